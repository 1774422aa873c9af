// General fuzzy controllers on the page (spec §16): a document
// with an `fll` controller switches the page to its whole wasm module
// (App.useWholeModule) and runs as `fuzzynav run --trace` says; the
// controller-file Import brings any two-input engine in as
// `fuzzynav import FILE --as NAME` does, or shows the validator's line and
// changes nothing; Export, the batch panel and the Tune panel give the CLI's
// bytes for such a controller. Every step is real input (the file input,
// the menus, the buttons) compared with the CLI.
//
// Needs a release build of the page and of the CLI (scripts/test.sh does both):
//   cargo build --release -p fuzzynav-cli && trunk build --release

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { ROOT, CLI, useBrowser, openPage, cli, cliResult, base64url, nextFrames, useTempDir, writeDoc, twoSteps } from './helpers.mjs';

const FIS = path.join(ROOT, 'crates', 'fuzzynav-engine', 'tests', 'fixtures', 'mamdani.fis');
const FLL = path.join(ROOT, 'crates', 'fuzzynav', 'src', 'scenario', 'mamdani-pd.fll');

const web = useBrowser();
const tmp = useTempDir('fuzzynav-general-');

/** Writes `doc` to a file of the temporary folder and returns its path. */
function save(doc, name) {
  return writeDoc(tmp(), doc, name);
}

/** Asserts that two trace CSVs are equal, naming the first line that differs. */
function sameTrace(got, want, what) {
  assert.ok(want.split('\n').length > 10, `${what}: the CLI's trace is too short`);
  if (got === want) return;
  const a = got.split('\n'), b = want.split('\n');
  const k = a.findIndex((line, i) => line !== b[i]);
  assert.fail(`${what}: traces differ first at line ${k + 1}:\n  page: ${a[k]}\n  CLI:  ${b[k]}`);
}

/** `fuzzynav run FILE --trace` of a document. */
function cliTrace(file) {
  const csv = `${file}.csv`;
  cli(['run', file, '--trace', csv]);
  return fs.readFileSync(csv, 'utf8');
}

/** The page's own Sim run to the end in uneven chunks (as frames step it),
 *  then its trace (the recording, completed to the end). */
function pageRunTrace(page) {
  return page.evaluate(() => {
    for (let i = 0; i < 60; i += 1) window.playground.step(13);
    return window.playground.runTraceCsv();
  });
}

/** An init script that notes when the page's boot ended (main.js sets
 *  body[data-ready] after its first render), on the page's clock. */
