// @ts-check
// Setting the stage for a lesson step, and giving the user their own run back
// afterwards.
//
// `stash` takes the user's run out of the app — the wasm Sim itself, its
// histories, the document and the view — without freeing anything, and stops
// the app from saving to localStorage and the URL while the lesson shows its
// own scenes. `restore` puts that very run back: the same document object
// (so the same bytes), the same time, trails and metrics, mid-run edits
// included, then saves as before. The run goes aside and back through one
// call (`App.swapRun`), the view through the store (`store.setView`): the
// toolbar's controls and the scene follow the store, so nothing here sets
// them by hand.
//
// Time: a step's scene is a fresh run at t = 0, so reaching its `seek` time is
// running it forward with the step API (`App.stepN`), which is exactly the
// state the run has at that time. When the page has a timeline
// (`playground.seek`, timeline.js), `seekTo` hands the call to it instead.

import { History } from '../shared/robot-history.js';

/** What `stash` took out of the app, for `restore`.
 * @typedef {ReturnType<typeof stash>} Stashed */

/** Takes the user's run out of the app; returns what `restore` needs.
 * @param {App} app
 */
export function stash(app) {
  app.pause();
  // Whatever the user did last is saved before saving is switched off.
  app.persistNow();
  /** @param {string} id */
  const $ = (id) => document.getElementById(id);
  const saved = {
    /** @type {import('../app.js').Run | null} */
    run: null,
    lastPreset: app.lastPreset,
    explain: app.explain,
    selection: app.selection,
    view: { ...app.scene.view },
    speed: app.speed,
    speedValue: /** @type {HTMLSelectElement} */ ($('speed-select'))?.value,
    overlay: app.showOverlay,
    // The robot the fuzzy editor's Editing menu shows (a step may pick another).
    editing: app.fuzzy?.targetName ?? null,
    json: JSON.stringify(app.doc),
    // The lesson has an undo scope of its own: undo inside it never reaches
    // the user's edits, and leaving gives the user's stack back as it was.
    undo: app.undoStack.openScope(),
  };
  app.store.setView({ persistSuspended: true });
  // App.replaceDoc frees the Sim it replaces: hand it a throwaway one, so the
  // user's stays alive.
  saved.run = app.swapRun({ sim: new app.wasm.Sim(app.doc), doc: app.doc, histories: app.doc.controllers.map(() => new History()) });
  return saved;
}

/** Puts the stashed run back and saves it again (the same bytes as before).
 * The run is the very Sim put aside, even when a step has switched the page
 * to the whole wasm module meanwhile: a Sim carries its own module, so it
 * goes on from where it was (App.commit moves to the whole module's Sim
 * when a later edit needs the general engine).
 * @param {App} app
 * @param {Stashed} saved
 */
export function restore(app, saved) {
  app.pause();
  /** @param {string} id */
  const $ = (id) => document.getElementById(id);
  const lesson = app.swapRun(saved.run);
  lesson.sim.free();
  app.store.setView({ preset: saved.lastPreset, explain: saved.explain, selection: saved.selection });
  const preset = /** @type {HTMLSelectElement} */ ($('preset-select'));
  if (preset) preset.value = saved.lastPreset;
  pickEditing(app, saved.editing);
  app.plots.resetAxis();
  app.afterDocChange({ persist: false });
  app.afterSteps(); // the histories' views follow the Sim they belong to
  Object.assign(app.scene.view, saved.view);
  setSpeed(app, saved.speed, saved.speedValue);
  setOverlay(app, saved.overlay);
  app.panels.syncInspector(true);
  app.undoStack.restoreScope(saved.undo);
  app.invalidate('scene', 'plots', 'fuzzy', 'metrics');
  app.store.setView({ persistSuspended: false });
  app.persistNow();
  app.render();
}

/** Has the fuzzy editor show the fuzzy robot named `name` (if there is one).
 * @param {App} app
 * @param {string | null} name */
