// @ts-check
// The console and test API (web/README.md, "Console API"): window.playground.
// Every call validates its input and answers bad input with an Error naming
// the field, changing nothing; the e2e suite drives the page through it as
// well as through real input. It reaches the page through App's methods
// only; panels loaded later add their own calls (`App.registerPanel`).

/** The console API of `app`.
 * @param {App} app
 */
export function consoleApi(app) {
  return {
    /** The current scenario document (a copy). */
    scenario: () => structuredClone(app.doc),
    /** Replaces the scenario; throws an Error naming the field on bad input and changes nothing. */
    setScenario: (/** @type {unknown} */ obj) => app.inModuleFor(obj, () => {
      let doc;
      try {
        doc = app.wasm.validate(obj);
      } catch (err) {
        throw new Error(err.message || String(err));
      }
      app.pause();
      app.replaceDoc(doc);
      app.persistNow();
      app.render();
    }),
    /** Switches the page to the whole wasm module (what a general fuzzy
     *  controller needs; App.useWholeModule). */
    useWholeModule: () => app.useWholeModule(),
    /** Takes back the last scenario edit (a drag is one edit); whether there was one. */
    undo: () => { const r = app.undoStack.undo(); app.render(); return r; },
    /** Puts back the last edit taken back; whether there was one. */
    redo: () => { const r = app.undoStack.redo(); app.render(); return r; },
    /** How many edits can be undone and redone. */
    undoState: () => ({ undo: app.undoStack.done.length, redo: app.undoStack.undone.length }),
    /** Metrics of every robot, as the CLI's `robots`. */
    metrics: () => app.sim.metrics(),
    time: () => app.sim.time(),
    /** The step shown: t, k and per robot the CLI trace row at t (controller, x, y, heading, omega, e, case), status, metrics; obstacles. */
    state: () => app.sim.state(),
    /** Shows the run at time t (simulating up to it if needed); returns the time shown. */
    seek: (/** @type {number} */ t) => app.timeline.seek(t),
    /** The furthest time simulated (the scrubber's end). */
    headTime: () => app.sim.headTime(),
    /** The trace CSV of the whole run (recorded steps, completed to the end), as the page downloads it. */
    runTraceCsv: () => app.sim.runTraceCsv(),
    worldToClient: (/** @type {number} */ x, /** @type {number} */ y) => app.scene.worldToClient(x, y),
    /** Client coordinates of fuzzy set i's centre handle on the MF plot. */
    mfCenterClient: (/** @type {number} */ i) => app.fuzzy.centerHandleClient(i),
    /** The fuzzy editor's test hooks (drawn label boxes, handle positions). */
    fuzzyEditor: () => app.fuzzy.testHooks(),
    play: () => app.play(),
    pause: () => app.pause(),
    reset: () => { app.reset(); app.render(); },
    step: (n = 1) => { const r = app.stepN(n); app.render(); return r; },
    /** Runs the current scenario to the end in wasm and returns the trace CSV (the CLI's --trace). */
    traceCsv: (/** @type {Scenario | undefined} */ doc) => app.wasm.traceCsv(doc ?? app.doc),
    fit: () => app.scene.fit(),
    /** Centres the scene on (x, y) at `scale` pixels per metre. */
    view: (/** @type {number} */ x, /** @type {number} */ y, /** @type {number | undefined} */ scale) => {
      Object.assign(app.scene.view, { cx: x, cy: y, scale: Math.min(2000, Math.max(0.5, scale ?? app.scene.view.scale)) });
      app.scene.userView = true; // a chosen view stays put (no refit on resize)
      app.invalidate('scene');
      app.render();
    },
    /** Selects the robot whose planner is explained (index into controllers). */
    explain: (/** @type {number} */ i) => { app.setExplain(i); app.render(); },
    flush: () => app.persistNow(),
    wasm: app.wasm,
    /** The app object itself, for debugging from the console and for the
     *  e2e suite's look inside (not a stable API). No module of the page
     *  reads it: the panels loaded later get a PageContext
     *  (App.registerPanel). */
    _app: app,
  };
}
