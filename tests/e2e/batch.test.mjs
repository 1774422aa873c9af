// Batch mode in the page: the worker pool's summary equals the
// CLI's, for any worker count; Cancel stops a run; the page stays responsive.
//
// Needs a release build of the page and of the CLI (scripts/test.sh does both):
//   trunk build --release && cargo build --release -p fuzzynav-cli
// The page's API: playground.batch({seed, episodes, workers, controllers})
// → Promise of the summary, playground.batchCancel(), playground.batchState()
// (web/js/batch/panel.js).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, useBrowser, openPage, cli, useTempDir } from './helpers.mjs';

const ALL = ['fuzzy', 'sign', 'saturation'];

function cliSummary(seed, episodes) {
  return JSON.parse(cli(['batch', '--seed', String(seed), '--episodes', String(episodes)]));
}

let page, log;
const tmp = useTempDir('e2e-batch-', { under: path.join(ROOT, 'target') });
useBrowser(async ({ browser, server }) => {
  ({ page, log } = await openPage(browser, server.url, { viewport: { width: 1400, height: 900 } }));
  await page.waitForFunction(() => document.body.dataset.batchReady === 'true', null, { timeout: 20000 });
});

const summaries = {};

test('seed 7, 200 episodes: the same summary with the pool, 1 worker and 3 workers', async (t) => {
  const pool = await page.evaluate(() => navigator.hardwareConcurrency);
  for (const workers of [undefined, 1, 3]) {
    const got = await page.evaluate(
      ({ workers, ALL }) => playground.batch({ seed: 7, episodes: 200, workers, controllers: ALL }),
      { workers, ALL },
    );
    const st = await page.evaluate(() => playground.batchState());
    assert.equal(st.state, 'done');
    assert.equal(st.workers, workers ?? Math.max(1, pool));
    assert.equal(got.episodes, 200);
    summaries[st.workers === 1 ? 'one' : st.workers === 3 ? 'three' : 'pool'] = got;
    t.diagnostic(`${st.workers} worker(s): 200 episodes in ${st.ms.toFixed(0)} ms`);
  }
  assert.deepEqual(summaries.one, summaries.pool, '1 worker vs the pool');
  assert.deepEqual(summaries.three, summaries.pool, '3 workers vs the pool');
  // The panel shows it: one row per controller, success rate as in the summary.
  const rows = await page.$$eval('#batch-table tbody tr', (trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
  assert.deepEqual(rows.map((r) => r[0]), ALL);
  assert.equal(rows[0][1], `${(100 * summaries.pool.controllers[0].success_rate).toFixed(1)} %`);
  assert.deepEqual(log.errors, []);
  assert.deepEqual(log.consoleErrors, []);
});

test('seed 7, 200 episodes: the page summary equals `fuzzynav batch --seed 7 --episodes 200`', async () => {
  const want = cliSummary(7, 200);
  assert.deepEqual(want.config.controllers, ALL, 'the CLI default compares all three controllers');
  assert.ok(summaries.pool, 'the page ran the batch');
  assert.deepEqual(summaries.pool, want.summary);
});

test('the Run button uses the panel inputs, clamped to the core limits', async () => {
  const lim = await page.evaluate(() => playground.wasm.batchLimits());
  await page.fill('#batch-episodes', String(lim.max_episodes + 5));
  await page.locator('#batch-episodes').dispatchEvent('change');
  assert.equal(await page.inputValue('#batch-episodes'), String(lim.max_episodes));
  await page.fill('#batch-episodes', '0');
  await page.locator('#batch-episodes').dispatchEvent('change');
  assert.equal(await page.inputValue('#batch-episodes'), '1');
  await page.fill('#batch-seed', '-3');
  await page.locator('#batch-seed').dispatchEvent('change');
  assert.equal(await page.inputValue('#batch-seed'), '0');
  await page.fill('#batch-seed', '7');
  await page.fill('#batch-episodes', '40');
  await page.click('#batch-run');
  await page.waitForFunction(() => playground.batchState().state === 'done', null, { timeout: 30000 });
  const st = await page.evaluate(() => playground.batchState());
  const active = await page.evaluate(() => playground.scenario().controllers);
  const controllers = ALL.filter((k) => active.includes(k));
  assert.deepEqual(st.config.controllers, controllers.length ? controllers : ALL);
  assert.equal(st.config.seed, 7);
  assert.equal(st.config.episodes, 40);
  const api = await page.evaluate((c) => playground.batch({ seed: 7, episodes: 40, workers: 1, controllers: c }), st.config.controllers);
  assert.deepEqual(st.summary, api, 'the button and the API agree');
  // The pairs table under the results: one row per two controllers, the
  // summary's own counts and p (spec §13's pairs, computed by the core).
  const n = st.summary.controllers.length;
  const pairRows = await page.$$eval('#batch-pairs tbody tr', (trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
  assert.equal(pairRows.length, (n * (n - 1)) / 2);
  for (const [k, p] of st.summary.pairs.entries()) {
    assert.equal(pairRows[k][0], `${p.a} vs ${p.b}`);
    assert.equal(pairRows[k][1], `${p.collided_only_a} / ${p.collided_only_b}`);
    assert.ok(Math.abs(Number(pairRows[k][2]) - p.mcnemar_p) <= 0.0005 + 0.05 * p.mcnemar_p, `${pairRows[k].join(' | ')} vs p = ${p.mcnemar_p}`);
  }
});

test('Cancel stops a long batch, shows "cancelled", and the page stays responsive meanwhile', async () => {
  await page.fill('#batch-seed', '3');
  await page.fill('#batch-episodes', '500000');
  await page.click('#batch-run');
  await page.waitForFunction(() => playground.batchState().done > 0, null, { timeout: 30000 });
  assert.equal(await page.isDisabled('#batch-run'), true);
  assert.equal(await page.isEnabled('#batch-cancel'), true);
  // Responsive: animation frames keep coming and a click is handled at once.
  const probe = await page.evaluate(() => new Promise((resolve) => {
    let frames = 0;
    const t0 = performance.now();
    const tick = () => { frames++; if (performance.now() - t0 < 1000) requestAnimationFrame(tick); else finish(); };
    let clickDelay = null;
    const btn = document.createElement('button');
    btn.addEventListener('click', () => { clickDelay = performance.now() - clickAt; });
    document.body.append(btn);
    const clickAt = performance.now();
    setTimeout(() => btn.click(), 0);
    const progressAt0 = playground.batchState().done;
    let finished = false;
    function finish() {
      if (finished) return;
      finished = true;
      btn.remove();
      resolve({ frames, clickDelay, progressed: playground.batchState().done - progressAt0 });
    }
    // If animation frames stop altogether, fail on the frame count below
    // instead of hanging until the runner's timeout.
    setTimeout(finish, 5000);
    requestAnimationFrame(tick);
  }));
  assert.ok(probe.frames >= 20, `rAF kept firing during the batch (${probe.frames} frames in 1 s)`);
  assert.ok(probe.clickDelay !== null && probe.clickDelay < 250, `a click was handled in ${probe.clickDelay} ms`);
  assert.ok(probe.progressed > 0, 'the batch progressed meanwhile');
  // A real click on the page's own control, too.
  await page.click('#batch-cancel');
  await page.waitForFunction(() => playground.batchState().state === 'cancelled', null, { timeout: 5000 });
  const a = await page.evaluate(() => ({ done: playground.batchState().done, bar: document.getElementById('batch-progress').value }));
  await page.waitForTimeout(600);
  const b = await page.evaluate(() => ({ done: playground.batchState().done, bar: document.getElementById('batch-progress').value }));
  assert.deepEqual(b, a, 'progress stopped');
  assert.ok(a.done < 500000);
  assert.match(await page.textContent('#batch-status'), /Cancelled/);
  assert.equal(await page.getAttribute('#batch-panel', 'data-state'), 'cancelled');
  assert.equal(await page.isEnabled('#batch-run'), true);
  assert.equal(await page.isDisabled('#batch-cancel'), true);
  // The API's promise rejects with a CancelledError, and the next run works.
  const rejected = await page.evaluate(async () => {
    const p = playground.batch({ seed: 1, episodes: 500000 });
    await new Promise((r) => setTimeout(r, 200));
    playground.batchCancel();
    try { await p; return null; } catch (err) { return err.name; }
  });
  assert.equal(rejected, 'CancelledError');
  const again = await page.evaluate((ALL) => playground.batch({ seed: 7, episodes: 200, controllers: ALL }), ALL);
  assert.deepEqual(again, summaries.pool);
});

test('the batch runs the scenario on screen, names it, marks it stale, and keeps it through a cancel', async () => {
  // Steeper consequents and a saturation boundary of its own, on a route of its own.
  const base = await page.evaluate(() => playground.wasm.preset('paper-static'));
  const mine = structuredClone(base);
  mine.name = 'steep & moved';
  mine.fuzzy.consequents = mine.fuzzy.consequents.map((y) => 1.5 * y);
  mine.goal = { x: 3, y: 11 };
  await page.evaluate((doc) => playground.setScenario(doc), mine);
  const got = await page.evaluate((ALL) => playground.batch({ seed: 5, episodes: 60, workers: 2, controllers: ALL }), ALL);
  const file = path.join(tmp(), 'mine.json');
  fs.writeFileSync(file, await page.evaluate(() => playground.wasm.scenarioToJson(playground.scenario())));
  const want = JSON.parse(cli(['batch', '--scenario', file, '--seed', '5', '--episodes', '60']));
  assert.deepEqual(got, want.summary, 'the page batch equals `fuzzynav batch --scenario FILE`');
  const paper = cliSummary(5, 60).summary;
  const fz = (s) => s.controllers.find((c) => c.controller === 'fuzzy');
  assert.notDeepEqual(fz(got), fz(paper), 'the edited fuzzy controller changed the fuzzy figures');
  // The panel names the scenario it ran, and says when that is no longer the one on screen.
  const ran = () => page.evaluate(() => ({ text: document.getElementById('batch-scenario').textContent, stale: document.getElementById('batch-scenario').dataset.stale, st: playground.batchState() }));
  let r = await ran();
  assert.match(r.text, /steep & moved/);
  assert.equal(r.stale, 'false');
  assert.equal(r.st.scenario, 'steep & moved');
  // Moving an obstacle does not matter to a batch (its fields are random)...
  await page.evaluate(() => { const d = playground.scenario(); d.obstacles[0].x += 1; playground.setScenario(d); });
  assert.equal((await ran()).stale, 'false', 'obstacles are not part of a batch');
  // ...the robot does.
  await page.evaluate(() => { const d = playground.scenario(); d.robot.speed = 0.25; playground.setScenario(d); });
  r = await ran();
  assert.equal(r.stale, 'true');
  assert.equal(r.st.stale, true);
  assert.match(r.text, /stale/);
  // Undo brings the scenario back: the results are current again.
  await page.evaluate(() => playground.undo());
  assert.equal((await ran()).stale, 'false', 'undo makes them current again');
  // A cancelled run leaves the previous results on show.
  const rowsBefore = await page.$$eval('#batch-table tbody tr', (trs) => trs.map((tr) => tr.textContent));
  await page.evaluate(async () => {
    const p = playground.batch({ seed: 9, episodes: 500000 });
    await new Promise((res) => setTimeout(res, 300));
    playground.batchCancel();
    await p.catch(() => {});
  });
  r = await ran();
  assert.equal(r.st.state, 'cancelled');
  assert.deepEqual(r.st.summary, got, 'the previous summary is kept');
  assert.deepEqual(await page.$$eval('#batch-table tbody tr', (trs) => trs.map((tr) => tr.textContent)), rowsBefore);
  assert.match(await page.textContent('#batch-status'), /previous results are still shown/);
  assert.match(r.text, /steep & moved/);
  await page.evaluate(() => playground.setScenario(playground.wasm.preset('paper-static')));
});

// The timing figures (1,000 episodes with the pool and with 1 worker) are
// benchmarks, not tests: crates/fuzzynav-bench/web/driver.mjs, page_batch_ms_*.
