// @ts-check
// The playground's run and its edit path. One scenario document (`doc`,
// always the validator's normalised form, kept in the store with the view)
// and one wasm `Sim`; every edit builds a new document, hands it to
// `Sim.update` (which applies it between two steps, or resets when it
// must), and marks what to redraw on the next frame. Nothing physical is
// computed here. App builds the page's components and registers them with
// the frame loop (shared/frame-loop.js); its neighbours each do one job
// (ARCHITECTURE.md, "web/ — the page").

import { onFailure, showFailure } from './shared/errors.js';
import { History } from './shared/robot-history.js';
import { Scene, ARROW_SECONDS } from './scene/scene.js';
import { FuzzyEditor } from './fuzzy/editor.js';
import { TimePlots } from './plots/time-plots.js';
import { UndoStack } from './shared/undo.js';
import { Panels } from './controls/scenario-panels.js';
import { loadInitial, DEFAULT_PRESET } from './shared/persist.js';
import { Timeline } from './plots/timeline.js';
import { bindFigures } from './plots/figure-export.js';
import { Notices } from './shared/notices.js';
import { Keeping } from './shared/keeping.js';
import { Toolbar } from './controls/toolbar.js';
import { MetricsReadout, TimeReadout } from './controls/readouts.js';
import { consoleApi } from './api.js';
import { describeSelection } from './scene/keys.js';
import { SceneEdits } from './scene/edits.js';
import { Documents } from './shared/documents.js';
import { FrameLoop } from './shared/frame-loop.js';
import { ModuleSwitch } from './shared/module-switch.js';
import { PageStore, initialView, select } from './shared/store.js';
import { fieldNote } from './shared/field-note.js';
import { needsGeneralEngine } from './shared/controllers.js';


/** @typedef {import('./shared/store.js').Selection} Selection */
/** @typedef {import('./shared/frame-loop.js').Part} Part */
/** @typedef {import('./shared/frame-loop.js').Component} Component */

/** @typedef {import('./shared/contracts.js').PageContext} PageContext */
/** @typedef {import('./shared/contracts.js').Run} Run */
/** @typedef {import('./shared/contracts.js').Frame} Frame */

export class App {
  /** @param {LeanWasm | Wasm} wasm the module the page booted on */
  constructor(wasm) {
    /** The module the Sim, the validator and the presets come from: the
     *  lean first-frame one, until a document needs the general engine
     *  (`useWholeModule`). Typed as the lean one, so that a whole-module
     *  function called through it is a type error: such calls go through
     *  `wholeWasm` (or loadFullWasm) instead.
     *  @type {LeanWasm} */
    this.wasm = wasm;
    /** The whole module once the page runs on it, else null.
     *  @type {Wasm | null} */
    this.wholeWasm = 'importGeneral' in wasm ? wasm : null;
    this.limits = wasm.limits();
    this.presetList = wasm.presets();
    /** The scenario and its version (web/js/shared/store.js); `doc` and
     *  `docVersion` below read it. */
    this.store = new PageStore(initialView(DEFAULT_PRESET));
    /** @type {Sim} */
    this.sim = null;
    /** One per controller: the recorded trace rows the plots draw. @type {History[]} */
    this.histories = [];
    this.acc = 0;
    this.failed = false;
    /** @type {Frame} */
    this.frame = null;
    /** The frame loop: what is dirty, the components, the animation frames (shared/frame-loop.js). */
    this.frames = new FrameLoop(this);
    /** @type {string[]} */
    this.warningsList = [];
    this.notices = new Notices(DEFAULT_PRESET);
    this.keeping = new Keeping(this);
    /** Moving, adding and deleting what is in the scene (scene/edits.js). */
    this.edits = new SceneEdits(this);
    /** Documents from outside: presets and imported files (shared/documents.js). */
    this.documents = new Documents(this);
    /** Which wasm module runs the page (shared/module-switch.js). */
    this.modules = new ModuleSwitch(this);
    /** What Copy link copies instead of the page's URL (`provideLink`). @type {(() => {url: string, message: string} | null) | null} */
    this.linkOverride = null;
    onFailure(() => {
      this.failed = true;
      this.pause();
    });
  }

