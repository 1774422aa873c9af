// @ts-check
// Batch panel: a seeded Monte Carlo over random obstacle fields, run
// by a pool of Web Workers (pool.js) so the page stays responsive, reduced on
// this thread by the wasm `summarize` (the core's Summary::from_results), so
// the summary equals `fuzzynav batch --seed S --episodes N`'s `summary` for
// any number of workers.
//
// Controllers: the current scenario's active ones, in the canonical order
// fuzzy, sign, saturation (all three if none is active).
//
// Base scenario (spec §9): the scenario on screen when Run is pressed — its
// robot, planner, dt, t_max, goal tolerance, fuzzy controller and saturation
// boundary, with random fields along its start → goal route. The panel names
// it, and marks the results stale when any of those (or the controllers)
// change afterwards; the obstacles and the name do not matter to a batch.
// Cancel keeps the previous results on show.
//
// Console / test API, added to window.playground once the page is ready (and
// also on window.fuzzynavBatch):
//   playground.batch({seed, episodes, workers, controllers, config})
//       → Promise of the summary; rejects with a CancelledError on cancel.
//       Missing fields: the panel's seed and episodes, workers =
//       navigator.hardwareConcurrency (≥ 1), controllers as above, the rest
//       of the configuration the CLI's defaults. Seed and episodes are
//       clamped like the inputs.
//   playground.batchCancel()  → whether a run was cancelled.
//   playground.batchState()   → {state: 'idle'|'running'|'done'|'cancelled'|'error',
//                                done, total, workers, ms, config, summary, error,
//                                scenario (the base's name), stale, fields}.
//       After a cancel or an error, `summary` is the previous run's (null if none).
//       `fields`: {file, episodes} while the user's fields are loaded, else null.
//   playground.batchFields(text, fileName) → Promise: loads a fields file (as
//       `fuzzynav batch --fields FILE.jsonl`: one {"obstacles": [ … ]} per line,
//       optionally start and goal); later runs use its lines as the episodes
//       (seed and episode count do not apply). Rejects with `FILE:LINE: …` and
//       keeps what was loaded before. `batchFields(null)` goes back to random fields.
//   playground.batchEpisode(k) → the scenario of episode k of the last
//       finished run (wasm `batchEpisode`, the core's batch::episode, or the
//       k-th field laid onto the base), without opening it.
//   playground.batchOpenEpisode(k) → opens it as the scenario on screen, one
//       undoable replacement (Undo or Back returns); whether it opened.

import { ctlName } from '../shared/controllers.js';
import { BatchPool, CancelledError, defaultWorkers } from './pool.js';
import { drawHistogram } from './histogram.js';
import { CONTROLLERS } from '../shared/theme.js';
import { loadFullWasm, playgroundReady } from '../wasm-full.js';
import { select } from '../shared/store.js';
import { fieldNote } from '../shared/field-note.js';
import { clampNote, fieldName } from '../shared/number-fields.js';

/**
 * A batch's reduction, as the wasm `summarize` returns it (the core's
 * batch::Summary, what `fuzzynav batch` prints as `summary`).
 * @typedef {object} BatchSummary
 * @property {number} episodes episodes summarised
 * @property {number} mean_obstacles mean obstacle count per episode
 * @property {ControllerSummary[]} controllers one per controller, in order of first appearance
 * @property {BatchPair[]} pairs every two controllers a before b compared on the same episodes (spec §13)
 */

/**
 * One controller's results over a batch (the core's ControllerSummary).
 * @typedef {object} ControllerSummary
 * @property {string} controller its name
 * @property {ControllerKind} [kind] its kind, given only for a controller written as an object
 * @property {number} episodes
 * @property {number} reached
 * @property {number} success_rate reached / episodes
 * @property {number} collisions episodes with any contact
 * @property {number} timeouts
 * @property {number | null} mean_path_length over the reached episodes, null if none
 * @property {number | null} mean_time_to_goal over the reached episodes, null if none
 * @property {number} mean_omega_total_variation
 * @property {number} mean_omega_sign_flips
 * @property {PathHistogram} path_length_histogram path lengths of the reached episodes
 */

/**
 * A histogram of path lengths (the core's summary::Histogram).
 * @typedef {object} PathHistogram
 * @property {number} min the first bin's lower edge, m
 * @property {number} bin_width m
 * @property {number[]} counts episodes per bin
 * @property {number} below episodes below `min`
 * @property {number} above episodes beyond the last bin
 */

