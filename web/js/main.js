// @ts-check
// Boot: load the wasm bindings Trunk built (their hashed names are on this
// script's data attributes, see Trunk.toml's pattern_script), start the app and
// publish window.playground. No inline script is needed, so the page's CSP can
// forbid them.
//
// Which wasm module the page boots on is chosen here (boot/first-frame.js):
// an unedited preset with no link starts on the first-frame module and moves
// to the lean one right after its first frame; any other start on the lean
// (or, for a general controller, the whole) module.
//
// Start-up order, for the first frame's sake: the wasm is fetched and compiled
// (WebAssembly.compileStreaming) first, while the bindings and the app's
// modules are imported in parallel, instead of after the whole static import
// graph has been evaluated. The batch panel (web/js/batch/*) is not needed for
// the first frame: it is imported once the page is idle after it (or at once
// if the Batch section scrolls into view or is interacted with first).

import { installFailureHandlers, showFailure } from './shared/errors.js';
import { useControllers } from './shared/theme.js';
import { firstFrameStart, confirmStart, Gate, afterNextFrame } from './boot/first-frame.js';

installFailureHandlers();

/** Settles `ready` with the console API once the page runs. @type {(api: unknown) => void} */
let resolveReady;
/** @type {(err: unknown) => void} */
let rejectReady;
const ready = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });
ready.catch(() => { /* reported by the banner */ });
window.playground = { ready };

/** Fetches and compiles the wasm at `wasmUrl`, streaming where it can.
 * @param {string} wasmUrl
 * @returns {Promise<WebAssembly.Module>} */
function compileWasm(wasmUrl) {
  const response = fetch(wasmUrl);
  if (typeof WebAssembly.compileStreaming === 'function') {
    // A server that does not send application/wasm makes compileStreaming
    // fail; fall back to compiling the bytes.
    return WebAssembly.compileStreaming(response)
      .catch(() => fetch(wasmUrl).then((r) => r.arrayBuffer()).then((b) => WebAssembly.compile(b)));
  }
  return response.then((r) => r.arrayBuffer()).then((b) => WebAssembly.compile(b));
}

/** The batch and tune panels' modules, loading or loaded. @type {Promise<unknown[]> | null} */
let batchLoading = null;
/** Loads the batch and tune panels and mounts them with the page's context
 *  (App.registerPanel), once.
 * @param {App} app */
function loadBatch(app) {
  const mount = (/** @type {Promise<{mount: (ctx: PageContext) => Promise<void>}>} */ module, /** @type {string} */ name) =>
    module.then((m) => app.registerPanel(m.mount)).catch((err) => console.error(`${name} panel failed to load:`, err));
  batchLoading ??= Promise.all([
    mount(import('./batch/panel.js'), 'batch'),
    mount(import('./tune/panel.js'), 'tune'),
  ]);
  return batchLoading;
}

/** @param {App} app */
function scheduleBatch(app) {
  const load = () => loadBatch(app);
  const panel = document.getElementById('batch-panel');
  const idle = window.requestIdleCallback
    ? (/** @type {() => void} */ f) => requestIdleCallback(f, { timeout: 1000 })
    : (/** @type {() => void} */ f) => setTimeout(f, 200);
  // After the first frame has been painted, when the page is idle.
  requestAnimationFrame(() => setTimeout(() => idle(load), 0));
  for (const el of [panel, document.getElementById('tune-panel')]) {
    if (!el) continue;
    for (const type of ['pointerenter', 'focusin']) el.addEventListener(type, load, { once: true });
  }
  if (panel) {
    if (window.IntersectionObserver) {
      const io = new IntersectionObserver((entries) => {
        if (entries.some((e) => e.isIntersecting)) { io.disconnect(); load(); }
      });
      io.observe(panel);
    }
  }
}

/** Loads a wasm module's bindings and initialises them with its compiled
 *  .wasm (started by the caller, so that it compiles meanwhile).
 * @param {string} bindingsUrl
 * @param {Promise<WebAssembly.Module>} compiled */