  /** The scenario, always the validator's normalised form; replaced, never
   *  mutated (the store's). @type {Scenario} */
  get doc() { return this.store.doc; }

  set doc(doc) { this.store.update(() => ({ doc })); }

  /** Bumped by every scenario change (the store's version). */
  get docVersion() { return this.store.version; }

  // The view lives in the store (shared/store.js); these read it. They have
  // no setters on purpose: a change goes through `store.update`, so that
  // whatever shows it (the toolbar's controls, the scene) hears of it.

  /** Whether the run is playing. */
  get playing() { return this.store.view.playing; }

  /** Simulated seconds per wall-clock second. */
  get speed() { return this.store.view.speed; }

  /** The robot whose planner is drawn and explained (index into doc.controllers). */
  get explain() { return this.store.view.explain; }

  /** What is selected in the scene. @returns {Selection | null} */
  get selection() { return this.store.view.selection; }

  /** Whether the planner's overlay is drawn. */
  get showOverlay() { return this.store.view.overlays.planner; }

  /** Whether the inflated radii are drawn. */
  get showInflated() { return this.store.view.overlays.inflated; }

  /** The preset the page last loaded (what Reset to preset loads). */
  get lastPreset() { return this.store.view.preset; }

  /** The URL hash the page itself last wrote. */
  get ownHash() { return this.store.view.ownHash; }

  /** Set while a lesson shows its own scenes (lesson/stage.js): nothing is saved. */
  get persistSuspended() { return this.store.view.persistSuspended; }

  // ---- start-up ----------------------------------------------------------

  /** Starts on the lean module, or, when the saved or linked scenario has a
   *  general fuzzy controller, on the whole one (then it returns a promise).
   *  @returns {void | Promise<void>} */
  start() {
    const wants = (/** @type {string} */ text) => !this.whole && needsGeneralEngine(text);
    const init = loadInitial(this.wasm, DEFAULT_PRESET, undefined, wants);
    if (init.wants) return this.useWholeModule().then(() => this.startWith(loadInitial(this.wasm, DEFAULT_PRESET)));
    this.startWith(init);
  }

  /** Builds the page around the first document and starts the frame loop.
   * @param {{doc: Scenario, source: string, problems: any[], sim?: Sim}} init */
  startWith(init) {
    this.scene = new Scene(/** @type {HTMLCanvasElement} */ (document.getElementById('scene')), this);
    // A first frame on the first-frame module comes with its Sim, made from
    // the preset in Rust (web/js/boot/first-frame.js).
    this.sim = init.sim ?? new this.wasm.Sim(init.doc);
    this.doc = this.sim.scenario();
    this.histories = this.doc.controllers.map(() => new History());
    this.computeFrame();
    this.fuzzy = new FuzzyEditor(this, this.store);
    this.plots = new TimePlots(this);
    this.panels = new Panels(this);
    this.toolbar = new Toolbar(this);
    this.toolbar.mount();
    this.timeline = new Timeline(this);
    bindFigures(this);
    this.undoStack = new UndoStack((doc, kind) => this.putBack(doc, kind), () => this.undoStack.syncButtons());
    this.undoStack.bind({
      undoButton: /** @type {HTMLButtonElement} */ (document.getElementById('btn-undo')),
      redoButton: /** @type {HTMLButtonElement} */ (document.getElementById('btn-redo')),
    });
    this.registerComponents();
    this.subscribeView();
    for (const p of init.problems) this.notices.unreadable(p, init.source);
    if (this.presetList.some((p) => p.name === this.doc.name)) this.store.setView({ preset: this.doc.name });
    this.afterDocChange({ persist: false });
    this.scene.fit();
    this.keeping.mount();
    this.timeline.openAtLinkTime();
    this.frames.start();
  }

