// The Tune panel (web/js/tune/*) in headless Chromium: the page's
// tune equals `fuzzynav tune` for 1 and 3 workers, bad input is one line
// naming the field, a click on the scatter previews without editing, Apply is
// one undoable edit (undone with Ctrl+Z), Compare shows before and after on
// the validation seed, equal to the CLI's batch.
//
// Needs release builds of the page and the CLI:
//   cargo build --release -p fuzzynav-cli && trunk build --release
// Small episodes/budget keep it quick.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, useBrowser, openPage, cli, useTempDir } from './helpers.mjs';

const ARGS = { seed: 4, episodes: 16, budget: 10 };

/** The CLI's tune report without its provenance (spec §14: which build and
 *  which document made it), which only the command line writes; the rest is
 *  the page's report byte for byte. */
function cliReport(args) {
  const { fuzzynav: _build, scenario_sha256: _sha, ...rest } = JSON.parse(cli(args));
  assert.ok(_build && typeof _sha === 'string', 'the CLI report carries its provenance');
  return rest;
}

let page, log;
const tmp = useTempDir('e2e-tune-', { under: path.join(ROOT, 'target') });

useBrowser(async ({ browser, server }) => {
  ({ page, log } = await openPage(browser, server.url, { viewport: { width: 1400, height: 900 } }));
  await page.waitForFunction(() => document.body.dataset.tuneReady === 'true', null, { timeout: 30000 });
});

let report;

test('playground.tune equals `fuzzynav tune` for 1 and 3 workers', async (t) => {
  const want = cliReport(['tune', 'paper-static', '--seed', String(ARGS.seed), '--episodes', String(ARGS.episodes), '--budget', String(ARGS.budget), '--threads', '2']);
  assert.equal(want.scenario, 'paper-static');
  for (const workers of [1, 3]) {
    const got = await page.evaluate((o) => playground.tune(o), { ...ARGS, workers });
    assert.deepEqual(got, want, `${workers} worker(s)`);
    const st = await page.evaluate(() => playground.tuneState());
    assert.equal(st.state, 'done');
    assert.equal(st.workers, workers);
    assert.equal(st.evaluations.length, want.evaluations, 'every evaluation reached the scatter');
    t.diagnostic(`${workers} worker(s): ${st.evaluations.length} evaluations in ${st.ms.toFixed(0)} ms`);
  }
  report = want;
  // The panel shows it: the report's four rows, and a drawn scatter.
  const rows = await page.$$eval('#tune-report tbody tr', (trs) => trs.map((tr) => tr.dataset.row));
  assert.deepEqual(rows, ['start', 'best', 'sign', 'saturation']);
  assert.match(await page.textContent('#tune-status'), /^Done: /);
  // How sure it is: the validation collision rate with its Wilson interval,
  // and the paired comparison with sign and saturation in words.
  const cells = await page.$$eval('#tune-report tbody tr[data-row="best"] td', (tds) => tds.map((td) => td.textContent));
  const [lo, hi] = want.confidence.collision_rate.best;
  assert.equal(cells[4], `${(100 * want.validation.best.collision_rate).toFixed(1)} % (${(100 * lo).toFixed(1)}–${(100 * hi).toFixed(1)})`);
  const verdict = await page.textContent('#tune-verdict');
  for (const [p, other] of [[want.confidence.best_vs_sign, 'sign'], [want.confidence.best_vs_saturation, 'saturation']]) {
    const words = { 'not distinguishable': `Not distinguishable from ${other}`, 'less safe': `Worse than ${other}`, safer: `Safer than ${other}` }[p.verdict];
    assert.ok(verdict.includes(words), `${verdict} says ${words}`);
    assert.ok(verdict.includes(`it collided alone in ${p.worse} validation episodes, ${other} alone in ${p.better}`), verdict);
  }
  assert.deepEqual(log.errors, []);
  assert.deepEqual(log.consoleErrors, []);
});

test('params, symmetric and a scenario of its own: still the CLI\'s report', async () => {
  const doc = await page.evaluate(() => playground.wasm.preset('paper-dynamic'));
  doc.name = 'dynamic, mine';
  await page.evaluate((d) => playground.setScenario(d), doc);
  const file = path.join(tmp(), 'mine.json');
  fs.writeFileSync(file, await page.evaluate(() => playground.wasm.scenarioToJson(playground.scenario())));
  const want = cliReport(['tune', file, '--seed', '2', '--episodes', '8', '--budget', '6', '--params', 'all', '--symmetric', '--margin', '0.2']);
  const got = await page.evaluate(() => playground.tune({ seed: 2, episodes: 8, budget: 6, params: 'all', symmetric: true, margin: 0.2, workers: 2 }));
  assert.equal(got.scenario, 'dynamic, mine');
  assert.deepEqual(got, want);
  await page.evaluate(() => playground.undo()); // back to paper-static
  assert.equal(await page.evaluate(() => playground.scenario().name), 'paper-static');
});

