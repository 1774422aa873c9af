// @ts-check
// Lesson mode: a guided walk through the paper on the live
// playground. A lesson is data (web/lessons/paper.json, format in
// docs/lesson.md): each step sets up a scene, says what to look at with
// figures read live from the run, and asks for one action, which the page
// notices. Opening a lesson puts the user's own run aside untouched (stage.js);
// leaving puts it back, byte for byte.
//
// Ways in: the "Lesson" button, `#lesson=N` (1-based) in the URL, a lesson
// file ("Open a lesson file…" on the card), and the console API:
//   playground.lesson()            → report of the current step (see report())
//   playground.lessonOpen(n = 1)   → Promise of the report; opens the default lesson at step n
//   playground.lessonGo(n)         → go to step n (1-based), or to the optional step whose id n is
//   playground.lessonNext(), lessonBack(), lessonLeave()
//   playground.lessonLoad(textOrObject) → Promise; validates and opens at step 1,
//                                         or throws an Error naming the field

import { parseLesson } from './validate.js';
import { resolve, isRunSource } from './placeholders.js';
import { taskDone, neutral, checkAnswer } from './tasks.js';
import { needsGeneralEngine } from '../shared/controllers.js';
import { loadFullWasm } from '../wasm-full.js';
import { LessonPanel } from './panel.js';
import { stash, restore, stage, atRunStart } from './stage.js';
import { hashFor } from '../shared/persist.js';
import { taskActions } from './actions.js';

/** @typedef {import('./validate.js').Lesson} Lesson */
/** @typedef {import('./validate.js').LessonStep} LessonStep */
/** @typedef {import('./validate.js').LessonEnv} LessonEnv */
/** @typedef {import('./placeholders.js').RobotMetrics} RobotMetrics */
/** @typedef {import('./tasks.js').LiveState} LiveState */

/**
 * The part of the console API (window.playground) the lesson reads and
 * writes besides adding its own functions: the timeline's seek, the batch
 * panel's state (once that panel is there), and `lessonReady`.
 * @typedef {object} LessonConsole
 * @property {(t: number) => number} [seek]
 * @property {() => import('../batch/panel.js').BatchState} [batchState]
 * @property {Promise<unknown>} [lessonReady] settles once a `#lesson=N` link has been opened
 */

/**
 * The live state of the step shown (LessonController.step).
 * @typedef {object} StepState
 * @property {Scenario} setupDoc the document the step set up
 * @property {string} setupJson its JSON
 * @property {number} shown the time the step showed when set up
 * @property {string} batchBase the batch panel's last run when the step was set up (batchKey)
 * @property {string} runJson the document the current run began with
 * @property {boolean} done
 * @property {boolean} answered whether the checker has accepted an answer
 * @property {string} key what the figures were last filled for (refresh)
 * @property {number} [at] when they were last filled (performance.now)
 * @property {boolean} [changed] whether the scene differs from the step's beyond the task's own edit
 * @property {boolean} [stale] whether run figures mix old and new settings
 * @property {import('./panel.js').Baseline} [baseline] the figures before the task's edit
 */

/** A whole run's metrics, kept while the document it ran is the same.
 * @typedef {{json: string | null, metrics: RobotMetrics[] | null}} RunCache */

export const DEFAULT_LESSON_URL = 'lessons/paper.json';
/** Marks the browser-history entry the open lesson pushed. */
const HISTORY_KEY = 'fuzzynavLesson';

/** Tasks whose doing changes the scene (so the step's text then describes the scene before). */
const CHANGES_SCENE = ['move-obstacle', 'edit-set', 'edit-consequent', 'set-field'];

