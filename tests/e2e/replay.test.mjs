// The timeline (spec §11) in a real browser: seek/state against
// the CLI's trace, playing on to the CLI's metrics, the scene's time keys, a
// link that opens at t, figure downloads (PNG 2×, SVG), the trace CSV
// download, and axe-core's accessibility audit.
// Needs the CLI built first: cargo build --release -p fuzzynav-cli

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { useBrowser, openPage, base64url, cli, focusedLook, useTempDir } from './helpers.mjs';

const require = createRequire(import.meta.url);
const AXE = require.resolve('axe-core/axe.min.js');

const web = useBrowser();
const tmp = useTempDir('fuzzynav-replay-');

/** The CLI's trace and metrics for a scenario document. */
function cliTrace(doc, name) {
  const file = path.join(tmp(), `${name}.json`);
  const trace = path.join(tmp(), `${name}.csv`);
  fs.writeFileSync(file, JSON.stringify(doc));
  const out = cli(['run', file, '--trace', trace]);
  const csv = fs.readFileSync(trace, 'utf8');
  return { csv, metrics: JSON.parse(out).robots };
}

/** Rows of a trace CSV at time t (one per robot still moving), as numbers. */
function rowsAt(csv, t) {
  return csv.trim().split('\n').slice(1).map((l) => l.split(','))
    .filter((c) => Number(c[0]) === t)
    .map((c) => ({ t: Number(c[0]), controller: c[1], x: Number(c[2]), y: Number(c[3]), heading: Number(c[4]), omega: Number(c[5]), e: Number(c[6]), case: Number(c[7]) }));
}

function assertStateIsRow(state, rows, t) {
  assert.equal(state.t, t, 'time shown');
  assert.ok(rows.length > 0, `the CLI has rows at t = ${t}`);
  for (const row of rows) {
    const r = state.robots.find((x) => x.controller === row.controller);
    assert.ok(r, `robot ${row.controller} in state()`);
    for (const key of ['x', 'y', 'heading', 'omega', 'e', 'case']) {
      assert.equal(r[key], row[key], `${row.controller}.${key} at t = ${t}`);
    }
  }
}