/**
 * Two controllers compared on the same episodes (the core's summary::Pair).
 * @typedef {object} BatchPair
 * @property {string} a
 * @property {string} b
 * @property {number} collided_only_a
 * @property {number} collided_only_b
 * @property {number} mcnemar_p the exact two-sided McNemar p
 * @property {number} tv_diff_mean mean of a's ω total variation minus b's
 * @property {[number, number] | null} tv_diff_ci95 its 95 % interval; null below two episodes
 */

/**
 * A batch configuration, as `validateBatchConfig` returns it with every
 * default filled in (the core's BatchConfig).
 * @typedef {object} BatchConfig
 * @property {number} seed
 * @property {number} episodes
 * @property {Scenario['controllers']} controllers
 * @property {{min: number, max: number}} obstacle_count
 * @property {{min: number, max: number}} radius
 * @property {{min: number, max: number}} speed
 * @property {{min: number, max: number}} field_x
 * @property {{min: number, max: number} | null} [field_y]
 * @property {number} clearance
 */

/** The core's batch limits (wasm `batchLimits`).
 * @typedef {{max_episodes: number, max_obstacles: number, max_seed: number}} BatchLimits */

/** The user's fields, as wasm `parseFields` reads them.
 * @typedef {ReturnType<Wasm['parseFields']>} Fields */

/**
 * The panel's state (`playground.batchState()`, without `fields`).
 * @typedef {object} BatchStatus
 * @property {'idle' | 'running' | 'done' | 'cancelled' | 'error'} state
 * @property {number} done episodes finished
 * @property {number} total
 * @property {number} workers
 * @property {number | null} ms how long the run took
 * @property {BatchConfig | null} config
 * @property {BatchSummary | null} summary
 * @property {string | null} error
 * @property {string | null} scenario the base's name
 * @property {boolean} stale
 * @property {string} [fieldsFile] the fields file the run used, if any
 */

/** What `playground.batchState()` returns.
 * @typedef {BatchStatus & {fields: {file: string, episodes: number} | null}} BatchState */

/**
 * What `playground.batch(opts)` and the Run button ask for; missing fields
 * are the panel's (the header comment). Seed, episodes and workers may be
 * the inputs' text: they are clamped like the inputs.
 * @typedef {object} BatchOptions
 * @property {number | string} [seed]
 * @property {number | string} [episodes]
 * @property {number | string} [workers]
 * @property {Scenario['controllers']} [controllers]
 * @property {Partial<BatchConfig>} [config]
 */

const MAX_WORKERS = 64;
/** @param {string} id */
const $ = (id) => document.getElementById(id);

/**
 * `v` as a whole number clamped to [lo, hi]; `fallback` if it is not a number.
 * @param {unknown} v
 * @param {number} lo
 * @param {number} hi
 * @param {number} fallback
 */
function clampInt(v, lo, hi, fallback) {
  const n = Math.floor(Number(v));
  if (!Number.isFinite(n)) return fallback;
  return Math.min(hi, Math.max(lo, n));
}

/** What a batch reads from its base scenario: everything but the obstacles
 *  (replaced by the random fields) and the name.
 * @param {Scenario} doc */
export function batchKey(doc) {
  const { name: _n, obstacles: _o, ...rest } = doc;
  return JSON.stringify(rest);
}

/** @param {number | null | undefined} v @param {number} digits */
function num(v, digits) {
  if (v === null || v === undefined) return '—';
  return Number.isFinite(v) ? v.toFixed(digits) : String(v);
}