/** The `lesson` parameter of a URL hash, or null. */
export function hashLessonParam(hash = location.hash) {
  for (const part of hash.replace(/^#/, '').split('&')) {
    const eq = part.indexOf('=');
    if (eq > 0 && part.slice(0, eq) === 'lesson') return decodeURIComponent(part.slice(eq + 1));
  }
  return null;
}

/** @param {string} hash @param {number | string} n a step's number or an optional step's id */
function withLessonParam(hash, n) {
  const parts = hash.replace(/^#/, '').split('&').filter((p) => p && !p.startsWith('lesson='));
  parts.push(`lesson=${n}`);
  return `#${parts.join('&')}`;
}

class LessonController {
  /** @param {App} app @param {LessonConsole} pg */
  constructor(app, pg) {
    this.app = app;
    this.pg = pg;
    /** @type {Lesson | null} */
    this.lesson = null;
    /** @type {Lesson | null} */
    this.defaultLesson = null;
    this.index = 0;
    /** The optional step shown (index into lesson.optional), or null: a main step. @type {number | null} */
    this.opt = null;
    /** Bumped by every go: a step waiting for the whole module is dropped if another was asked for meanwhile. */
    this.goToken = 0;
    this.opened = false;
    /** @type {import('./stage.js').Stashed | null} */
    this.saved = null;
    /** The done steps: main ones by index, optional ones as `optional-K`. @type {Set<number | string>} */
    this.doneSet = new Set();
    /** @type {StepState | null} */
    this.step = null; // per-step live state
    /** The card's buttons for the step's task (actions.js). @type {{nodes: HTMLElement[], sync: () => void} | null} */
    this.actions = null;
    /** While leaving steps back over the lesson's history entry (stepBackOverEntry). @type {Promise<void> | null} */
    this.backPending = null;
    /** @type {(() => void) | null} */
    this.backFinish = null;
    this.panel = new LessonPanel({
      back: () => this.back(),
      next: () => this.next(),
      leave: () => this.leave(),
      go: (i) => this.go(i),
      goOptional: (k) => this.goOptional(k),
      restage: () => (this.opt === null ? this.go(this.index) : this.goOptional(this.opt)),
      resetRun: () => { this.app.reset(); this.app.render(); },
      loadFile: (f) => this.loadFile(f),
    });
    /** @type {LessonEnv} */
    this.env = {
      // The module's presets now (the whole module's list has `mamdani`).
      get presets() { return app.presetList.map((p) => p.name); },
      preset: (name) => app.wasm.preset(name),
      validate: (doc) => app.wasm.validate(doc),
    };
    /** @type {RunCache} */
    this.runCache = { json: null, metrics: null };
    /** @type {RunCache} */
    this.setupCache = { json: null, metrics: null };
    this.tick = this.tick.bind(this);
  }

  /** @returns {Promise<Lesson>} */
  async defaultLessonData() {
    if (!this.defaultLesson) {
      const url = new URL(DEFAULT_LESSON_URL, document.baseURI);
      const res = await fetch(url);
      if (!res.ok) throw new Error(`lesson: could not load ${DEFAULT_LESSON_URL} (HTTP ${res.status})`);
      const text = await res.text();
      this.defaultLesson = parseLesson(text, await this.envFor(text));
    }
    return this.defaultLesson;
  }

  /** What a lesson is checked with: the page's module, or, when a step's
   *  scene is one only the whole module has (a preset such as `mamdani`, a
   *  general fuzzy controller), the whole module's presets and validator.
   *  Loading the whole module for that does not switch the page to it: a
   *  step that needs it switches when it is entered (`goOptional`).
   * @param {unknown} input a lesson, as text or parsed
   * @returns {Promise<LessonEnv>} */
  async envFor(input) {
    if (this.app.whole) return this.env;
    /** The lesson as parsed, not checked yet (parseLesson does that), hence any. @type {any} */
    let obj = input;
    if (typeof input === 'string') {
      try { obj = JSON.parse(input); } catch { return this.env; }
    }
    const steps = obj && typeof obj === 'object' ? [...(Array.isArray(obj.steps) ? obj.steps : []), ...(Array.isArray(obj.optional) ? obj.optional : [])] : [];
    const unknown = steps.some((s) => typeof s?.setup?.preset === 'string' && !this.env.presets.includes(s.setup.preset));
    if (!unknown && !needsGeneralEngine(obj)) return this.env;
    const full = /** @type {Wasm} */ (await loadFullWasm());
    return { presets: full.presets().map((p) => p.name), preset: (name) => full.preset(name), validate: (doc) => full.validate(doc) };
  }

  /** The step shown: a main step, or the optional one.
   * @returns {LessonStep} */
  current() {
    return this.opt === null ? this.lesson.steps[this.index] : this.lesson.optional[this.opt];
  }

  /** The done set's key of the step shown (main steps by index, as the dots). */
  doneKey() {
    return this.opt === null ? this.index : `optional-${this.opt}`;
  }

  /** Opens `lesson` (default: the paper's) at step index `i`.
   * @param {number} [i]
   * @param {Lesson | null} [lesson] */
  async open(i = 0, lesson = null) {
    if (this.backPending) await this.backPending;
    const data = lesson ?? this.lesson ?? await this.defaultLessonData();
    if (data !== this.lesson) this.doneSet = new Set();
    this.lesson = data;
    if (!this.opened) {
      this.saved = stash(this.app);
      // The lesson gets a browser-history entry of its own, so that the
      // browser's Back leaves the lesson (back to the user's run), not the
      // page. Coming Forward onto that entry reopens it in place.
      const entry = withLessonParam(location.hash, i + 1);
      if (history.state?.[HISTORY_KEY]) history.replaceState(history.state, '', entry);
      else history.pushState({ [HISTORY_KEY]: true }, '', entry);
      this.app.store.setView({ ownHash: location.hash });
      this.opened = true;
      this.panel.show(true);
      this.panel.toggleMin(false);
      document.getElementById('btn-lesson')?.setAttribute('aria-pressed', 'true');
      requestAnimationFrame(this.tick);
    }
    this.go(i);
    this.panel.root.focus({ preventScroll: true });
    return this.report();
  }

  /** Opens the lesson (if it is not open) at optional step `k`.
   * @param {number} k */
  async openOptional(k) {
    const data = this.lesson ?? await this.defaultLessonData();
    if (!this.opened) await this.open(data.optional[k].after, data);
    return this.goOptional(k);
  }

  /** Goes to main step index `i` (clamped to the lesson's steps). @param {number} i */
  go(i) {
    if (!this.opened) return null;
    this.goToken += 1;
    const n = this.lesson.steps.length;
    this.index = Math.min(n - 1, Math.max(0, Math.floor(i)));
    this.opt = null;
    return this.enter(this.lesson.steps[this.index]);
  }

  /** Goes to optional step `k`. A step whose scene needs the general engine
   *  (the Mamdani step) first switches the page to the whole wasm module
   *  (App.useWholeModule), so the lean one is never handed it; the user's
   *  own run, put aside by stash(), stays as it was. Returns the report, or
   *  a promise of it while the module loads.
   * @param {number} k */
  goOptional(k) {
    if (!this.opened) return null;
    const token = (this.goToken += 1);
    const step = this.lesson.optional[k];
    if (!step) return this.report();
    const show = () => {
      if (!this.opened || token !== this.goToken) return this.report();
      this.index = step.after;
      this.opt = k;
      return this.enter(step);
    };
    if (this.app.whole || !needsGeneralEngine(step.setup.doc)) return show();
    this.panel.setLoading(step.title);
    return this.app.useWholeModule().then(show, (err) => {
      this.panel.setLoading(null);
      this.app.notice('error', 'Could not open the optional step', `${step.title}: the whole module could not load (${err.message || err})`, { id: 'lesson-error' });
      return this.report();
    });
  }

  /** Sets `step` up and shows it on the card.
   * @param {LessonStep} step */
  enter(step) {
    this.panel.setLoading(null);
    const shown = stage(this.app, this.pg, step.setup);
    const setupJson = JSON.stringify(this.app.doc);
    this.step = {
      setupDoc: this.app.doc,
      setupJson,
      shown,
      batchBase: this.batchKey(),
      // The document the current run began with (updated while the run has
      // nothing simulated beyond t = 0).
      runJson: setupJson,
      done: false,
      answered: false,
      key: '',
    };
    this.panel.showStep(this.lesson, this.index, this.doneSet, this.opt);
    this.actions = taskActions(this.app, step.task, { check: (text) => this.checkAnswer(text) });
    this.panel.setActions(this.actions.nodes);
    this.panel.highlight(step.setup.highlight);
    this.setHash(this.opt === null ? this.index + 1 : step.id);
    this.refresh(true);
    return this.report();
  }

  /** The checker of an `answer` task: the typed text against the task's
   *  value, or its source's live value now.
   * @param {string} text
   * @returns {{ok: boolean, message: string}} */
  checkAnswer(text) {
    const task = this.current().task;
    if (!this.step || task.kind !== 'answer') return { ok: false, message: 'This step asks no question.' };
    const expected = task.source !== undefined ? resolve(task.source, this.snapshot()) : task.value;
    const r = checkAnswer(task, text, typeof expected === 'number' ? expected : undefined);
    if (r.ok) {
      this.step.answered = true;
      this.checkTask(this.liveFor(this.batchKey()));
      this.refresh(true);
    }
    return r;
  }

  /** Next: the next main step (an optional step is passed by: it is entered
   *  only from its own link). From an optional step, the step after the one
   *  it follows. */
  next() {
    if (!this.opened) return null;
    if (this.index >= this.lesson.steps.length - 1) { this.leave(); return null; }
    return this.go(this.index + 1);
  }

  /** Back: the main step before; from an optional step, the one it follows. */
  back() {
    if (!this.opened) return this.report();
    if (this.opt !== null) return this.go(this.index);
    if (this.index === 0) return this.report();
    return this.go(this.index - 1);
  }

  /** Leaves the lesson. `fromHistory`: the browser's Back did (its entry is
   *  already gone); otherwise the lesson's own history entry is stepped
   *  back over, so that Back afterwards goes where it went before the lesson. */
  leave({ fromHistory = false } = {}) {
    if (!this.opened) return;
    const ownEntry = !fromHistory && history.state?.[HISTORY_KEY] === true;
    this.opened = false;
    this.goToken += 1;
    this.opt = null;
    this.panel.setLoading(null);
    this.panel.show(false);
    // restore() saves the user's document again, which also puts its own
    // `#s=…` back in place of the lesson's hash.
    restore(this.app, this.saved);
    this.saved = null;
    this.step = null;
    const btn = document.getElementById('btn-lesson');
    btn?.setAttribute('aria-pressed', 'false');
    btn?.focus({ preventScroll: true });
    if (ownEntry) this.stepBackOverEntry();
  }

  /** Steps the browser history back over the lesson's own entry. That is
   *  asynchronous: until the browser has done it, nothing is saved (a save
   *  would land on the entry being left) and a new lesson waits to open. */
  stepBackOverEntry() {
    const app = this.app;
    app.store.setView({ persistSuspended: true });
    let done = () => {};
    this.backPending = new Promise((resolve) => { done = resolve; });
    const finish = () => {
      if (this.backFinish !== finish) return;
      this.backFinish = null;
      this.backPending = null;
      app.store.setView({ persistSuspended: false });
      app.persistNow();
      done();
    };
    this.backFinish = finish;
    setTimeout(finish, 1000); // should the browser never report it
    history.back();
  }

  /** What Copy link copies during a lesson: this step of the paper's lesson
   *  (`#lesson=N`), never the user's own scenario kept aside. A lesson from a
   *  file cannot be put in a link, so its link opens the step's scene. */
  link() {
    if (!this.opened) return null;
    const base = location.href.split('#')[0];
    const n = this.index + 1;
    if (this.lesson === this.defaultLesson && this.opt !== null) {
      const s = this.current();
      return { url: `${base}#lesson=${s.id}`, message: `The link opens the optional step “${s.title}” of the lesson “${this.lesson.title}” (not your own scenario).` };
    }
    if (this.lesson === this.defaultLesson) {
      return { url: `${base}#lesson=${n}`, message: `The link opens step ${n} of the lesson “${this.lesson.title}” (not your own scenario).` };
    }
    return {
      url: base + hashFor(JSON.stringify(this.app.doc)),
      message: `A lesson opened from a file cannot be put in a link: this one opens the scene of step ${n} as shown.`,
    };
  }

  /** Puts `lesson=N` into the URL hash, next to whatever else it holds.
   * @param {number | string} n a step's number or an optional step's id */
  setHash(n) {
    // While the lesson is open the app does not save, so its own `#s=…`
    // stays in the URL; the lesson only adds or drops `lesson=N`.
    const next = withLessonParam(location.hash, n);
    this.app.store.setView({ ownHash: next });
    if (location.hash !== next) history.replaceState(history.state, '', next);
  }

  /** @param {File} file */
  async loadFile(file) {
    const text = await file.text();
    try {
      await this.load(text);
    } catch (err) {
      this.app.notice('error', `Could not load the lesson ${file.name}`, err.message || String(err), { raw: text, rawName: 'unreadable-lesson.json', id: 'lesson-error' });
    }
  }

  /** Validates and opens a lesson (JSON text or object) at its first step.
   * @param {unknown} input */
  async load(input) {
    const lesson = parseLesson(input, await this.envFor(input));
    // A main step whose scene has a general fuzzy controller is run by the
    // whole module (App.useWholeModule): switch now, so that Next and Back
    // set every main step up at once. An optional one switches on entry.
    if (lesson.steps.some((s) => needsGeneralEngine(s.setup.doc))) await this.app.useWholeModule();
    return this.open(0, lesson);
  }

  batchKey() {
    const s = this.pg.batchState?.();
    return s && s.state === 'done' ? JSON.stringify([s.ms, s.config]) : '';
  }

  batch() {
    const s = this.pg.batchState?.();
    return s && s.summary ? { summary: s.summary, config: s.config } : null;
  }

  /** The metrics of `doc` (whose JSON is `json`) run to the end, from
   *  `cache` while it is the same document.
   * @param {RunCache} cache @param {string} json @param {Scenario} doc
   * @returns {RobotMetrics[]} */
  wholeRun(cache, json, doc) {
    if (cache.json !== json) {
      cache.json = json;
      cache.metrics = this.app.wasm.runMetrics(doc);
    }
    return cache.metrics;
  }

  /** A snapshot of everything a figure can read.
   * @returns {import('./placeholders.js').Snapshot & {json: string, step: LessonStep}} */
  snapshot() {
    const app = this.app;
    const sim = app.sim;
    const step = this.current();
    const sources = [...this.panel.figures.map((f) => f.source), ...(step.task.source ? [step.task.source] : [])];
    /** @param {string} head */
    const needs = (head) => sources.some((s) => s.startsWith(head + '.'));
    const json = JSON.stringify(app.doc);
    return {
      t: sim.time(),
      doc: app.doc,
      explain: app.explain,
      metrics: sim.metrics(),
      state: sim.state(),
      plan: app.frame.plan,
      act: app.frame.act,
      run: needs('run') ? this.wholeRun(this.runCache, json, app.doc) : null,
      setup: needs('setup') ? this.wholeRun(this.setupCache, this.step.setupJson, this.step.setupDoc) : null,
      batch: needs('batch') ? this.batch() : null,
      json,
      step,
    };
  }

  tick() {
    if (!this.opened) return;
    try {
      this.actions?.sync();
      this.refresh(false);
    } catch (err) {
      console.error('lesson refresh failed:', err);
    }
    requestAnimationFrame(this.tick);
  }

  /** Re-reads the live figures and the task when anything they depend on changed.
   * @param {boolean} force */
  refresh(force) {
    if (!this.opened || !this.step) return;
    const app = this.app;
    const bk = this.batchKey();
    const key = `${app.sim.time()}|${app.docVersion}|${app.explain}|${app.sim.finished()}|${bk}|${this.panel.figures.length}`;
    // While playing, figures follow at about 5 Hz; the task is checked every frame.
    const now = performance.now();
    if (!force && key === this.step.key) return;
    if (!force && app.playing && now - (this.step.at ?? 0) < 200 && !app.sim.finished()) {
      this.checkTask(this.liveFor(bk));
      return;
    }
    this.step.key = key;
    this.step.at = now;
    const live = this.liveFor(bk);
    this.checkTask(live);
    const snap = this.snapshot();
    if (atRunStart(app)) this.step.runJson = snap.json;
    const step = snap.step;
    const changed = JSON.stringify(neutral(step.task, app.doc, this.step.setupDoc)) !== this.step.setupJson;
    const stale = snap.t > 0 && this.step.runJson !== null && this.step.runJson !== snap.json
      && this.panel.figures.some((f) => isRunSource(f.source) && !f.frozen);
    this.step.changed = changed;
    this.step.stale = stale;
    this.panel.setNotes(changed, stale);
    this.panel.updateFigures((src) => resolve(src, snap), stale);
    // While the task's own edit is not made yet, remember the figures: they
    // are what the text says "before your change" once it is.
    if (!this.step.done && JSON.stringify(neutral(step.task, app.doc, this.step.setupDoc)) === snap.json) {
      this.step.baseline = this.panel.values();
    }
  }

  /** @param {string} bk the batch panel's last run (batchKey) @returns {LiveState} */
  liveFor(bk) {
    const app = this.app;
    return {
      doc: app.doc,
      setup: this.step.setupDoc,
      t: app.sim.time(),
      finished: app.sim.finished(),
      explainKind: app.doc.controllers[app.explain],
      batchRuns: bk && bk !== this.step.batchBase ? 1 : 0,
      answered: this.step.answered,
    };
  }

  /** @param {LiveState} live */
  checkTask(live) {
    const step = this.current();
    if (this.step.done || step.task.kind === 'none') return;
    if (taskDone(step.task, live)) {
      this.step.done = true;
      this.doneSet.add(this.doneKey());
      if (CHANGES_SCENE.includes(step.task.kind) && this.step.baseline) this.panel.freeze(this.step.baseline);
      this.panel.setDone(true);
      this.panel.markDone(this.index, this.opt, step.title);
      this.step.key = ''; // fill the done text's figures on this refresh
    }
  }

  /** What playground.lesson() returns. */
  report() {
    if (!this.opened) return { open: false, lesson: this.lesson?.title ?? null };
    const step = this.current();
    return {
      open: true,
      lesson: this.lesson.title,
      // An optional step reports the number of the step it follows.
      step: this.index + 1,
      steps: this.lesson.steps.length,
      optional: this.opt !== null,
      optionalSteps: this.lesson.optional.map((s) => ({ id: s.id, title: s.title, after: s.after + 1 })),
      id: step.id,
      title: step.title,
      task: { kind: step.task.kind, prompt: this.panel.prompt.textContent, done: this.step.done },
      done: this.step.done,
      changed: !!this.step.changed,
      stale: !!this.step.stale,
      highlight: [...step.setup.highlight],
      seek: step.setup.seek,
      shown: this.step.shown,
      setup: structuredClone(this.step.setupDoc),
      text: this.panel.text.textContent,
      figures: this.panel.figures.map((f) => ({
        source: f.source, format: f.format, group: f.group, value: f.value === undefined ? null : f.value, missing: f.value === undefined, text: f.el.textContent, stale: f.stale, frozen: f.frozen,
      })),
    };
  }
}

/** Installs lesson mode on the app and the console API; opens `#lesson=N`.
 * @param {App} app
 * @param {LessonConsole} pg the console API (window.playground)
 */
export function installLesson(app, pg) {
  const ctl = new LessonController(app, pg);
  // Step numbers from the console are checked like every other input.
  /** @param {any} n what the console was given, checked here (hence any) @param {string} name */
  const stepIndex = async (n, name) => {
    const count = (ctl.lesson ?? await ctl.defaultLessonData()).steps.length;
    if (!Number.isInteger(n) || n < 1 || n > count) throw new Error(`${name}: n must be a whole number from 1 to ${count}, got ${JSON.stringify(n)}`);
    return n - 1;
  };
  /** The optional step whose id `n` is, or -1.
   * @param {unknown} n */
  const optionalIndex = async (n) => {
    if (typeof n !== 'string') return -1;
    return (ctl.lesson ?? await ctl.defaultLessonData()).optional.findIndex((s) => s.id === n);
  };
  const open = async (n = 1) => ctl.open(await stepIndex(n, 'lessonOpen'));
  Object.assign(pg, {
    lesson: () => ctl.report(),
    lessonOpen: open,
    /** @param {unknown} n a step's number or an optional step's id */
    lessonGo: async (n) => {
      const k = await optionalIndex(n);
      if (k >= 0) return ctl.openOptional(k);
      const i = await stepIndex(n, 'lessonGo');
      return ctl.opened ? ctl.go(i) : ctl.open(i);
    },
    lessonNext: () => ctl.next(),
    lessonBack: () => ctl.back(),
    lessonLeave: () => ctl.leave(),
    lessonLoad: (/** @type {unknown} */ input) => ctl.load(input),
  });
  const button = document.getElementById('btn-lesson');
  button?.addEventListener('click', () => {
    if (ctl.opened) ctl.panel.root.focus();
    else ctl.open(0).catch((err) => app.notice('error', 'Could not open the lesson', err.message || String(err)));
  });
  const fromHash = () => {
    const param = hashLessonParam();
    if (param === null) return null;
    const n = Number(param);
    /** @param {number} i */
    const go = (i) => (ctl.opened ? Promise.resolve(ctl.go(i)) : ctl.open(i));
    return ctl.defaultLessonData().then((lesson) => {
      const k = (ctl.lesson ?? lesson).optional.findIndex((s) => s.id === param);
      if (k >= 0) return ctl.openOptional(k);
      const count = (ctl.lesson ?? lesson).steps.length;
      if (!Number.isInteger(n) || n < 1 || n > count) {
        app.notice('warn', 'Lesson link', `lesson=${param} in the link is not a step: it must be a whole number from 1 to ${count}; step 1 is shown.`, { id: 'lesson-link' });
        return go(0);
      }
      return go(n - 1);
    }).catch((err) => app.notice('error', 'Could not open the lesson', err.message || String(err)));
  };
  // The browser's Back from the lesson's own entry leaves the lesson.
  window.addEventListener('popstate', (e) => {
    if (ctl.backFinish) { ctl.backFinish(); return; }
    if (ctl.opened && !e.state?.[HISTORY_KEY]) ctl.leave({ fromHistory: true });
  });
  app.provideLink(() => ctl.link());
  window.addEventListener('hashchange', () => {
    if (ctl.opened && location.hash === app.ownHash) return;
    fromHash();
  });
  pg.lessonReady = fromHash() ?? Promise.resolve(null);
  return ctl;
}
