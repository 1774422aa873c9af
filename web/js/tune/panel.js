// @ts-check
// Tune panel (spec §9): searches the fuzzy controller's parameters
// on random fields along the scenario on screen, in the page's Web Worker
// pool, with the same tuner (crates/fuzzynav-tune through the wasm façade)
// and the same report as `fuzzynav tune`.
//
// Inputs: params, episodes, budget, seed, workers, symmetric (the tuner's
// default for the scenario until the user sets it), margin. Each is checked
// before anything runs, and bad input is answered with one line naming the
// field. Progress: evaluations done of budget and the best objective so far;
// Cancel stops at once (the report so far is not kept: a cancelled tune has
// no validation). Plots: convergence, and every candidate's collision rate
// against its mean ω total variation, with the non-dominated front and sign,
// saturation, the start and the best controller as labelled points. Clicking
// a candidate previews its control curve in the fuzzy editor (not an edit).
// Apply puts the best (or the previewed) controller into the scenario as one
// undoable edit. Compare runs the batch on the validation seed with the
// controller before and after Apply and shows both rows.
//
// Console / test API, on window.playground once the panel is loaded:
//   playground.tune({seed, episodes, budget, workers, params, symmetric, margin,
//                    z, tolerance, fields, start, finalists, controller})
//       `controller`: the name of the fuzzy controller to tune (spec §12, as
//       `fuzzynav tune --controller NAME`; default the first fuzzy one, or
//       the top-level `fuzzy` when none runs). Apply writes the result back
//       where it came from: the named object's own `fuzzy`, or the top-level
//       one for the string entry "fuzzy".
//       → Promise of the CLI's report (with `scenario`); rejects with an
//       Error naming the field on bad input, a CancelledError on cancel.
//   playground.tuneCancel()  → whether a tune was cancelled.
//   playground.tuneStop()    → stops the search early; the promise resolves to
//       the report of the best so far (validated), as after Ctrl-C in the CLI.
//   playground.tuneState()   → {state, done, budget, best, workers, ms, options,
//                               report, error, evaluations, stale, selected}.
//   playground.tuneApply(which = 'best') → applies the best controller (or a
//       candidate index of tuneState().evaluations) as one edit; whether it changed.
//   playground.tunePreview(index | null)  → previews candidate `index` (null clears).
//   playground.tuneCompare({workers}) → Promise of {before, after} summary rows.

import { WorkerPool, CancelledError, defaultWorkers } from '../batch/pool.js';
import { loadFullWasm, playgroundReady } from '../wasm-full.js';
import { select } from '../shared/store.js';
import { h } from '../shared/dom.js';
import { drawConvergence, drawScatter } from './plots.js';
import { Preview } from './preview.js';
import * as driver from './driver.js';
import { MAX_WORKERS, checkInt, checkOptions } from './options.js';
import { compareRows, reportRows } from './report-view.js';
import { num, pct, verdictOf } from './driver.js';
import { ctlName, fuzzyEntries, isGeneral, setFuzzyOf, withFuzzyOf, withoutFuzzyOf } from '../shared/controllers.js';

/** @typedef {import('./driver.js').Report} Report */
/** @typedef {import('./driver.js').Evaluation} Evaluation */
/** @typedef {import('./driver.js').Subject} Subject */
/** @typedef {import('./report-view.js').SummaryRow} SummaryRow */

/**
 * Where the tune is, as tuneState() gives it.
 * @typedef {object} TuneStatus
 * @property {'idle' | 'running' | 'done' | 'cancelled' | 'error'} state
 * @property {number} done evaluations finished
 * @property {number} budget
 * @property {number | null} best the best objective so far
 * @property {number} workers
 * @property {number | null} ms how long the tune took, once it ended
 * @property {import('./options.js').TuneOptions | null} options
 * @property {Report | null} report
 * @property {string | null} error
 * @property {boolean} stale the scenario changed since, beyond the tuned controller
 * @property {import('./driver.js').Phase} [phase] the tuner's, while it runs
 */

