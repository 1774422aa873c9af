// @ts-check
// A pool of wasm workers (web/js/batch/worker.js) and the dispatcher that
// shares a list of jobs among them. A job is `{fn, args}`, a call of one wasm
// export; the batch panel and the tune panel both use it.
//
// The batch is cut into contiguous index ranges ("chunks") handed out one at
// a time to whichever worker is idle, so a slow chunk does not hold the others
// back. Results are stored by chunk and concatenated in index order; the
// caller reduces them with the wasm `summarize` (the core's
// Summary::from_results, which sorts by index anyway), so the summary does not
// depend on the number of workers or on which worker ran what.
//
// Cancel terminates the workers at once (a chunk cannot be interrupted from
// outside, and termination is what makes Cancel immediate); the next run
// starts a fresh pool.

import { fullWasmUrls } from '../wasm-full.js';

/**
 * One episode's outcome, as the wasm `runEpisodes` and `runFieldEpisodes`
 * return them (the core's batch::EpisodeResult).
 * @typedef {object} EpisodeResult
 * @property {number} index the episode's index
 * @property {number} obstacles obstacles in its scene
 * @property {import('../lesson/placeholders.js').RobotMetrics[]} robots one per controller, in the configuration's order
 */

/**
 * A job for a pool worker: the wasm export `fn` called with `args`. The
 * arguments, and the answer, are whatever that export takes and gives,
 * structured-cloned through a message: any.
 * @typedef {{fn: string, args: any[]}} PoolJob
 */

/** Where the whole module's wasm-bindgen glue and .wasm are: the hashed
 *  names on js/main.js's <script id="fz-boot"> (Trunk.toml's pattern_script;
 *  data-full-* once scripts/post-build.mjs has added a lean first-frame
 *  module, see ../wasm-full.js), made absolute against the document. */
export function wasmUrls(doc = document) {
  const el = doc.getElementById('fz-boot');
  if (el && el.dataset.bindings && el.dataset.wasm) {
    // Workers run batch functions, which only the whole module has.
    return fullWasmUrls(doc);
  }
  // Fallback: the preload links Trunk injects for the same two files.
  const js = /** @type {HTMLLinkElement} */ (doc.querySelector('link[rel="modulepreload"][href$=".js"]'));
  const wasm = /** @type {HTMLLinkElement} */ (doc.querySelector('link[rel="preload"][href$=".wasm"]'));
  if (js && wasm) return { bindings: js.href, wasm: wasm.href };
  throw new Error('cannot find the wasm bindings (the page was not built by Trunk)');
}

/** Default pool size: one worker per logical core, at least 1. */
export function defaultWorkers() {
  return Math.max(1, Math.floor(Number(navigator.hardwareConcurrency) || 1));
}

/** Episodes per chunk: small enough for smooth progress and load balance
 *  (about 12 chunks per worker), large enough that messaging stays cheap. */
/** @param {number} episodes @param {number} workers */
export function chunkSize(episodes, workers) {
  return Math.max(1, Math.min(50, Math.ceil(episodes / (workers * 12))));
}

export class CancelledError extends Error {
  constructor(what = 'batch') {
    super(`${what} cancelled`);
    this.name = 'CancelledError';
  }
}

/**
 * Cuts episodes 0..total into contiguous [start, count] ranges of `size`
 * (the last one shorter).
 * @param {number} total
 * @param {number} size
 * @returns {[number, number][]}
 */
export function ranges(total, size) {
  /** @type {[number, number][]} */
  const out = [];
  for (let s = 0; s < total; s += size) out.push([s, Math.min(size, total - s)]);
  return out;
}

/** Cuts episodes 0..total into the batch's chunks (`chunkSize`).
 * @param {number} total
 * @param {number} workers */
export function chunks(total, workers) {
  return ranges(total, chunkSize(total, workers));
}