class BatchPanel {
  /** `wasm`: the whole wasm module's bindings (batch functions are not in the
   *  lean first-frame module, see ../wasm-full.js).
   * @param {ReturnType<App['api']>} pg the console API (window.playground)
   * @param {Wasm} wasm
   * @param {PageContext} ctx the page's context (App.registerPanel)
   */
  constructor(pg, wasm, ctx) {
    this.pg = pg;
    this.wasm = wasm;
    this.ctx = ctx;
    /** @type {BatchLimits} */
    this.limits = this.wasm.batchLimits();
    /** @type {BatchConfig} */
    this.defaults = this.wasm.defaultBatchConfig();
    this.pool = new BatchPool();
    /** @type {BatchStatus} */
    this.status = { state: 'idle', done: 0, total: 0, workers: 0, ms: null, config: null, summary: null, error: null, scenario: null, stale: false };
    /** The user's fields file, while loaded: {file, bytes, fields}.
     *  @type {{file: string, bytes: Uint8Array, fields: Fields} | null} */
    this.fields = null;
    // The last completed run, kept on show through a cancel or an error.
    /** @type {{summary: BatchSummary, config: BatchConfig, name: string, key: string, base: Scenario, fields: Fields | null, file: string | null, results: import('./pool.js').EpisodeResult[], colors: string[] | null} | null} */
    this.last = null;
    this.el = {
      panel: $('batch-panel'),
      seed: /** @type {HTMLInputElement} */ ($('batch-seed')),
      episodes: /** @type {HTMLInputElement} */ ($('batch-episodes')),
      workers: /** @type {HTMLInputElement} */ ($('batch-workers')),
      run: /** @type {HTMLButtonElement} */ ($('batch-run')),
      cancel: /** @type {HTMLButtonElement} */ ($('batch-cancel')),
      progress: /** @type {HTMLProgressElement} */ ($('batch-progress')),
      state: $('batch-status'),
      ctls: $('batch-controllers'),
      body: $('batch-table') && $('batch-table').querySelector('tbody'),
      hist: /** @type {HTMLCanvasElement} */ ($('batch-hist')),
      histNote: $('batch-hist-note'),
      pairs: /** @type {HTMLTableElement} */ ($('batch-pairs')),
      legend: $('batch-legend'),
      ran: $('batch-scenario'),
      fieldsOpen: /** @type {HTMLButtonElement} */ ($('batch-fields-open')),
      fieldsFile: /** @type {HTMLInputElement} */ ($('batch-fields-file')),
      fieldsClear: /** @type {HTMLButtonElement} */ ($('batch-fields-clear')),
      fieldsStatus: $('batch-fields-status'),
      episode: /** @type {HTMLInputElement} */ ($('batch-episode')),
      open: /** @type {HTMLButtonElement} */ ($('batch-open')),
      collided: $('batch-collided'),
    };
  }

  start() {
    const { seed, episodes, workers, run, cancel } = this.el;
    if (!this.el.panel) return;
    seed.max = String(this.limits.max_seed);
    seed.value = String(this.defaults.seed);
    episodes.max = String(this.limits.max_episodes);
    episodes.value = String(this.defaults.episodes);
    workers.max = String(MAX_WORKERS);
    workers.value = String(defaultWorkers());
    workers.title = `navigator.hardwareConcurrency = ${navigator.hardwareConcurrency ?? 'unknown'}`;
    // Clamp as soon as a value is committed, so what is shown is what runs.
    for (const [input, lo, hi, def] of /** @type {[HTMLInputElement, number, number, number][]} */ ([
      [seed, 0, this.limits.max_seed, this.defaults.seed],
      [episodes, 1, this.limits.max_episodes, this.defaults.episodes],
      [workers, 1, MAX_WORKERS, defaultWorkers()],
    ])) {
      // A value changed on the way (500 workers → 64) is said next to the field.
      input.addEventListener('change', () => {
        const raw = input.value.trim();
        const typed = Number(raw);
        const used = clampInt(raw, lo, hi, def);
        input.value = String(used);
        if (raw !== '' && typed !== used) {
          const why = Number.isFinite(typed) ? clampNote(typed, used, lo, hi) : `${used} is used.`;
          fieldNote(input, `${fieldName(input)}: ${input === workers && typed > hi ? `at most ${hi} workers run at once; ` : ''}${why}`);
        }
      });
    }
    run.addEventListener('click', () => {
      this.run({ workers: this.el.workers.value }).catch(() => { /* shown in the status line */ });
    });
    cancel.addEventListener('click', () => this.cancel());
    this.el.panel.addEventListener('keydown', (ev) => {
      if (ev.key !== 'Enter' || !(ev.target instanceof HTMLInputElement)) return;
      if (ev.target === this.el.episode) { if (!this.el.open.disabled) this.el.open.click(); return; }
      if (!run.disabled) run.click();
    });
    const { fieldsOpen, fieldsFile, fieldsClear, open, episode } = this.el;
    fieldsOpen.addEventListener('click', () => fieldsFile.click());
    fieldsFile.addEventListener('change', async () => {
      const f = fieldsFile.files?.[0];
      fieldsFile.value = '';
      if (!f) return;
      const bytes = new Uint8Array(await f.arrayBuffer());
      try { this.loadFields(bytes, f.name); } catch { /* said in the status line */ }
    });
    fieldsClear.addEventListener('click', () => { this.loadFields(null); fieldsOpen.focus(); });
    open.addEventListener('click', () => {
      const k = episode.valueAsNumber;
      try {
        this.openEpisode(k);
      } catch (err) {
        fieldNote(episode, `Episode not opened: ${err.message || String(err)}`, { invalid: true });
      }
    });
    // Every scenario change (edits, undo, presets, imports) goes through the
    // store: the controllers' note and the staleness of the shown results follow it.
    this.ctx.store.subscribe(select.docVersion, () => {
      this.showControllers();
      this.checkStale();
    });
    this.showControllers();
    new ResizeObserver(() => drawHistogram(this.el.hist, this.shownSummary(), this.last?.colors)).observe(this.el.hist);
    this.render();
  }