class TunePanel {
  /** `wasm`: the whole wasm module (the tuner is not in the lean first-frame
   *  one, see ../wasm-full.js).
   * @param {any} pg the console API (window.playground)
   * @param {Wasm} wasm
   * @param {PageContext} ctx the page's context (App.registerPanel)
   */
  constructor(pg, wasm, ctx) {
    this.pg = pg;
    this.ctx = ctx;
    this.wasm = wasm;
    this.pool = new WorkerPool('fuzzynav-tune');
    this.preview = new Preview(ctx);
    this.limits = driver.limits(this.wasm);
    this.defaults = driver.defaults(this.wasm);
    /** Every evaluated candidate, in evaluation order. @type {Evaluation[]} */
    this.evaluations = [];
    /** The best objective up to each evaluation. @type {number[]} */
    this.history = [];
    /** Where the scatter drew each candidate. @type {import('./plots.js').ScreenPoint[]} */
    this.screen = [];
    /** The previewed candidate's index, or null. @type {number | null} */
    this.selected = null;
    /** @type {import('./report-view.js').CompareState | null} */
    this.compare = null;
    /** @type {TuneStatus} */
    this.status = { state: 'idle', done: 0, budget: 0, best: null, workers: 0, ms: null, options: null, report: null, error: null, stale: false };
  }

  // ---- DOM -------------------------------------------------------------------

  build() {
    const panel = document.getElementById('tune-panel');
    this.panel = panel;
    /** @param {string} id @param {Record<string, unknown>} [attrs] */
    const input = (id, attrs = {}) => h('input', { id, type: 'number', step: '1', inputmode: 'numeric', ...attrs });
    /** @param {string} label @param {HTMLElement} control @param {string} [cls] */
    const field = (label, control, cls = 'field') => h('label', { class: cls }, h('span', { text: label }), control);
    this.el = {
      params: h('select', { id: 'tune-params' }, ...this.limits.params.map((p) => h('option', { value: p, text: p }))),
      controller: h('select', { id: 'tune-controller', title: 'Which fuzzy controller of the scenario to tune (fuzzynav tune --controller NAME)' }),
      episodes: input('tune-episodes', { min: '1' }),
      budget: input('tune-budget', { min: '1' }),
      seed: input('tune-seed', { min: '0' }),
      workers: input('tune-workers', { min: '1' }),
      symmetric: h('input', { id: 'tune-symmetric', type: 'checkbox' }),
      margin: h('input', { id: 'tune-margin', type: 'number', step: '0.01', min: '0', max: '0.5', placeholder: 'default', title: 'A candidate must collide in this share of the training episodes fewer than sign to count as safe (0 to 0.5; empty: the CLI\'s default)' }),
      run: h('button', { id: 'tune-run', type: 'button', class: 'primary', text: 'Tune' }),
      stop: h('button', { id: 'tune-stop', type: 'button', text: 'Stop early', disabled: true, title: 'Stop the search now and validate the best controller found so far (as Ctrl-C does for fuzzynav tune)' }),
      cancel: h('button', { id: 'tune-cancel', type: 'button', text: 'Cancel', disabled: true, title: 'Abandon the tune; nothing is changed' }),
      error: h('p', { id: 'tune-error', class: 'tune-error', role: 'alert', hidden: true }),
      progress: h('progress', { id: 'tune-progress', max: '1', value: '0', 'aria-label': 'Tune progress' }),
      state: h('output', { id: 'tune-status', class: 'batch-status', 'aria-live': 'polite', 'data-state': 'idle' }),
      conv: h('canvas', { id: 'tune-convergence', class: 'tune-canvas', 'aria-label': 'Convergence: best objective per evaluation' }),
      scatter: h('canvas', { id: 'tune-scatter', class: 'tune-canvas tune-scatter', tabindex: '0', 'aria-label': 'Every candidate: collision rate against mean ω total variation; click a point (or use the arrow keys) to preview it, Escape stops the preview' }),
      previewLine: h('div', { id: 'tune-preview', class: 'tune-preview', 'data-active': 'false', 'aria-live': 'polite' }),
      apply: h('button', { id: 'tune-apply', type: 'button', class: 'primary', text: 'Apply best', disabled: true, title: 'Put the tuned controller into the scenario (one edit; Undo takes it back)' }),
      compareBtn: h('button', { id: 'tune-compare', type: 'button', text: 'Compare on validation seed', disabled: true, title: 'Run the batch on the validation seed with the controller before and after' }),
      note: h('p', { id: 'tune-note', class: 'tune-note', 'data-stale': 'false' }),
      verdict: h('p', { id: 'tune-verdict', class: 'tune-note', 'data-verdict': 'none', 'aria-live': 'polite' }),
      report: h('tbody'),
      compareBody: h('tbody'),
    };
    const e = this.el;
    /** @param {...string} cols */
    const head = (...cols) => h('thead', {}, h('tr', {}, ...cols.map((c) => h('th', { scope: 'col', text: c }))));
    panel.replaceChildren(
      h('div', { class: 'panel-head' },
        h('h2', { id: 'tune-title' }, 'Tune ', h('span', { class: 'muted', text: '(search the fuzzy controller on random fields along this scenario\'s route, as fuzzynav tune)' }))),
      h('div', { class: 'batch-form tune-form', role: 'group', 'aria-label': 'Tuner' },
        field('Controller', e.controller),
        field('Parameters', e.params),
        field('Episodes', e.episodes),
        field('Budget (evaluations)', e.budget),
        field('Seed', e.seed),
        field('Workers', e.workers, 'field narrow'),
        field('Safety margin', e.margin, 'field narrow'),
        h('label', { class: 'check', title: 'Keep ω odd in e: ω(−e) = −ω(e)' }, e.symmetric, ' symmetric'),
        h('div', { class: 'batch-buttons' }, e.run, e.stop, e.cancel)),
      e.error,
      h('div', { class: 'batch-progress-row' }, e.progress, e.state),
      h('div', { class: 'tune-plots' },
        h('figure', { class: 'tune-fig' }, h('figcaption', { text: 'Convergence: best objective so far (line), each evaluation (dots); lower is better' }), e.conv),
        h('figure', { class: 'tune-fig' }, h('figcaption', { text: 'Safety vs smoothness on the training episodes: every candidate, the non-dominated front, and the references. Click a point to preview its control curve in the fuzzy editor.' }), e.scatter)),
      e.previewLine,
      h('div', { class: 'tune-actions' }, e.apply, e.compareBtn),
      e.note,
      e.verdict,
      h('div', { class: 'tune-tables' },
        h('div', { class: 'table-wrap', tabindex: '0', role: 'region', 'aria-label': 'Tune report table' },
          h('h3', { text: 'Report (training and validation episodes)' }),
          h('table', { id: 'tune-report', class: 'tune-table' },
            head('controller', 'objective', 'collisions (train)', 'timeouts (train)', 'ω TV (train)', 'collisions (valid., 95 % interval)', 'timeouts (valid.)', 'ω TV (valid.)'),
            e.report)),
        h('div', { class: 'table-wrap', tabindex: '0', role: 'region', 'aria-label': 'Compare table' },
          h('h3', { text: 'Compare: batch on the validation seed' }),
          h('table', { id: 'tune-compare-table', class: 'tune-table' },
            head('fuzzy', 'reached [%]', 'collisions', 'timeouts', 'mean path [m]', 'mean ω TV [rad/s]'),
            e.compareBody))),
    );
  }

