// @ts-check
// A classic script in <head> (scripts/post-build.mjs puts it there, with
// the two modules' file names on its data attributes): it starts fetching
// the wasm module the first frame will need while the document is still
// being parsed, as Trunk's static preload links did when there was one
// module to boot on. main.js only runs once the document is parsed, and a
// static preload of either module would be fetched for nothing whenever
// the other one is chosen.
//
// The choice is boot/first-frame.js's `firstFrameStart` (no URL hash, and
// nothing saved or a saved scenario noted as an unedited preset), read
// here without importing it, since a module script would run too late.
// It is only a hint: main.js decides with `firstFrameStart` itself, and if
// the two ever disagreed the preloaded file would merely go unused.
(() => {
  const me = /** @type {HTMLScriptElement | null} */ (document.currentScript);
  const d = me ? me.dataset : /** @type {DOMStringMap} */ ({});
  if (!d.firstWasm || !d.leanWasm) return;
  // persist.js's STORAGE_KEY and PRESET_KEY; a storage that cannot be read
  // holds nothing, as readStorage has it.
  const read = (/** @type {string} */ key) => {
    try {
      return localStorage.getItem(key);
    } catch {
      return null;
    }
  };
  const first = location.hash.replace(/^#/, '') === ''
    && (read('fuzzynav.scenario.v1') === null || !!read('fuzzynav.scenario.preset'));
  const add = (/** @type {string} */ rel, /** @type {string} */ href, /** @type {Partial<HTMLLinkElement>} */ more) => {
    const link = document.createElement('link');
    link.rel = rel;
    link.href = href;
    link.crossOrigin = 'anonymous';
    Object.assign(link, more);
    document.head.append(link);
  };
  add('preload', first ? d.firstWasm : d.leanWasm, { as: 'fetch', type: 'application/wasm' });
  add('modulepreload', first ? d.firstBindings : d.leanBindings, {});
})();