function pickEditing(app, name) {
  if (!app.fuzzy || name === null || app.fuzzy.targetName === name) return;
  const i = app.doc.controllers.findIndex((c) => (typeof c === 'string' ? c : c.name) === name);
  if (i >= 0) app.fuzzy.pick(i);
}

/** Sets the run's speed; the speed menu follows the store
 *  (controls/toolbar.js), and shows `value` when given (the user's own
 *  choice, put back as it was).
 * @param {App} app
 * @param {number} speed
 * @param {string} [value] */
export function setSpeed(app, speed, value) {
  app.store.setView({ speed });
  const sel = /** @type {HTMLSelectElement} */ (document.getElementById('speed-select'));
  if (sel && value !== undefined) sel.value = value;
}

/** Whether the planner's overlay is drawn (the box and the scene follow the store).
 * @param {App} app
 * @param {boolean} on */
export function setOverlay(app, on) {
  app.store.setOverlays({ planner: on });
}

/**
 * Shows time `t` (seconds, or 'end') of the current run; returns the time
 * shown. With the timeline (timeline.js) this is `playground.seek`, which
 * simulates up to t if needed. Without it, the run is simulated from t = 0
 * with the step API, which is the same state for a freshly set-up step.
 * @param {App} app
 * @param {{seek?: (t: number) => number}} pg the console API (window.playground): its timeline's seek, if any
 * @param {number | 'end'} t
 * @returns {number}
 */
export function seekTo(app, pg, t) {
  const d = app.doc;
  if (typeof pg.seek === 'function') return pg.seek(t === 'end' ? d.t_max : t);
  const n = t === 'end' ? Math.round(d.t_max / d.dt) + 1 : Math.round(t / d.dt);
  if (app.sim.time() > 0) app.reset();
  if (n > 0) app.stepN(n);
  app.render();
  return app.sim.time();
}

/** Whether the run has nothing simulated beyond t = 0 (so the document in
 *  force now is the one its every step will use).
 * @param {App} app
 */
export function atRunStart(app) {
  const sim = app.sim;
  return typeof sim.headStep === 'function' ? sim.headStep() === 0 : sim.time() === 0;
}

/**
 * Sets up a step's scene (see validate.js for `setup`): a fresh run of its
 * document, the robot explained, the time, the view, speed and overlay.
 * Returns the time shown.
 * @param {App} app
 * @param {{seek?: (t: number) => number}} pg the console API (window.playground), as seekTo
 * @param {import('./validate.js').LessonSetup} setup
 */
export function stage(app, pg, setup) {
  app.pause();
  app.replaceDoc(structuredClone(setup.doc), { fit: true, persist: false });
  if (setup.preset) {
    app.store.setView({ preset: setup.preset });
    const sel = /** @type {HTMLSelectElement} */ (document.getElementById('preset-select'));
    if (sel) sel.value = setup.preset;
  }
  const names = app.doc.controllers.map((c) => (typeof c === 'string' ? c : c.name));
  app.setExplain(Math.max(0, names.indexOf(setup.explain)));
  pickEditing(app, setup.editor ?? null);
  app.select(null);
  if (setup.speed !== null) setSpeed(app, setup.speed);
  setOverlay(app, setup.overlay);
  if (setup.view !== 'fit') {
    const sc = app.scene;
    const side = Math.max(50, Math.min(sc.cssWidth, sc.cssHeight));
    Object.assign(sc.view, { cx: setup.view.x, cy: setup.view.y, scale: Math.min(2000, Math.max(0.5, side / setup.view.span)) });
    app.invalidate('scene');
  }
  const shown = seekTo(app, pg, setup.seek);
  // Setting a step up is not an edit of the student's: each step starts
  // with nothing to undo (undo cannot bring another step's scene back).
  app.undoStack.clearScope();
  app.render();
  return shown;
}