async function instantiate(bindingsUrl, compiled) {
  const bindings = await import(bindingsUrl);
  const instance = await bindings.default({ module_or_path: await compiled });
  return { bindings, instance };
}

async function boot() {
  const el = document.getElementById('fz-boot');
  if (!el || !el.dataset.bindings) throw new Error('the page was not built by Trunk (no wasm bindings found)');
  const url = (/** @type {string} */ u) => new URL(u, document.baseURI).href;
  // Which module the first frame needs (boot/first-frame.js): the
  // first-frame one for an unedited preset with no link, else the lean one.
  const start = el.dataset.firstBindings ? firstFrameStart() : null;
  // Installed before the app binds any listener: what a user does before
  // the lean module runs the page waits for it.
  const gate = start ? new Gate() : null;
  const leanUrls = { bindings: url(el.dataset.bindings), wasm: url(el.dataset.wasm) };
  const bootUrls = start ? { bindings: url(el.dataset.firstBindings), wasm: url(el.dataset.firstWasm) } : leanUrls;
  const compiled = compileWasm(bootUrls.wasm);
  compiled.catch(() => { /* awaited below */ });
  const appModule = import('./app.js');
  appModule.catch(() => { /* awaited below */ });
  // The lesson and file modules are installed once the page can be edited:
  // on the first-frame module's boot that is after the swap, so they are
  // fetched after the first frame too (with the lean module), not before.
  const later = () => {
    const lesson = import('./lesson/index.js');
    const files = import('./controls/files.js');
    lesson.catch(() => { /* awaited below */ });
    files.catch(() => { /* awaited below */ });
    return { lesson, files };
  };
  let modules = start ? null : later();
  let { bindings, instance } = await instantiate(bootUrls.bindings, compiled);
  let init = start ? confirmStart(bindings, start) : null;
  if (start && !init) {
    // The saved scenario is not the preset it was noted as: boot as before.
    gate.open();
    ({ bindings, instance } = await instantiate(leanUrls.bindings, compileWasm(leanUrls.wasm)));
  }
  window.wasmBindings = bindings;
  // The core's controller kinds and their colours, before any panel reads them.
  useControllers(bindings.controllers());
  const { App } = await appModule;
  const app = new App(bindings);
  // A saved or linked scenario with a general fuzzy controller starts on
  // the whole module (App.useWholeModule); any other on the lean one, or
  // on the first-frame one as above.
  if (init) app.startWith(init);
  else await app.start();
  // figureSvg (spec §15): figure-export.js is in app.js's graph, so this is at hand.
  const api = { ...app.api(), ...(await import('./plots/figure-export.js')).figuresApi(app) };
  Object.assign(window.playground, init ? gate.hold(api) : api);
  // The app has rendered its first frame's state and asked for the frame:
  // body[data-ready] marks that (the bench's first_frame_ms is the end of
  // the next animation frame). The console API is complete, and
  // playground.ready resolves, once the lean module runs the page and the
  // lesson and file modules are in.
  document.body.dataset.ready = 'true';
  if (init) {
    // Right after the first frame: the lean module, then the swap, then
    // what the gate held.
    await afterNextFrame();
    const leanWasm = compileWasm(leanUrls.wasm);
    modules = later();
    const lean = await instantiate(leanUrls.bindings, leanWasm);
    app.swapToLean(lean.bindings);
    window.wasmBindings = lean.bindings;
    instance = lean.instance;
    window.playground.wasm = lean.bindings;
    gate.open();
  }
  modules ??= later();
  // Lesson mode is optional: the playground runs without it.
  try {
    (await modules.lesson).installLesson(app, window.playground);
  } catch (err) {
    console.error('lesson mode failed to load:', err);
  }
  // Controller files (.fis/.fll): a small module of its own (web/js/controls/files.js).
  const { ControllerFiles } = await modules.files;
  Object.assign(window.playground, new ControllerFiles(app).api());
  dispatchEvent(new CustomEvent('TrunkApplicationStarted', { detail: { wasm: instance } }));
  resolveReady(window.playground);
  scheduleBatch(app);
}

boot().catch((err) => {
  showFailure(err, 'The playground could not start');
  rejectReady(err);
});