/**
 * A pool of module workers, each holding the page's wasm module. A job is
 * `{fn, args}`: the worker calls the wasm export `fn(...args)` and posts its
 * (structured-cloned) return value back. Batch (`runEpisodes`) and tune share
 * the pool this way; the results of a `map` come back in job order, whatever
 * worker ran which job, so callers that reduce them in order get the same
 * answer for any pool size.
 */
export class WorkerPool {
  constructor(name = 'fuzzynav-pool') {
    this.name = name;
    /** @type {Worker[]} */
    this.workers = [];
    /** The map in progress, if any: `reject` ends it with CancelledError.
     *  @type {{reject: (err: Error) => void, what: string} | null} */
    this.run = null;
    /** The workers' start-up in progress, if any: `abort` rejects it.
     *  @type {{abort: (err: Error) => void, promise: Promise<void>} | null} */
    this.starting = null;
  }

  get size() { return this.workers.length; }

  get busy() { return this.run !== null; }

  /** Starts `n` workers (reusing the pool if it already has that size).
   *  Rejects with CancelledError if the pool is terminated before they are
   *  all ready (Cancel during start-up): a terminated worker never answers,
   *  so without this the start would wait forever.
   * @param {number} n */
  async ensure(n) {
    if (this.workers.length === n && !this.starting) return;
    if (this.workers.length === n && this.starting) return this.starting.promise;
    this.terminate();
    const urls = wasmUrls();
    // Against the document, not this module: the batch and tune panels both
    // import this file, so the bundler puts it in a shared chunk elsewhere,
    // while the worker stays at js/batch/worker.js (scripts/post-build.mjs).
    const url = new URL('js/batch/worker.js', document.baseURI);
    const starting = [];
    for (let i = 0; i < n; i++) {
      const w = new Worker(url, { type: 'module', name: `${this.name}-${i}` });
      this.workers.push(w);
      starting.push(new Promise(/** @param {(value?: void) => void} resolve */ (resolve, reject) => {
        w.onmessage = (ev) => {
          if (ev.data.type === 'ready') resolve();
          else reject(new Error(ev.data.message || 'worker failed to start'));
        };
        w.onerror = (ev) => reject(new Error(ev.message || 'worker failed to load'));
      }));
      w.postMessage({ type: 'init', ...urls });
    }
    /** @type {(err: Error) => void} */
    let abort = () => {};
    const aborted = new Promise((_, reject) => { abort = reject; });
    /** @type {{abort: (err: Error) => void, promise: Promise<void>}} */
    const start = { abort, promise: null };
    start.promise = Promise.race([Promise.all(starting), aborted]).then(/** @returns {void} */ () => undefined);
    this.starting = start;
    try {
      await start.promise;
    } finally {
      if (this.starting === start) this.starting = null;
    }
  }

  terminate() {
    for (const w of this.workers) w.terminate();
    this.workers = [];
    const start = this.starting;
    this.starting = null;
    start?.abort(new CancelledError('start-up'));
  }

  /** Cancels the map in progress, if any: its promise rejects with
   *  CancelledError. The workers are terminated (a job cannot be interrupted
   *  from outside); the next map starts fresh ones. */
  cancel() {
    if (!this.run) return false;
    const r = this.run;
    this.run = null;
    this.terminate();
    r.reject(new CancelledError(r.what));
    return true;
  }

