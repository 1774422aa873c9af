// @ts-check
// Batch panel (issue 4): a seeded Monte Carlo over random obstacle fields, run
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
//                                scenario (the base's name), stale}.
//       After a cancel or an error, `summary` is the previous run's (null if none).

import { ctlName } from '../controllers.js';
import { BatchPool, CancelledError, defaultWorkers } from './pool.js';
import { drawHistogram } from './histogram.js';
import { CONTROLLERS } from '../theme.js';
import { loadFullWasm, playgroundReady } from '../wasm-full.js';
import { fieldNote } from '../field-note.js';
import { clampNote, fieldName } from '../numbers.js';

const MAX_WORKERS = 64;
const $ = (id) => document.getElementById(id);

function clampInt(v, lo, hi, fallback) {
  const n = Math.floor(Number(v));
  if (!Number.isFinite(n)) return fallback;
  return Math.min(hi, Math.max(lo, n));
}

/** What a batch reads from its base scenario: everything but the obstacles
 *  (replaced by the random fields) and the name. */
export function batchKey(doc) {
  const { name: _n, obstacles: _o, ...rest } = doc;
  return JSON.stringify(rest);
}

function num(v, digits) {
  if (v === null || v === undefined) return '—';
  return Number.isFinite(v) ? v.toFixed(digits) : String(v);
}

class BatchPanel {
  /** `wasm`: the whole wasm module's bindings (batch functions are not in the
   *  lean first-frame module, see ../wasm-full.js).
   * @param {any} pg the console API (window.playground)
   * @param {Wasm} wasm
   */
  constructor(pg, wasm) {
    this.pg = pg;
    this.wasm = wasm;
    this.limits = this.wasm.batchLimits();
    this.defaults = this.wasm.defaultBatchConfig();
    this.pool = new BatchPool();
    this.status = { state: 'idle', done: 0, total: 0, workers: 0, ms: null, config: null, summary: null, error: null, scenario: null, stale: false };
    // The last completed run, kept on show through a cancel or an error.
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
      hist: $('batch-hist'),
      histNote: $('batch-hist-note'),
      pairs: /** @type {HTMLTableElement} */ ($('batch-pairs')),
      legend: $('batch-legend'),
      ran: $('batch-scenario'),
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
    for (const [input, lo, hi, def] of [
      [seed, 0, this.limits.max_seed, this.defaults.seed],
      [episodes, 1, this.limits.max_episodes, this.defaults.episodes],
      [workers, 1, MAX_WORKERS, defaultWorkers()],
    ]) {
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
      if (ev.key === 'Enter' && ev.target instanceof HTMLInputElement && !run.disabled) run.click();
    });
    // The scenario's controllers change through inputs, imports and presets:
    // refresh the note on any of those (cheap), and before every run.
    document.addEventListener('change', () => this.showControllers());
    this.el.panel.addEventListener('pointerenter', () => this.showControllers());
    // Every scenario change (edits, undo, presets, imports) goes through the store.
    this.pg._app.store.subscribe(() => this.checkStale());
    this.showControllers();
    new ResizeObserver(() => drawHistogram(this.el.hist, this.shownSummary())).observe(this.el.hist);
    this.render();
  }

  controllers() {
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
      el.textContent = `These results are stale: they ran on “${last.name}” (seed ${last.config.seed}), and the scenario has changed since. Run again to update them.`;
    } else {
      el.textContent = `These results ran on the scenario on screen, “${last.name}” (seed ${last.config.seed}, ${last.config.episodes} episodes).`;
    }
  }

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
    const config = this.wasm.validateBatchConfig({
      ...this.defaults,
      ...(opts.config || {}),
      seed: s,
      episodes: n,
      controllers: opts.controllers ?? this.controllers(),
    }, base);
    const prev = this.last;
    // The last finished run's results stay on screen if this one is
    // cancelled or fails (issue 14: cancelling wiped them).
    if (this.status.state === 'done') this.previous = { summary: this.status.summary, config: this.status.config };
    this.status = {
      state: 'running', done: 0, total: n, workers: k, ms: null, config,
      summary: prev?.summary ?? null, error: null, scenario: prev?.name ?? null, stale: this.status.stale,
    };
    this.render();
    const t0 = performance.now();
    try {
      const running = this.pool.runAll(config, k, (done) => {
        this.status.done = done;
        this.renderProgress();
      }, base);
      this.renderProgress(); // "Starting k workers…" while they load
      const results = await running;
      const summary = this.wasm.summarize(results, base);
      this.last = { summary, config, name: base.name, key: batchKey(base) };
      this.status = { ...this.status, state: 'done', done: n, ms: performance.now() - t0, summary, scenario: base.name, stale: false };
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

  state() {
    return structuredClone(this.status);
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
      done: st.config && `Done: ${st.total} episodes (seed ${st.config.seed}) in ${secs} on ${on}.`,
      cancelled: `Cancelled after ${st.done} / ${st.total} episodes (${secs}).${kept}`,
      error: `Error: ${st.error}${kept}`,
    }[st.state];
    if (running) this.renderProgress();
    this.renderRan();
    this.renderTable(st.summary);
    drawHistogram(this.el.hist, this.shownSummary());
  }

  /** The summary on screen: this run's, or after a cancel or an error the previous run's. */
  shownSummary() {
    const st = this.status;
    if (st.summary) return st.summary;
    return this.previous && (st.state === 'cancelled' || st.state === 'error') ? this.previous.summary : null;
  }

  /** The summary's pairs, one row each: the page's view of `fuzzynav batch`'s
   *  `pairs` (spec §13), computed by the core from the same episodes. */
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
    const notes = [];
    for (const c of summary.controllers) {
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
        }
        td.textContent = text;
        tr.append(td);
      });
      body.append(tr);
      const item = document.createElement('span');
      item.className = `batch-key batch-ctl-${c.kind ?? c.controller}`;
      item.textContent = c.controller;
      this.el.legend.append(item);
      const hg = c.path_length_histogram;
      const top = hg.min + hg.counts.length * hg.bin_width;
      if (hg.below) notes.push(`${c.controller} ${hg.below} below ${hg.min} m`);
      if (hg.above) notes.push(`${c.controller} ${hg.above} beyond ${top} m`);
    }
    const off = notes.length ? ` Reached paths off the histogram's axis: ${notes.join(', ')}.` : '';
    const prev = kept ? `Shown: the previous run (seed ${this.previous.config.seed}, ${this.previous.config.episodes} episodes). ` : '';
    this.el.histNote.textContent = `${prev}Reached = the robot got to the goal by t_max, whether or not it touched an obstacle on the way; collisions count the episodes with any contact, reached or not. Mean obstacles per episode: ${num(summary.mean_obstacles, 2)}. Mean path and the histogram count reached episodes only; ω TV is over all episodes.${off}`;
  }
}

/** The p of an exact test, to three significant digits (small ones in e-notation). */
function pValue(p) {
  return p >= 0.001 ? p.toFixed(3) : p.toExponential(1);
}

async function install() {
  const pg = await playgroundReady();
  const panel = new BatchPanel(pg, await loadFullWasm());
  panel.start();
  const api = {
    batch: (opts) => panel.run(opts),
    batchCancel: () => panel.cancel(),
    batchState: () => panel.state(),
  };
  Object.assign(pg, api);
  window.fuzzynavBatch = api;
  document.body.dataset.batchReady = 'true';
}

install().catch((err) => console.error('batch panel failed to start:', err));