  controllers() {
    /** @type {Scenario['controllers']} */
    let on = [];
    try { on = this.pg.scenario().controllers || []; } catch { /* no scenario yet */ }
    // The scenario's own entries, in its order, named ones included: what
    // `fuzzynav batch --scenario FILE` runs.
    return on.length ? on : CONTROLLERS.slice();
  }

  showControllers() {
    if (this.el.ctls) this.el.ctls.textContent = this.controllers().map(ctlName).join(', ');
  }

  /** Marks the shown results stale once the scenario they ran on has changed. */
  checkStale() {
    const last = this.last;
    if (!last) return;
    let stale = true;
    try { stale = batchKey(this.pg.scenario()) !== last.key; } catch { /* no scenario */ }
    if (stale !== this.status.stale) {
      this.status.stale = stale;
      this.renderRan();
    }
  }

  renderRan() {
    const el = this.el.ran;
    if (!el) return;
    const last = this.last;
    el.dataset.stale = String(Boolean(last && this.status.stale));
    if (!last) {
      el.textContent = 'Runs the scenario on screen: its robot, planner, τ, t_max, goal tolerance, fuzzy controller and saturation boundary, on random fields along its start → goal route.';
    } else if (this.status.stale) {
      el.textContent = `These results are stale: they ran on “${last.name}” (${last.file ? `fields ${last.file}` : `seed ${last.config.seed}`}), and the scenario has changed since. Run again to update them.`;
    } else {
      el.textContent = `These results ran on the scenario on screen, “${last.name}” (${last.file ? `fields ${last.file}` : `seed ${last.config.seed}`}, ${last.summary.episodes} episodes).`;
    }
  }

  /** Loads the user's fields file (its bytes, as the CLI reads them), each
   *  line checked on the scenario on screen; null goes back to random fields.
   *  Throws `FILE:LINE: …` and keeps what was loaded before.
   * @param {Uint8Array | null} bytes
   * @param {string} [file] */
  loadFields(bytes, file = 'fields.jsonl') {
    const el = this.el;
    if (bytes === null) {
      this.fields = null;
    } else {
      try {
        this.fields = { file, bytes, fields: this.wasm.parseFields(bytes, file, this.pg.scenario()) };
      } catch (err) {
        const why = err.message || String(err);
        el.fieldsStatus.parentElement.dataset.error = 'true';
        el.fieldsStatus.textContent = `Refused: ${why}${this.fields ? ` (still using ${this.fields.file})` : ''}`;
        throw new Error(why);
      }
    }
    el.fieldsStatus.parentElement.dataset.error = 'false';
    el.fieldsClear.hidden = !this.fields;
    el.fieldsStatus.textContent = this.fields
      ? `Fields: ${this.fields.file}, ${this.fields.fields.length} line${this.fields.fields.length === 1 ? '' : 's'}, one episode each (seed and episodes do not apply), as fuzzynav batch --fields.`
      : 'Random fields (seed and episodes above).';
    el.seed.disabled = el.episodes.disabled = Boolean(this.fields);
    return this.fields ? this.fields.fields.length : 0;
  }

