// The lesson's optional step that contrasts the paper's zero-order Sugeno
// controller with a Mamdani one on the same scene (spec §16;
// docs/lesson.md "Optional steps"). Walked with real input (the card's link
// and buttons, the answer field, the keyboard): the step switches the page
// to its whole wasm module and runs both robots on the mamdani preset's
// scene as `fuzzynav run --trace` does; the checker accepts the right
// answer and refuses a wrong one with the lesson's message; skipping it
// leaves the paper's lesson as it was (numbers, order, Next/Back, the lean
// module); leaving it or the lesson puts back the step before or the user's
// own run, byte for byte, and the user's undo.
//
// Needs a release build of the page and of the CLI (scripts/test.sh does both):
//   cargo build --release -p fuzzynav-cli && trunk build --release

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, useBrowser, openPage, cli, nextFrames, useTempDir, userRunNow, writeDoc } from './helpers.mjs';

const LESSON = JSON.parse(fs.readFileSync(path.join(ROOT, 'web', 'lessons', 'paper.json'), 'utf8'));
const OPT = LESSON.optional.find((s) => s.id === 'mamdani-sugeno');
const HOST = LESSON.steps.findIndex((s) => s.id === OPT.after); // 0-based
const FIS = path.join(ROOT, 'crates', 'fuzzynav-engine', 'tests', 'fixtures', 'mamdani.fis');

const web = useBrowser();
const tmp = useTempDir('fuzzynav-lesson-mamdani-');

/** Writes `doc` to the temporary folder and returns the file's path. */
const save = (doc, name) => writeDoc(tmp(), doc, name);

const report = (page) => page.evaluate(() => window.playground.lesson());
const whole = (page) => page.evaluate(() => window.playground._app.whole);
const names = (doc) => doc.controllers.map((c) => (typeof c === 'string' ? c : c.name));

/** A run of the user's own on the lean module: a scene, a run in progress
 *  with a mid-run edit through the page's field, a past step shown. */
async function makeUserRun(page) {
  await page.evaluate(() => {
    const pg = window.playground;
    const d = pg.wasm.preset('paper-dynamic');
    d.name = 'my own scene';
    d.controllers = ['fuzzy', 'saturation'];
    pg.setScenario(d);
    pg.step(120);
  });
  await page.fill('#in-disc', '0.7');
  await page.locator('#in-disc').blur();
  await page.evaluate(() => { window.playground.step(30); window.playground.seek(9); window.playground.flush(); });
  return userRunNow(page);
}

/** Opens the lesson with its button and goes to the optional step's host by its dot. */
async function openAtHost(page) {
  await page.click('#btn-lesson');
  await page.waitForFunction(() => window.playground.lesson().open);
  await page.click(`#lesson .lesson-dot >> nth=${HOST}`);
  assert.equal((await report(page)).step, HOST + 1);
}

/** Enters the optional step from its host's card, as a student would. */
async function enterOptional(page) {
  const offer = page.locator('#lesson .lesson-optional-go');
  assert.equal(await offer.count(), 1, 'the host step offers its optional step');
  assert.equal(await offer.textContent(), `${OPT.title} →`);
  await offer.click();
  await page.waitForFunction(() => window.playground.lesson().optional === true, null, { timeout: 20000 });
  await nextFrames(page);
}

/** Types `text` in the answer field and presses Check; returns the note. */
async function answer(page, text, how = 'click') {
  await page.fill('#lesson .lesson-answer', text);
  if (how === 'enter') await page.press('#lesson .lesson-answer', 'Enter');
  else await page.click('#lesson .lesson-actions button:has-text("Check")');
  await nextFrames(page);
  return (await page.locator('#lesson .lesson-answer-note').textContent()) ?? '';
}