  start() {
    this.build();
    const e = this.el;
    const d = this.defaults;
    e.params.value = d.params;
    e.episodes.value = String(d.episodes);
    e.episodes.max = String(this.limits.max_episodes);
    e.budget.value = String(d.budget);
    e.budget.max = String(this.limits.max_budget);
    e.seed.value = String(d.seed);
    e.seed.max = String(this.limits.max_seed);
    e.workers.value = String(defaultWorkers());
    e.workers.max = String(MAX_WORKERS);
    // Symmetry follows the tuner's default for the scenario on screen until
    // the user ticks or unticks it.
    this.symmetricTouched = false;
    e.symmetric.addEventListener('change', () => { this.symmetricTouched = true; });
    this.syncSymmetric();
    // Say what is wrong as soon as a value is committed, but never change it.
    for (const el of [e.episodes, e.budget, e.seed, e.workers, e.margin]) el.addEventListener('change', () => this.showError(this.readForm().error));
    e.run.addEventListener('click', () => this.run().catch(() => { /* shown in the panel */ }));
    e.cancel.addEventListener('click', () => this.cancel());
    e.stop.addEventListener('click', () => this.stop());
    e.apply.addEventListener('click', () => this.apply(this.selected ?? 'best'));
    e.compareBtn.addEventListener('click', () => this.runCompare().catch(() => { /* shown */ }));
    this.panel.addEventListener('keydown', (ev) => {
      if (ev.key === 'Enter' && ev.target instanceof HTMLInputElement && ev.target.type === 'number' && !e.run.disabled) e.run.click();
    });
    e.scatter.addEventListener('click', (ev) => this.pick(ev));
    // Keyboard: ←/→ preview the previous/next candidate, Esc stops the preview.
    e.scatter.addEventListener('keydown', (ev) => {
      const n = this.evaluations.length;
      if (!n) return;
      if (ev.key === 'ArrowRight' || ev.key === 'ArrowLeft') {
        ev.preventDefault();
        const step = ev.key === 'ArrowRight' ? 1 : -1;
        const i = this.selected === null ? (step > 0 ? 0 : n - 1) : (this.selected + step + n) % n;
        this.setPreview(i);
      } else if (ev.key === 'Escape') {
        this.setPreview(null);
      }
    });
    // The default symmetry needs the tuner's fit of the start (a few ms of
    // wasm): asked for once edits pause, and only when the controller (or
    // what the fit reads) changed.
    this.ctx.store.subscribe(select.docVersion, () => {
      this.syncControllers();
      this.checkStale();
      clearTimeout(this.symmetricTimer);
      this.symmetricTimer = setTimeout(() => this.syncSymmetric(), 250);
    });
    new ResizeObserver(() => this.draw()).observe(e.scatter);
    this.syncControllers();
    e.controller.addEventListener('change', () => { this.symmetricKey = ''; this.syncSymmetric(); });
    this.render();
  }