  /** The scenario of episode `k` of the last finished run: the core's
   *  `batch::episode` for random fields, the k-th field laid onto the base
   *  for the user's.
   * @param {number} k */
  episode(k) {
    const last = this.last;
    if (!last) throw new Error('run a batch first');
    const n = last.summary.episodes;
    if (!Number.isInteger(k) || k < 0 || k >= n) throw new Error(`episode must be a whole number from 0 to ${n - 1}, got ${Number.isFinite(k) ? k : JSON.stringify(String(this.el.episode.value))}`);
    if (last.fields) return this.wasm.fieldEpisode(last.fields[k], last.base);
    return this.wasm.batchEpisode(last.base, last.config, k);
  }

  /** Opens episode `k` as the scenario on screen: one replacement, which
   *  Undo (and the browser's Back) takes back. Whether it changed anything.
   * @param {number} k */
  openEpisode(k) {
    const doc = this.episode(k);
    const changed = this.ctx.replace(doc);
    this.ctx.render();
    return changed;
  }

  /** @param {BatchOptions} [opts] */
  async run(opts = {}) {
    if (this.status.state === 'running') throw new Error('a batch is already running');
    const { seed, episodes, workers } = this.el;
    const s = clampInt(opts.seed ?? seed.value, 0, this.limits.max_seed, this.defaults.seed);
    const n = clampInt(opts.episodes ?? episodes.value, 1, this.limits.max_episodes, this.defaults.episodes);
    const k = clampInt(opts.workers ?? defaultWorkers(), 1, MAX_WORKERS, defaultWorkers());
    seed.value = String(s);
    episodes.value = String(n);
    workers.value = String(k);
    this.showControllers();
    const base = this.pg.scenario();
    // The user's fields are read again against this base, so a line the
    // scenario's edits made invalid is refused as FILE:LINE before anything runs.
    let fields = null;
    if (this.fields) {
      // As the CLI's --fields: the file's lines are the episodes, and the
      // scenario's own controllers run them.
      for (const k of /** @type {const} */ (['seed', 'episodes', 'config', 'controllers'])) {
        if (opts[k] !== undefined) throw new Error(`a fields file cannot be combined with ${k}: the file's lines are the episodes (batchFields(null) goes back to random fields)`);
      }
      try {
        fields = this.wasm.parseFields(this.fields.bytes, this.fields.file, base);
      } catch (err) {
        // Said in the status line (the Run button's click has no one else to tell).
        const why = err.message || String(err);
        this.status = { ...this.status, state: 'error', error: why };
        this.render();
        throw new Error(why);
      }
    }
    const config = this.wasm.validateBatchConfig({
      ...this.defaults,
      ...(opts.config || {}),
      seed: s,
      episodes: n,
      controllers: opts.controllers ?? this.controllers(),
    }, base);
    const prev = this.last;
    // The last finished run's results stay on screen if this one is
    // cancelled or fails: a Cancel must not cost the user what they had.
    if (this.status.state === 'done') this.previous = { summary: this.status.summary, config: this.status.config };
    this.status = {
      state: 'running', done: 0, total: n, workers: k, ms: null, config,
      summary: prev?.summary ?? null, error: null, scenario: prev?.name ?? null, stale: this.status.stale,
    };
    if (fields) Object.assign(this.status, { total: fields.length, fieldsFile: this.fields.file });
    this.render();
    const t0 = performance.now();
    try {
      /** @param {number} done */
      const progress = (done) => {
        this.status.done = done;
        this.renderProgress();
      };
      const running = fields ? this.pool.runFields(fields, k, progress, base) : this.pool.runAll(config, k, progress, base);
      this.renderProgress(); // "Starting k workers…" while they load
      const results = await running;
      /** @type {BatchSummary} */
      const summary = this.wasm.summarize(results, base);
      // The renderer's colour of each robot, as the scene and the legend
      // draw them, when the batch ran the scenario's own list.
      const colors = opts.controllers ? null : this.ctx.robotStyles().map((st) => st.color);
      this.last = { summary, config, name: base.name, key: batchKey(base), base, fields, file: this.fields?.file ?? null, results, colors };
      this.status = { ...this.status, state: 'done', done: this.status.total, ms: performance.now() - t0, summary, scenario: base.name, stale: false };
      this.checkStale();
      this.render();
      return summary;
    } catch (err) {
      const cancelled = err instanceof CancelledError;
      this.status = {
        ...this.status,
        state: cancelled ? 'cancelled' : 'error',
        ms: performance.now() - t0,
        error: cancelled ? null : (err.message || String(err)),
      };
      this.render();
      throw err;
    }
  }