  // ---- components -----------------------------------------------------------------

  /** The page's components, in the order they draw. Each has one contract
   *  (`Component`, shared/frame-loop.js): `render(frame, dirty, ts)` draws
   *  what changed of it. */
  registerComponents() {
    const loop = this.frames;
    loop.register(this.scene, ['scene'], { first: true });
    loop.register(this.plots, ['plots']);
    loop.register(this.fuzzy, ['fuzzy']);
    loop.register({ render: (frame) => this.panels.syncExplain(frame) }, ['scene', 'fuzzy']);
    loop.register(new MetricsReadout(this), ['metrics']);
    // The inspector follows a selected obstacle as it moves, every frame.
    loop.register({ render: () => { if (this.selection) this.panels.syncInspector(); } }, []);
    loop.register(new TimeReadout(this), [], { first: true });
  }

  /** What a change of the view redraws: a subscription each, so that
   *  whoever changes the view (the toolbar, the keyboard, a lesson step,
   *  the console) need not know who shows it. */
  subscribeView() {
    const { store } = this;
    store.subscribe(select.overlays, (now, before) => {
      if (now.planner !== before.planner || now.inflated !== before.inflated) this.invalidate('scene');
      if (now.curve !== before.curve) this.invalidate('fuzzy');
    });
    store.subscribe(select.explain, () => {
      this.computeFrame();
      this.panels.buildLegend();
      this.invalidate('scene', 'fuzzy');
    });
    store.subscribe(select.selection, () => {
      this.panels.syncInspector();
      this.invalidate('scene');
    });
  }

  /** The context a panel loaded after the first frame (batch/panel.js,
   *  tune/panel.js) is mounted with: what it may read and do, and nothing
   *  of App's own fields.
   *  @returns {PageContext} */
  context() {
    const app = this;
    return {
      store: this.store,
      sim: () => this.sim,
      get wasm() { return app.wasm; },
      edit: (mutate, options) => this.edit(mutate, options),
      replace: (doc) => this.documents.replaceKeepingHistory(doc),
      notice: (kind, title, message, options) => this.notice(kind, title, message, options),
      invalidate: (...parts) => this.invalidate(...parts),
      render: () => this.render(),
      robotStyles: () => this.robotStyles(),
      registerPanel: (mount) => this.registerPanel(mount),
    };
  }

  /** Mounts a panel loaded later with the page's context (instead of
   *  handing it the App); returns what its `mount` returns.
   * @template T
   * @param {(ctx: PageContext) => T} mount
   * @returns {T} */
  registerPanel(mount) {
    return mount(this.context());
  }

  /** Puts another run in place of the current one — its Sim, document and
   *  histories — and returns the one taken out, freeing nothing: a lesson
   *  puts the user's run aside while it shows its own scenes and gives the
   *  same run back afterwards (lesson/stage.js). The caller redraws
   *  (afterDocChange, afterSteps) once the rest of its view is set.
   * @param {Run} run
   * @returns {Run} */
  swapRun(run) {
    const out = { sim: this.sim, doc: this.doc, histories: this.histories };
    this.sim = run.sim;
    this.doc = run.doc;
    this.histories = run.histories;
    this.acc = 0;
    return out;
  }

  // ---- which wasm module runs the page ------------------------------------------

  /** The one place the page's module is chosen (shared/module-switch.js):
   *  from now on the Sim, the validator, the presets and `playground.wasm`
   *  are the whole module's, whose core has the general fuzzy engine (spec
   *  §16). Resolves once switched; idempotent.
   *  @returns {Promise<void>} */
  useWholeModule() {
    return this.modules.useWhole();
  }

  /** Moves the running page from the first-frame module onto the lean one
   *  (boot/first-frame.js, right after the first frame; ModuleSwitch.toLean).
   *  @param {LeanWasm} lean */
  swapToLean(lean) {
    this.modules.toLean(lean);
  }