  /**
   * Runs `jobs` (each `{fn, args}`) on `n` workers, handing the next job to
   * whichever worker is idle. `onProgress(finished, total, result, index)` is
   * called after every job. Resolves to the results in job order.
   * @param {PoolJob[]} jobs
   * @param {number} n
   * @param {(finished: number, total: number, result: any, index: number) => void} [onProgress]
   * @param {{what?: string}} [options]
   * @returns {Promise<any[]>}
   */
  map(jobs, n, onProgress = () => {}, { what = 'batch' } = {}) {
    if (this.run) return Promise.reject(new Error(`a ${this.run.what} is already running`));
    const results = new Array(jobs.length);
    /** @type {(results: any[]) => void} */
    let resolve;
    /** @type {(err: Error) => void} */
    let reject;
    // The promise handed back at once, so that a cancel during the workers'
    // start-up rejects a promise the caller already awaits (a rejection
    // nobody listens to would show the failure banner).
    const promise = new Promise((res, rej) => { resolve = res; reject = rej; });
    const run = { reject, what };
    this.run = run;
    /** @param {Error} err */
    const fail = (err) => {
      if (this.run !== run) return;
      this.run = null;
      this.terminate();
      reject(err);
    };
    const dispatch = () => {
      if (this.run !== run) return; // cancelled while starting: already rejected
      if (jobs.length === 0) { this.run = null; resolve(results); return; }
      let next = 0, finished = 0;
      /** @param {Worker} w */
      const feed = (w) => {
        if (next >= jobs.length) return;
        const job = next++;
        w.postMessage({ type: 'call', job, fn: jobs[job].fn, args: jobs[job].args });
      };
      for (const w of this.workers) {
        w.onerror = (ev) => fail(new Error(ev.message || 'a worker failed'));
        /** @param {MessageEvent} ev a worker's answer: {type: 'done', job, result} or {type: 'error', message} */
        w.onmessage = (ev) => {
          if (this.run !== run) return;
          const m = ev.data;
          if (m.type === 'error') return fail(new Error(m.message));
          results[m.job] = m.result;
          finished++;
          onProgress(finished, jobs.length, m.result, m.job);
          if (finished === jobs.length) {
            this.run = null;
            resolve(results);
          } else {
            feed(w);
          }
        };
        feed(w);
      }
    };
    let starting;
    try {
      starting = this.ensure(n);
    } catch (err) {
      fail(err);
      return promise;
    }
    // A start-up aborted by cancel() has already rejected `promise` with the
    // run's own CancelledError; any other start-up failure fails the run.
    starting.then(dispatch, (err) => fail(err));
    return promise;
  }

  /**
   * Runs batch episodes 0..config.episodes of the base scenario `base` on `n`
   * workers (`runEpisodes` on contiguous ranges). `onProgress(done, total)`
   * counts episodes. Resolves to every episode's result in index order.
   * @param {import('./panel.js').BatchConfig} config the batch configuration (wasm `validateBatchConfig`)
   * @param {number} n
   * @param {(done: number, total: number) => void} [onProgress]
   * @param {Scenario} [base]
   * @returns {Promise<EpisodeResult[]>}
   */
  async runAll(config, n, onProgress = () => {}, base = undefined) {
    const total = config.episodes;
    const ranges = chunks(total, n);
    let done = 0;
    const parts = await this.map(
      ranges.map(([start, count]) => ({ fn: 'runEpisodes', args: [config, start, count, base] })),
      n,
      (_f, _t, result) => { done += result.length; onProgress(done, total); },
    );
    return parts.flat();
  }

  /**
   * Runs the user's fields (wasm `parseFields`' answer; episode i is field
   * i) on the base scenario `base` on `n` workers, each job one contiguous
   * slice (`runFieldEpisodes`), cut as `runAll` cuts random episodes.
   * Resolves to every episode's result in index order.
   * @param {import('./panel.js').Fields} fields
   * @param {number} n
   * @param {(done: number, total: number) => void} onProgress
   * @param {Scenario} base
   * @returns {Promise<EpisodeResult[]>}
   */
  async runFields(fields, n, onProgress, base) {
    const total = fields.length;
    let done = 0;
    const parts = await this.map(
      chunks(total, n).map(([start, count]) => ({ fn: 'runFieldEpisodes', args: [fields.slice(start, start + count), start, base] })),
      n,
      (_f, _t, result) => { done += result.length; onProgress(done, total); },
    );
    return parts.flat();
  }
}

/** The batch panel's name for the pool (kept for existing imports). */
export const BatchPool = WorkerPool;