  cancel() {
    return this.pool.cancel();
  }

  /** @returns {BatchState} */
  state() {
    return structuredClone({ ...this.status, fields: this.fields ? { file: this.fields.file, episodes: this.fields.fields.length } : null });
  }

  /** The episode picker and, per controller, the episodes it collided in
   *  (the first few), each a button that opens it. */
  renderEpisodes() {
    const el = this.el;
    const last = this.last;
    el.episode.disabled = el.open.disabled = !last;
    el.collided.replaceChildren();
    if (!last) return;
    el.episode.max = String(last.summary.episodes - 1);
    if (el.episode.value === '') el.episode.value = '0';
    const names = last.summary.controllers.map((c) => c.controller);
    const SHOW = 12;
    names.forEach((name, r) => {
      const hits = last.results.filter((e) => e.robots[r]?.collided).map((e) => e.index);
      const p = document.createElement('p');
      p.dataset.controller = name;
      p.append(hits.length ? `${name} collided in ${hits.length}: ` : `${name} collided in no episode.`);
      for (const k of hits.slice(0, SHOW)) {
        const b = document.createElement('button');
        b.type = 'button';
        b.textContent = String(k);
        b.dataset.episode = String(k);
        b.setAttribute('aria-label', `Open episode ${k}, where ${name} collided`);
        b.addEventListener('click', () => this.openEpisode(k));
        p.append(b);
      }
      if (hits.length > SHOW) p.append(` … and ${hits.length - SHOW} more`);
      el.collided.append(p);
    });
  }

  renderProgress() {
    const { done, total } = this.status;
    this.el.progress.max = Math.max(1, total);
    this.el.progress.value = done;
    if (this.status.state === 'running') {
      const on = `${this.status.workers} worker${this.status.workers === 1 ? '' : 's'}`;
      this.el.state.textContent = this.pool.starting ? `Starting ${on}… (Cancel stops them)` : `Running: ${done} / ${total} episodes on ${on}…`;
    }
  }

  render() {
    const st = this.status;
    const running = st.state === 'running';
    this.el.panel.dataset.state = st.state;
    this.el.state.dataset.state = st.state;
    this.el.run.disabled = running;
    this.el.cancel.disabled = !running;
    this.el.progress.max = Math.max(1, st.total);
    this.el.progress.value = st.state === 'done' ? st.total : st.done;
    const secs = st.ms === null ? '' : `${(st.ms / 1000).toFixed(2)} s`;
    const on = `${st.workers} worker${st.workers === 1 ? '' : 's'}`;
    const kept = this.last ? ' The previous results are still shown.' : '';
    this.el.state.textContent = {
      idle: 'Idle — set a seed and an episode count, then Run.',
      running: '',
      done: st.config && `Done: ${st.total} episodes (${st.fieldsFile ? `fields ${st.fieldsFile}` : `seed ${st.config.seed}`}) in ${secs} on ${on}.`,
      cancelled: `Cancelled after ${st.done} / ${st.total} episodes (${secs}).${kept}`,
      error: `Error: ${st.error}${kept}`,
    }[st.state];
    if (running) this.renderProgress();
    this.renderRan();
    this.renderEpisodes();
    this.renderTable(st.summary);
    drawHistogram(this.el.hist, this.shownSummary(), this.last?.colors);
  }

  /** The summary on screen: this run's, or after a cancel or an error the previous run's. */
  shownSummary() {
    const st = this.status;
    if (st.summary) return st.summary;
    return this.previous && (st.state === 'cancelled' || st.state === 'error') ? this.previous.summary : null;
  }

  /** The summary's pairs, one row each: the page's view of `fuzzynav batch`'s
   *  `pairs` (spec §13), computed by the core from the same episodes.
   * @param {BatchSummary | null} summary */
  renderPairs(summary) {
    const table = this.el.pairs;
    if (!table) return;
    const body = table.tBodies[0];
    body.replaceChildren();
    const pairs = summary?.pairs ?? [];
    table.closest('.table-wrap')?.toggleAttribute('hidden', pairs.length === 0);
    for (const p of pairs) {
      const tr = document.createElement('tr');
      tr.dataset.pair = `${p.a}|${p.b}`;
      const ci = p.tv_diff_ci95 ? ` [${num(p.tv_diff_ci95[0], 1)}, ${num(p.tv_diff_ci95[1], 1)}]` : '';
      const cells = [`${p.a} vs ${p.b}`, `${p.collided_only_a} / ${p.collided_only_b}`, pValue(p.mcnemar_p), `${num(p.tv_diff_mean, 1)}${ci}`];
      cells.forEach((text, i) => {
        const td = document.createElement(i === 0 ? 'th' : 'td');
        if (i === 0) td.scope = 'row';
        td.textContent = text;
        tr.append(td);
      });
      body.append(tr);
    }
  }

