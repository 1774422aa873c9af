// Regression tests of what a new user tripped over on the page, in its
// details: number fields and their steps, narrow columns, disabled
// buttons, the controller import's focus, the scene's live text, Compare
// after applying a candidate, drops and lesson files, file names, the
// planner mode select and plurals in the lesson. Real keyboard, mouse and
// touch input in headless Chromium; a dropped file is a DataTransfer
// dispatched as dragover + drop events (a test cannot drag a file in from the
// desktop), and a file chosen in a picker goes in with setInputFiles.
// Each of these failed on the page before its fix.
// Run from the repo root after `trunk build --release`:
//   node --test tests/e2e/defects-polish.test.mjs

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, nextFrames, focusedLook, retype } from './helpers.mjs';

const web = useBrowser();

/** Waits for two animation frames (the page draws in requestAnimationFrame). */

/** Every number field on the page that is shown, with whether the browser finds its value valid. */
const numberFields = (page) => page.evaluate(() => [...document.querySelectorAll('input[type="number"]')]
  .filter((el) => el.getClientRects().length > 0)
  .map((el) => ({
    id: el.id || el.getAttribute('aria-label') || el.closest('label')?.textContent.trim(),
    value: el.value, min: el.min, step: el.step, valid: el.checkValidity(),
  })));

/** Focuses a field with a real click and presses a key on it; returns its value after. */
async function pressOn(page, selector, key) {
  const field = page.locator(selector);
  await field.scrollIntoViewIfNeeded();
  await field.click();
  await page.keyboard.press(key);
  await nextFrames(page);
  return field.inputValue();
}

/** What tells a button's look apart: text colour, fill, border. */
const look = (page, selector) => page.$eval(selector, (el) => {
  const cs = getComputedStyle(el);
  return { color: cs.color, background: cs.backgroundColor, border: `${cs.borderTopStyle} ${cs.borderTopColor}`, opacity: cs.opacity };
});

/** Dispatches a drop of `files` ([{name, text, type}]) on the scene, as a drag from the desktop ends. */
const dropFiles = (page, files) => page.evaluate((files) => {
  const dt = new DataTransfer();
  for (const f of files) dt.items.add(new File([f.text], f.name, { type: f.type ?? 'text/plain' }));
  const target = document.querySelector('#scene');
  target.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
  target.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
}, files);

const noticeTexts = (page) => page.$$eval('#notices .banner', (bs) => bs.map((b) => b.textContent));