  /** Whether the page runs on the whole module (it stays so once it does). */
  get whole() {
    return this.wholeWasm !== null;
  }

  /** The Sim as the whole module's (with `signals`), or null while the
   *  page runs on the lean module.
   *  @returns {WholeSim | null} */
  wholeSim() {
    return this.wholeWasm && this.sim ? /** @type {WholeSim} */ (this.sim) : null;
  }

  /** Runs `then` on the module `input` (a document or its JSON text) needs:
   *  at once, or (a general controller on the lean module) after
   *  `useWholeModule`, as a promise.
   *  @template T
   *  @param {unknown} input
   *  @param {() => T} then
   *  @returns {T | Promise<T>} */
  inModuleFor(input, then) {
    if (this.whole || !needsGeneralEngine(input)) return then();
    return this.useWholeModule().then(then);
  }

  // ---- documents ---------------------------------------------------------------

  /** Applies an edit: `mutate` changes a copy of the document; it then goes
   *  through Sim.update. An edit the validator refuses changes nothing and
   *  says why. `transient` edits (mid-drag) are persisted when the drag ends.
   *  `field`: the control the edit came from; a refusal is said next to it.
   * @param {(doc: Scenario) => void} mutate changes the copy it is given
   * @param {{transient?: boolean, field?: HTMLElement | null}} [options]
   * @returns {boolean} whether the edit was taken
   */
  edit(mutate, { transient = false, field = null } = {}) {
    const next = structuredClone(this.doc);
    mutate(next);
    try {
      this.commit(next, { transient });
    } catch (err) {
      const why = err.message || String(err);
      if (field?.isConnected) fieldNote(field, `Refused: ${why}`, { invalid: true });
      else this.notice('error', 'That edit was refused', why);
      return false;
    }
    if (!transient) this.persistSoon();
    return true;
  }

  /**
   * @param {Scenario} next
   * @param {{transient?: boolean}} [options]
   */
  commit(next, { transient = false } = {}) {
    // A run kept from before the switch to the whole module (a lesson puts
    // the user's aside and back, lesson/stage.js) is the lean module's Sim,
    // which cannot run a general controller: such an edit adds one, which
    // restarts the run anyway, so it starts afresh on the whole module.
    if (this.whole && !(this.sim instanceof this.wasm.Sim) && needsGeneralEngine(next)) {
      this.replaceDoc(next, { fit: false });
      return;
    }
    const past = !this.sim.atHead();
    const shownT = this.sim.time();
    // A field that loses focus re-applies its value even when unchanged; handing
    // that to the Sim while a past step is shown would drop the steps after it.
    const same = JSON.stringify(next) === JSON.stringify(this.doc);
    const reset = same ? false : this.sim.update(next);
    const before = this.doc;
    this.doc = this.sim.scenario();
    this.undoStack.record(before, this.doc, { transient });
    if (reset || JSON.stringify(this.doc.controllers) !== JSON.stringify(before.controllers)) {
      this.histories = this.doc.controllers.map(() => new History());
      this.acc = 0;
      this.plots.resetAxis();
    }
    // An edit while a past step is shown continues the run from that step.
    if (past && !reset && !same) this.timeline.editedInPast(shownT);
    this.histories.forEach((hs, i) => hs.sync(this.sim, i));
    this.afterDocChange();
  }

