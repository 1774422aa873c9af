// @ts-check
// The playground's state and frame loop. One scenario document (`doc`, always
// the validator's normalised form) and one wasm `Sim`; every edit builds a new
// document, hands it to `Sim.update` (which applies it between two steps, or
// resets when it must), and redraws on the next frame. Nothing physical is
// computed here.

import { h, download, safeFileName } from './shared/dom.js';
import { onFailure, showFailure } from './shared/errors.js';
import { History } from './shared/robot-history.js';
import { Scene, ARROW_SECONDS } from './scene/scene.js';
import { FuzzyEditor } from './fuzzy/editor.js';
import { TimePlots } from './plots/time-plots.js';
import { UndoStack } from './shared/undo.js';
import { Panels } from './controls/scenario-panels.js';
import { fmtFixed } from './shared/number-format.js';
import { loadInitial, hashFor, writeStorage, writePresetMark, hashScenarioParam, base64urlDecode, CORRUPT_KEY, DEFAULT_PRESET } from './shared/persist.js';
import { Timeline } from './plots/timeline.js';
import { bindFigures } from './plots/figure-export.js';
import { withSubject } from './shared/messages.js';
import { describeSelection } from './scene/keys.js';
import { freeSpot } from './scene/placement.js';
import { DocStore } from './shared/store.js';
import { fieldNote } from './shared/field-note.js';
import { loadFullWasm } from './wasm-full.js';
import { needsGeneralEngine } from './shared/controllers.js';

/** The preset menu's entry for a scenario that is not (or no longer) a preset. */
const CUSTOM = '__custom';
/** At most this many notices are shown at once; the oldest go first. */
const MAX_NOTICES = 3;

/**
 * What a selection in the scene is: the start, the goal or obstacle `index`.
 * @typedef {{kind: 'start' | 'goal' | 'obstacle', index?: number}} Selection
 */