const NOTE_READY = () => {
  new MutationObserver((_, o) => {
    if (document.body?.dataset.ready) { /** @type {any} */ (window).__readyAt = performance.now(); o.disconnect(); }
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
};

/** Whether the page has fetched its whole module's .wasm, and runs on it.
 *  `atBoot` (pages opened with NOTE_READY only): whether that fetch started
 *  before the boot ended; the batch panel may fetch the module later, once
 *  the page is idle, so only that start tells what the first frame loaded. */
function moduleState(page) {
  return page.evaluate(() => {
    const full = document.getElementById('fz-boot').dataset.fullWasm;
    const entries = performance.getEntriesByType('resource').filter((r) => full && r.name.endsWith(full.replace(/^\.\//, '')));
    const readyAt = /** @type {any} */ (window).__readyAt;
    const state = { whole: window.playground._app.whole, fetched: entries.length > 0, hasFull: Boolean(full) };
    return readyAt === undefined ? state : { ...state, atBoot: entries.some((r) => r.startTime <= readyAt) };
  });
}

const presetMenu = (page) => page.$$eval('#preset-select option', (os) => os.filter((o) => !o.disabled).map((o) => o.value));

test('a plain page stays lean; a link with a general controller boots on the whole module and runs as `fuzzynav run --trace`', async () => {
  const doc = JSON.parse(cli(['show', 'mamdani']));
  assert.ok(doc.controllers.some((c) => typeof c === 'object' && c.fll), 'the mamdani preset has a general controller');

  const { page: plain, ctx: plainCtx } = await openPage(web.browser, web.server.url, { init: NOTE_READY });
  const lean = await moduleState(plain);
  assert.ok(lean.hasFull, 'the build has a lean first-frame module');
  assert.deepEqual({ whole: lean.whole, atBoot: lean.atBoot, hasFull: lean.hasFull }, { whole: false, atBoot: false, hasFull: true }, 'nothing loads the whole module at boot');
  assert.ok(!(await presetMenu(plain)).includes('mamdani'), 'the lean page does not offer mamdani');
  // The console API's setScenario switches too (and the preset menu then offers mamdani).
  await plain.evaluate((d) => window.playground.setScenario(d), doc);
  assert.equal((await moduleState(plain)).whole, true);
  assert.deepEqual(await plain.evaluate(() => window.playground.scenario()), doc);
  assert.equal(await plain.inputValue('#preset-select'), 'mamdani');
  await plainCtx.close();

  // Import JSON (the toolbar's file input) of such a document, on a lean page.
  const { page: imp, ctx: impCtx } = await openPage(web.browser, web.server.url);
  assert.equal((await moduleState(imp)).whole, false);
  const json = path.join(tmp(), 'mamdani-import.json');
  fs.writeFileSync(json, JSON.stringify(doc));
  await imp.setInputFiles('#file-import', json);
  await imp.waitForFunction(() => window.playground.scenario().name === 'mamdani', null, { timeout: 20000 });
  assert.deepEqual(await imp.evaluate(() => window.playground.scenario()), doc);
  assert.equal((await moduleState(imp)).whole, true);
  sameTrace(await pageRunTrace(imp), cliTrace(save(doc, 'mamdani-imported')), 'the imported JSON');
  await impCtx.close();

  const { page, ctx, log } = await openPage(web.browser, `${web.server.url}#s=${base64url(JSON.stringify(doc))}`);
  assert.deepEqual(await moduleState(page), { whole: true, fetched: true, hasFull: true });
  assert.deepEqual(await page.evaluate(() => window.playground.scenario()), doc, 'the linked document is on screen');
  assert.equal(await page.$$eval('#notices .banner', (bs) => bs.length), 0, 'no "could not read the link" notice');
  const state = await page.evaluate(() => window.playground.state());
  assert.deepEqual(state.robots.map((r) => r.name), ['fuzzy', 'sign', 'saturation', 'mamdani']);
  const file = save(doc, 'mamdani');
  const want = cliTrace(file);
  sameTrace(await pageRunTrace(page), want, 'the page\'s Sim');
  sameTrace(await page.evaluate(() => window.playground.traceCsv()), want, 'traceCsv');

  // The preset menu offers mamdani once the whole module runs the page: a
  // real choice of paper-static and back loads it again.
  const menu = await presetMenu(page);
  assert.ok(menu.includes('mamdani') && menu.includes('paper-static'), menu.join(', '));
  assert.equal(await page.inputValue('#preset-select'), 'mamdani');
  await page.selectOption('#preset-select', 'paper-static');
  assert.equal(await page.evaluate(() => window.playground.scenario().name), 'paper-static');
  await page.selectOption('#preset-select', 'mamdani');
  assert.deepEqual(await page.evaluate(() => window.playground.scenario()), doc);
  // Undo and redo through the toolbar's buttons bring either back.
  await page.click('#btn-undo');
  assert.equal(await page.evaluate(() => window.playground.scenario().name), 'paper-static');
  await page.click('#btn-redo');
  assert.deepEqual(await page.evaluate(() => window.playground.scenario()), doc);
  await nextFrames(page);
  assert.deepEqual(log.errors, []);
  assert.deepEqual(log.consoleErrors, []);
  await ctx.close();
});

test('Import of a two-input .fis/.fll adds a general controller: `fuzzynav import FILE --as NAME --into DOC`, or the validator\'s line and no change', async () => {
  const { page, ctx, log } = await openPage(web.browser, web.server.url, { viewport: { width: 1400, height: 900 } });
  assert.equal((await moduleState(page)).whole, false);
  const start = await page.evaluate(() => window.playground.scenario());
  assert.equal(start.name, 'paper-static');

  // The FIS file: its engine's name, `mamdani`, is free in paper-static.
  await page.setInputFiles('#file-import-controller', FIS);
  await page.waitForFunction(() => window.playground.scenario().controllers.length === 4, null, { timeout: 20000 });
  const want1 = JSON.parse(cli(['import', FIS, '--as', 'mamdani', '--into', save(start, 'start')]));
  const got1 = await page.evaluate(() => window.playground.scenario());
  assert.deepEqual(got1, want1);
  assert.equal((await moduleState(page)).whole, true, 'the import switched the page to the whole module');
  sameTrace(await pageRunTrace(page), cliTrace(save(got1, 'imported')), 'the imported scenario');

  // Again: the name is taken, so it is `mamdani-2`.
  await page.setInputFiles('#file-import-controller', FIS);
  await page.waitForFunction(() => window.playground.scenario().controllers.length === 5, null, { timeout: 20000 });
  const got2 = await page.evaluate(() => window.playground.scenario());
  assert.deepEqual(got2, JSON.parse(cli(['import', FIS, '--as', 'mamdani-2', '--into', save(got1, 'got1')])));

  // The preset's own FLL, named by its `Engine: mamdani-pd`.
  await page.setInputFiles('#file-import-controller', FLL);
  await page.waitForFunction(() => window.playground.scenario().controllers.length === 6, null, { timeout: 20000 });
  const got3 = await page.evaluate(() => window.playground.scenario());
  assert.deepEqual(got3, JSON.parse(cli(['import', FLL, '--as', 'mamdani-pd', '--into', save(got2, 'got2')])));

  // An input bound to no signal: the validator's one line (the CLI's, after
  // `error: `), said next to the Import button; the scenario is unchanged.
  const bad = path.join(tmp(), 'speed.fll');
  fs.writeFileSync(bad, fs.readFileSync(FLL, 'utf8').replace('InputVariable: de', 'InputVariable: speed').replaceAll(' de is ', ' speed is '));
  const refused = cliResult(['import', bad, '--as', 'speed', '--into', save(got3, 'got3')]);
  assert.equal(refused.status, 1);
  const line = refused.stderr.replace(/^error: /, '').trim();
  assert.match(line, /^controllers\[6\]\.fll has input speed, which is bound to no signal/);
  await page.setInputFiles('#file-import-controller', bad);
  await page.waitForFunction((m) => [...document.querySelectorAll('.field-note')].some((n) => n.textContent === `Could not import speed.fll: ${m}`), line, { timeout: 20000 });
  assert.deepEqual(await page.evaluate(() => window.playground.scenario()), got3);
  assert.deepEqual(log.errors, []);
  await ctx.close();
});

test('Export of a general controller is `fuzzynav export DOC --format fll --controller NAME`; FIS is refused with the CLI\'s line', async () => {
  const { page, ctx } = await openPage(web.browser, web.server.url, { viewport: { width: 1400, height: 900 } });
  await page.setInputFiles('#file-import-controller', FIS);
  await page.waitForFunction(() => window.playground.scenario().controllers.length === 4, null, { timeout: 20000 });
  const doc = await page.evaluate(() => window.playground.scenario());
  const file = save(doc, 'export');
  // The import picked the new controller in the editor's menu; pick it by
  // hand too (from the paper's controller), as a user would.
  await page.selectOption('#fuzzy-target', '0');
  await page.selectOption('#fuzzy-target', '3');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-export-fll')]);
  const saved = path.join(tmp(), 'out.fll');
  await download.saveAs(saved);
  assert.equal(fs.readFileSync(saved, 'utf8'), cli(['export', file, '--format', 'fll', '--controller', 'mamdani']));
  const r = cliResult(['export', file, '--format', 'fis', '--controller', 'mamdani']);
  assert.equal(r.status, 1);
  const line = r.stderr.replace(/^error: /, '').trim();
  await page.click('#btn-export-fis');
  await page.waitForFunction((m) => [...document.querySelectorAll('#notices .notice-message')].some((n) => n.textContent === m), line, { timeout: 20000 });
  // The paper's controller still exports as before.
  await page.selectOption('#fuzzy-target', '0');
  assert.equal(await page.evaluate(() => window.playground.exportController('fis')), cli(['export', file, '--format', 'fis']));
  await ctx.close();
});

test('the batch panel runs a general controller: its row is `fuzzynav batch --scenario DOC`\'s', async () => {
  const doc = JSON.parse(cli(['show', 'mamdani']));
  const { page, ctx, log } = await openPage(web.browser, `${web.server.url}#s=${base64url(JSON.stringify(doc))}`, { viewport: { width: 1400, height: 900 } });
  await page.waitForFunction(() => document.body.dataset.batchReady === 'true', null, { timeout: 30000 });
  const want = JSON.parse(cli(['batch', '--scenario', save(doc, 'batch'), '--seed', '5', '--episodes', '24']));
  await page.fill('#batch-seed', '5');
  await page.fill('#batch-episodes', '24');
  await page.click('#batch-run');
  await page.waitForFunction(() => window.playground.batchState().state === 'done', null, { timeout: 120000 });
  const st = await page.evaluate(() => window.playground.batchState());
  assert.deepEqual(st.summary, want.summary);
  const row = want.summary.controllers.find((c) => c.controller === 'mamdani');
  assert.ok(row, 'the CLI ran mamdani');
  const rows = await page.$$eval('#batch-table tbody tr', (trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
  const shown = rows.find((r) => r[0] === 'mamdani');
  assert.ok(shown, rows.map((r) => r[0]).join(', '));
  assert.equal(shown[1], `${(100 * row.success_rate).toFixed(1)} %`);
  assert.deepEqual(log.errors, []);
  await ctx.close();
});

test('the Tune panel tunes a general controller picked in its menu: `fuzzynav tune DOC --controller NAME`\'s report', async () => {
  const doc = JSON.parse(cli(['show', 'mamdani']));
  const { page, ctx, log } = await openPage(web.browser, `${web.server.url}#s=${base64url(JSON.stringify(doc))}`, { viewport: { width: 1400, height: 900 } });
  await page.waitForFunction(() => document.body.dataset.tuneReady === 'true', null, { timeout: 30000 });
  const options = await page.$$eval('#tune-controller option', (os) => os.map((o) => o.value));
  assert.deepEqual(options, ['fuzzy', 'mamdani'], 'the menu offers the general controller');
  const file = save(doc, 'tune');
  const { fuzzynav: _build, scenario_sha256: _sha, ...want } = JSON.parse(cli(['tune', file, '--seed', '3', '--controller', 'mamdani', '--episodes', '8', '--budget', '5', '--threads', '2']));
  await page.selectOption('#tune-controller', 'mamdani');
  await page.selectOption('#tune-params', 'all');
  await page.fill('#tune-seed', '3');
  await page.fill('#tune-episodes', '8');
  await page.fill('#tune-budget', '5');
  await page.fill('#tune-workers', '2');
  await page.click('#tune-run');
  await page.waitForFunction(() => ['done', 'error'].includes(window.playground.tuneState().state), null, { timeout: 240000 });
  const st = await page.evaluate(() => window.playground.tuneState());
  assert.equal(st.state, 'done', st.error ?? '');
  assert.deepEqual(st.report, want);
  assert.equal(st.report.controller, 'mamdani');
  assert.equal(typeof st.report.best, 'string', 'the best is the FLL text');
  // Apply puts the best into that controller's `fll` (as `tune --out`), one undoable edit.
  await page.click('#tune-apply');
  const after = await page.evaluate(() => window.playground.scenario());
  assert.equal(after.controllers[3].fll, want.best);
  assert.deepEqual(after.controllers.slice(0, 3), doc.controllers.slice(0, 3));
  assert.deepEqual(log.errors, []);
  await ctx.close();
});

test('the fuzzy editor shows a two-input general controller\'s control surface, ω as `fuzzynav eval DOC --controller NAME`, with its robot\'s (e, ė) now', async () => {
  const doc = JSON.parse(cli(['show', 'mamdani']));
  const { page, ctx, log } = await openPage(web.browser, `${web.server.url}#s=${base64url(JSON.stringify(doc))}`, { viewport: { width: 1400, height: 900 } });
  assert.equal(await page.isVisible('#fig-surface'), false, 'no surface for the paper\'s controller');
  await page.selectOption('#fuzzy-target', '3');
  await page.waitForSelector('#fig-surface', { state: 'visible', timeout: 10000 });
  await nextFrames(page);
  const s = await page.evaluate(() => window.playground.fuzzyEditor().surface);
  assert.ok(s, 'the surface is drawn');
  assert.deepEqual([s.x.name, s.y.name], ['e', 'de']);
  assert.equal(s.omega.length, s.xs.length * s.ys.length);
  // The same points, in the same order, through the CLI's evaluator.
  const csv = ['e,de', ...s.ys.flatMap((y) => s.xs.map((x) => `${x},${y}`))].join('\n') + '\n';
  const r = spawnSync(CLI, ['eval', save(doc, 'surface'), '--controller', 'mamdani'], { input: csv, encoding: 'utf8', maxBuffer: 64 << 20 });
  assert.equal(r.status, 0, r.stderr);
  const want = r.stdout.trim().split('\n').slice(1).map(Number);
  assert.deepEqual(s.omega, want);
  assert.ok(Math.min(...want) < 0 && Math.max(...want) > 0, 'the surface turns both ways');
  // The marked point is what the mamdani robot's controller read at its
  // latest step, the one that led to the step shown: e then (the trace's e
  // of the step before) and ė = (e_k − e_{k−1})/dt; stepped with the Step button.
  const { ea, eb } = await twoSteps(page, 3);
  const p = await page.evaluate(() => window.playground.fuzzyEditor().surface.point);
  assert.equal(p.x, eb);
  assert.equal(p.y, (eb - ea) / doc.dt);
  const box = await page.locator('#surface-canvas').boundingBox();
  assert.ok(p.client.x > box.x && p.client.x < box.x + box.width && p.client.y > box.y && p.client.y < box.y + box.height, 'the marker is on the map');
  // Picking the paper's controller hides it again.
  await page.selectOption('#fuzzy-target', '0');
  await nextFrames(page);
  assert.equal(await page.isVisible('#fig-surface'), false);
  assert.deepEqual(log.errors, []);
  await ctx.close();
});