describe('polish regressions', () => {
  it('every number field\'s value is valid for the browser, and ↑/↓ step to round values', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    for (const name of await page.evaluate(() => window.playground.wasm.presets().map((p) => p.name))) {
      await page.evaluate((n) => window.playground.setScenario(window.playground.wasm.preset(n)), name);
      await nextFrames(page);
      const bad = (await numberFields(page)).filter((f) => !f.valid);
      assert.deepEqual(bad, [], `${name}: fields the browser calls invalid`);
    }
    await page.evaluate(() => window.playground.setScenario(window.playground.wasm.preset('paper-static')));
    // The inspector's fields too, for the start, the goal and an obstacle (selected from the keyboard).
    await page.locator('#scene').focus();
    for (const key of ['s', 'g', '1']) {
      await page.keyboard.press(key);
      await nextFrames(page);
      const bad = (await numberFields(page)).filter((f) => !f.valid);
      assert.deepEqual(bad, [], `inspector after "${key}": fields the browser calls invalid`);
    }
    await page.keyboard.press('Escape');

    assert.equal(await pressOn(page, '#in-tmax', 'ArrowUp'), '310');
    assert.equal(await page.evaluate(() => window.playground.scenario().t_max), 310);
    assert.equal(await pressOn(page, '#in-tmax', 'ArrowDown'), '300');
    assert.equal(await pressOn(page, '#in-omega', 'ArrowUp'), '0.35');
    assert.equal(await page.evaluate(() => window.playground.scenario().robot.omega_max), 0.35);
    assert.equal(await pressOn(page, '#in-omega', 'ArrowDown'), '0.3');
    assert.equal(await pressOn(page, '#in-dt', 'ArrowUp'), '0.11');
    assert.equal(await page.evaluate(() => window.playground.scenario().dt), 0.11);
    assert.equal(await pressOn(page, '#in-dt', 'ArrowDown'), '0.1');
    assert.equal(await pressOn(page, '#in-boundary', 'ArrowUp'), '31');
    assert.equal(await pressOn(page, '#in-boundary', 'ArrowDown'), '30');
    assert.equal(await pressOn(page, '#in-speed', 'ArrowUp'), '0.25');
    assert.equal(await pressOn(page, '#in-disc', 'ArrowDown'), '0.45');
    // A set's centre (−π/2) and width (π/12): the next round value, not ± 1.
    const centre = 'input[aria-label="center of set 1"]';
    const width = 'input[aria-label="width of set 1"]';
    assert.equal(await pressOn(page, centre, 'ArrowUp'), '-1.57');
    assert.equal(await page.evaluate(() => window.playground.scenario().fuzzy.sets[0].center), -1.57);
    assert.equal(await pressOn(page, centre, 'ArrowDown'), '-1.58');
    assert.equal(await pressOn(page, width, 'ArrowUp'), '0.27');
    assert.equal(await page.evaluate(() => window.playground.scenario().fuzzy.sets[0].width), 0.27);
    assert.equal(await pressOn(page, width, 'ArrowDown'), '0.26');
    // ↓ stops at the smallest round value the validator allows (ω_max > 0).
    await page.locator('#in-omega').click();
    await page.keyboard.press('Control+A');
    await page.keyboard.type('0.1');
    await page.keyboard.press('Enter');
    for (let k = 0; k < 4; k += 1) await page.keyboard.press('ArrowDown');
    await nextFrames(page);
    assert.equal(await page.inputValue('#in-omega'), '0.05');
    const bad = (await numberFields(page)).filter((f) => !f.valid);
    assert.deepEqual(bad, [], 'after stepping, every field is still valid');
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('at 1280 px the sets and rules tables show every parameter and "μ now", and the batch table its digits and that it scrolls', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    // A width typed as 1e-300 (valid: widths need only be > 0) is shown as
    // the number it is, not as "1.00".
    const width = page.locator('#rules tbody tr[data-index="0"] input[data-field="width"]');
    await retype(page, width, '1e-300', 'Enter');
    await page.waitForFunction(() => window.playground.scenario().fuzzy.sets[0].width === 1e-300);
    await nextFrames(page);
    assert.ok(Number(await width.inputValue()) === 1e-300, `the field shows ${await width.inputValue()}`);
    // Every parameter and consequent field shows its whole text ("-1.5708",
    // "1e-300"), and the last columns sit inside the panel, not past its edge.
    const cut = await page.$$eval('#rules input[type="number"], #rule-table input[type="number"]', (els) => els
      .filter((el) => el.getClientRects().length > 0)
      .map((el) => {
        const c = document.createElement('canvas').getContext('2d');
        const cs = getComputedStyle(el);
        c.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
        const room = el.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight);
        return { label: el.getAttribute('aria-label'), value: el.value, need: c.measureText(el.value).width, room };
      })
      .filter((f) => f.need > f.room + 0.5));
    assert.deepEqual(cut, [], 'fields whose value is cut off');
    const heads = await page.evaluate(() => ['#rules', '#rule-table'].map((sel) => {
      const table = document.querySelector(sel);
      const wrap = table.closest('.table-wrap').getBoundingClientRect();
      const last = [...table.querySelectorAll('thead th')].find((th) => /now$/.test(th.textContent)).getBoundingClientRect();
      return { sel, right: last.right, wrapRight: wrap.right, scrolls: table.closest('.table-wrap').scrollWidth > table.closest('.table-wrap').clientWidth + 1 };
    }));
    for (const h of heads) {
      assert.ok(h.right <= h.wrapRight + 0.5 && !h.scrolls, `${h.sel}'s "now" column ends at ${h.right.toFixed(0)} px, its panel at ${h.wrapRight.toFixed(0)}`);
    }

    // The batch table writes the mean path to the millimetre (19.026, not
    // 19.0), and a table wider than its panel says so (data-overflow, shown
    // by the CSS as a caption); at 1280 px it fits and says nothing.
    await page.fill('#batch-seed', '7');
    await page.fill('#batch-episodes', '20');
    await page.click('#batch-run');
    await page.waitForFunction(() => window.playground.batchState().state === 'done', null, { timeout: 60000 });
    await nextFrames(page);
    const batch = await page.evaluate(() => {
      const wrap = document.querySelector('#batch-table').closest('.table-wrap');
      const cells = [...document.querySelectorAll('#batch-table tbody tr')].map((tr) => [...tr.children].map((c) => c.textContent));
      return { cells, overflow: wrap.dataset.overflow, scrolls: wrap.scrollWidth > wrap.clientWidth + 1 };
    });
    const summary = await page.evaluate(() => window.playground.batchState().summary);
    for (const [k, c] of summary.controllers.entries()) {
      if (c.mean_path_length !== null) assert.equal(batch.cells[k][5], c.mean_path_length.toFixed(3), JSON.stringify(batch.cells[k]));
    }
    assert.equal(batch.overflow, String(batch.scrolls), JSON.stringify(batch));
    // On a 390 px phone the same table scrolls and says so.
    await page.setViewportSize({ width: 390, height: 844 });
    await page.waitForFunction(() => document.querySelector('#batch-table').closest('.table-wrap').dataset.overflow === 'true', null, { timeout: 5000 });
    const caption = await page.$eval('#batch-table', (t) => getComputedStyle(t.closest('.table-wrap'), '::before').content);
    assert.match(caption, /scrolls sideways/);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('disabled buttons look disabled (Undo/Redo, Run batch while it runs, Apply best before a tune)', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.waitForFunction(() => document.body.dataset.tuneReady === 'true', null, { timeout: 30000 });
    // Undo before any edit, then after one (typed in a field).
    assert.equal(await page.isDisabled('#btn-undo'), true);
    const undoOff = await look(page, '#btn-undo');
    await page.locator('#in-speed').click();
    await page.keyboard.press('ArrowUp');
    await page.locator('#scene').focus();
    assert.equal(await page.isDisabled('#btn-undo'), false);
    const undoOn = await look(page, '#btn-undo');
    assert.notDeepEqual(undoOff, undoOn, 'Undo looks the same disabled and enabled');
    assert.notEqual(undoOff.color, undoOn.color, 'a disabled Undo has greyed text');
    assert.notEqual(undoOff.border, undoOn.border, 'and another border');
    assert.deepEqual(await look(page, '#btn-redo'), undoOff, 'Redo (disabled) looks like Undo disabled');
    // Run batch: enabled, then disabled while it runs.
    await page.locator('#batch-run').scrollIntoViewIfNeeded();
    const runOn = await look(page, '#batch-run');
    await page.locator('#batch-episodes').fill('4000');
    await page.click('#batch-run');
    assert.equal(await page.isDisabled('#batch-run'), true);
    const runOff = await look(page, '#batch-run');
    assert.notEqual(runOff.color, runOn.color, 'a running batch\'s Run button has greyed text');
    assert.notEqual(runOff.background, runOn.background, 'and no accent fill');
    await page.click('#batch-cancel');
    await page.waitForFunction(() => !document.getElementById('batch-run').disabled, null, { timeout: 30000 });
    // Apply best before any tune, against the Tune button (the same kind, enabled).
    await page.locator('#tune-apply').scrollIntoViewIfNeeded();
    assert.equal(await page.isDisabled('#tune-apply'), true);
    const tuneRun = await page.$eval('#tune-panel button.primary:not(:disabled)', (b) => `#${b.id}`);
    const applyOff = await look(page, '#tune-apply');
    const tuneOn = await look(page, tuneRun);
    assert.notEqual(applyOff.color, tuneOn.color);
    assert.notEqual(applyOff.background, tuneOn.background);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('Tab reaches Import FIS/FLL with a visible focus ring; Enter opens the file picker', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    // The last control before the fuzzy panel: the list of robots' Add button.
    await page.focus('#ctl-add');
    await page.keyboard.press('Tab');
    const focus = await focusedLook(page);
    assert.equal(focus.text, 'Import FIS/FLL', JSON.stringify(focus));
    assert.ok(focus.w > 20 && focus.h > 10, `the focused element is visible (${focus.w}×${focus.h})`);
    assert.ok(focus.visible && focus.outline !== 'none' && focus.outlineWidth >= 2, JSON.stringify(focus));
    // A controller of another scenario, to tell the import apart.
    const fis = await page.evaluate(() => {
      const pg = window.playground;
      const keep = pg.scenario();
      const d = pg.wasm.preset('paper-static');
      d.fuzzy.consequents[6] = 0.25;
      pg.setScenario(d);
      return pg.exportController('fis').then((text) => { pg.setScenario(keep); return text; });
    });
    // Listen first, and let the listener's set-up reach the browser (one
    // round trip) before the key: else the picker can open unintercepted.
    const chooserP = page.waitForEvent('filechooser');
    await page.evaluate(() => 0);
    await page.keyboard.press('Enter');
    const chooser = await chooserP;
    assert.equal(chooser.isMultiple(), false);
    await chooser.setFiles({ name: 'k.fis', mimeType: 'text/plain', buffer: Buffer.from(fis) });
    await page.waitForFunction(() => window.playground.scenario().fuzzy.consequents[6] === 0.25);
    await ctx.close();
  });

  it('the scene\'s live text follows a keyboard move of the start and the deletion of an obstacle', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    const summary = () => page.textContent('#scene-summary');
    const status = () => page.textContent('#scene-status');
    await page.locator('#scene').focus();
    await page.keyboard.press('s');
    const start0 = await page.evaluate(() => window.playground.scenario().start);
    await page.keyboard.press('Shift+ArrowRight');
    await page.keyboard.press('ArrowUp');
    const start1 = await page.evaluate(() => window.playground.scenario().start);
    assert.ok(Math.abs(start1.x - start0.x - 1) < 1e-9 && Math.abs(start1.y - start0.y - 0.1) < 1e-9, JSON.stringify(start1));
    const place = `x ${start1.x.toFixed(2)} m, y ${start1.y.toFixed(2)} m`;
    await page.waitForFunction((p) => document.getElementById('scene-summary').textContent.includes(p), place, { timeout: 3000 });
    assert.match(await summary(), /Start selected/);
    assert.ok(!(await summary()).includes(`x ${start0.x.toFixed(2)} m, y ${start0.y.toFixed(2)} m`), 'the old place is not announced');
    assert.ok((await status()).includes(place), `status: ${await status()}`);
    // Delete obstacle 1, chosen with its digit key.
    const n0 = await page.evaluate(() => window.playground.scenario().obstacles.length);
    await page.keyboard.press('1');
    await page.waitForFunction(() => document.getElementById('scene-summary').textContent.includes('Obstacle 1 selected'), null, { timeout: 3000 });
    await page.keyboard.press('Delete');
    assert.equal(await page.evaluate(() => window.playground.scenario().obstacles.length), n0 - 1);
    await page.waitForFunction((n) => document.getElementById('scene-summary').textContent.includes(`${n} obstacle`), n0 - 1, { timeout: 3000 });
    assert.ok(!(await summary()).includes('Obstacle 1 selected'), `summary: ${await summary()}`);
    assert.match(await status(), /^Obstacle 1 deleted/);
    await ctx.close();
  });

  it('Compare after "Apply candidate k" compares candidate k; Compare and Batch say "reached"', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url, { viewport: { width: 1400, height: 900 } });
    await page.waitForFunction(() => document.body.dataset.tuneReady === 'true', null, { timeout: 30000 });
    const report = await page.evaluate(() => window.playground.tune({ seed: 4, episodes: 16, budget: 10, workers: 2 }));
    const evals = await page.evaluate(() => window.playground.tuneState().evaluations);
    // A candidate that is not the best, and whose controller differs from it.
    const best = Math.min(...evals.map((e) => e.objective));
    const k = evals.findIndex((e) => e.objective > best * 1.05 + 1e-9);
    assert.ok(k >= 0, 'a candidate worse than the best');
    await page.locator('#tune-scatter').scrollIntoViewIfNeeded();
    const pt = await page.evaluate((i) => window.playground.tunePointClient(i), k);
    await page.mouse.click(pt.x, pt.y);
    const picked = (await page.evaluate(() => window.playground.tuneState())).selected;
    assert.notEqual(picked, null);
    assert.equal(await page.textContent('#tune-apply'), `Apply candidate ${picked + 1}`);
    await page.click('#tune-apply');
    const applied = await page.evaluate(() => window.playground.scenario().fuzzy);
    assert.notDeepEqual(applied, report.best, 'the picked candidate is not the best');
    await page.click('#tune-compare');
    await page.waitForFunction(() => document.querySelectorAll('#tune-compare-table tbody tr[data-row]').length === 2, null, { timeout: 60000 });
    const rows = await page.$$eval('#tune-compare-table tbody tr', (trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
    assert.match(rows[1][0], new RegExp(`^after: candidate ${picked + 1} `));
    // The batch of the scenario on screen (candidate k applied) on the validation seed.
    const want = await page.evaluate(({ seed, episodes }) => window.playground.batch({ seed, episodes, workers: 2, controllers: ['fuzzy'] }), { seed: report.validation.seed, episodes: report.options.episodes });
    const fz = want.controllers.find((c) => c.controller === 'fuzzy');
    assert.equal(rows[1][2], String(fz.collisions), 'collisions of the applied candidate');
    assert.equal(rows[1][1], `${(100 * fz.success_rate).toFixed(1)} %`);
    assert.equal(rows[1][5], fz.mean_omega_total_variation.toFixed(3), 'mean ω TV of the applied candidate');
    // One word for an episode that got to the goal.
    const compareHead = await page.$$eval('#tune-compare-table thead th', (ths) => ths.map((t) => t.textContent));
    const batchHead = await page.$$eval('#batch-table thead th', (ths) => ths.map((t) => t.textContent));
    assert.ok(compareHead.includes('reached [%]') && batchHead.includes('reached [%]'), `${compareHead} / ${batchHead}`);
    assert.ok(![...compareHead, ...batchHead].some((t) => /success/i.test(t)));
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('drops: two files are named, a scenario .json loads, a lesson .json opens; a scenario as a lesson is told so', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const scenario = await page.evaluate(() => { const d = window.playground.wasm.preset('gap'); d.name = 'dropped scene'; return JSON.stringify(d); });
    const fis = await page.evaluate(() => window.playground.exportController('fis'));
    // A scenario .json: loaded as Import JSON loads it (one Back away from the one before).
    await dropFiles(page, [{ name: 'lecture.json', text: scenario, type: 'application/json' }]);
    await page.waitForFunction(() => window.playground.scenario().name === 'dropped scene', null, { timeout: 5000 });
    assert.ok((await noticeTexts(page)).some((t) => /Loaded “dropped scene” from lecture\.json/.test(t)));
    // Two files: the first is opened, and the notice names the one that was not.
    await dropFiles(page, [{ name: 'first.fis', text: fis }, { name: 'second.fll', text: 'x' }]);
    await page.waitForFunction(() => [...document.querySelectorAll('#notices .banner')].some((b) => /2 files dropped/.test(b.textContent)), null, { timeout: 5000 });
    const texts = await noticeTexts(page);
    assert.ok(texts.some((t) => /Only the first, first\.fis, was opened/.test(t) && /second\.fll/.test(t)), texts.join(' | '));
    await page.waitForFunction(() => [...document.querySelectorAll('#notices .banner')].some((b) => /Fuzzy controller from first\.fis/.test(b.textContent)), null, { timeout: 10000 });
    // A lesson .json dropped opens the lesson.
    const lesson = await page.evaluate(() => fetch('lessons/paper.json').then((r) => r.text()));
    await dropFiles(page, [{ name: 'paper.json', text: lesson, type: 'application/json' }]);
    await page.waitForFunction(() => window.playground.lesson().open, null, { timeout: 10000 });
    // A scenario chosen as a lesson file, on the card: "this is a scenario".
    await page.setInputFiles('#lesson-file', { name: 'lecture.json', mimeType: 'application/json', buffer: Buffer.from(scenario) });
    const banner = page.locator('[data-notice-id="lesson-error"]');
    await banner.waitFor();
    const msg = await banner.locator('.notice-message').textContent();
    assert.match(msg, /this is a scenario file, not a lesson/);
    assert.match(msg, /Import JSON/);
    assert.doesNotMatch(msg, /unknown field/);
    const viaApi = await page.evaluate((s) => window.playground.lessonLoad(s).then(() => 'loaded', (e) => e.message), scenario);
    assert.match(viaApi, /^lesson: this is a scenario file/);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('file names keep Unicode letters and never come out empty; the mode select is not cut off; the lesson says "once"', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const exportName = async (button) => {
      const [d] = await Promise.all([page.waitForEvent('download'), page.click(button)]);
      return d.suggestedFilename();
    };
    const rename = async (text) => {
      await page.locator('#scenario-name').click();
      await page.keyboard.press('Control+A');
      await page.keyboard.type(text);
      await page.keyboard.press('Tab');
      await page.waitForFunction((t) => window.playground.scenario().name === t, text);
    };
    await rename('Übung 1');
    assert.equal(await exportName('#btn-export'), 'Übung-1.json');
    assert.equal(await exportName('#btn-export-fis'), 'Übung-1.fis');
    await rename('..');
    assert.equal(await exportName('#btn-export'), 'scenario.json');
    assert.equal(await exportName('#btn-export-fll'), 'scenario.fll');

    // The Planner mode select shows its whole text.
    const fit = await page.$eval('#in-mode', (sel) => {
      const c = document.createElement('canvas').getContext('2d');
      const cs = getComputedStyle(sel);
      c.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
      const widest = Math.max(...[...sel.options].map((o) => c.measureText(o.textContent).width));
      return { widest, room: sel.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight) - 16 };
    });
    assert.ok(fit.widest <= fit.room, `the mode select needs ${fit.widest.toFixed(0)} px and has ${fit.room.toFixed(0)}`);

    // Lesson step 2 at the first sign switch: "switched sign once", not "1 times".
    await page.click('#btn-lesson');
    await page.waitForFunction(() => window.playground.lesson().open);
    await page.locator('#lesson').getByRole('button', { name: /^Next/ }).click();
    await page.waitForFunction(() => window.playground.lesson().step === 2);
    await page.locator('#time-scrub').focus();
    await page.keyboard.press('Home');
    const flips = () => page.evaluate(() => window.playground.metrics().find((m) => m.controller === 'sign').omega_sign_flips);
    for (let k = 0; k < 200 && (await flips()) < 1; k += 1) await page.keyboard.press('ArrowRight');
    assert.equal(await flips(), 1);
    await nextFrames(page);
    const text = await page.textContent('#lesson');
    assert.match(text, /switched sign once/);
    assert.doesNotMatch(text, /\b1 times\b/);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });
});
