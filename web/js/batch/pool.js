// A pool of batch workers (web/js/batch/worker.js) and the dispatcher that
// shares one batch among them.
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
  const js = doc.querySelector('link[rel="modulepreload"][href$=".js"]');
  const wasm = doc.querySelector('link[rel="preload"][href$=".wasm"]');
  if (js && wasm) return { bindings: js.href, wasm: wasm.href };
  throw new Error('cannot find the wasm bindings (the page was not built by Trunk)');
}

/** Default pool size: one worker per logical core, at least 1. */
export function defaultWorkers() {
  return Math.max(1, Math.floor(Number(navigator.hardwareConcurrency) || 1));
}

/** Episodes per chunk: small enough for smooth progress and load balance
 *  (about 12 chunks per worker), large enough that messaging stays cheap. */
export function chunkSize(episodes, workers) {
  return Math.max(1, Math.min(50, Math.ceil(episodes / (workers * 12))));
}

export class CancelledError extends Error {
  constructor() {
    super('batch cancelled');
    this.name = 'CancelledError';
  }
}

export class BatchPool {
  constructor() {
    this.workers = [];
    this.run = null;
  }

  get size() { return this.workers.length; }

  /** Starts `n` workers (reusing the pool if it already has that size). */
  async ensure(n) {
    if (this.workers.length === n) return;
    this.terminate();
    const urls = wasmUrls();
    const url = new URL('./worker.js', import.meta.url);
    const starting = [];
    for (let i = 0; i < n; i++) {
      const w = new Worker(url, { type: 'module', name: `fuzzynav-batch-${i}` });
      this.workers.push(w);
      starting.push(new Promise((resolve, reject) => {
        w.onmessage = (ev) => {
          if (ev.data.type === 'ready') resolve();
          else reject(new Error(ev.data.message || 'worker failed to start'));
        };
        w.onerror = (ev) => reject(new Error(ev.message || 'worker failed to load'));
      }));
      w.postMessage({ type: 'init', ...urls });
    }
    await Promise.all(starting);
  }

  terminate() {
    for (const w of this.workers) w.terminate();
    this.workers = [];
  }

  /** Cancels the run in progress, if any: its promise rejects with CancelledError. */
  cancel() {
    if (!this.run) return false;
    const r = this.run;
    this.run = null;
    this.terminate();
    r.reject(new CancelledError());
    return true;
  }

  /**
   * Runs episodes 0..config.episodes on `n` workers. `onProgress(done, total)`
   * is called after every chunk. Resolves to every episode's result in index
   * order.
   */
  async runAll(config, n, onProgress = () => {}) {
    if (this.run) throw new Error('a batch is already running');
    const total = config.episodes;
    const size = chunkSize(total, n);
    const chunks = [];
    for (let s = 0; s < total; s += size) chunks.push([s, Math.min(size, total - s)]);
    const parts = new Array(chunks.length);
    let resolve, reject;
    const promise = new Promise((res, rej) => { resolve = res; reject = rej; });
    const run = { reject };
    this.run = run;
    try {
      await this.ensure(n);
    } catch (err) {
      if (this.run === run) { this.run = null; this.terminate(); reject(err); }
      return promise;
    }
    if (this.run !== run) return promise; // cancelled while starting
    let next = 0, finished = 0, done = 0;
    const fail = (err) => {
      if (this.run !== run) return;
      this.run = null;
      this.terminate();
      reject(err);
    };
    const feed = (w) => {
      if (next >= chunks.length) return;
      const job = next++;
      const [start, count] = chunks[job];
      w.postMessage({ type: 'run', job, config, start, count });
    };
    for (const w of this.workers) {
      w.onerror = (ev) => fail(new Error(ev.message || 'a batch worker failed'));
      w.onmessage = (ev) => {
        if (this.run !== run) return;
        const m = ev.data;
        if (m.type === 'error') return fail(new Error(m.message));
        parts[m.job] = m.results;
        finished++;
        done += m.results.length;
        onProgress(done, total);
        if (finished === chunks.length) {
          this.run = null;
          resolve(parts.flat());
        } else {
          feed(w);
        }
      };
      feed(w);
    }
    return promise;
  }
}