/**
 * Everything the canvases need for the step shown, fetched from wasm once
 * per change (`App.computeFrame`).
 * @typedef {object} Frame
 * @property {number} t the time shown
 * @property {number} tHead the furthest time simulated
 * @property {Float64Array | null} obsHead obstacle centres (x, y flat) at tHead, null when t is tHead
 * @property {Float64Array} poses per robot x, y, heading, status (`Sim.poses`)
 * @property {Float64Array} obs obstacle centres at t
 * @property {Float64Array} obs0 obstacle centres at 0
 * @property {Float64Array} obsAhead obstacle centres ARROW_SECONDS after t (the velocity arrows)
 * @property {Plan | null} plan the explained robot's plan
 * @property {Activations | null} act the rule viewer at the plan's e
 * @property {number[] | null} omegas ω of each controller kind at the plan's e
 */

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
    /** @type {Promise<void> | null} */
    this.switching = null;
    this.limits = wasm.limits();
    this.presetList = wasm.presets();
    /** The scenario and its version (web/js/shared/store.js); `doc` and
     *  `docVersion` below read it. */
    this.store = new DocStore();
    /** @type {Sim} */
    this.sim = null;
    /** One per controller: the recorded trace rows the plots draw. @type {History[]} */
    this.histories = [];
    this.playing = false;
    this.speed = 4;
    this.acc = 0;
    /** The robot whose planner is drawn and explained (index into doc.controllers). */
    this.explain = 0;
    /** @type {Selection | null} */
    this.selection = null;
    this.showOverlay = true;
    this.showInflated = true;
    this.failed = false;
    /** @type {Frame} */
    this.frame = null;
    /** What to redraw on the next frame. @type {Set<'scene' | 'plots' | 'fuzzy' | 'metrics'>} */
    this.dirty = new Set(['scene', 'plots', 'fuzzy', 'metrics']);
    this.lastMetrics = 0;
    /** @type {any[]} */
    this.metricsCache = [];
    /** @type {string[]} */
    this.warningsList = [];
    this.persistTimer = 0;
    this.lastTs = 0;
    this.lastPreset = DEFAULT_PRESET;
    this.ownHash = '';
    /** Set while a lesson shows its own scenes (lesson/stage.js): nothing is saved. */
    this.persistSuspended = false;
    /** Set by lesson mode: what Copy link copies instead of the page's URL. @type {(() => {url: string, message: string} | null) | null} */
    this.linkOverride = null;
    onFailure(() => {
      this.failed = true;
      this.pause();
    });
  }

  /** The scenario, always the validator's normalised form; replaced, never
   *  mutated (the store's). @type {Scenario} */
  get doc() { return this.store.doc; }

  set doc(doc) { this.store.set(doc); }

  /** Bumped by every scenario change (the store's version). */
  get docVersion() { return this.store.version; }

  // ---- start-up ----------------------------------------------------------

  /** Starts on the lean module, or, when the saved or linked scenario has a
   *  general fuzzy controller, on the whole one (then it returns a promise).
   *  @returns {void | Promise<void>} */
  start() {
    const wants = (text) => !this.whole && needsGeneralEngine(text);
    const init = loadInitial(this.wasm, DEFAULT_PRESET, undefined, wants);
    if (init.wants) return this.useWholeModule().then(() => this.startWith(loadInitial(this.wasm, DEFAULT_PRESET)));
    this.startWith(init);
  }

  /** @param {{doc: Scenario, source: string, problems: any[], sim?: Sim}} init */
  startWith(init) {
    this.scene = new Scene(/** @type {HTMLCanvasElement} */ (document.getElementById('scene')), this);
    this.doc = init.doc;
    // A first frame on the first-frame module comes with its Sim, made from
    // the preset in Rust (web/js/boot/first-frame.js).
    this.sim = init.sim ?? new this.wasm.Sim(init.doc);
    this.doc = this.sim.scenario();
    this.histories = this.doc.controllers.map(() => new History());
    this.computeFrame();
    this.fuzzy = new FuzzyEditor(this, this.store);
    this.plots = new TimePlots(this);
    this.panels = new Panels(this);
    this.bindToolbar();
    this.timeline = new Timeline(this);
    bindFigures(this);
    this.undoStack = new UndoStack((doc, kind) => this.putBack(doc, kind), () => this.undoStack.syncButtons());
    this.undoStack.bind({
      undoButton: /** @type {HTMLButtonElement} */ (document.getElementById('btn-undo')),
      redoButton: /** @type {HTMLButtonElement} */ (document.getElementById('btn-redo')),
    });
    this.fillPresets();
    for (const p of init.problems) this.showUnreadable(p, init.source);
    if (this.presetList.some((p) => p.name === this.doc.name)) this.lastPreset = this.doc.name;
    this.afterDocChange({ persist: false });
    this.scene.fit();
    window.addEventListener('hashchange', () => this.onHashChange());
    this.timeline.openAtLinkTime();
    window.addEventListener('pagehide', () => this.persistNow());
    requestAnimationFrame((ts) => this.loop(ts));
  }

  fillPresets() {
    const select = /** @type {HTMLSelectElement} */ (document.getElementById('preset-select'));
    this.fillPresetOptions();
    select.addEventListener('change', () => { if (select.value !== CUSTOM) this.loadPreset(select.value); });
  }

  /** The preset menu's entries: the module's presets (the whole module's
   *  list adds those with general controllers, e.g. `mamdani`). */
  fillPresetOptions() {
    const select = /** @type {HTMLSelectElement} */ (document.getElementById('preset-select'));
    select.replaceChildren(
      ...this.presetList.map((p) => h('option', { value: p.name, title: p.description, text: p.name })),
      h('option', { value: CUSTOM, text: 'custom', disabled: true, title: 'This scenario is not one of the presets (edited, imported or from a link)' }),
    );
  }

  // ---- which wasm module runs the page ------------------------------------------

  /** The one place the page's module is chosen: from now on the Sim, the
   *  validator, the presets and `playground.wasm` are the whole module's
   *  (loadFullWasm), whose core has the general fuzzy engine (spec §16).
   *  Called when a document with a general controller arrives; the page
   *  boots on the lean module otherwise. The current document is run again
   *  from t = 0 by the new Sim (every caller then replaces or edits it,
   *  which starts a fresh run anyway). Resolves once switched; idempotent.
   *  @returns {Promise<void>} */
  useWholeModule() {
    if (this.whole) return Promise.resolve();
    this.switching ??= (async () => {
      const full = /** @type {Wasm} */ (await loadFullWasm());
      if (full !== this.wasm) {
        if (this.sim) {
          const sim = new full.Sim(this.doc);
          this.pause();
          this.sim.free();
          this.sim = sim;
        }
        this.wasm = full;
        this.limits = full.limits();
        this.presetList = full.presets();
        this.presetJson = null;
        const pg = /** @type {any} */ (window).playground;
        if (pg && this.sim) pg.wasm = full;
      }
      this.wholeWasm = full;
      if (this.sim) {
        this.fillPresetOptions();
        this.histories = this.doc.controllers.map(() => new History());
        this.acc = 0;
        this.plots.resetAxis();
        this.afterDocChange({ persist: false });
      }
    })();
    return this.switching;
  }

  /** Moves the running page from the first-frame module onto the lean one
   *  (web/js/boot/first-frame.js calls it right after the first frame): a
   *  Sim of the lean module runs the same document to the same step and
   *  shows the step shown, so the time, the play state, the selection and
   *  the document stay as they were; nothing goes on the undo stack.
   *  @param {LeanWasm} lean */
  swapToLean(lean) {
    const old = this.sim;
    const sim = new lean.Sim(this.doc);
    // The first-frame Sim cannot be edited (it has no `update`), so its run
    // is the document's own from t = 0: stepping as far replays it bit for bit.
    const head = old.headStep();
    if (head > 0) sim.step(head);
    if (old.shownStep() !== head) sim.seekStep(old.shownStep());
    this.sim = sim;
    this.wasm = lean;
    this.presetJson = null;
    this.stylesOf = null;
    old.free();
    // The histories view the old module's memory: they start again on the new Sim.
    this.histories = this.doc.controllers.map(() => new History());
    this.plots.resetAxis();
    this.afterSteps();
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

  bindToolbar() {
    const $ = (id) => document.getElementById(id);
    $('btn-play').addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    $('btn-step').addEventListener('click', () => this.stepN(1));
    $('btn-reset').addEventListener('click', () => this.reset());
    const speed = /** @type {HTMLSelectElement} */ ($('speed-select'));
    this.speed = Number(speed.value);
    speed.addEventListener('change', () => { this.speed = Number(speed.value); });
    $('btn-add-obstacle').addEventListener('click', () => {
      // Near the view's centre, where the user will see it, but not on top
      // of another obstacle, the start, the goal or a robot (placement.js).
      const r = this.newObstacleRadius();
      const [x, y] = freeSpot(this, r);
      this.addObstacle(x, y);
    });
    $('btn-delete').addEventListener('click', () => this.deleteSelected());
    $('btn-fit').addEventListener('click', () => this.scene.fit());
    $('chk-overlay').addEventListener('change', (e) => { this.showOverlay = /** @type {HTMLInputElement} */ (e.target).checked; this.invalidate('scene'); });
    $('chk-inflated').addEventListener('change', (e) => { this.showInflated = /** @type {HTMLInputElement} */ (e.target).checked; this.invalidate('scene'); });
    $('chk-eplot').addEventListener('change', (e) => {
      const on = /** @type {HTMLInputElement} */ (e.target).checked;
      this.plots.showE = on;
      $('fig-e').hidden = !on;
      this.invalidate('plots');
    });
    $('btn-reset-preset').addEventListener('click', () => this.loadPreset(this.lastPreset, { reset: true }));
    $('btn-export').addEventListener('click', () => {
      download(safeFileName(this.doc.name, '.json'), this.wasm.scenarioToJson(this.doc) + '\n');
    });
    $('btn-share').addEventListener('click', () => this.copyLink());
    const file = /** @type {HTMLInputElement} */ ($('file-import'));
    // A real button opens the file picker, so keyboard focus lands on
    // something visible (the input itself is hidden and out of the tab order).
    $('btn-import').addEventListener('click', () => file.click());
    file.addEventListener('change', async () => {
      const f = file.files?.[0];
      file.value = '';
      if (!f) return;
      const text = await f.text();
      this.importText(text, f.name);
    });
    document.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement || e.target instanceof HTMLTextAreaElement) return;
      if (e.key === ' ' && e.target === document.body) { e.preventDefault(); this.playing ? this.pause() : this.play(); }
    });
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
    if (this.presetList.some((p) => p.name === this.doc.name)) this.lastPreset = this.doc.name;
    this.histories = this.doc.controllers.map(() => new History());
    this.selection = null;
    this.acc = 0;
    this.plots.resetAxis();
    this.afterDocChange({ persist });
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
    if (this.explain >= this.doc.controllers.length) this.explain = 0;
    if (this.selection?.kind === 'obstacle' && this.selection.index >= this.doc.obstacles.length) this.selection = null;
    this.warningsList = this.sim.warnings();
    this.syncPresetMenu();
    this.computeFrame();
    this.panels.syncDoc();
    this.invalidate('scene', 'plots', 'fuzzy', 'metrics');
    if (persist) this.persistSoon();
    // The version moves and the subscribers (the batch and tune panels)
    // hear of it once App's own state follows the new document.
    this.store.publish();
  }

  /** The preset the document is, unedited (its normalised form), or null.
   * @param {Scenario} doc
   * @returns {string | null}
   */
  presetOf(doc) {
    if (!this.presetJson) {
      // A preset is already in its normalised form (the core's
      // presets_validate_and_round_trip test), so it is not validated again.
      this.presetJson = new Map(this.presetList.map((p) => [p.name, JSON.stringify(this.wasm.preset(p.name))]));
    }
    const json = JSON.stringify(doc);
    return this.presetList.find((p) => this.presetJson.get(p.name) === json)?.name ?? null;
  }

  /** The preset menu says which preset this is, or "custom": a scenario
   *  from a link or an edit must not look like the preset it started from. */
  syncPresetMenu() {
    const select = /** @type {HTMLSelectElement} */ (document.getElementById('preset-select'));
    const name = this.presetOf(this.doc);
    select.value = name ?? CUSTOM;
    const reset = document.getElementById('btn-reset-preset');
    reset.title = `Load the preset “${this.lastPreset}” (the browser's Back button brings this scenario back)`;
    select.title = name ? (this.presetList.find((p) => p.name === name)?.description ?? '')
      : `Custom scenario (edited, imported or from a link); Reset to preset loads “${this.lastPreset}”`;
  }

  /** Replaces the scenario by a user's choice (preset, reset, import) so that
   *  nothing is lost: the current document stays in the browser history
   *  (its URL hash), the new one gets a history entry of its own, and Back
   *  brings the old one back (web/README.md, "Keeping and sharing").
   * @param {Scenario} doc
   */
  replaceKeepingHistory(doc) {
    const before = this.doc;
    this.persistNow(); // the current entry's URL holds the current document
    this.pause();
    this.replaceDoc(doc);
    const changed = JSON.stringify(before) !== JSON.stringify(this.doc);
    if (changed) this.persistNow({ push: true });
    return changed;
  }

  /**
   * @param {string} name
   * @param {{reset?: boolean}} [options]
   */
  loadPreset(name, { reset = false } = {}) {
    this.lastPreset = name;
    const custom = this.presetOf(this.doc) === null;
    const changed = this.replaceKeepingHistory(this.wasm.preset(name));
    if (reset && changed && custom) {
      this.notice('info', `Loaded the preset “${name}”`, 'The previous scenario is one step back in the browser history.', {
        id: 'reset-preset', timeout: 8000, action: { text: 'Bring it back', onclick: () => history.back() },
      });
    }
  }

  /**
   * @param {string} text
   * @param {string} fileName
   */
  importText(text, fileName) {
    if (!this.whole && needsGeneralEngine(text)) {
      return this.useWholeModule().then(() => this.importText(text, fileName), (err) => {
        this.notice('error', `Could not import ${fileName}`, err.message || String(err));
      });
    }
    try {
      const doc = this.wasm.parseScenario(text);
      this.replaceKeepingHistory(doc);
      this.notice('info', 'Imported', `Loaded “${doc.name}” from ${fileName}.`, { timeout: 4000, id: 'imported' });
    } catch (err) {
      this.notice('error', `Could not import ${fileName}`, withSubject(err.message || String(err), 'the file'), { raw: text, rawName: 'unreadable-import.json' });
    }
  }

  // ---- persistence ----------------------------------------------------------------

  persistSoon() {
    clearTimeout(this.persistTimer);
    this.persistTimer = setTimeout(() => this.persistNow(), 150);
  }

  /** Saves now. `push`: the document gets a new browser-history entry
   *  (a replaced scenario), instead of updating the current one (an edit).
   * @param {{push?: boolean}} [options]
   */
  persistNow({ push = false } = {}) {
    clearTimeout(this.persistTimer);
    // A lesson shows its own scenes; the user's saved one must survive it.
    if (!this.doc || this.persistSuspended) return;
    const json = JSON.stringify(this.doc);
    writeStorage(json);
    // A preset with a general controller (the whole module's) is not one
    // the first-frame module can start on.
    writePresetMark(needsGeneralEngine(this.doc) ? null : this.presetOf(this.doc));
    const hash = hashFor(json);
    this.ownHash = hash;
    if (location.hash !== hash) {
      if (push) history.pushState(null, '', hash);
      else history.replaceState(history.state, '', hash); // an entry keeps its state (lesson mode marks its own)
    }
  }

  onHashChange() {
    if (location.hash === this.ownHash) return;
    const param = hashScenarioParam();
    if (param === null) return;
    // The scenario the page itself last wrote (only another parameter, such
    // as lesson=N, differs): nothing to load, and the run keeps its time.
    if (param === hashScenarioParam(this.ownHash)) return;
    let text = null;
    try {
      text = base64urlDecode(decodeURIComponent(param));
      if (!this.whole && needsGeneralEngine(text)) {
        this.useWholeModule().then(() => this.onHashChange(), (err) => showFailure(err, 'The whole module could not load'));
        return;
      }
      const doc = this.wasm.parseScenario(text);
      this.pause();
      this.replaceDoc(doc);
      // This entry's hash is now ours: a later Back/Forward to another
      // entry must be seen as a change.
      this.ownHash = location.hash;
    } catch (err) {
      this.showUnreadable({ source: 'link', error: err.message || String(err), raw: text ?? location.hash }, 'current');
    }
  }

  async copyLink() {
    this.persistNow();
    // A lesson names what its link is (lesson/index.js): the step, not the
    // user's own scenario that it keeps aside.
    const custom = this.linkOverride?.() ?? null;
    const url = custom?.url ?? location.href;
    try {
      await navigator.clipboard.writeText(url);
      this.notice('info', 'Link copied', custom?.message ?? 'The link reproduces this scenario, fuzzy parameters included.', { timeout: 3000 });
    } catch {
      this.notice('info', 'Copy this link', url, { raw: url, rawName: 'link.txt' });
    }
  }

  // ---- notices ---------------------------------------------------------------------

  /** A dismissible notice. Text only (textContent); `raw` adds a copy/download box.
   * @param {'info' | 'warn' | 'error'} kind
   * @param {string} title
   * @param {string} message
   * @param {{raw?: string | null, rawName?: string, timeout?: number, id?: string | null, action?: {text: string, onclick: () => void} | null}} [options]
   * @returns {HTMLElement}
   */
  notice(kind, title, message, { raw = null, rawName = 'unreadable.txt', timeout = 0, id = null, action = null } = {}) {
    const host = document.getElementById('notices');
    if (id) host.querySelector(`[data-notice-id="${id}"]`)?.remove();
    // The same notice again (eight failed imports of one file) is counted,
    // not stacked; and at most MAX_NOTICES are shown, so they never push the
    // app off the screen.
    const same = /** @type {HTMLElement[]} */ ([...host.children]).find((b) => b.dataset.title === title && b.dataset.message === message);
    if (same) {
      const n = Number(same.dataset.count || 1) + 1;
      same.dataset.count = String(n);
      same.querySelector('.notice-count').textContent = ` (×${n})`;
      host.append(same);
      return same;
    }
    const box = h('div', { class: `banner banner-${kind}`, role: kind === 'error' || kind === 'warn' ? 'alert' : 'status', 'data-notice-id': id ?? undefined });
    box.dataset.title = title;
    box.dataset.message = message;
    const close = h('button', { type: 'button', class: 'close', 'aria-label': 'Dismiss', text: '×', onclick: () => box.remove() });
    box.append(close, h('strong', { text: title + ': ' }), h('span', { class: 'notice-message', text: message }), h('span', { class: 'notice-count' }));
    if (action) {
      box.append(h('div', { class: 'banner-actions' }, h('button', { type: 'button', text: action.text, onclick: () => { box.remove(); action.onclick(); } })));
    }
    if (raw !== null) {
      const area = h('textarea', { class: 'raw-text', readonly: true, rows: '3', spellcheck: 'false', 'aria-label': 'Unreadable text' });
      area.value = raw;
      box.append(
        h('div', { class: 'banner-actions' },
          h('button', { type: 'button', text: 'Copy text', onclick: () => { area.select(); navigator.clipboard?.writeText(raw).catch(() => {}); } }),
          h('button', { type: 'button', text: 'Download text', onclick: () => download(rawName, raw, 'text/plain') }),
        ),
        area,
      );
    }
    host.append(box);
    while (host.children.length > MAX_NOTICES) host.firstElementChild.remove();
    if (timeout) setTimeout(() => box.remove(), timeout);
    return box;
  }

  showUnreadable(p, loaded) {
    const link = p.source === 'link';
    const where = link ? 'The scenario in the link (URL #s=…)' : 'The scenario saved in this browser (localStorage)';
    const fallback = loaded === 'storage' ? 'the scenario saved in this browser was loaded instead'
      : loaded === 'current' ? 'the current scenario was kept'
        : `the default scenario “${DEFAULT_PRESET}” was loaded instead`;
    const kept = p.source === 'storage' ? ` The unreadable text is kept below (and in localStorage as “${CORRUPT_KEY}”).` : ' The unreadable text is kept below.';
    const why = withSubject(p.error, 'it');
    this.notice('warn', link ? 'Could not read the link' : 'Could not read the saved scenario', `${where} is unreadable: ${why}. So ${fallback}.${kept}`, {
      raw: p.raw, rawName: p.source === 'link' ? 'unreadable-link.txt' : 'unreadable-saved-scenario.json', id: `unreadable-${p.source}`,
    });
  }

  // ---- scene edits (semantics documented in web/README.md) ----------------------------

  /** @param {Selection | null} sel */
  select(sel) {
    this.selection = sel;
    this.panels.syncInspector();
    this.invalidate('scene');
    this.sayStatus(describeSelection(this, sel));
    this.timeline?.announceSoon(true);
  }

  /** The scene's short status line for screen readers (#scene-status). */
  sayStatus(text) {
    const status = document.getElementById('scene-status');
    if (status) status.textContent = text;
  }

  /** Time stepping from the scene's keyboard when nothing is selected
   *  (←/→, Home/End; see scene/keys.js). The replay feature overrides this;
   *  returning false means "not handled".
   * @param {KeyboardEvent} event
   * @returns {boolean}
   */
  timeKey(event) {
    void event;
    return false;
  }

  /** Radius of a new obstacle: 1 m, or smaller when zoomed out so it does not cover the view. */
  newObstacleRadius() {
    return Number(Math.max(0.1, Math.min(1, 30 / this.scene.view.scale)).toFixed(2));
  }

  /** @param {number} i */
  setExplain(i) {
    this.explain = i;
    this.computeFrame();
    this.panels.buildLegend();
    this.invalidate('scene', 'fuzzy');
  }

  /** Sets obstacle i's c(0) so that it is at (x, y) now: c(0) = (x, y) − v·t (computed by wasm).
   * @param {Scenario} doc
   * @param {number} i
   * @param {number} x
   * @param {number} y
   */
  placeObstacle(doc, i, x, y) {
    const o = doc.obstacles[i];
    const [x0, y0] = this.wasm.obstacleOrigin(x, y, o.heading, o.speed, this.sim.time());
    const L = this.limits.max_coord;
    o.x = Math.min(L, Math.max(-L, x0));
    o.y = Math.min(L, Math.max(-L, y0));
  }

  /** New velocity for obstacle i, keeping it where it is now.
   * @param {Scenario} doc
   * @param {number} i
   * @param {number} heading
   * @param {number} speed
   */
  reVelocity(doc, i, heading, speed) {
    const x = this.frame.obs[2 * i], y = this.frame.obs[2 * i + 1];
    doc.obstacles[i].heading = heading;
    doc.obstacles[i].speed = speed;
    this.placeObstacle(doc, i, x, y);
  }

  /**
   * @param {number} i
   * @param {number} x
   * @param {number} y
   * @param {{transient?: boolean}} [opts]
   */
  moveObstacleTo(i, x, y, opts) {
    this.edit((d) => this.placeObstacle(d, i, x, y), opts);
  }

  /**
   * @param {number} i
   * @param {[number, number] | Float64Array | number[]} at
   * @param {number} heading
   * @param {number} speed
   * @param {{transient?: boolean}} [opts]
   */
  setObstacleVelocity(i, at, heading, speed, opts) {
    this.edit((d) => {
      d.obstacles[i].heading = heading;
      d.obstacles[i].speed = speed;
      this.placeObstacle(d, i, at[0], at[1]);
    }, opts);
  }

  /**
   * @param {number} x
   * @param {number} y
   */
  addObstacle(x, y) {
    if (this.doc.obstacles.length >= this.limits.max_obstacles) {
      this.notice('warn', 'Too many obstacles', `At most ${this.limits.max_obstacles} are allowed.`, { timeout: 4000 });
      return;
    }
    const r = this.newObstacleRadius();
    const ok = this.edit((d) => {
      d.obstacles.push({ x: 0, y: 0, radius: r, heading: 0, speed: 0 });
      this.placeObstacle(d, d.obstacles.length - 1, x, y);
    });
    if (ok) this.select({ kind: 'obstacle', index: this.doc.obstacles.length - 1 });
  }

  deleteSelected() {
    const sel = this.selection;
    if (!sel || sel.kind !== 'obstacle') return;
    if (!this.edit((d) => { d.obstacles.splice(sel.index, 1); })) return;
    this.select(null);
    const n = this.doc.obstacles.length;
    this.sayStatus(`Obstacle ${sel.index} deleted; ${n} ${n === 1 ? 'obstacle' : 'obstacles'} left, nothing selected.`);
  }

  /**
   * @param {number} dx
   * @param {number} dy
   */
  nudgeSelected(dx, dy) {
    const sel = this.selection;
    if (!sel) return;
    if (sel.kind === 'obstacle') {
      const i = sel.index;
      this.moveObstacleTo(i, this.frame.obs[2 * i] + dx, this.frame.obs[2 * i + 1] + dy);
    } else if (sel.kind === 'start') {
      this.edit((d) => { d.start.x += dx; d.start.y += dy; });
    } else {
      this.edit((d) => { d.goal.x += dx; d.goal.y += dy; });
    }
    // Say where it is now (the edit recomputed the frame), not where it was selected.
    this.sayStatus(describeSelection(this, sel).replace(' selected,', ' moved, now'));
  }

  // ---- running -----------------------------------------------------------------------

  play() {
    if (this.failed) return;
    // At the end of the run, play replays it from 0 (the recording is kept).
    if (this.sim.finished()) this.timeline.seekStep(0);
    this.playing = true;
    this.acc = 0;
    const b = document.getElementById('btn-play');
    b.textContent = 'Pause';
    b.setAttribute('aria-pressed', 'true');
  }

  pause() {
    this.playing = false;
    // One more plot update, so the plots show everything up to now.
    this.invalidate('plots');
    const b = document.getElementById('btn-play');
    if (b) {
      b.textContent = 'Play';
      b.setAttribute('aria-pressed', 'false');
    }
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

  /** @param {...('scene' | 'plots' | 'fuzzy' | 'metrics')} parts */
  invalidate(...parts) {
    for (const p of parts) this.dirty.add(p);
  }

  loop(ts) {
    if (this.failed) return;
    try {
      const wall = this.lastTs ? Math.min(0.1, (ts - this.lastTs) / 1000) : 0;
      this.lastTs = ts;
      if (this.playing) {
        this.acc += (wall * this.speed) / this.doc.dt;
        const n = Math.min(Math.floor(this.acc), 20000);
        if (n > 0) {
          this.acc -= n;
          const running = this.sim.step(n);
          this.afterSteps();
          if (!running) this.pause();
        }
      }
      // The first frame draws the scene only; the plots, the fuzzy editor
      // and the tables (still dirty) follow on the next frame.
      this.render(ts, { sceneOnly: this.firstFrame !== false });
      this.firstFrame = false;
    } catch (err) {
      showFailure(err, 'The simulation stopped');
      return;
    }
    requestAnimationFrame((t) => this.loop(t));
  }

  /**
   * @param {number} [ts]
   * @param {{sceneOnly?: boolean}} [options]
   */
  render(ts = performance.now(), { sceneOnly = false } = {}) {
    const d = this.dirty;
    if (sceneOnly) {
      if (d.has('scene')) this.scene.draw();
      d.delete('scene');
      this.syncTime();
      return;
    }
    if (d.has('scene')) this.scene.draw();
    if (d.has('plots')) this.plots.update();
    if (d.has('fuzzy')) this.fuzzy.render();
    if (d.has('scene') || d.has('fuzzy')) this.panels.syncExplain(this.frame);
    if (d.has('metrics') && (!this.playing || ts - this.lastMetrics > 200)) {
      this.lastMetrics = ts;
      this.metricsCache = this.sim.metrics();
      this.panels.syncMetrics(this.metricsCache, this.frame);
      this.panels.syncLegendStatus(this.frame, this.metricsCache);
      d.delete('metrics');
    }
    d.delete('scene'); d.delete('plots'); d.delete('fuzzy');
    if (this.selection) this.panels.syncInspector();
    this.syncTime();
  }

  syncTime() {
    const out = document.getElementById('time-readout');
    const text = `t = ${fmtFixed(this.frame.t, 1)} s / ${fmtFixed(this.doc.t_max, 0)} s`;
    if (out.textContent !== text) out.textContent = text;
    this.timeline?.sync();
  }

  // ---- console / test API ---------------------------------------------------------------

  api() {
    return {
      /** The current scenario document (a copy). */
      scenario: () => structuredClone(this.doc),
      /** Replaces the scenario; throws an Error naming the field on bad input and changes nothing. */
      setScenario: (obj) => this.inModuleFor(obj, () => {
        let doc;
        try {
          doc = this.wasm.validate(obj);
        } catch (err) {
          throw new Error(err.message || String(err));
        }
        this.pause();
        this.replaceDoc(doc);
        this.persistNow();
        this.render();
      }),
      /** Switches the page to the whole wasm module (what a general fuzzy
       *  controller needs; App.useWholeModule). */
      useWholeModule: () => this.useWholeModule(),
      /** Takes back the last scenario edit (a drag is one edit); whether there was one. */
      undo: () => { const r = this.undoStack.undo(); this.render(); return r; },
      /** Puts back the last edit taken back; whether there was one. */
      redo: () => { const r = this.undoStack.redo(); this.render(); return r; },
      /** How many edits can be undone and redone. */
      undoState: () => ({ undo: this.undoStack.done.length, redo: this.undoStack.undone.length }),
      /** Metrics of every robot, as the CLI's `robots`. */
      metrics: () => this.sim.metrics(),
      time: () => this.sim.time(),
      /** The step shown: t, k and per robot the CLI trace row at t (controller, x, y, heading, omega, e, case), status, metrics; obstacles. */
      state: () => this.sim.state(),
      /** Shows the run at time t (simulating up to it if needed); returns the time shown. */
      seek: (t) => this.timeline.seek(t),
      /** The furthest time simulated (the scrubber's end). */
      headTime: () => this.sim.headTime(),
      /** The trace CSV of the whole run (recorded steps, completed to the end), as the page downloads it. */
      runTraceCsv: () => this.sim.runTraceCsv(),
      worldToClient: (x, y) => this.scene.worldToClient(x, y),
      /** Client coordinates of fuzzy set i's centre handle on the MF plot. */
      mfCenterClient: (i) => this.fuzzy.centerHandleClient(i),
      /** The fuzzy editor's test hooks (drawn label boxes, handle positions). */
      fuzzyEditor: () => this.fuzzy.testHooks(),
      play: () => this.play(),
      pause: () => this.pause(),
      reset: () => { this.reset(); this.render(); },
      step: (n = 1) => { const r = this.stepN(n); this.render(); return r; },
      /** Runs the current scenario to the end in wasm and returns the trace CSV (the CLI's --trace). */
      traceCsv: (doc) => this.wasm.traceCsv(doc ?? this.doc),
      fit: () => this.scene.fit(),
      /** Centres the scene on (x, y) at `scale` pixels per metre. */
      view: (x, y, scale) => {
        Object.assign(this.scene.view, { cx: x, cy: y, scale: Math.min(2000, Math.max(0.5, scale ?? this.scene.view.scale)) });
        this.scene.userView = true; // a chosen view stays put (no refit on resize)
        this.invalidate('scene');
        this.render();
      },
      /** Selects the robot whose planner is explained (index into controllers). */
      explain: (i) => { this.setExplain(i); this.render(); },
      flush: () => this.persistNow(),
      wasm: this.wasm,
      /** The app object itself, for debugging from the console (not a stable API). */
      _app: this,
    };
  }
}
