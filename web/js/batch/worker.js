// @ts-check
// One pool worker (a module worker). It instantiates the same wasm-bindgen
// glue and .wasm that Trunk emitted for the page — the main thread sends their
// (hashed) URLs in the 'init' message, read from js/main.js's data attributes —
// then answers jobs: `{type: 'call', job, fn, args}` calls the wasm export
// `fn(...args)` and posts its plain result back. It keeps no state between
// jobs except the module, so any worker can run any job: a batch episode
// depends on (base scenario, config, i) alone, a tune evaluation on its
// candidate and episodes alone.

/** The module's bindings once 'init' has loaded them, called by the name a
 *  job message gives (checked against CALLABLE); their arguments and results
 *  are whatever the message carries, structured-cloned, hence `any`.
 *  @type {Record<string, (...args: any[]) => unknown> | null} */
let wasm = null;

/** The exports a job may call: pure functions of their arguments. */
const CALLABLE = new Set(['runEpisodes', 'runFieldEpisodes', 'evaluateJob']);

self.onmessage = async (ev) => {
  const m = ev.data;
  try {
    if (m.type === 'init') {
      const bindings = await import(m.bindings);
      await bindings.default({ module_or_path: m.wasm });
      wasm = bindings;
      self.postMessage({ type: 'ready' });
    } else if (m.type === 'call') {
      if (!wasm) throw new Error('worker used before init');
      if (!CALLABLE.has(m.fn) || typeof wasm[m.fn] !== 'function') throw new Error(`worker: unknown job function ${JSON.stringify(m.fn)}`);
      const result = wasm[m.fn](...(m.args || []));
      self.postMessage({ type: 'done', job: m.job, result });
    }
  } catch (err) {
    self.postMessage({ type: 'error', job: m && m.job, message: (err && err.message) || String(err) });
  }
};
