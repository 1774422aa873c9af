// @ts-check
// The whole wasm module, for what loads after the first frame.
//
// The page boots on a lean module: the façade (crates/fuzzynav-web) built
// without its `lazy` feature, i.e. without batch mode and the other functions
// the first frame does not need (scripts/post-build.mjs builds it and names
// the whole module on the boot script as data-full-bindings/data-full-wasm).
// Panels loaded later and their workers use the whole module from here. Both
// are the same Rust code built with the same profile, so a function present
// in both behaves identically. In a build without the lean module (e.g.
// FUZZYNAV_LEAN=0) the boot module is the whole one and is used as such.

/** URLs of the whole module's wasm-bindgen glue and .wasm, absolute. */
export function fullWasmUrls(doc = document) {
  const el = doc.getElementById('fz-boot');
  const d = el ? el.dataset : {};
  const bindings = d.fullBindings || d.bindings;
  const wasm = d.fullWasm || d.wasm;
  if (!bindings || !wasm) throw new Error('cannot find the wasm bindings (the page was not built by Trunk)');
  return { bindings: new URL(bindings, doc.baseURI).href, wasm: new URL(wasm, doc.baseURI).href };
}

/** The whole module, loading or loaded. @type {Promise<Wasm> | null} */
let loading = null;

/** The whole module's bindings on this thread, initialised once; the boot
 *  module itself when the build has no separate lean one. */
export function loadFullWasm() {
  loading ??= (async () => {
    const el = document.getElementById('fz-boot');
    if (!el?.dataset.fullBindings && window.wasmBindings) return window.wasmBindings;
    const { bindings, wasm } = fullWasmUrls();
    const m = await import(bindings);
    await m.default({ module_or_path: wasm });
    // The console API's `playground.wasm` then offers every façade function:
    // the lean module's (which the app's Sim lives in) and the rest from here.
    const pg = window.playground;
    if (pg && pg.wasm) pg.wasm = Object.freeze(Object.assign(Object.create(null), m, pg.wasm));
    return m;
  })();
  return loading;
}

/** The console API (window.playground) once the page is running: what a
 *  panel loaded later installs itself into. */
export async function playgroundReady() {
  let pg = window.playground;
  if (!pg || !pg.ready) {
    await new Promise((resolve) => addEventListener('TrunkApplicationStarted', resolve, { once: true }));
    pg = window.playground;
  }
  await pg.ready;
  return pg;
}
