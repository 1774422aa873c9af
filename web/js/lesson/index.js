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
//   playground.lessonGo(n)         → go to step n (1-based)
//   playground.lessonNext(), lessonBack(), lessonLeave()
//   playground.lessonLoad(textOrObject) → Promise; validates and opens at step 1,
//                                         or throws an Error naming the field

import { parseLesson } from './validate.js';
import { resolve, isRunSource } from './placeholders.js';
import { taskDone, neutral } from './tasks.js';
import { LessonPanel } from './panel.js';
import { stash, restore, stage, atRunStart } from './stage.js';
import { hashFor } from '../shared/persist.js';
import { taskActions } from './actions.js';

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

function withLessonParam(hash, n) {
  const parts = hash.replace(/^#/, '').split('&').filter((p) => p && !p.startsWith('lesson='));
  parts.push(`lesson=${n}`);
  return `#${parts.join('&')}`;
}

class LessonController {
  /** @param {App} app */
  constructor(app, pg) {
    this.app = app;
    this.pg = pg;
    this.lesson = null;
    this.defaultLesson = null;
    this.index = 0;
    this.opened = false;
    this.saved = null;
    this.doneSet = new Set();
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
      restage: () => this.go(this.index),
      resetRun: () => { this.app.reset(); this.app.render(); },
      loadFile: (f) => this.loadFile(f),
    });
    this.env = {
      presets: app.presetList.map((p) => p.name),
      preset: (name) => app.wasm.preset(name),
      validate: (doc) => app.wasm.validate(doc),
    };
    this.runCache = { json: null, metrics: null };
    this.setupCache = { json: null, metrics: null };
    this.tick = this.tick.bind(this);
  }

  async defaultLessonData() {
    if (!this.defaultLesson) {
      const url = new URL(DEFAULT_LESSON_URL, document.baseURI);
      const res = await fetch(url);
      if (!res.ok) throw new Error(`lesson: could not load ${DEFAULT_LESSON_URL} (HTTP ${res.status})`);
      this.defaultLesson = parseLesson(await res.text(), this.env);
    }
    return this.defaultLesson;
  }

  /** Opens `lesson` (default: the paper's) at step index `i`. */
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
      this.app.ownHash = location.hash;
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

  go(i) {
    if (!this.opened) return null;
    const n = this.lesson.steps.length;
    this.index = Math.min(n - 1, Math.max(0, Math.floor(i)));
    const step = this.lesson.steps[this.index];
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
      key: '',
    };
    this.panel.showStep(this.lesson, this.index, this.doneSet);
    this.actions = taskActions(this.app, step.task);
    this.panel.setActions(this.actions.nodes);
    this.panel.highlight(step.setup.highlight);
    this.setHash(this.index + 1);
    this.refresh(true);
    return this.report();
  }

  next() {
    if (!this.opened) return null;
    if (this.index >= this.lesson.steps.length - 1) { this.leave(); return null; }
    return this.go(this.index + 1);
  }

  back() {
    if (!this.opened || this.index === 0) return this.report();
    return this.go(this.index - 1);
  }

  /** Leaves the lesson. `fromHistory`: the browser's Back did (its entry is
   *  already gone); otherwise the lesson's own history entry is stepped
   *  back over, so that Back afterwards goes where it went before the lesson. */
  leave({ fromHistory = false } = {}) {
    if (!this.opened) return;
    const ownEntry = !fromHistory && history.state?.[HISTORY_KEY] === true;
    this.opened = false;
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
    app.persistSuspended = true;
    let done = () => {};
    this.backPending = new Promise((resolve) => { done = resolve; });
    const finish = () => {
      if (this.backFinish !== finish) return;
      this.backFinish = null;
      this.backPending = null;
      app.persistSuspended = false;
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
    if (this.lesson === this.defaultLesson) {
      return { url: `${base}#lesson=${n}`, message: `The link opens step ${n} of the lesson “${this.lesson.title}” (not your own scenario).` };
    }
    return {
      url: base + hashFor(JSON.stringify(this.app.doc)),
      message: `A lesson opened from a file cannot be put in a link: this one opens the scene of step ${n} as shown.`,
    };
  }

  /** Puts `lesson=N` into the URL hash, next to whatever else it holds. */
  setHash(n) {
    // While the lesson is open the app does not save, so its own `#s=…`
    // stays in the URL; the lesson only adds or drops `lesson=N`.
    const next = withLessonParam(location.hash, n);
    this.app.ownHash = next;
    if (location.hash !== next) history.replaceState(history.state, '', next);
  }

  async loadFile(file) {
    const text = await file.text();
    try {
      await this.load(text);
    } catch (err) {
      this.app.notice('error', `Could not load the lesson ${file.name}`, err.message || String(err), { raw: text, rawName: 'unreadable-lesson.json', id: 'lesson-error' });
    }
  }

  /** Validates and opens a lesson (JSON text or object) at its first step. */
  async load(input) {
    // A lesson whose scenes have a general fuzzy controller is read and run
    // by the whole module (App.useWholeModule).
    await this.app.inModuleFor(input, () => null);
    const lesson = parseLesson(input, this.env);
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

  wholeRun(cache, json, doc) {
    if (cache.json !== json) {
      cache.json = json;
      cache.metrics = this.app.wasm.runMetrics(doc);
    }
    return cache.metrics;
  }

  /** A snapshot of everything a figure can read. */
  snapshot() {
    const app = this.app;
    const sim = app.sim;
    const step = this.lesson.steps[this.index];
    const sources = this.panel.figures.map((f) => f.source);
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

  /** Re-reads the live figures and the task when anything they depend on changed. */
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

  liveFor(bk) {
    const app = this.app;
    return {
      doc: app.doc,
      setup: this.step.setupDoc,
      t: app.sim.time(),
      finished: app.sim.finished(),
      explainKind: app.doc.controllers[app.explain],
      batchRuns: bk && bk !== this.step.batchBase ? 1 : 0,
    };
  }

  checkTask(live) {
    const step = this.lesson.steps[this.index];
    if (this.step.done || step.task.kind === 'none') return;
    if (taskDone(step.task, live)) {
      this.step.done = true;
      this.doneSet.add(this.index);
      if (CHANGES_SCENE.includes(step.task.kind) && this.step.baseline) this.panel.freeze(this.step.baseline);
      this.panel.setDone(true);
      const dot = this.panel.dots.children[this.index]?.firstChild;
      if (dot) {
        dot.classList.add('done');
        dot.setAttribute('aria-label', `Step ${this.index + 1}: ${step.title} (done)`);
      }
      this.step.key = ''; // fill the done text's figures on this refresh
    }
  }

  /** What playground.lesson() returns. */
  report() {
    if (!this.opened) return { open: false, lesson: this.lesson?.title ?? null };
    const step = this.lesson.steps[this.index];
    return {
      open: true,
      lesson: this.lesson.title,
      step: this.index + 1,
      steps: this.lesson.steps.length,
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
 */
export function installLesson(app, pg) {
  const ctl = new LessonController(app, pg);
  // Step numbers from the console are checked like every other input.
  const stepIndex = async (n, name) => {
    const count = (ctl.lesson ?? await ctl.defaultLessonData()).steps.length;
    if (!Number.isInteger(n) || n < 1 || n > count) throw new Error(`${name}: n must be a whole number from 1 to ${count}, got ${JSON.stringify(n)}`);
    return n - 1;
  };
  const open = async (n = 1) => ctl.open(await stepIndex(n, 'lessonOpen'));
  Object.assign(pg, {
    lesson: () => ctl.report(),
    lessonOpen: open,
    lessonGo: async (n) => {
      const i = await stepIndex(n, 'lessonGo');
      return ctl.opened ? ctl.go(i) : ctl.open(i);
    },
    lessonNext: () => ctl.next(),
    lessonBack: () => ctl.back(),
    lessonLeave: () => ctl.leave(),
    lessonLoad: (input) => ctl.load(input),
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
    const go = (i) => (ctl.opened ? Promise.resolve(ctl.go(i)) : ctl.open(i));
    return ctl.defaultLessonData().then((lesson) => {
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
  app.linkOverride = () => ctl.link();
  window.addEventListener('hashchange', () => {
    if (ctl.opened && location.hash === app.ownHash) return;
    fromHash();
  });
  pg.lessonReady = fromHash() ?? Promise.resolve(null);
  return ctl;
}