test('bad input: one line naming the field, nothing runs', async () => {
  const reject = (o) => page.evaluate((o) => playground.tune(o).then(() => null, (e) => e.message), o);
  for (const [opts, field] of [
    [{ episodes: 0 }, /^episodes must be between 1 and \d+, got 0$/],
    [{ budget: 1e9 }, /^budget must be between 1 and \d+, got 1000000000$/],
    [{ seed: -1 }, /^seed must be between 0 and \d+, got -1$/],
    [{ seed: 1.5 }, /^seed must be a whole number, got "1.5"$/],
    [{ workers: 0 }, /^workers must be between 1 and 64, got 0$/],
    [{ params: 'rules' }, /^params must be one of consequents, centers, widths, all, got "rules"$/],
    [{ symmetric: 'yes' }, /^symmetric must be true or false/],
    [{ margin: 0.9 }, /^margin must be a number between 0 and 0.5, got "0.9"$/],
    [{ z: -1 }, /^z must be a number between 0 and 5, got "-1"$/],
    [{ fields: 'wide' }, /^fields must be one of batch, mixed, got "wide"$/],
    [{ start: 'sign' }, /^start must be one of saturation, current, got "sign"$/],
    [{ finalists: 51 }, /^finalists must be between 0 and 50, got 51$/],
    [{ budgett: 3 }, /^unknown tune option "budgett"$/],
  ]) {
    const msg = await reject(opts);
    assert.ok(msg !== null, `${JSON.stringify(opts)} was accepted`);
    assert.match(msg, field);
    assert.ok(!msg.includes('\n'), 'one line');
  }
  // The form says it too, in the panel, and nothing starts.
  await page.fill('#tune-budget', '2.5');
  await page.click('#tune-run');
  assert.equal(await page.isVisible('#tune-error'), true);
  assert.equal(await page.textContent('#tune-error'), 'error: budget must be a whole number, got "2.5"');
  assert.equal((await page.evaluate(() => playground.tuneState())).state, 'done', 'the last result stays');
  await page.fill('#tune-budget', String(ARGS.budget));
  await page.locator('#tune-budget').dispatchEvent('change');
  assert.equal(await page.isVisible('#tune-error'), false, 'the line goes once the value is fixed');
});