  /** @param {BatchSummary | null} summary */
  renderTable(summary) {
    const kept = !summary && this.previous && (this.status.state === 'cancelled' || this.status.state === 'error');
    if (kept) summary = this.previous.summary;
    const body = this.el.body;
    body.replaceChildren();
    this.el.legend.replaceChildren();
    this.renderPairs(summary);
    if (!summary) {
      const tr = document.createElement('tr');
      const td = document.createElement('td');
      td.colSpan = 7;
      td.className = 'batch-empty';
      td.textContent = this.status.state === 'running' ? 'Running…' : 'No results yet.';
      tr.append(td);
      body.append(tr);
      this.el.histNote.textContent = '';
      return;
    }
    /** @type {string[]} */
    const notes = [];
    summary.controllers.forEach((c, row) => {
      const color = this.last?.colors?.[row];
      const tr = document.createElement('tr');
      const cells = [
        c.controller,
        `${num(100 * c.success_rate, 1)} %`,
        `${c.reached} / ${c.episodes}`,
        String(c.collisions),
        String(c.timeouts),
        num(c.mean_path_length, 3),
        num(c.mean_omega_total_variation, 3),
      ];
      cells.forEach((text, i) => {
        const td = document.createElement(i === 0 ? 'th' : 'td');
        if (i === 0) {
          td.scope = 'row';
          td.className = `batch-ctl batch-ctl-${c.kind ?? c.controller}`;
          if (color) td.style.setProperty('--robot', color);
        }
        td.textContent = text;
        tr.append(td);
      });
      body.append(tr);
      const item = document.createElement('span');
      item.className = `batch-key batch-ctl-${c.kind ?? c.controller}`;
      item.textContent = c.controller;
      if (color) item.style.setProperty('--robot', color);
      this.el.legend.append(item);
      const hg = c.path_length_histogram;
      const top = hg.min + hg.counts.length * hg.bin_width;
      if (hg.below) notes.push(`${c.controller} ${hg.below} below ${hg.min} m`);
      if (hg.above) notes.push(`${c.controller} ${hg.above} beyond ${top} m`);
    });
    const off = notes.length ? ` Reached paths off the histogram's axis: ${notes.join(', ')}.` : '';
    const prev = kept ? `Shown: the previous run (seed ${this.previous.config.seed}, ${this.previous.config.episodes} episodes). ` : '';
    this.el.histNote.textContent = `${prev}Reached = the robot got to the goal by t_max, whether or not it touched an obstacle on the way; collisions count the episodes with any contact, reached or not. Mean obstacles per episode: ${num(summary.mean_obstacles, 2)}. Mean path and the histogram count reached episodes only; ω TV is over all episodes.${off}`;
  }
}

/** The p of an exact test, to three significant digits (small ones in e-notation). */
/** @param {number} p */
function pValue(p) {
  return p >= 0.001 ? p.toFixed(3) : p.toExponential(1);
}

/** Mounts the panel (main.js, through App.registerPanel) and adds its calls
 *  to the console API.
 * @param {PageContext} ctx */
export async function mount(ctx) {
  const pg = await playgroundReady();
  const panel = new BatchPanel(pg, await loadFullWasm(), ctx);
  panel.start();
  const api = {
    batch: (/** @type {BatchOptions} */ opts) => panel.run(opts),
    batchCancel: () => panel.cancel(),
    batchState: () => panel.state(),
    /** @param {string | null} text @param {string} [fileName] */
    batchFields: async (text, fileName = 'fields.jsonl') => (text === null ? panel.loadFields(null) : panel.loadFields(new TextEncoder().encode(String(text)), String(fileName))),
    batchEpisode: (/** @type {number} */ k) => panel.episode(k),
    batchOpenEpisode: (/** @type {number} */ k) => panel.openEpisode(k),
  };
  Object.assign(pg, api);
  window.fuzzynavBatch = api;
  document.body.dataset.batchReady = 'true';
}

