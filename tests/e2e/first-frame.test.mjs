// The first-frame module (web/js/boot/first-frame.js; web/README.md,
// "Three wasm modules"): a first visit, or a return to an unedited preset, draws its first frame
// from the first-frame wasm module and then runs on the lean one; what a
// user does before the lean module has arrived waits for it and happens
// once; a link or an edited saved scenario boots on the lean module as
// before; and the first-frame module's runs and answers are the lean
// module's, bit for bit.

import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, drag, base64url } from './helpers.mjs';

const web = useBrowser();

const FIRST = /fuzzynav-web-first-[0-9a-f]+_bg\.wasm$/;
const LEAN = /fuzzynav-web-lean-[0-9a-f]+_bg\.wasm$/;

/** Installed before the page's scripts: when body[data-ready] was set, on
 *  the page's clock (main.js sets it once the first frame is asked for). */
function readyProbe() {
  new MutationObserver(() => {
    if (window.__readyAt === undefined && document.body?.dataset.ready === 'true') window.__readyAt = performance.now();
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
}

/** The .wasm files the page fetched, with when each request started and
 *  when data-ready was set. */
async function wasmRequests(page) {
  return page.evaluate(() => ({
    readyAt: window.__readyAt,
    wasm: performance.getEntriesByType('resource').filter((e) => e.name.endsWith('.wasm'))
      .map((e) => ({ name: e.name, start: e.startTime })),
  }));
}

/** Opens the page without waiting for playground.ready: the lean module's
 *  .wasm is held back until `release()` is called. */
async function openHeld(url) {
  const ctx = await web.browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  await ctx.addInitScript(readyProbe);
  const page = await ctx.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  let release;
  const released = new Promise((r) => { release = r; });
  let leanAsked = false;
  await page.route(LEAN, async (route) => {
    leanAsked = true;
    await released;
    await route.continue();
  });
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  return { ctx, page, errors, release, leanAsked: () => leanAsked };
}

/** Drags obstacle 0 one metre to the right, with the mouse, through the
 *  scene's own view (App.scene, not the console API, which waits), then
 *  moves it on with the keyboard (the scene has the focus and the obstacle
 *  is selected): two edits, one by each kind of input. */
async function editObstacle(page) {
  const [from, to] = await page.evaluate(() => {
    const app = window.playground._app;
    const o = app.doc.obstacles[0];
    return [app.scene.worldToClient(o.x, o.y), app.scene.worldToClient(o.x + 1, o.y)];
  });
  await drag(page, from, to, 10);
  await page.keyboard.press('Shift+ArrowUp');
}

describe('the first-frame module', () => {
  it('a first visit draws its first frame from the first-frame module, then runs on the lean one', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url, { init: readyProbe });
    const { readyAt, wasm } = await wasmRequests(page);
    const first = wasm.filter((w) => FIRST.test(w.name));
    const lean = wasm.filter((w) => LEAN.test(w.name));
    assert.equal(first.length, 1, JSON.stringify(wasm));
    assert.equal(lean.length, 1, JSON.stringify(wasm));
    assert.ok(first[0].start < readyAt, `the first-frame module was requested before the first frame (${first[0].start} ≥ ${readyAt})`);
    assert.ok(lean[0].start > readyAt, `the lean module was requested after it (${lean[0].start} ≤ ${readyAt})`);
    // The page now runs on the lean module: it can be edited.
    assert.equal(await page.evaluate(() => typeof window.playground.wasm.validate), 'function');
    assert.equal(await page.evaluate(() => typeof window.playground._app.sim.update), 'function');
    assert.equal(await page.evaluate(() => window.playground.scenario().name), 'paper-static');
    // A return to the preset, unedited, starts on it again (the page saved it on leaving).
    await page.evaluate(() => window.playground.flush());
    await page.goto(web.server.url);
    await page.evaluate(() => window.playground.ready);
    const again = await wasmRequests(page);
    assert.ok(again.wasm.some((w) => FIRST.test(w.name) && w.start < again.readyAt), JSON.stringify(again));
    assert.deepEqual(log.consoleErrors, []);
    assert.deepEqual(log.errors, []);
    await ctx.close();
  });

  it('edits made before the lean module arrives (a drag, a key) wait for it, happen once, as on a lean boot, and can be undone', async () => {
    // The same edits on a page booted on the lean module (a link to the preset).
    const preset = await (async () => {
      const { page, ctx } = await openPage(web.browser, web.server.url);
      const doc = await page.evaluate(() => window.playground.scenario());
      await ctx.close();
      return doc;
    })();
    const lean = await openPage(web.browser, `${web.server.url}#s=${base64url(JSON.stringify(preset))}`);
    await lean.page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await editObstacle(lean.page);
    const expected = await lean.page.evaluate(() => ({ doc: window.playground.scenario(), trace: window.playground.runTraceCsv() }));
    assert.notDeepEqual(expected.doc.obstacles[0], preset.obstacles[0], 'the drag moved the obstacle');
    assert.deepEqual(await lean.page.evaluate(() => window.playground.undoState()), { undo: 2, redo: 0 }, 'a drag and a key: two edits');
    await lean.ctx.close();

    const held = await openHeld(web.server.url);
    const { page } = held;
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await editObstacle(page);
    // A checkbox clicked in the gap toggles once, when its click is let through.
    await page.click('#chk-overlay');
    assert.equal(await page.evaluate(() => document.getElementById('chk-overlay').checked), true, 'not yet');
    // A console call in the gap waits too.
    const undoState = page.evaluate(() => window.playground.undoState());
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    assert.ok(held.leanAsked(), 'the lean module was asked for after the first frame');
    assert.deepEqual(await page.evaluate(() => window.playground._app.doc.obstacles[0]), preset.obstacles[0], 'nothing happened before the lean module arrived');
    assert.equal(await page.evaluate(() => typeof window.playground._app.sim.update), 'undefined', 'still on the first-frame module');
    held.release();
    await page.evaluate(() => window.playground.ready);
    assert.deepEqual(await undoState, { undo: 2, redo: 0 }, 'the held call ran after the two edits, one undo step each');
    assert.deepEqual(await page.evaluate(() => [document.getElementById('chk-overlay').checked, window.playground._app.showOverlay]), [false, false], 'toggled once');
    const got = await page.evaluate(() => ({ doc: window.playground.scenario(), trace: window.playground.runTraceCsv() }));
    assert.deepEqual(got.doc, expected.doc, 'the same edit as on a lean boot, made once');
    assert.equal(got.trace, expected.trace);
    assert.equal(await page.evaluate(() => window.playground.undo()), true);
    assert.equal(await page.evaluate(() => window.playground.undo()), true);
    assert.deepEqual(await page.evaluate(() => window.playground.scenario()), preset, 'both undone');
    assert.deepEqual(held.errors, []);
    await held.ctx.close();
  });

  it('the hand-over keeps the time, the step shown, the play state, the selection and the document', async () => {
    const held = await openHeld(web.server.url);
    const { page } = held;
    // Straight through the App (the console API waits): a run already under
    // way on the first-frame module, a past step shown, an obstacle selected.
    const before = await page.evaluate(() => {
      const app = window.playground._app;
      app.stepN(37);
      app.timeline.seekStep(20);
      app.select({ kind: 'obstacle', index: 1 });
      // Playing, at speed 0, so that the steps stay where they were put.
      app.store.setView({ speed: 0 });
      app.play();
      return { doc: structuredClone(app.doc), head: app.sim.headStep(), shown: app.sim.shownStep() };
    });
    assert.deepEqual([before.head, before.shown], [37, 20]);
    held.release();
    await page.evaluate(() => window.playground.ready);
    const after = await page.evaluate(() => {
      const app = window.playground._app;
      return {
        update: typeof app.sim.update,
        doc: app.doc,
        head: app.sim.headStep(),
        shown: app.sim.shownStep(),
        selection: app.selection,
        playing: app.playing,
        undo: window.playground.undoState(),
        recorded: app.sim.recordedTraceCsv(),
        lean: (() => { const s = new app.wasm.Sim(app.doc); s.step(37); const csv = s.recordedTraceCsv(); s.free(); return csv; })(),
      };
    });
    assert.equal(after.update, 'function', 'on the lean module');
    assert.deepEqual(after.doc, before.doc);
    assert.deepEqual([after.head, after.shown], [37, 20]);
    assert.deepEqual(after.selection, { kind: 'obstacle', index: 1 });
    assert.equal(after.playing, true, 'still playing');
    assert.deepEqual(after.undo, { undo: 0, redo: 0 }, 'the hand-over is no edit');
    assert.equal(after.recorded, after.lean, 'the run so far is the lean module\'s own');
    assert.deepEqual(held.errors, []);
    await held.ctx.close();
  });

  it('a link, an edited saved scenario, a wrongly noted one and a general controller\'s preset boot on the lean module as before', async () => {
    const { page, ctx, log } = await openPage(web.browser, web.server.url, { init: readyProbe });
    const gap = await page.evaluate(() => JSON.stringify(window.playground.wasm.preset('gap')));
    const noFirst = async (what) => {
      const { readyAt, wasm } = await wasmRequests(page);
      assert.ok(wasm.some((w) => LEAN.test(w.name) && w.start < readyAt), `${what}: the lean module before the first frame: ${JSON.stringify(wasm)}`);
      return wasm.filter((w) => FIRST.test(w.name));
    };
    // A link to a preset (from another page: a new hash on this one would
    // not load it again).
    await page.goto('about:blank');
    await page.goto(`${web.server.url}#s=${base64url(gap)}`);
    await page.evaluate(() => window.playground.ready);
    assert.deepEqual(await noFirst('a link'), []);
    assert.equal(await page.evaluate(() => window.playground.scenario().name), 'gap');
    // An edited saved scenario (the page notes it as no preset).
    await page.evaluate(() => { window.playground.setScenario({ ...window.playground.scenario(), t_max: 77 }); window.playground.flush(); });
    await page.evaluate(() => history.replaceState(null, '', location.pathname));
    await page.goto(web.server.url);
    await page.evaluate(() => window.playground.ready);
    assert.deepEqual(await noFirst('an edited saved scenario'), []);
    assert.equal(await page.evaluate(() => window.playground.scenario().t_max), 77);
    // A saved scenario noted as a preset it is not: the first-frame module
    // finds out, and the lean one reads it.
    // (Written after the page's own save on leaving, which notes it as none.)
    await page.evaluate(() => addEventListener('pagehide', () => localStorage.setItem('fuzzynav.scenario.preset', 'gap')));
    await page.goto(web.server.url);
    await page.evaluate(() => window.playground.ready);
    assert.equal((await noFirst('a wrong note')).length, 1, 'the first-frame module was asked, then not used');
    assert.equal(await page.evaluate(() => window.playground.scenario().t_max), 77);
    assert.equal(await page.evaluate(() => typeof window.playground._app.sim.update), 'function');
    // A preset with a general controller, unedited, is the whole module's:
    // not noted, so its return boots on the lean module (then the whole).
    await page.evaluate(async () => {
      await window.playground.useWholeModule();
      await window.playground.setScenario(window.playground.wasm.preset('mamdani'));
      window.playground.flush();
    });
    assert.equal(await page.evaluate(() => localStorage.getItem('fuzzynav.scenario.preset')), null);
    await page.goto('about:blank');
    await page.goto(web.server.url);
    await page.evaluate(() => window.playground.ready);
    assert.deepEqual(await noFirst('a general controller\'s preset'), []);
    assert.equal(await page.evaluate(() => window.playground.scenario().name), 'mamdani');
    assert.deepEqual(log.consoleErrors, []);
    await ctx.close();
  });

  it('Sim.fromPreset runs every preset as new Sim(preset(name)) of the lean module, and answers the first render alike', async () => {
    const { page, ctx } = await openPage(web.browser, web.server.url);
    const rows = await page.evaluate(async () => {
      const el = document.getElementById('fz-boot');
      const first = await import(new URL(el.dataset.firstBindings, document.baseURI).href);
      // Initialised by the boot already; if not, here (a second call is a no-op).
      await first.default({ module_or_path: new URL(el.dataset.firstWasm, document.baseURI).href });
      const lean = window.playground.wasm;
      const out = [];
      for (const { name } of lean.presets()) {
        const a = first.Sim.fromPreset(name);
        const b = new lean.Sim(lean.preset(name));
        const doc = b.scenario();
        const same = {
          scenario: JSON.stringify(a.scenario()) === JSON.stringify(doc),
          handles: doc.fuzzy.sets.every((s, k) => JSON.stringify(a.setHandles(k)) === JSON.stringify(lean.setHandles(s))),
          rules: JSON.stringify(a.effectiveRules()) === JSON.stringify(lean.effectiveRules(doc)),
        };
        while (a.step(500));
        while (b.step(500));
        const ta = a.runTraceCsv();
        const tb = b.runTraceCsv();
        out.push({ name, ...same, trace: ta === tb, rows: ta.split('\n').length });
        a.free();
        b.free();
      }
      let error = null;
      try { first.Sim.fromPreset('nope'); } catch (e) { error = e.message; }
      return { out, error, noReader: ['validate', 'parseScenario', 'scenarioToJson'].filter((f) => f in first) };
    });
    assert.ok(rows.out.length >= 5, JSON.stringify(rows.out));
    for (const r of rows.out) {
      assert.deepEqual(r, { name: r.name, scenario: true, handles: true, rules: true, trace: true, rows: r.rows }, r.name);
      assert.ok(r.rows > 10, `${r.name} ran (${r.rows} rows)`);
    }
    assert.equal(rows.error, 'unknown preset "nope"');
    assert.deepEqual(rows.noReader, [], 'the first-frame module reads no document');
    await ctx.close();
  });
});