  /** The Controller menu: the scenario's fuzzy entries by name (the choice
   *  kept across edits while that name exists), or one disabled entry when
   *  no fuzzy controller runs (the top-level `fuzzy` is tuned then, as the
   *  CLI does). */
  syncControllers() {
    const sel = this.el.controller;
    /** @type {Scenario['controllers']} */
    const list = this.pg.scenario().controllers;
    const names = fuzzyEntries(list).map((i) => ctlName(list[i]));
    const key = names.join('\u0001');
    if (key === this.controllersKey) return;
    /** The menu's names, as last built. @type {string} */
    this.controllersKey = key;
    const was = sel.value;
    sel.replaceChildren(...(names.length ? names.map((n) => h('option', { value: n, text: n })) : [h('option', { value: '', text: 'fuzzy (top-level, not running)' })]));
    sel.disabled = names.length <= 1;
    if (names.includes(was)) sel.value = was;
  }

  /** The entry a tune of `name` works on, or an error line naming the
   *  field: `fuzzynav tune --controller`'s rule and words. With no name, the
   *  first fuzzy entry (null: none runs, the top-level `fuzzy` is tuned).
   * @param {Scenario} doc
   * @param {string | undefined} name
   * @returns {{index: number | null, error?: string}} */
  target(doc, name) {
    const list = doc.controllers;
    if (name === undefined || name === null || name === '') {
      const first = fuzzyEntries(list);
      return { index: first.length ? first[0] : null };
    }
    const i = list.findIndex((c) => ctlName(c) === name);
    if (i < 0) return { index: null, error: `controller must name one of the scenario's controllers (${list.map(ctlName).join(', ')}), got ${JSON.stringify(name)}` };
    if (fuzzyEntries(list).indexOf(i) < 0) return { index: null, error: `controller must name a fuzzy controller, got ${JSON.stringify(name)}, of kind ${typeof list[i] === 'string' ? list[i] : list[i].kind}` };
    return { index: i };
  }

  // ---- inputs --------------------------------------------------------------------

  /** Shows the tuner's default symmetry for the scenario on screen, unless
   *  the user has set the box. */
  syncSymmetric() {
    if (this.symmetricTouched || !this.el) return;
    /** @type {Scenario} */
    const doc = this.pg.scenario();
    const at = this.target(doc, this.el.controller.value).index;
    // A general controller has no mirrored start: nothing to resolve.
    if (at !== null && isGeneral(doc.controllers[at])) return;
    const sc = withFuzzyOf(doc, at);
    const key = JSON.stringify([sc.fuzzy, sc.saturation, sc.robot?.omega_max, this.el.params.value]);
    if (key === this.symmetricKey) return;
    /** What the default symmetry was last resolved for. @type {string} */
    this.symmetricKey = key;
    const d = this.defaults;
    const auto = driver.resolvedSymmetric(this.wasm, sc, { seed: d.seed, episodes: d.episodes, budget: d.budget, params: this.el.params.value || d.params });
    if (auto !== null) this.el.symmetric.checked = auto;
  }