describe('timeline', () => {
  it('seek(t) shows the CLI trace row at t; playing on gives the CLI metrics', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const pg = (fn, ...a) => page.evaluate(fn, ...a);
    const doc = await pg(() => { window.playground.setScenario(window.playground.wasm.preset('paper-dynamic')); return window.playground.scenario(); });
    const ref = cliTrace(doc, 'dynamic');
    // Forward seeks simulate up to t; backward ones rebuild the past.
    const dt = doc.dt;
    for (const k of [120, 37, 250, 0, 1, 199]) {
      const t = k * dt;
      const shown = await pg((x) => window.playground.seek(x), t);
      assert.equal(shown, t);
      assertStateIsRow(await pg(() => window.playground.state()), rowsAt(ref.csv, t), t);
    }
    // Seeking changes neither the scenario nor the run: play on from t = 19.9 s.
    assert.deepEqual(await pg(() => window.playground.scenario()), doc);
    await pg(() => window.playground.seek(5));
    await pg(() => { window.playground.step(1e6); });
    assert.deepEqual(await pg(() => window.playground.metrics()), ref.metrics);
    // Bad input: one line naming the field, nothing changes.
    const t0 = await pg(() => window.playground.time());
    for (const bad of [-1, NaN, 'abc', null]) {
      const msg = await pg((b) => { try { window.playground.seek(b); return null; } catch (e) { return e.message; } }, bad);
      assert.match(msg, /^seek: t must be a finite number of seconds ≥ 0, got /);
    }
    assert.equal(await pg(() => window.playground.time()), t0);
    assert.deepEqual(log.errors, []);
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });

  it('the scene\'s time keys step back and forth; the scrubber shows the time', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const pg = (fn, ...a) => page.evaluate(fn, ...a);
    const dt = await pg(() => window.playground.scenario().dt);
    await pg(() => window.playground.seek(30));
    await page.locator('#scene').focus();
    await page.keyboard.press('ArrowLeft');
    assert.equal(await pg(() => window.playground.time()), Math.round(30 / dt - 1) * dt);
    await page.keyboard.press('Shift+ArrowLeft');
    assert.equal(await pg(() => window.playground.time()), Math.round(30 / dt - 11) * dt);
    await page.keyboard.press('ArrowRight');
    assert.equal(await pg(() => window.playground.time()), Math.round(30 / dt - 10) * dt);
    await page.keyboard.press('Home');
    assert.equal(await pg(() => window.playground.time()), 0);
    await page.keyboard.press('End');
    assert.equal(await pg(() => window.playground.time()), Math.round(30 / dt) * dt);
    const slider = page.locator('#time-scrub');
    assert.equal(await slider.getAttribute('max'), String(Math.round(30 / dt)));
    // The scrubber itself: a keyboard step on it goes back one step.
    await slider.focus();
    await page.keyboard.press('ArrowLeft');
    assert.equal(await pg(() => window.playground.time()), Math.round(30 / dt - 1) * dt);
    assert.match(await page.locator('#time-shown').textContent(), /^29\.90 s · step 299 of 300$/);
    // Space on the scene plays from the step shown, and pauses.
    await page.locator('#scene').focus();
    await page.keyboard.press('Space');
    assert.equal(await page.locator('#btn-play').getAttribute('aria-pressed'), 'true');
    await page.keyboard.press('Space');
    assert.equal(await page.locator('#btn-play').getAttribute('aria-pressed'), 'false');
    // Clicking a time plot seeks there.
    await page.locator('#plot-omega').scrollIntoViewIfNeeded();
    const box = await page.locator('#plot-omega').boundingBox();
    await page.mouse.click(box.x + 48 + 5, box.y + box.height / 2);
    assert.ok(await pg(() => window.playground.time()) < 5, 'near the start');
    // The live region says what each robot does.
    await page.waitForFunction(() => /fuzzy: (case|arrived)/.test(document.getElementById('scene-summary').textContent), null, { timeout: 5000 });
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('a URL with t opens at t', async () => {
    const doc = await (async () => {
      const { page, ctx } = await openPage(web.browser, web.server.url);
      const d = await page.evaluate(() => window.playground.wasm.preset('paper-static'));
      await ctx.close();
      return d;
    })();
    const ref = cliTrace(doc, 'static');
    const { page, ctx, log } = await openPage(web.browser, `${web.server.url}#s=${base64url(JSON.stringify(doc))}&t=12.3`);
    const state = await page.evaluate(() => window.playground.state());
    const t = 123 * doc.dt;
    assertStateIsRow(state, rowsAt(ref.csv, t), t);
    assert.equal(await page.locator('#time-scrub').inputValue(), '123');
    // "Copy link at t" gives a link with the time.
    await ctx.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: web.server.url });
    await page.click('#btn-copy-link-t');
    const url = await page.evaluate(() => navigator.clipboard.readText());
    assert.match(url, /#s=[A-Za-z0-9_-]+&t=12\.3$/);
    assert.deepEqual(log.errors, []);
    await ctx.close();
    // A bad time says so and opens at 0.
    const bad = await openPage(web.browser, `${web.server.url}#s=${base64url(JSON.stringify(doc))}&t=soon`);
    assert.equal(await bad.page.evaluate(() => window.playground.time()), 0);
    assert.match(await bad.page.locator('#notices').textContent(), /the link's time t must be a finite number of seconds ≥ 0, got "soon"/);
    await bad.ctx.close();
  });

  it('downloads figures (PNG 2×, SVG) and the trace CSV equal to the CLI\'s', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const doc = await page.evaluate(() => window.playground.scenario());
    const shownT = await page.evaluate(() => window.playground.seek(40));
    const save = async (button) => {
      const [dl] = await Promise.all([page.waitForEvent('download'), page.click(button)]);
      const file = path.join(tmp(), dl.suggestedFilename());
      await dl.saveAs(file);
      return { name: dl.suggestedFilename(), bytes: fs.readFileSync(file) };
    };
    for (const fig of ['scene', 'omega', 'x', 'y', 'e']) {
      await page.selectOption('#fig-select', fig);
      const canvasId = fig === 'scene' ? 'scene' : `plot-${fig}`;
      const size = await page.evaluate((id) => { const r = document.getElementById(id).getBoundingClientRect(); return { w: Math.round(r.width), h: Math.round(r.height) }; }, canvasId);
      const png = await save('#btn-fig-png');
      assert.match(png.name, /\.png$/);
      assert.equal(png.bytes.subarray(0, 8).toString('hex'), '89504e470d0a1a0a', `${fig}: PNG signature`);
      assert.equal(png.bytes.readUInt32BE(16), 2 * size.w, `${fig}: PNG width is 2×`);
      assert.equal(png.bytes.readUInt32BE(20), 2 * size.h, `${fig}: PNG height is 2×`);
      // Content: decode it in the page and count distinct colours.
      const colours = await page.evaluate(async (b64) => {
        const blob = new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' });
        const bmp = await createImageBitmap(blob);
        const c = new OffscreenCanvas(bmp.width, bmp.height);
        const g = c.getContext('2d');
        g.drawImage(bmp, 0, 0);
        const px = g.getImageData(0, 0, bmp.width, bmp.height).data;
        const seen = new Set();
        for (let i = 0; i < px.length; i += 4 * 7) seen.add((px[i] << 16) | (px[i + 1] << 8) | px[i + 2]);
        return seen.size;
      }, png.bytes.toString('base64'));
      assert.ok(colours > 20, `${fig}: the PNG has content (${colours} colours)`);
      const svg = await save('#btn-fig-svg');
      assert.match(svg.name, /\.svg$/);
      const info = await page.evaluate((text) => {
        const d = new DOMParser().parseFromString(text, 'image/svg+xml');
        const root = d.documentElement;
        return {
          root: root.nodeName,
          error: d.querySelector('parsererror')?.textContent ?? null,
          paths: d.querySelectorAll('path').length,
          texts: [...d.querySelectorAll('text')].map((t) => t.textContent),
          width: root.getAttribute('width'),
        };
      }, svg.bytes.toString('utf8'));
      assert.equal(info.error, null, `${fig}: SVG parses`);
      assert.equal(info.root, 'svg');
      assert.equal(info.width, String(size.w));
      assert.ok(info.paths > 10, `${fig}: SVG has ${info.paths} paths`);
      for (const c of doc.controllers) assert.ok(info.texts.some((t) => t.includes(c)), `${fig}: legend names ${c}`);
      assert.ok(info.texts.some((t) => /\[m\]|\[s\]/.test(t)), `${fig}: axis titles`);
    }
    // The trace CSV, byte for byte the CLI's (no mid-run edits here).
    const csv = await save('#btn-trace-csv');
    assert.equal(csv.bytes.toString('utf8'), cliTrace(doc, 'default').csv);
    assert.equal(await page.evaluate(() => window.playground.time()), shownT, 'the download changed nothing shown');
    assert.deepEqual(log.errors, []);
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });

  it('a burst of downloads past Chromium\'s ten a second all arrive', async () => {
    // Chromium drops a page's eleventh download within a second without a
    // word; the page spaces them out instead.
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const names = [];
    page.on('download', (dl) => names.push(dl.suggestedFilename()));
    const clicks = 13;
    for (let i = 0; i < clicks; i++) await page.click('#btn-trace-csv');
    const deadline = Date.now() + 20000;
    while (names.length < clicks && Date.now() < deadline) await new Promise((r) => setTimeout(r, 100));
    assert.equal(names.length, clicks, `${names.length} of ${clicks} downloads arrived`);
    assert.ok(names.every((n) => n.endsWith('-trace.csv')));
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('an edit while a past step is shown continues the run from there', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    const pg = (fn, ...a) => page.evaluate(fn, ...a);
    await pg(() => window.playground.seek(30));
    const t = await pg(() => window.playground.seek(10));
    // An edit, as the radius field or handle makes it.
    await pg(() => window.playground._app.edit((d) => { d.obstacles[0].radius *= 1.1; }));
    assert.equal(await pg(() => window.playground.time()), t);
    assert.equal(await pg(() => window.playground.headTime()), t, 'the steps after t = 10 s were dropped');
    assert.match(await page.locator('#notices').textContent(), /Edited at t = 10\.0 s/);
    await ctx.close();
  });

  it('leaving a field unchanged while a past step is shown drops nothing', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    const pg = (fn, ...a) => page.evaluate(fn, ...a);
    await pg(() => window.playground.seek(19));
    const head = await pg(() => window.playground.headTime());
    await pg(() => window.playground.seek(12));
    // Focus the disc radius field and leave it without typing: its change
    // handler re-applies the same value.
    await page.focus('#in-disc');
    await page.locator('#in-disc').dispatchEvent('change');
    await page.locator('#in-disc').blur();
    assert.equal(await pg(() => window.playground.headTime()), head, 'no step after t = 12 s was dropped');
    assert.doesNotMatch(await page.locator('#notices').textContent(), /Edited at t/);
    await ctx.close();
  });

  it('axe-core finds no serious or critical violations', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => window.playground.seek(20));
    // Evaluated through the devtools protocol: the page's CSP forbids inline scripts.
    await page.evaluate(fs.readFileSync(AXE, 'utf8'));
    const result = await page.evaluate(async () => {
      const r = await window.axe.run(document, { resultTypes: ['violations'] });
      return r.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.map((n) => n.target.join(' ')).slice(0, 5) }));
    });
    const bad = result.filter((v) => v.impact === 'serious' || v.impact === 'critical');
    // Keyboard: Tab reaches the scene and every timeline and figure control,
    // each with a visible focus outline.
    await page.evaluate(() => document.activeElement?.blur());
    const reached = new Map();
    for (let i = 0; i < 80; i += 1) {
      await page.keyboard.press('Tab');
      const f = await focusedLook(page);
      if (f.id) reached.set(f.id, f.outline !== 'none' && f.outlineWidth >= 2);
    }
    for (const id of ['scene', 'time-scrub', 'btn-latest', 'fig-select', 'btn-fig-png', 'btn-fig-svg', 'btn-trace-csv', 'btn-copy-link-t']) {
      assert.ok(reached.has(id), `Tab reaches #${id}`);
      assert.ok(reached.get(id), `#${id} shows a focus outline`);
    }
    if (process.env.AXE_REPORT) console.log(JSON.stringify(result, null, 1));
    assert.deepEqual(bad, [], JSON.stringify(bad, null, 1));
    await ctx.close();
  });

  it('axe-core finds no serious or critical violations on a phone (390×844)', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url, { viewport: { width: 390, height: 844 } });
    await page.waitForFunction(() => document.body.dataset.batchReady === 'true', null, { timeout: 30000 });
    await page.evaluate(fs.readFileSync(AXE, 'utf8'));
    const result = await page.evaluate(async () => {
      const r = await window.axe.run(document, { resultTypes: ['violations'] });
      return r.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.map((n) => n.target.join(' ')).slice(0, 5) }));
    });
    const bad = result.filter((v) => v.impact === 'serious' || v.impact === 'critical');
    assert.deepEqual(bad, [], JSON.stringify(bad, null, 1));
    await ctx.close();
  });
});
