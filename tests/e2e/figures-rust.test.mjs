// Figures from one renderer (spec §15): the page's `playground.figureSvg`
// and its SVG download give the same bytes as `fuzzynav figure` for the same
// document, kind, size and time, over every preset and every kind.
//
// Needs a release build of the page and of the CLI (scripts/test.sh does
// both): trunk build --release && cargo build --release -p fuzzynav-cli
// (FUZZYNAV_CLI=path/to/fuzzynav picks another build of the CLI).

import { describe, it, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { useBrowser, openPage, cli, requireCli, useTempDir } from './helpers.mjs';

const KINDS = ['scene', 'omega', 'x', 'y', 'e'];

const web = useBrowser();
const tmp = useTempDir('fuzzynav-figures-');

before(() => {
  requireCli();
});

/** `fuzzynav figure` of a document, as text (SVG on stdout). */
function cliFigure(doc, kind, { width, height, t }) {
  const file = path.join(tmp(), `${doc.name || 'doc'}.json`);
  fs.writeFileSync(file, JSON.stringify(doc));
  const args = ['figure', file, '--kind', kind, '--width', String(width), '--height', String(height), '--out', '-'];
  if (t !== undefined && t !== null) args.push('--t', String(t));
  return cli(args);
}

describe('figures from the Rust renderer', () => {
  it('playground.figureSvg gives the CLI\'s bytes for every preset and every kind', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const presets = await page.evaluate(() => window.playground.wasm.presets().map((p) => p.name));
    assert.ok(presets.length >= 5, `presets: ${presets}`);
    for (const name of presets) {
      const doc = await page.evaluate((n) => {
        window.playground.setScenario(window.playground.wasm.preset(n));
        return window.playground.scenario();
      }, name);
      for (const kind of KINDS) {
        // Some at the end of the run (the default), some at a time inside it.
        const opts = kind === 'scene' || kind === 'x'
          ? { width: 610, height: kind === 'scene' ? 430 : 230, t: 12.3 }
          : { width: 700, height: 250 };
        const svg = await page.evaluate(([k, o]) => window.playground.figureSvg(k, o), [kind, opts]);
        const want = cliFigure(doc, kind, opts);
        assert.ok(svg === want, `${name} ${kind}: the page's SVG differs from the CLI's (${svg.length} vs ${want.length} bytes)`);
        assert.ok(svg.includes(`${doc.name} · `), `${name} ${kind}: the title names the scenario`);
      }
    }
    // Bad input is one clear error naming the field.
    const err = await page.evaluate(() => window.playground.figureSvg('bogus').then(() => 'no error', (e) => e.message));
    assert.match(err, /kind must be one of scene, omega, x, y, e/);
    const err2 = await page.evaluate(() => window.playground.figureSvg('scene', { width: 12.5 }).then(() => 'no error', (e) => e.message));
    assert.match(err2, /width must be a whole number of pixels/);
    const err3 = await page.evaluate(() => window.playground.figureSvg('omega', { t: -3 }).then(() => 'no error', (e) => e.message));
    assert.match(err3, /t must be from 0 to the scenario's t_max/);
    assert.deepEqual(log.errors, []);
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });

  it('the SVG download is the CLI\'s figure at the on-screen size and the time shown', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => window.playground.setScenario(window.playground.wasm.preset('paper-dynamic')));
    const t = await page.evaluate(() => window.playground.seek(21.5));
    const doc = await page.evaluate(() => window.playground.scenario());
    for (const kind of KINDS) {
      await page.selectOption('#fig-select', kind);
      const id = kind === 'scene' ? 'scene' : `plot-${kind}`;
      const size = await page.evaluate((i) => {
        const r = document.getElementById(i).getBoundingClientRect();
        return { width: Math.round(r.width), height: Math.round(r.height) };
      }, id);
      const button = page.locator('#btn-fig-svg');
      await button.scrollIntoViewIfNeeded();
      const box = await button.boundingBox();
      const [dl] = await Promise.all([
        page.waitForEvent('download'),
        page.mouse.click(box.x + box.width / 2, box.y + box.height / 2),
      ]);
      const file = path.join(tmp(), dl.suggestedFilename());
      await dl.saveAs(file);
      const got = fs.readFileSync(file, 'utf8');
      const want = cliFigure(doc, kind, { ...size, t });
      assert.ok(got === want, `${kind}: the download differs from \`fuzzynav figure --t ${t}\` (${got.length} vs ${want.length} bytes)`);
    }
    assert.equal(await page.evaluate(() => window.playground.time()), t, 'the download changed nothing shown');
    assert.deepEqual(log.errors, []);
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });
});