  /** The form's values, or the first bad one's message. */
  readForm() {
    const e = this.el;
    return this.checkOptions({
      params: e.params.value,
      episodes: e.episodes.value,
      budget: e.budget.value,
      seed: e.seed.value,
      workers: e.workers.value,
      symmetric: this.symmetricTouched ? e.symmetric.checked : undefined,
      margin: e.margin.value.trim() === '' ? undefined : e.margin.value,
      controller: e.controller.value || undefined,
    });
  }

  /** @param {Record<string, any>} o */
  checkOptions(o) {
    return checkOptions(o, this.limits, this.defaults, defaultWorkers());
  }

  /** Shows `msg` under the form, or hides the line when there is none.
   * @param {string | null | undefined} msg
   */
  showError(msg) {
    this.el.error.hidden = !msg;
    this.el.error.textContent = msg ? `error: ${msg}` : '';
  }

  // ---- running ---------------------------------------------------------------------

  /** Runs a tune of the form's options, or of `opts` (playground.tune's).
   * @param {Record<string, any> | null} [opts] the console's options, checked here
   * @returns {Promise<Report>}
   */
  async run(opts = null) {
    if (this.status.state === 'running') throw new Error('a tune is already running');
    if (this.pool.busy) throw new Error('a comparison is running');
    const { options, error } = opts ? this.checkOptions(opts) : this.readForm();
    if (error) {
      this.showError(error);
      throw new Error(error);
    }
    /** @type {Scenario} */
    const doc = this.pg.scenario();
    const { index: target, error: which } = this.target(doc, options.controller);
    if (which) {
      this.showError(which);
      throw new Error(which);
    }
    // The tuner works on a document's top-level `fuzzy`: it gets the
    // document with that replaced by the chosen controller's, as the CLI's
    // `tune --controller` does (the same document for the string "fuzzy").
    // A general controller (spec §16) is tuned in the document as it is
    // (Tuner.forGeneral, what the CLI runs for one), from itself.
    const general = target !== null && isGeneral(doc.controllers[target]);
    const scenario = general ? doc : withFuzzyOf(doc, target);
    const { controller: _c, ...rest } = options;
    const tuneOptions = general ? { ...rest, general: target } : rest;
    const issue = driver.validate(this.wasm, scenario, tuneOptions);
    if (issue) {
      this.showError(issue);
      throw new Error(issue);
    }
    this.showError(null);
    const e = this.el;
    e.params.value = options.params;
    e.episodes.value = String(options.episodes);
    e.budget.value = String(options.budget);
    e.seed.value = String(options.seed);
    e.workers.value = String(options.workers);
    if (options.symmetric !== undefined) e.symmetric.checked = options.symmetric;
    e.margin.value = options.margin === undefined ? '' : String(options.margin);
    this.preview.clear();
    this.selected = null;
    this.compare = null;
    /** What Apply last put in from this tune, for Compare. @type {{fuzzy: Subject, label: string} | null} */
    this.applied = null;
    this.evaluations = [];
    this.history = [];
    this.scenario = scenario;
    /** Where Apply writes: the tuned entry, by index and name (null: the top-level `fuzzy`). */
    this.tuned = { index: target, name: target === null ? null : ctlName(doc.controllers[target]) };
    if (target !== null) e.controller.value = this.tuned.name;
    this.key = JSON.stringify(withoutFuzzyOf(doc, target));
    this.status = { state: 'running', done: 0, budget: options.budget, best: null, workers: options.workers, ms: null, options, report: null, error: null, stale: false };
    this.render();
    const t0 = performance.now();
    let lastDraw = 0;
    this.control = { stop: false };
    try {
      const tuned = await driver.run(this.wasm, this.pool, scenario, tuneOptions, {
        onEvaluation: (ev) => {
          this.evaluations.push(ev);
          const prev = this.history.length ? this.history[this.history.length - 1] : Infinity;
          this.history.push(Math.min(prev, ev.objective));
        },
        onProgress: (done, best, phase) => {
          this.status.done = done;
          this.status.best = best;
          this.status.phase = phase;
          const now = performance.now();
          this.renderProgress();
          if (now - lastDraw > 120) { lastDraw = now; this.draw(); }
        },
      }, this.control);
      // Where the document names its controllers, the report says which one
      // it tuned, as the CLI's does (spec §12); otherwise it keeps its bytes.
      const report = target !== null && doc.controllers.some((c) => typeof c !== 'string') ? { controller: this.tuned.name, ...tuned } : tuned;
      this.status = { ...this.status, state: 'done', done: this.evaluations.length, ms: performance.now() - t0, report };
      e.symmetric.checked = Boolean(report.options.symmetric);
      this.checkStale();
      this.render();
      return report;
    } catch (err) {
      const cancelled = err instanceof CancelledError;
      this.status = { ...this.status, state: cancelled ? 'cancelled' : 'error', ms: performance.now() - t0, error: cancelled ? null : (err.message || String(err)) };
      this.render();
      throw err;
    }
  }