test('a click on the scatter previews a candidate without editing; Apply is one edit, undone by Ctrl+Z', async () => {
  // Run from the form, as a user would.
  await page.selectOption('#tune-params', 'all'); // the default, as the CLI's
  await page.fill('#tune-seed', String(ARGS.seed));
  await page.fill('#tune-episodes', String(ARGS.episodes));
  await page.fill('#tune-budget', String(ARGS.budget));
  await page.fill('#tune-workers', '2');
  // Symmetry shows the tuner's default for this scenario (mirrored: on),
  // and the form sends nothing the user did not set, as the CLI without flags.
  assert.equal(await page.isChecked('#tune-symmetric'), true);
  await page.fill('#tune-margin', '');
  await page.click('#tune-run');
  await page.waitForFunction(() => playground.tuneState().state === 'done', null, { timeout: 60000 });
  assert.deepEqual((await page.evaluate(() => playground.tuneState())).report, report, 'the Tune button = the CLI');
  const before = await page.evaluate(() => playground.scenario());
  const undo0 = await page.evaluate(() => playground.undoState());
  // Preview: a real click on candidate 3's point.
  await page.locator('#tune-scatter').scrollIntoViewIfNeeded();
  const pt = await page.evaluate(() => playground.tunePointClient(3));
  assert.ok(pt, 'candidate 3 is on the scatter');
  await page.mouse.click(pt.x, pt.y);
  assert.equal(await page.getAttribute('#tune-preview', 'data-active'), 'true');
  assert.match(await page.textContent('#tune-preview'), /Previewing candidate/);
  assert.notEqual((await page.evaluate(() => playground.tuneState())).selected, null);
  assert.deepEqual(await page.evaluate(() => playground.scenario()), before, 'a preview is not an edit');
  assert.deepEqual(await page.evaluate(() => playground.undoState()), undo0);
  // The keyboard walks the candidates, Escape stops.
  const sel = (await page.evaluate(() => playground.tuneState())).selected;
  await page.keyboard.press('ArrowRight');
  assert.equal((await page.evaluate(() => playground.tuneState())).selected, (sel + 1) % report.evaluations);
  await page.keyboard.press('Escape');
  assert.equal((await page.evaluate(() => playground.tuneState())).selected, null);
  await page.keyboard.press('ArrowLeft');
  assert.equal((await page.evaluate(() => playground.tuneState())).selected, report.evaluations - 1);
  await page.click('#tune-preview-clear');
  assert.equal(await page.getAttribute('#tune-preview', 'data-active'), 'false');
  // Apply the best: one edit that changes only `fuzzy`.
  await page.click('#tune-apply');
  const applied = await page.evaluate(() => playground.scenario());
  assert.deepEqual(applied.fuzzy, report.best);
  assert.deepEqual({ ...applied, fuzzy: null }, { ...before, fuzzy: null }, 'only fuzzy changed');
  assert.deepEqual(await page.evaluate(() => playground.undoState()), { undo: undo0.undo + 1, redo: 0 }, 'one edit');
  await page.locator('#scene').focus();
  await page.keyboard.press('Control+z');
  assert.deepEqual(await page.evaluate(() => playground.scenario()), before, 'Ctrl+Z takes the tuned controller back');
  await page.keyboard.press('Control+Shift+Z');
  assert.deepEqual((await page.evaluate(() => playground.scenario())).fuzzy, report.best, 'and redo puts it back');
  await page.evaluate(() => playground.undo());
  assert.deepEqual(log.errors, []);
});

test('Compare runs the batch on the validation seed before and after, as the CLI\'s batch', async () => {
  await page.click('#tune-compare');
  await page.waitForFunction(() => document.querySelectorAll('#tune-compare-table tbody tr[data-row]').length === 2, null, { timeout: 60000 });
  const rows = await page.$$eval('#tune-compare-table tbody tr', (trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
  assert.match(rows[0][0], new RegExp(`^before \\(seed ${report.validation.seed}\\)`));
  assert.match(rows[1][0], /^after/);
  const got = await page.evaluate(() => playground.tuneCompare({ workers: 3 }));
  for (const [key, fuzzy] of [['before', null], ['after', report.best]]) {
    const doc = await page.evaluate(() => playground.scenario());
    if (fuzzy) doc.fuzzy = fuzzy;
    const file = path.join(tmp(), `${key}.json`);
    fs.writeFileSync(file, JSON.stringify(doc));
    const want = JSON.parse(cli(['batch', '--scenario', file, '--seed', String(report.validation.seed), '--episodes', String(ARGS.episodes)]));
    assert.deepEqual(got[key], want.summary.controllers.find((c) => c.controller === 'fuzzy'), key);
  }
  assert.equal(rows[0][2], String(got.before.collisions));
  assert.equal(rows[1][2], String(got.after.collisions));
});

test('Stop early validates the best so far; Cancel changes nothing', async () => {
  const stopped = await page.evaluate(async () => {
    const p = playground.tune({ seed: 9, episodes: 40, budget: 400, workers: 2 });
    await new Promise((resolve) => {
      const tick = () => (playground.tuneState().done >= 3 ? resolve() : setTimeout(tick, 20));
      tick();
    });
    playground.tuneStop();
    return p;
  });
  assert.equal(stopped.stopped, true);
  assert.ok(stopped.evaluations >= 3 && stopped.evaluations < 400);
  assert.equal(typeof stopped.validation.best.collision_rate, 'number', 'the best so far was validated');
  const before = await page.evaluate(() => playground.scenario());
  const cancelled = await page.evaluate(async () => {
    const p = playground.tune({ seed: 9, episodes: 40, budget: 400, workers: 2 });
    await new Promise((resolve) => setTimeout(resolve, 300));
    playground.tuneCancel();
    return p.then(() => 'resolved', (e) => e.name);
  });
  assert.equal(cancelled, 'CancelledError');
  assert.equal((await page.evaluate(() => playground.tuneState())).state, 'cancelled');
  assert.deepEqual(await page.evaluate(() => playground.scenario()), before);
  assert.deepEqual(log.consoleErrors, []);
});
