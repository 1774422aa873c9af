// Lesson mode in headless Chromium: every step of the paper's
// lesson is walked through the page's own buttons; each figure the step
// quotes is checked against the live source it names, read independently of
// the lesson code (metrics(), state(), the wasm planner and rule viewer at the
// shown pose, a whole run of the document, the batch state); each step's task
// is performed with real input and must be noticed; leaving restores the
// user's document byte for byte, and its run; bad lesson files are refused
// with one line naming the field. Screenshots of each step go to
// /work/notes/shots/ (or $LESSON_SHOTS).

import { describe, it, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { useBrowser, openPage, drag, ROOT, userRunNow } from './helpers.mjs';

const KEY = 'fuzzynav.scenario.v1';
const SHOTS = process.env.LESSON_SHOTS ?? (fs.existsSync('/work/notes') ? '/work/notes/shots' : path.join(ROOT, 'target', 'screenshots'));
const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');
const LESSON = JSON.parse(fs.readFileSync(path.join(ROOT, 'web', 'lessons', 'paper.json'), 'utf8'));

const web = useBrowser();

before(() => {
  fs.mkdirSync(SHOTS, { recursive: true });
});

/** Two animation frames: the lesson refreshes its figures on the next one. */
async function frames(page, n = 2) {
  for (let i = 0; i < n; i += 1) await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
}

/**
 * Reads every figure on the lesson card and, independently, the value its
 * source has on the page now. Runs in the page.
 */
function readFigures() {
  const pg = window.playground;
  const w = pg.wasm;
  const doc = pg.scenario();
  const state = pg.state();
  const metrics = pg.metrics();
  const report = pg.lesson();
  const checked = document.querySelector('input[name="explain-robot"]:checked');
  const ei = checked ? Number(checked.value) : 0;
  const robot = state.robots[ei];
  const plan = w.planAt(doc, robot.x, robot.y, robot.heading, state.t);
  const act = w.activations(doc, plan.e);
  const pt = (p) => (Array.isArray(p) ? p : [p.x, p.y]);
  const [cx, cy] = pt(plan.disc_center);
  const unseen = state.obstacles.filter((o, i) => Math.hypot(o.x - cx, o.y - cy) < plan.disc_radius + o.radius + doc.robot.radius + doc.planner.safety_margin
    && !plan.blocked.some((b) => b.obstacle === i)).length;
  let run = null;
  let setup = null;
  const byCtl = (rows, c) => rows.find((r) => r.controller === c);
  const get = (o, keys) => keys.reduce((v, k) => (v === undefined || v === null ? undefined : v[Array.isArray(v) ? Number(k) : k]), o);
  const expected = (src) => {
    const p = src.split('.');
    switch (p[0]) {
      case 't': return pg.time();
      case 'run': run ??= w.runMetrics(doc); return byCtl(run, p[1])[p[2]];
      case 'setup': setup ??= w.runMetrics(report.setup); return byCtl(setup, p[1])[p[2]];
      case 'plan':
        if (p[1] === 'edges') return plan.theta.length;
        if (p[1] === 'blocked') return plan.blocked.length;
        if (p[1] === 'unseen') return unseen;
        if (p[1] === 'robot') return doc.controllers[ei];
        return plan[p[1]];
      case 'rules': {
        if (p[1] === 'firing') return act.mu.filter((m) => m >= 0.05).length;
        const best = act.mu.indexOf(Math.max(...act.mu));
        if (p[1] === 'top') return doc.fuzzy.sets[best].label;
        if (p[1] === 'top_mu') return act.mu[best];
        return act[p[1]];
      }
      case 'scenario': return get(doc, p.slice(1));
      case 'batch': {
        const s = pg.batchState().summary;
        if (p.length === 2) return s[p[1]];
        return byCtl(s.controllers, p[1])[p[2]];
      }
      default: {
        const m = byCtl(metrics, p[0]);
        if (p[1] in m) return m[p[1]];
        return state.robots.find((r) => r.controller === p[0])[p[1]];
      }
    }
  };
  return [...document.querySelectorAll('#lesson .lesson-fig')].map((el) => ({
    source: el.dataset.source,
    format: el.dataset.format,
    text: el.textContent,
    missing: el.dataset.missing === 'true',
    frozen: el.dataset.frozen === 'true',
    value: el.dataset.value === undefined ? undefined : JSON.parse(el.dataset.value),
    expected: expected(el.dataset.source),
  }));
}

/** The number a figure's text shows, back in the source's unit, and the
 *  rounding its format allows. */
function shown(f) {
  const words = { once: '1', twice: '2' };
  const t = f.format === 'times'
    ? (words[f.text] ?? f.text.replace(/ times$/, '')).replace(/−/g, '-')
    : f.text.replace(/−/g, '-').replace(/[°%]/g, '');
  const n = Number(t);
  const decimals = (t.split('.')[1] ?? '').length;
  const scale = f.format === 'deg' || f.format === 'deg0' ? 180 / Math.PI : f.format === 'pct' ? 100 : 1;
  return { n, tol: (0.5 * 10 ** -decimals) / scale + 1e-12, scale };
}

async function checkFigures(page, where, before = null) {
  await frames(page);
  const figs = await page.evaluate(readFigures);
  const stale = await page.evaluate(() => window.playground.lesson().stale);
  for (const [k, f] of figs.entries()) {
    const label = `${where}: {${f.source}${f.format ? ':' + f.format : ''}}`;
    assert.equal(f.missing, false, `${label} has no value`);
    if (f.frozen) {
      // After a task that changed the scene, the step's text tells the scene
      // before the change: the live values it showed then, unchanged.
      assert.ok(before, `${label} is frozen before any task`);
      assert.equal(f.source, before[k].source);
      assert.deepEqual(f.value, before[k].value, `${label} keeps the value it had before the change`);
      assert.equal(f.text, before[k].text, label);
      continue;
    }
    assert.deepEqual(f.value, f.expected, `${label} shows ${JSON.stringify(f.value)}, the live source says ${JSON.stringify(f.expected)}`);
    if (f.text.startsWith('≈')) {
      // Marked as coming from a run made (partly) with earlier settings:
      // only run figures, and only when the step says the run is stale.
      assert.ok(stale && /^(fuzzy|sign|saturation)\./.test(f.source), `${label} is marked stale`);
      f.text = f.text.slice(1);
    }
    if (typeof f.expected === 'number') {
      const { n, tol } = shown(f);
      assert.ok(Number.isFinite(n), `${label}: text "${f.text}" is not a number`);
      assert.ok(Math.abs(n / shown(f).scale - f.expected) <= tol, `${label}: text "${f.text}" is not ${f.expected} rounded`);
    } else if (typeof f.expected === 'boolean') {
      assert.equal(f.text, f.expected ? 'yes' : 'no', label);
    } else if (f.expected === null) {
      assert.equal(f.text, '—', label);
    } else {
      assert.equal(f.text, String(f.expected), label);
    }
  }
  return figs;
}

/** A scenario of the user's own, with a run in progress and a mid-run edit. */
async function makeUserRun(page) {
  await page.evaluate(() => {
    const pg = window.playground;
    const d = pg.wasm.preset('paper-dynamic');
    d.name = 'my own ✓ scene';
    d.obstacles.push({ x: -1.5, y: 6, radius: 0.45, heading: 0.3, speed: 0.04 });
    d.fuzzy.consequents[6] = 0.27;
    d.controllers = ['fuzzy', 'saturation'];
    pg.setScenario(d);
    pg.step(150);
  });
  // A mid-run edit through the page's own field, so the run cannot be
  // re-made from the document alone.
  await page.fill('#in-disc', '0.7');
  await page.locator('#in-disc').blur(); // commit it now, at the head of the run
  // …and the user is looking at a past step of it on the timeline.
  await page.evaluate(() => { window.playground.step(40); window.playground.seek(12); window.playground.explain(1); window.playground.flush(); });
  // View settings of the user's that the lesson's steps change.
  await page.selectOption('#speed-select', '2');
  await page.uncheck('#chk-overlay');
  return userRunNow(page);
}


/** Performs step `s`'s task through the page's own controls. */
async function doTask(page, s) {
  const task = s.task;
  switch (task.kind) {
    case 'move-obstacle': {
      const from = await page.evaluate((i) => {
        const o = window.playground.state().obstacles[i];
        return { c: window.playground.worldToClient(o.x, o.y), to: window.playground.worldToClient(o.x + 0.6, o.y) };
      }, task.obstacle);
      await drag(page, from.c, from.to);
      break;
    }
    case 'play':
      await page.click('#btn-play');
      break;
    case 'edit-set': {
      // The step brings the control curve into view; the student scrolls to the sets.
      await page.locator('#mf-canvas').scrollIntoViewIfNeeded();
      const c = await page.evaluate((i) => window.playground.mfCenterClient(i), task.set);
      await page.mouse.click(c.x, c.y);
      for (let k = 0; k < 3; k += 1) await page.keyboard.press('Shift+ArrowUp');
      break;
    }
    case 'set-field':
      if (task.path === 'planner.mode') await page.selectOption('#in-mode', task.value);
      else if (task.path === 'saturation.boundary') { await page.fill('#in-boundary', '90'); await page.press('#in-boundary', 'Enter'); } else throw new Error(`no way to do ${task.path}`);
      break;
    case 'edit-consequent':
      for (const i of task.consequents) {
        const input = page.locator(`#rules tbody tr[data-index="${i}"] input[data-field="y"]`);
        const v = Number(await input.inputValue());
        await input.fill(String(2 * v));
        await input.press('Enter');
      }
      break;
    case 'run-batch':
      await page.locator('#batch-run').scrollIntoViewIfNeeded();
      await page.click('#batch-run');
      break;
    default:
      throw new Error(`the test cannot do a ${task.kind} task`);
  }
}

describe('lesson mode', () => {
  it('walks every step of the paper lesson: live figures, tasks noticed, Finish restores the user\'s run', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    await page.waitForFunction(() => document.body.dataset.batchReady === 'true', null, { timeout: 20000 });
    const before = await makeUserRun(page);
    assert.ok(before.t > 0);

    await page.click('#btn-lesson');
    await page.waitForFunction(() => window.playground.lesson().open);
    assert.equal(await page.evaluate(() => document.activeElement?.id), 'lesson', 'the card has focus');
    const steps = LESSON.steps;
    assert.ok(steps.length >= 6 && steps.length <= 8);
    for (let i = 0; i < steps.length; i += 1) {
      const s = steps[i];
      if (i > 0) await page.click('#lesson .lesson-nav button.primary');
      const r = await page.evaluate(() => window.playground.lesson());
      assert.equal(r.step, i + 1);
      assert.equal(r.steps, steps.length);
      assert.equal(r.title, s.title);
      assert.equal(r.done, false, `step ${i + 1} starts not done`);
      assert.equal(await page.locator('#lesson .lesson-counter').textContent(), `Step ${i + 1} of ${steps.length}`);
      assert.match(await page.evaluate(() => location.hash), new RegExp(`lesson=${i + 1}$`));
      // The scene is the one the step sets up.
      const scene = await page.evaluate(() => ({ doc: window.playground.scenario(), t: window.playground.time() }));
      if (s.setup.preset) assert.equal(scene.doc.name, s.setup.preset);
      assert.deepEqual(scene.doc.controllers, s.setup.controllers);
      if (typeof s.setup.seek === 'number') assert.ok(Math.abs(scene.t - s.setup.seek) < 1e-9, `step ${i + 1} is at t = ${scene.t}`);
      else assert.equal(await page.evaluate(() => window.playground.state().finished), true);
      // Highlighted panels that exist on this page are outlined.
      const outlined = await page.locator('.lesson-highlight').count();
      assert.ok(outlined >= 1, `step ${i + 1} highlights something`);

      const figsBefore = await checkFigures(page, `step ${i + 1} before the task`);
      assert.ok(figsBefore.length > 0 || s.task.kind === 'run-batch', `step ${i + 1} quotes live figures`);

      await doTask(page, s);
      await page.waitForFunction(() => window.playground.lesson().done, null, { timeout: 120000 });
      const after = await page.evaluate(() => window.playground.lesson());
      assert.equal(after.changed, false, `step ${i + 1}: the task's own edit does not count as changing the scene`);
      assert.equal(await page.locator(`#lesson .lesson-dot >> nth=${i}`).getAttribute('class'), 'lesson-dot done');
      assert.ok((await page.locator('#lesson .lesson-done').textContent()).startsWith('✓ Done.'));
      // Figures in the done text are read after the page settles (a run has finished, etc.).
      if (s.task.kind === 'play') await page.waitForFunction(() => !window.playground._app.playing);
      const figsAfter = await checkFigures(page, `step ${i + 1} after the task`, figsBefore);
      const frozen = figsAfter.filter((f) => f.frozen).length;
      if (['move-obstacle', 'edit-set', 'edit-consequent', 'set-field'].includes(s.task.kind)) {
        assert.equal(frozen, figsBefore.length, `step ${i + 1}: the text keeps the figures of the scene before the change`);
        assert.ok((await page.locator('#lesson .lesson-text').textContent()).startsWith('Before your change: '));
      } else {
        assert.equal(frozen, 0, `step ${i + 1}: the text stays live`);
      }
      assert.ok(figsAfter.length > figsBefore.length, `step ${i + 1}'s done text quotes figures`);
      if (s.task.kind === 'play') {
        // Played to the end, the run's figures are the CLI's whole-run metrics.
        const whole = await page.evaluate(() => window.playground.wasm.runMetrics(window.playground.scenario()));
        assert.deepEqual(await page.evaluate(() => window.playground.metrics()), whole);
      }
      await page.locator('#lesson').focus();
      await page.screenshot({ path: path.join(SHOTS, `lesson-step-${i + 1}.png`) });
    }
    // Finish on the last step leaves the lesson.
    assert.equal(await page.locator('#lesson .lesson-nav button.primary').textContent(), 'Finish');
    await page.click('#lesson .lesson-nav button.primary');
    assert.equal(await page.evaluate(() => window.playground.lesson().open), false);
    assert.equal(await page.locator('#lesson').isHidden(), true);
    assert.equal(await page.locator('.lesson-highlight').count(), 0);
    const back = await userRunNow(page);
    assert.equal(back.json, before.json, 'the document, byte for byte');
    assert.equal(back.stored, before.stored, 'localStorage, byte for byte');
    assert.equal(back.hash, before.hash, 'the URL hash');
    assert.equal(back.t, before.t, 'the step shown');
    assert.equal(back.head, before.head, 'the furthest step simulated');
    assert.deepEqual(back.state, before.state, 'the run itself (poses, metrics, obstacles)');
    assert.deepEqual(back.metrics, before.metrics);
    assert.deepEqual([back.speed, back.overlay, back.explain], [before.speed, before.overlay, before.explain], 'speed, planner overlay, explained robot');
    assert.deepEqual(log.errors, []);
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });

  it('follows the student: figures change with the scene, and the step says when the run is stale', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    await page.evaluate(() => window.playground.lessonOpen(5)); // saturation: a finished run
    const id = await page.evaluate(() => window.playground.lesson().id);
    assert.equal(id, 'saturation');
    await checkFigures(page, 'saturation step');
    // An edit that is not the task: the scene changed, the run's figures are stale.
    await page.fill('#in-omega', '0.4');
    await page.press('#in-omega', 'Enter');
    await frames(page);
    const r = await page.evaluate(() => window.playground.lesson());
    assert.equal(r.changed, true);
    assert.equal(r.stale, true);
    assert.ok(r.figures.filter((f) => /^(fuzzy|sign|saturation)\./.test(f.source)).every((f) => f.stale && f.text.startsWith('≈')));
    assert.equal(await page.locator('#lesson .lesson-note:not([hidden])').count(), 2);
    // Re-run from t = 0: the figures follow the new scene and are no longer stale.
    await page.click('#lesson .lesson-note button:has-text("Re-run")');
    await page.evaluate(() => window.playground.step(5000));
    await frames(page);
    const r2 = await page.evaluate(() => window.playground.lesson());
    assert.equal(r2.stale, false);
    assert.equal(r2.changed, true);
    await checkFigures(page, 'saturation step after the student\'s run');
    // "Set this step up again" restores the step's scene.
    await page.click('#lesson .lesson-note button:has-text("Set this step up again")');
    const r3 = await page.evaluate(() => window.playground.lesson());
    assert.equal(r3.changed, false);
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), r3.setup);
    await ctx.close();
  });

  it('opens from #lesson=N, steps with ←/→, leaves with Esc, and the saved scenario survives', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const before = await makeUserRun(page);
    const url = web.server.url + before.hash + '&lesson=6';
    const b = await openPage(web.browser, url, { context: ctx });
    const p = b.page;
    await p.waitForFunction(() => window.playground.lesson().open);
    let r = await p.evaluate(() => window.playground.lesson());
    assert.equal(r.step, 6);
    assert.equal(r.id, 'blind-spot');
    assert.equal(await p.evaluate(() => window.playground.scenario().name), 'blind-spot');
    await p.locator('#lesson').focus();
    await p.keyboard.press('ArrowRight');
    assert.equal((await p.evaluate(() => window.playground.lesson())).step, 7);
    await p.keyboard.press('ArrowLeft');
    await p.keyboard.press('ArrowLeft');
    assert.equal((await p.evaluate(() => window.playground.lesson())).step, 5);
    assert.match(await p.evaluate(() => location.hash), /lesson=5$/);
    // While the lesson is open, nothing of its scenes is saved.
    await p.evaluate(() => window.playground.flush());
    assert.equal(await p.evaluate((k) => localStorage.getItem(k), KEY), before.stored);
    await p.keyboard.press('Escape');
    r = await p.evaluate(() => window.playground.lesson());
    assert.equal(r.open, false);
    // The scenario the page opened with (the link's), byte for byte; the run
    // restarted at t = 0, since a link carries no run.
    assert.equal(await p.evaluate(() => JSON.stringify(window.playground.scenario())), before.json);
    assert.equal(await p.evaluate((k) => localStorage.getItem(k), KEY), before.stored);
    assert.equal(await p.evaluate(() => location.hash), before.hash);
    // A step number that does not exist: one line saying so, and step 1.
    await p.evaluate(() => { location.hash = '#lesson=99'; });
    await p.waitForFunction(() => window.playground.lesson().open);
    assert.equal((await p.evaluate(() => window.playground.lesson())).step, 1);
    assert.match(await p.locator('[data-notice-id="lesson-link"]').textContent(), /lesson=99 in the link is not a step: it must be a whole number from 1 to 8/);
    await p.click('#lesson button:has-text("Leave lesson")');
    assert.equal(await p.evaluate(() => JSON.stringify(window.playground.scenario())), before.json);
    assert.deepEqual(log.errors, []);
    assert.deepEqual(b.log.errors, []);
    await ctx.close();
  });

  it('loads a lesson file like a scenario file, and refuses bad ones with one line naming the field', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url);
    const bad = [
      // The paper's lesson has a step on the mamdani preset (its optional
      // step), so it is checked with the whole module's presets.
      [(l) => { l.steps[2].setup.preset = 'x'; }, 'steps[2].setup.preset: unknown preset "x" (one of paper-static, paper-dynamic, blind-spot, gap, crossing, mamdani)'],
      [(l) => { l.steps[1].text += ' {sgn.omega_sign_flips}'; }, 'steps[1].text: {sgn.omega_sign_flips}: unknown source "sgn" (t, fuzzy, sign, saturation, run, setup, plan, rules, scenario, batch)'],
      [(l) => { l.steps[1].text += ' {fuzzy.path_length}'; }, 'steps[1].text: {fuzzy.path_length}: the fuzzy robot does not run in this step (controllers: sign)'],
      [(l) => { l.steps[3].task.done += ' {plan.e:rad}'; }, 'steps[3].task.done: "{plan.e:rad}": unknown format "rad" (one of 0, 1, 2, 3, 4, 5, 6, deg, deg0, pct, yesno, times)'],
      [(l) => { l.steps[0].task.obstacle = 7; }, 'steps[0].task.obstacle: no obstacle 7 in this step\'s scene (it has 2)'],
      [(l) => { l.steps[4].setup.patch = { planner: { disc_radius: -1 } }; }, /^steps\[4\]\.setup\.patch: planner\.disc_radius must be/],
      [(l) => { l.steps[0].setup.highlight.push('nope'); }, /^steps\[0\]\.setup\.highlight\[2\]: unknown panel "nope"/],
      [(l) => { l.steps[6].task.kind = 'dance'; }, /^steps\[6\]\.task\.kind: unknown task kind "dance"/],
      [(l) => { l.steps[5].colour = 'red'; }, /^steps\[5\]\.colour: unknown field/],
      [(l) => { l.format = 'fuzzynav-scenario'; }, /^format: must be "fuzzynav-lesson"/],
      [(l) => { l.steps[1].setup.seek = 400; }, 'steps[1].setup.seek: must be ≤ the scene\'s t_max (300), got 400'],
    ];
    const before = await page.evaluate(() => JSON.stringify(window.playground.scenario()));
    for (const [mutate, want] of bad) {
      const l = structuredClone(LESSON);
      mutate(l);
      const msg = await page.evaluate((text) => window.playground.lessonLoad(text).then(() => 'loaded', (e) => e.message), JSON.stringify(l));
      assert.ok(!msg.includes('\n'), `one line: ${msg}`);
      if (typeof want === 'string') assert.equal(msg, want); else assert.match(msg, want);
    }
    const notJson = await page.evaluate(() => window.playground.lessonLoad('{"format": ').then(() => 'loaded', (e) => e.message));
    assert.match(notJson, /^lesson: not valid JSON/);
    // Nothing changed and no lesson opened.
    assert.equal(await page.evaluate(() => window.playground.lesson().open), false);
    assert.equal(await page.evaluate(() => JSON.stringify(window.playground.scenario())), before);

    // Through the file picker on the card, as a user would.
    await page.click('#btn-lesson');
    await page.waitForFunction(() => window.playground.lesson().open);
    const badFile = structuredClone(LESSON);
    badFile.steps[2].setup.preset = 'x';
    await page.setInputFiles('#lesson-file', { name: 'mine.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(badFile)) });
    const banner = page.locator('[data-notice-id="lesson-error"]');
    await banner.waitFor();
    assert.match(await banner.locator('.notice-message').textContent(), /^steps\[2\]\.setup\.preset: unknown preset "x"/);
    assert.equal((await page.evaluate(() => window.playground.lesson())).lesson, LESSON.title, 'the open lesson is kept');

    // A teacher's own lesson, with an inline scene.
    const own = {
      format: 'fuzzynav-lesson', version: 1, title: 'My lesson',
      steps: [{
        title: 'One obstacle', text: 'Sign has flipped {sign.omega_sign_flips} times by t = {t:1} s; ω_max is {{{scenario.robot.omega_max}}}.',
        setup: { scenario: { ...(await page.evaluate(() => window.playground.wasm.preset('gap'))), name: 'mine', controllers: ['sign'] }, seek: 12, highlight: ['omega-plot'] },
        task: { kind: 'play', until: 20, prompt: 'Press Play.', done: 'At {t:1} s: {sign.omega_sign_flips} flips.' },
      }],
    };
    await page.setInputFiles('#lesson-file', { name: 'own.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(own)) });
    await page.waitForFunction(() => window.playground.lesson().lesson === 'My lesson');
    const r = await page.evaluate(() => window.playground.lesson());
    assert.equal(r.steps, 1);
    assert.equal(await page.evaluate(() => window.playground.scenario().name), 'mine');
    assert.match(r.text, /ω_max is \{0\.3\}\.$/);
    await checkFigures(page, 'own lesson');
    await page.click('#btn-play');
    await page.waitForFunction(() => window.playground.lesson().done, null, { timeout: 60000 });
    await page.click('#lesson button:has-text("Leave lesson")');
    assert.equal(await page.evaluate(() => JSON.stringify(window.playground.scenario())), before);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('axe-core finds no serious or critical violations with the lesson open (task done, text before the change)', async () => {
    for (const viewport of [{ width: 1280, height: 800 }, { width: 390, height: 844 }]) {
      const { page, ctx } = await openPage(web.browser, web.server.url, { viewport });
      await page.evaluate(() => window.playground.lessonOpen(6));
      await page.selectOption('#in-mode', 'extent');
      await page.waitForFunction(() => window.playground.lesson().done);
      // Evaluated through the devtools protocol: the page's CSP forbids inline scripts.
      await page.evaluate(fs.readFileSync(AXE, 'utf8'));
      // The whole page at 1280×800 (as replay.test.mjs audits it without the
      // lesson); at 390×844 the lesson card itself (the phone layout of the
      // other panels is audited by their own tests).
      const context = viewport.width > 640 ? 'document' : '#lesson';
      const result = await page.evaluate(async (c) => {
        const r = await window.axe.run(c === 'document' ? document : { include: [c] }, { resultTypes: ['violations'] });
        return r.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.map((n) => n.target.join(' ')).slice(0, 5) }));
      }, context);
      const bad = result.filter((v) => v.impact === 'serious' || v.impact === 'critical');
      assert.deepEqual(bad, [], `${viewport.width}×${viewport.height}: ${JSON.stringify(bad, null, 1)}`);
      await ctx.close();
    }
  });

  it('fits a 390×844 phone: the card, its buttons and the highlighted panel are on screen', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url, { viewport: { width: 390, height: 844 } });
    await page.evaluate(() => window.playground.lessonOpen(1));
    for (let i = 0; i < LESSON.steps.length; i += 1) {
      await page.evaluate((n) => window.playground.lessonGo(n), i + 1);
      await frames(page);
      const box = await page.locator('#lesson').boundingBox();
      assert.ok(box.x >= 0 && box.x + box.width <= 390 + 0.5 && box.y >= 0 && box.y + box.height <= 844 + 0.5, `step ${i + 1}: the card is on screen`);
      assert.ok(box.height <= 844 * 0.5, `step ${i + 1}: the card leaves the page room (${box.height} px)`);
      for (const name of ['← Back', 'Leave lesson']) {
        const b = await page.locator(`#lesson button:has-text("${name}")`).boundingBox();
        assert.ok(b && b.y + b.height <= 844 && b.x >= 0 && b.x + b.width <= 390, `step ${i + 1}: ${name} is on screen`);
      }
      const hl = await page.locator('.lesson-highlight').first().boundingBox();
      assert.ok(hl && hl.y < box.y, `step ${i + 1}: the highlighted panel starts above the card`);
      await page.screenshot({ path: path.join(SHOTS, `lesson-step-${i + 1}-390x844.png`) });
    }
    const width = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(width <= 390, `no horizontal scroll (${width})`);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });
});