  /** Abandons the tune (or the comparison): nothing is kept or changed. */
  cancel() {
    if (this.control) this.control.stop = false;
    return this.pool.cancel();
  }

  /** Stops the search and goes on to validate the best so far. */
  stop() {
    if (this.status.state !== 'running' || !this.control) return false;
    this.control.stop = true;
    if (this.status.phase === 'search' || this.status.phase === 'references' || !this.status.phase) this.pool.cancel();
    return true;
  }

  state() {
    return structuredClone({ ...this.status, selected: this.selected, evaluations: this.evaluations.map(({ fuzzy: _f, ...rest }) => rest) });
  }

  checkStale() {
    if (!this.status.report) return;
    let stale = true;
    try {
      /** @type {Scenario} */
      const now = this.pg.scenario();
      // Applying the result changes only the tuned controller's `fuzzy`:
      // that is not stale.
      const i = now.controllers.findIndex((c) => ctlName(c) === this.tuned.name);
      stale = JSON.stringify(withoutFuzzyOf(now, this.tuned.index === null ? null : i)) !== this.key;
    } catch { /* no scenario */ }
    if (stale !== this.status.stale) {
      this.status.stale = stale;
      this.renderNote();
    }
  }

  // ---- preview, apply, compare ----------------------------------------------------

  /** The candidate under a click on the scatter (within 10 px), previewed.
   * @param {MouseEvent} ev
   */
  pick(ev) {
    const r = this.el.scatter.getBoundingClientRect();
    const x = ev.clientX - r.left - this.el.scatter.clientLeft, y = ev.clientY - r.top - this.el.scatter.clientTop;
    let best = null, bd = 100;
    for (const p of this.screen) {
      const d = (p.sx - x) ** 2 + (p.sy - y) ** 2;
      if (d <= bd) { bd = d; best = p; }
    }
    this.setPreview(best ? best.id : null);
  }

  /** Previews candidate `index` in the fuzzy editor (null: stops the
   *  preview); whether there was such a candidate.
   * @param {number | null | undefined} index
   * @returns {boolean}
   */
  setPreview(index) {
    const ev = index === null || index === undefined ? null : this.evaluations[index];
    if (!ev) {
      this.selected = null;
      this.preview.clear();
    } else {
      this.selected = index;
      // The MF preview draws the paper's sets; a general candidate is FLL text.
      if (typeof ev.fuzzy === 'string') this.preview.clear();
      else this.preview.show(ev.fuzzy, `candidate ${index + 1}`);
    }
    this.renderPreview();
    this.draw();
    return Boolean(ev);
  }

  /** Puts a controller into the scenario as one edit: the best of the report, or candidate `which`.
   * @param {'best' | number} [which]
   * @returns {boolean} whether the scenario changed
   */
  apply(which = 'best') {
    const fuzzy = which === 'best' ? this.status.report && driver.bestFuzzy(this.status.report) : this.evaluations[which]?.fuzzy;
    if (!fuzzy) throw new Error(which === 'best' ? 'no tune result to apply' : `no candidate ${which}`);
    // Back where it came from (spec §12): the tuned entry, found by name.
    /** @type {Scenario} */
    const doc = this.pg.scenario();
    let at = null;
    if (this.tuned.index !== null) {
      at = doc.controllers.findIndex((c) => ctlName(c) === this.tuned.name);
      if (at < 0) throw new Error(`the tuned controller ${JSON.stringify(this.tuned.name)} is no longer in the scenario`);
    }
    const ok = this.ctx.edit((/** @type {Scenario} */ d) => setFuzzyOf(d, at, fuzzy));
    if (ok) {
      // Compare then runs what was applied, named as it was on the button.
      this.applied = { fuzzy: structuredClone(fuzzy), label: which === 'best' ? 'best' : `candidate ${which + 1}` };
      this.preview.clear();
      this.selected = null;
      this.ctx.render();
    }
    this.render();
    return ok;
  }