describe('the lesson\'s optional Mamdani step', () => {
  it('runs the Sugeno and the Mamdani robot on the same scene, as the CLI does, and checks the answer', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await openAtHost(page);
    assert.equal(await whole(page), false, 'the host step runs on the lean module');
    await enterOptional(page);

    const r = await report(page);
    assert.equal(r.id, 'mamdani-sugeno');
    assert.equal(r.step, HOST + 1, 'reported as following its host');
    assert.equal(r.task.kind, 'answer');
    assert.equal(await page.locator('#lesson .lesson-counter').textContent(), `Optional · after ${HOST + 1}`);
    assert.match(await page.evaluate(() => location.hash), /lesson=mamdani-sugeno$/);
    assert.equal(await page.locator('#lesson .lesson-opt-dot[aria-current="step"]').count(), 1);
    assert.equal(await whole(page), true, 'entering the step switched the page to the whole module');
    assert.equal(await page.evaluate(() => window.playground._app.sim instanceof window.playground._app.wasm.Sim), true, 'the step runs on the whole module\'s Sim');

    // The same scene for both: the mamdani preset's (paper-static's
    // obstacles, start and goal) with its Sugeno and its Mamdani robot.
    const doc = await page.evaluate(() => window.playground.scenario());
    const preset = JSON.parse(cli(['show', 'mamdani']));
    assert.deepEqual(names(doc), ['fuzzy', 'mamdani']);
    assert.deepEqual(doc.controllers[1], preset.controllers.find((c) => c.name === 'mamdani'));
    for (const k of ['start', 'goal', 'obstacles', 'robot', 'planner', 'fuzzy', 'dt']) assert.deepEqual(doc[k], preset[k], k);
    assert.ok(Math.abs(await page.evaluate(() => window.playground.time()) - OPT.setup.seek) < 1e-9);
    // Both robots run it as `fuzzynav run --trace` does.
    const file = save(doc, 'step');
    cli(['run', file, '--trace', `${file}.csv`]);
    const want = fs.readFileSync(`${file}.csv`, 'utf8');
    const got = await page.evaluate(() => window.playground.runTraceCsv());
    assert.ok(want.split('\n').length > 100);
    assert.equal(got, want, 'the page\'s trace of both robots is the CLI\'s');
    const cliRun = JSON.parse(cli(['run', file])).robots;
    // The heat map of the Mamdani law is shown (the fuzzy editor edits it) and outlined.
    assert.equal(await page.locator('#fig-surface').isVisible(), true);
    assert.equal(await page.locator('#surface-name').textContent(), 'mamdani');
    assert.equal(await page.locator('#fig-surface.lesson-highlight').count(), 1);

    // Its figures: the whole runs are the CLI's, the mamdani robot is the explained one.
    const figs = () => page.evaluate(() => window.playground.lesson().figures);
    const at = (fs_, src) => fs_.find((f) => f.source === src);
    let f = await figs();
    assert.equal(at(f, 't').value, OPT.setup.seek);
    assert.ok(at(f, 'plan.e').value > 0.8, `the mamdani robot's e is beyond 0.8 rad (${at(f, 'plan.e').value})`);

    // A wrong answer: refused with the lesson's message, the task not done.
    assert.equal(await answer(page, '0.2'), `Not 0.2. ${OPT.task.wrong}`);
    assert.equal(await page.locator('#lesson .lesson-answer').getAttribute('aria-invalid'), 'true');
    assert.equal((await report(page)).done, false);
    assert.match(await answer(page, 'a lot'), /“a lot” is not a number/);
    assert.equal((await report(page)).done, false);
    // The right one (the centroid of PB: its peak, 0.3 rad/s), with Enter.
    assert.equal(await answer(page, '0.3', 'enter'), '');
    await page.waitForFunction(() => window.playground.lesson().done);
    assert.equal(await page.locator('#lesson .lesson-opt-dot[aria-current="step"]').getAttribute('class'), 'lesson-opt-dot done');
    assert.ok((await page.locator('#lesson .lesson-done').textContent()).startsWith('✓ Done.'));
    f = await figs();
    assert.equal(at(f, 'mamdani.omega').value, 0.3, 'the mamdani robot turns at ω_max, the centroid of PB');
    for (const ctl of ['fuzzy', 'mamdani']) {
      const m = cliRun.find((x) => x.controller === ctl);
      for (const k of ['omega_sign_flips', 'omega_total_variation', 'min_clearance']) assert.equal(at(f, `run.${ctl}.${k}`).value, m[k], `run.${ctl}.${k}`);
    }
    assert.equal(await page.locator('#notices .notice-message').count(), 0, 'no notice');
    assert.deepEqual(log.errors, []);
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });

  it('is skipped by Next and Back: the paper\'s steps keep their numbers, order and the lean module', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await openAtHost(page);
    assert.equal(await page.locator('#lesson .lesson-dot').count(), LESSON.steps.length, 'one numbered dot per main step');
    assert.equal(await page.locator('#lesson .lesson-opt-dot').count(), LESSON.optional.length);
    assert.equal(await page.locator(`#lesson .lesson-dots > li >> nth=${HOST}`).locator('.lesson-opt-dot').count(), 1, 'the optional dot sits with its host\'s');
    await page.locator('#lesson').focus();
    await page.keyboard.press('ArrowRight');
    let r = await report(page);
    assert.deepEqual([r.step, r.id, r.optional], [HOST + 2, LESSON.steps[HOST + 1].id, false], 'Next from the host is the next main step');
    assert.equal(await page.locator('#lesson .lesson-counter').textContent(), `Step ${HOST + 2} of ${LESSON.steps.length}`);
    assert.equal(await page.locator('#lesson .lesson-optional-go').count(), 0, 'only the host offers it');
    await page.keyboard.press('ArrowLeft');
    r = await report(page);
    assert.deepEqual([r.step, r.optional], [HOST + 1, false], 'Back from the next step is the host');
    await page.click('#lesson .lesson-nav button:has-text("Back")');
    assert.equal((await report(page)).step, HOST);
    // Through every main step with Next, to Finish: none is the optional one.
    await page.click('#lesson .lesson-dot >> nth=0');
    for (let i = 0; i < LESSON.steps.length; i += 1) {
      r = await report(page);
      assert.deepEqual([r.step, r.id, r.optional], [i + 1, LESSON.steps[i].id, false]);
      assert.match(await page.evaluate(() => location.hash), new RegExp(`lesson=${i + 1}$`));
      await page.click('#lesson .lesson-nav button.primary');
    }
    assert.equal((await report(page)).open, false, 'Finish on the last step left');
    assert.equal(await whole(page), false, 'skipping it, the page never left the lean module');
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('leaving it puts back the step before, or the user\'s own run and undo; a link opens it', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const before = await makeUserRun(page);
    await openAtHost(page);
    const hostSetup = (await report(page)).setup;
    await enterOptional(page);
    const setup = (await report(page)).setup;
    // Nothing to undo when the step starts; the student's edit undoes, and
    // undo stops there (never the host step's scene nor the user's edits).
    assert.equal(await page.locator('#btn-undo').isDisabled(), true);
    await page.fill('#in-omega', '0.4');
    await page.press('#in-omega', 'Enter');
    await page.waitForFunction(() => window.playground.lesson().changed);
    await page.click('#btn-undo');
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), setup);
    assert.equal(await page.locator('#btn-undo').isDisabled(), true);
    // Back: the host step, set up afresh (now on the whole module).
    await page.click('#lesson .lesson-nav button:has-text("Back")');
    let r = await report(page);
    assert.deepEqual([r.step, r.optional, r.id], [HOST + 1, false, OPT.after]);
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), hostSetup);
    assert.match(await page.evaluate(() => location.hash), new RegExp(`lesson=${HOST + 1}$`));
    // Into it again, then Leave lesson from it: the user's run, as it was.
    await enterOptional(page);
    await page.click('#lesson button:has-text("Leave lesson")');
    assert.equal((await report(page)).open, false);
    const back = await userRunNow(page);
    assert.equal(back.json, before.json, 'the document, byte for byte');
    assert.equal(back.stored, before.stored, 'localStorage, byte for byte');
    assert.equal(back.hash, before.hash);
    assert.equal(back.t, before.t);
    assert.equal(back.head, before.head);
    assert.deepEqual(back.state, before.state, 'the run itself');
    assert.deepEqual(back.metrics, before.metrics);
    assert.deepEqual([back.speed, back.overlay, back.explain], [before.speed, before.overlay, before.explain], 'speed, planner overlay, explained robot');
    // The user's undo: their own mid-run edit of the disc radius.
    await page.click('#btn-undo');
    const undone = await page.evaluate(() => window.playground.scenario());
    assert.notEqual(undone.planner.disc_radius, 0.7);
    await page.click('#btn-redo');
    assert.equal(await page.evaluate(() => JSON.stringify(window.playground.scenario())), before.json);
    // The run kept from the lean module goes on; a general controller
    // imported into it afterwards runs on the whole module, as the CLI says.
    await page.evaluate(() => window.playground.step(20));
    await page.setInputFiles('#file-import-controller', FIS);
    await page.waitForFunction(() => window.playground.scenario().controllers.length === 3, null, { timeout: 20000 });
    const imported = await page.evaluate(() => window.playground.scenario());
    assert.deepEqual(imported, JSON.parse(cli(['import', FIS, '--as', 'mamdani', '--into', save(JSON.parse(before.json), 'mine')])));
    const file = save(imported, 'mine-imported');
    cli(['run', file, '--trace', `${file}.csv`]);
    assert.equal(await page.evaluate(() => { for (let i = 0; i < 40; i += 1) window.playground.step(25); return window.playground.runTraceCsv(); }), fs.readFileSync(`${file}.csv`, 'utf8'));

    // A link to the optional step opens it, on the whole module.
    const b = await openPage(web.browser, `${web.server.url}#lesson=mamdani-sugeno`);
    await b.page.waitForFunction(() => window.playground.lesson().optional === true, null, { timeout: 20000 });
    r = await report(b.page);
    assert.deepEqual([r.id, r.step], ['mamdani-sugeno', HOST + 1]);
    assert.deepEqual(names(await b.page.evaluate(() => window.playground.scenario())), ['fuzzy', 'mamdani']);
    assert.deepEqual(log.errors, []);
    assert.deepEqual(b.log.errors, []);
    assert.deepEqual(log.consoleErrors, []);
    await b.ctx.close();
    await ctx.close();
  });
});