  /** Replaces the whole scenario (preset, import, link, setScenario): a fresh run at t = 0.
   * @param {Scenario} doc
   * @param {{fit?: boolean, persist?: boolean}} [options]
   */
  replaceDoc(doc, { fit = true, persist = true } = {}) {
    if (!this.whole && needsGeneralEngine(doc)) {
      this.useWholeModule().then(() => this.replaceDoc(doc, { fit, persist })).catch((err) => showFailure(err, 'The whole module could not load'));
      return;
    }
    const sim = new this.wasm.Sim(doc); // throws on an invalid document, before anything changes
    this.sim.free();
    this.sim = sim;
    const before = this.doc;
    this.doc = sim.scenario();
    this.undoStack.record(before, this.doc, { kind: 'replace' });
    this.histories = this.doc.controllers.map(() => new History());
    this.acc = 0;
    this.plots.resetAxis();
    this.store.batch(() => {
      if (this.presetList.some((p) => p.name === this.doc.name)) this.store.setView({ preset: this.doc.name });
      this.store.setView({ selection: null });
      this.afterDocChange({ persist });
    });
    if (fit) this.scene.fit();
  }

  /** Puts back a document from the undo stack, the way it was made: an edit
   *  through Sim.update, a replacement as a fresh run.
   * @param {Scenario} doc
   * @param {'edit' | 'replace'} kind
   */
  putBack(doc, kind) {
    if (kind === 'replace') {
      this.pause();
      this.replaceDoc(doc);
    } else {
      this.commit(doc);
    }
  }

  /** @param {{persist?: boolean}} [options] */
  afterDocChange({ persist = true } = {}) {
    // One batch: the subscribers hear of the new document, and of the view
    // it changed, once App's own state follows it.
    this.store.batch(() => {
      const view = this.store.view;
      if (view.explain >= this.doc.controllers.length) this.store.setView({ explain: 0 });
      if (view.selection?.kind === 'obstacle' && view.selection.index >= this.doc.obstacles.length) this.store.setView({ selection: null });
      this.warningsList = this.sim.warnings();
      this.computeFrame();
      this.panels.syncDoc();
      this.invalidate('scene', 'plots', 'fuzzy', 'metrics');
      if (persist) this.persistSoon();
      this.store.publish();
    });
  }

  // ---- keeping and sharing (shared/keeping.js) ------------------------------------

  /** Saves to storage and the URL shortly (edits in a burst save once). */
  persistSoon() {
    this.keeping.saveSoon();
  }

  /** Saves now; `push` gives the document a browser-history entry of its own.
   * @param {{push?: boolean}} [options] */
  persistNow(options) {
    this.keeping.saveNow(options);
  }

  /** What Copy link copies instead of the page's URL while a lesson names
   *  its own (lesson/index.js), or null for the page's.
   * @param {(() => {url: string, message: string} | null) | null} fn */
  provideLink(fn) {
    this.linkOverride = fn;
  }

  // ---- notices (shared/notices.js) ------------------------------------------------

  /** A dismissible notice (Notices.show).
   * @param {'info' | 'warn' | 'error'} kind
   * @param {string} title
   * @param {string} message
   * @param {import('./shared/notices.js').NoticeOptions} [options]
   * @returns {HTMLElement}
   */
  notice(kind, title, message, options) {
    return this.notices.show(kind, title, message, options);
  }

  // ---- selection and the explained robot ---------------------------------------------

  /** @param {Selection | null} sel */
  select(sel) {
    // The inspector and the scene follow the store (subscribeView).
    this.store.setView({ selection: sel });
    this.sayStatus(describeSelection(this, sel));
    this.timeline?.announceSoon(true);
  }

  /** The scene's short status line for screen readers (#scene-status).
   * @param {string} text */
  sayStatus(text) {
    const status = document.getElementById('scene-status');
    if (status) status.textContent = text;
  }

  /** Time stepping from the scene's keyboard when nothing is selected
   *  (←/→, Home/End; see scene/keys.js): the timeline's; false means "not
   *  handled".
   * @param {KeyboardEvent} event
   * @returns {boolean}
   */
  timeKey(event) {
    return this.timeline ? this.timeline.onKey(event) : false;
  }

  /** @param {number} i */
  setExplain(i) {
    // The frame, the legend and the redraw follow the store (subscribeView).
    this.store.setView({ explain: i });
  }

  // ---- running -----------------------------------------------------------------------