  /** The batch on the validation seed, with the start controller and with the tuned one.
   * @param {{workers?: unknown}} [opts] the console's; `workers` is checked here
   * @returns {Promise<{before?: SummaryRow, after?: SummaryRow}>}
   */
  async runCompare(opts = {}) {
    const report = this.status.report;
    if (!report) throw new Error('run the tuner first');
    if (this.status.state === 'running' || this.pool.busy) throw new Error('the tuner is busy');
    const k = opts.workers ?? this.status.options.workers;
    const err = checkInt('workers', k, 1, MAX_WORKERS);
    if (err) throw new Error(err);
    if (typeof driver.bestFuzzy(report) === 'string') throw new Error('the comparison runs the paper\'s controllers only: run the batch panel on the scenario for a general one');
    const v = driver.validation(report);
    /** @type {Scenario} */
    const now = this.pg.scenario();
    /** @type {Scenario} */
    const before = { ...now, fuzzy: this.scenario.fuzzy, controllers: ['fuzzy'] };
    // "After" is the controller Apply put in from this tune (a candidate
    // picked on the scatter, say); before any Apply, the best.
    const applied = this.applied ?? { fuzzy: driver.bestFuzzy(report), label: 'best' };
    // The paper's controller: a general one's result was refused above.
    /** @type {Scenario} */
    const after = { ...now, fuzzy: /** @type {Scenario['fuzzy']} */ (applied.fuzzy), controllers: ['fuzzy'] };
    this.compare = { state: 'running', seed: v.seed, episodes: v.episodes, afterLabel: applied.label };
    this.render();
    try {
      /** @type {{before?: SummaryRow, after?: SummaryRow}} */
      const rows = {};
      for (const [key, base] of /** @type {['before' | 'after', Scenario][]} */ ([['before', before], ['after', after]])) {
        const config = this.wasm.validateBatchConfig({ ...this.wasm.defaultBatchConfig(), seed: v.seed, episodes: v.episodes, controllers: ['fuzzy'] }, base);
        const results = await this.pool.runAll(config, Number(k), () => {}, base);
        rows[key] = this.wasm.summarize(results, base).controllers[0];
      }
      this.compare = { state: 'done', seed: v.seed, episodes: v.episodes, afterLabel: applied.label, ...rows };
      this.render();
      return structuredClone(rows);
    } catch (e) {
      this.compare = { state: e instanceof CancelledError ? 'cancelled' : 'error', error: e.message || String(e) };
      this.render();
      throw e;
    }
  }

  // ---- drawing ---------------------------------------------------------------------

  renderProgress() {
    const st = this.status;
    const e = this.el;
    e.progress.max = Math.max(1, st.budget);
    e.progress.value = st.state === 'done' ? st.budget : st.done;
    if (st.state === 'running' && st.phase === 'selection') {
      e.state.textContent = `Selecting: re-running the best candidates, the scenario's controller and sign on fresh episodes… (${st.done} evaluations done)`;
    } else if (st.state === 'running' && st.phase === 'validation') {
      e.state.textContent = `Validating the start, the best, sign and saturation on the validation seed… (${st.done} evaluations done; best objective ${num(st.best, 4)})`;
    } else if (st.state === 'running') {
      e.state.textContent = `Running: ${st.done} / ${st.budget} evaluations · best objective so far ${st.best === null ? '—' : num(st.best, 4)} · ${st.workers} worker${st.workers === 1 ? '' : 's'}`;
    }
  }

  render() {
    const st = this.status;
    const e = this.el;
    const running = st.state === 'running';
    this.panel.dataset.state = st.state;
    e.state.dataset.state = st.state;
    e.run.disabled = running || this.compare?.state === 'running';
    e.cancel.disabled = !running && this.compare?.state !== 'running';
    e.stop.disabled = !running;
    const secs = st.ms === null ? '' : `${(st.ms / 1000).toFixed(1)} s`;
    e.state.textContent = {
      idle: 'Idle — choose what to tune and a budget, then Tune.',
      running: '',
      done: st.report && `Done: ${st.done} evaluations in ${secs}; best objective ${num(driver.bestObjective(st.report), 4)}${driver.improved(st.report) ? '' : ' — no candidate beat the start controller, which is kept'}.`,
      cancelled: `Cancelled after ${st.done} / ${st.budget} evaluations (${secs}); nothing was changed.`,
      error: `Error: ${st.error}`,
    }[st.state];
    this.renderProgress();
    e.apply.disabled = running || !st.report;
    e.compareBtn.disabled = running || !st.report || this.compare?.state === 'running';
    this.renderPreview();
    this.renderNote();
    this.renderVerdict();
    this.renderReport();
    this.renderCompare();
    this.draw();
  }

