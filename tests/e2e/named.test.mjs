// A scenario that names its controllers (spec §12, schema version 3) on the
// page: the legend, the explanation and the batch name every robot by its
// name; the batch runs the document's own entries, as `fuzzynav batch
// --scenario FILE` does; the on/off boxes leave the named list as it is
// (they edit lists of kind names only). The page's list of robots, which
// adds, renames and removes controllers, is tested in controllers.test.mjs.
// Needs release builds of the page and the CLI:
//   cargo build --release -p fuzzynav-cli && trunk build --release
//   node --test tests/e2e/named.test.mjs

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { useBrowser, openPage, cli, useTempDir } from './helpers.mjs';

const web = useBrowser();
const tmp = useTempDir('fuzzynav-named-');

/** paper-static with four controllers, two of them named with their own parameters. */
function namedDoc() {
  const doc = JSON.parse(cli(['show', 'paper-static']));
  doc.version = 3;
  const wide = { ...doc.fuzzy, sets: doc.fuzzy.sets.map((s) => ({ ...s, width: s.width * 1.5 })) };
  doc.controllers = ['fuzzy', 'sign', { name: 'fuzzy-wide', kind: 'fuzzy', fuzzy: wide }, { name: 'sat-45', kind: 'saturation', boundary: Math.PI / 4 }];
  return doc;
}

describe('named controllers on the page', () => {
  it('a version 3 document: robots named in the legend and the explanation, the batch equals the CLI\'s, the boxes keep the list', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const doc = namedDoc();
    await page.evaluate((d) => window.playground.setScenario(d), doc);
    await page.evaluate(() => window.playground.step(50));
    const st = await page.evaluate(() => window.playground.state().robots.map((r) => [r.name, r.kind]));
    assert.deepEqual(st, [['fuzzy', 'fuzzy'], ['sign', 'sign'], ['fuzzy-wide', 'fuzzy'], ['sat-45', 'saturation']]);
    const legend = await page.$$eval('#legend .chip-name', (els) => els.map((e) => e.textContent));
    assert.deepEqual(legend, ['fuzzy', 'sign', 'fuzzy-wide', 'sat-45']);
    assert.doesNotMatch(await page.textContent('body'), /\[object Object\]/);
    // Each chip's dot has the renderer's colour for its robot: four robots, four colours.
    const dots = await page.$$eval('#legend .chip .dot', (els) => els.map((e) => getComputedStyle(e).backgroundColor));
    assert.equal(new Set(dots).size, 4, dots.join());

    // Explain the named robot with a real click on its chip.
    await page.locator('#legend label', { hasText: 'fuzzy-wide' }).click();
    await page.waitForFunction(() => /Why the fuzzy-wide robot turns/.test(document.querySelector('#explain')?.textContent ?? ''));

    // The on/off boxes say which kinds run and do not edit a named list.
    const boxes = await page.$$eval('.controllers input[type="checkbox"]', (els) => els.map((e) => [e.id, e.checked, e.disabled]));
    assert.deepEqual(boxes.map((b) => b[2]), boxes.map(() => true), JSON.stringify(boxes));
    assert.deepEqual((await page.evaluate(() => window.playground.scenario())).controllers, doc.controllers);

    // The page's batch runs the document's entries, as the CLI does on the same file.
    const file = path.join(tmp(), 'named.json');
    fs.writeFileSync(file, JSON.stringify(await page.evaluate(() => window.playground.scenario())));
    const want = JSON.parse(cli(['batch', '--scenario', file, '--seed', '5', '--episodes', '30'])).summary;
    await page.waitForFunction(() => document.body.dataset.batchReady === 'true', null, { timeout: 30000 });
    await page.fill('#batch-seed', '5');
    await page.fill('#batch-episodes', '30');
    await page.click('#batch-run');
    await page.waitForFunction(() => window.playground.batchState().state === 'done', null, { timeout: 60000 });
    const got = await page.evaluate(() => window.playground.batchState().summary);
    assert.deepEqual(got, want);
    assert.equal(got.pairs.length, 6);
    assert.equal(await page.textContent('#batch-controllers'), 'fuzzy, sign, fuzzy-wide, sat-45');
    assert.equal(await page.locator('#batch-pairs tbody tr').count(), 6);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });
});