  play() {
    if (this.failed) return;
    // At the end of the run, play replays it from 0 (the recording is kept).
    if (this.sim.finished()) this.timeline.seekStep(0);
    this.acc = 0;
    // The Play button follows the store (controls/toolbar.js).
    this.store.setView({ playing: true });
  }

  pause() {
    this.store.setView({ playing: false });
    // One more plot update, so the plots show everything up to now.
    this.invalidate('plots');
  }

  reset() {
    this.sim.reset();
    for (const hs of this.histories) hs.clear();
    this.acc = 0;
    this.plots.resetAxis();
    this.afterSteps();
  }

  /**
   * @param {number} n
   * @returns {boolean} whether the run goes on
   */
  stepN(n) {
    if (this.failed) return false;
    const running = this.sim.step(Math.max(1, Math.floor(n)));
    this.afterSteps();
    return running;
  }

  afterSteps() {
    this.histories.forEach((hs, i) => hs.sync(this.sim, i));
    this.computeFrame();
    this.invalidate('scene', 'plots', 'fuzzy', 'metrics');
  }

  /** The renderer's colour and dash of each robot (Sim.robotStyles), asked
   *  of wasm once per document: the legend, the metrics (refreshed while a
   *  run plays), the controller list and the batch all read them.
   *  @returns {{ color: string, dash: number[] }[]} */
  robotStyles() {
    if (!this.sim) return [];
    if (this.stylesOf !== this.doc) {
      /** The document `styles` were asked for. @type {Scenario | undefined} */
      this.stylesOf = this.doc;
      this.styles = this.sim.robotStyles();
    }
    return this.styles;
  }

  /** Everything the canvases need this frame, fetched from wasm once. */
  computeFrame() {
    const sim = this.sim;
    const t = sim.time();
    const plan = this.doc.controllers.length ? sim.planNow(Math.min(this.explain, this.doc.controllers.length - 1)) : null;
    // The time plots draw the whole recorded run (up to the head) with a
    // cursor at the step shown, so they need the head's time and obstacles.
    const tHead = sim.headTime();
    this.frame = {
      t,
      tHead,
      obsHead: tHead === t ? null : sim.obstaclesAt(tHead),
      poses: sim.poses(),
      obs: sim.obstaclesAt(t),
      obs0: sim.obstaclesAt(0),
      obsAhead: sim.obstaclesAt(t + ARROW_SECONDS),
      plan,
      act: null,
      omegas: null,
    };
    // The rule viewer and the curve's markers show the controller the fuzzy
    // editor edits (spec §12), at the explained robot's e.
    if (plan) {
      const act = this.fuzzy ? this.fuzzy.activationsAt(plan.e) : sim.activations(plan.e);
      this.frame.act = act;
      this.frame.omegas = this.fuzzy ? this.fuzzy.omegasAt(plan.e, act) : Array.from(sim.omegas(plan.e));
    }
  }

  /** Marks parts to redraw on the next frame.
   * @param {...Part} parts */
  invalidate(...parts) {
    this.frames.invalidate(...parts);
  }

  /** Redraws what is dirty now (the console API and the panels call this
   *  after a change, so that what they read next is drawn).
   * @param {number} [ts]
   * @param {{sceneOnly?: boolean}} [options] */
  render(ts, options) {
    this.frames.render(ts, options);
  }

  /** Steps a playing run by `wall` seconds of wall-clock time (at the
   *  view's speed; the frame loop calls this once per animation frame).
   * @param {number} wall */
  advance(wall) {
    if (!this.playing) return;
    this.acc += (wall * this.speed) / this.doc.dt;
    const n = Math.min(Math.floor(this.acc), 20000);
    if (n > 0) {
      this.acc -= n;
      const running = this.sim.step(n);
      this.afterSteps();
      if (!running) this.pause();
    }
  }

  /** The console and test API (api.js): window.playground. */
  api() {
    return consoleApi(this);
  }
}