  renderPreview() {
    const e = this.el;
    const ev = this.selected === null ? null : this.evaluations[this.selected];
    e.previewLine.dataset.active = String(Boolean(ev));
    e.apply.textContent = ev ? `Apply candidate ${this.selected + 1}` : 'Apply best';
    if (!ev) {
      e.previewLine.replaceChildren(this.evaluations.length ? 'Click a point on the scatter to preview its control curve in the fuzzy editor.' : '');
      return;
    }
    e.previewLine.replaceChildren(
      `Previewing candidate ${this.selected + 1} in the fuzzy editor (dashed): collision rate ${pct(ev.collision_rate)}, mean ω TV ${num(ev.omega_tv, 3)} rad/s, objective ${num(ev.objective, 4)}. Nothing is changed until you apply it.`,
      h('button', { type: 'button', id: 'tune-preview-clear', text: 'Stop preview', onclick: () => this.setPreview(null) }),
    );
  }

  renderNote() {
    const st = this.status;
    const n = this.el.note;
    n.dataset.stale = String(Boolean(st.report && st.stale));
    if (!st.report) {
      n.textContent = `Trains on the seed's episodes, validates on episodes of another seed, and reports both (the same report as fuzzynav tune on the exported scenario, whatever the worker count).`;
    } else if (st.stale) {
      n.textContent = `This result was tuned on “${this.scenario.name}” as it was; the scenario has changed since. Apply still only replaces the fuzzy controller.`;
    } else {
      const v = driver.validation(st.report);
      n.textContent = `Tuned on “${this.scenario.name}”: training seed ${st.options.seed} (${st.options.episodes} episodes), validation seed ${v.seed} (${v.episodes} episodes).`;
    }
  }

  /** In words: is the tuned controller distinguishable from sign and from
   *  saturation on the validation episodes, and is it worse? */
  renderVerdict() {
    const v = this.el.verdict;
    const { verdict, text } = verdictOf(this.status.report);
    v.dataset.verdict = verdict;
    v.textContent = text;
  }

  renderReport() {
    this.el.report.replaceChildren(...reportRows(this.status.report, this.status.state));
  }

  renderCompare() {
    this.el.compareBody.replaceChildren(...compareRows(this.compare));
  }

  draw() {
    const e = this.el;
    if (!e) return;
    drawConvergence(e.conv, this.history, this.evaluations.map((v) => v.objective), this.status.budget || null);
    const points = this.evaluations.map((v, i) => ({ id: i, x: v.omega_tv, y: v.collision_rate }));
    const refs = this.status.report ? driver.references(this.status.report) : [];
    this.screen = drawScatter(e.scatter, points, refs, this.selected);
  }
}

/** Mounts the panel (main.js, through App.registerPanel) and adds its calls
 *  to the console API.
 * @param {PageContext} ctx */
export async function mount(ctx) {
  const pg = await playgroundReady();
  const panel = new TunePanel(pg, await loadFullWasm(), ctx);
  panel.start();
  Object.assign(pg, {
    tune: (opts = {}) => panel.run(opts),
    tuneCancel: () => panel.cancel(),
    tuneStop: () => panel.stop(),
    tuneState: () => panel.state(),
    tuneApply: (/** @type {'best' | number} */ which = 'best') => panel.apply(which),
    tunePreview: (/** @type {number | null} */ index) => panel.setPreview(index),
    tuneCompare: (/** @type {{workers?: unknown}} */ opts) => panel.runCompare(opts),
    /** Client coordinates of candidate i on the scatter (test hook). */
    tunePointClient: (/** @type {number} */ i) => {
      const p = panel.screen.find((s) => s.id === i);
      if (!p) return null;
      const r = panel.el.scatter.getBoundingClientRect();
      return { x: r.left + panel.el.scatter.clientLeft + p.sx, y: r.top + panel.el.scatter.clientTop + p.sy };
    },
  });
  document.body.dataset.tuneReady = 'true';
}
