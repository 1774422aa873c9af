// @ts-check
// The page's one scenario store: the document every component shows, its
// version, and who wants to hear of a change.
//
// Before it, App owned the document and a version counter, every component
// read both off the App it was handed, and the panels loaded later heard of
// changes through a DOM event. Now the store owns them: App puts each new
// document in (`set`, always the validator's normalised form, from
// `Sim.scenario()`) and publishes once its own bookkeeping is done
// (`publish`, from App.afterDocChange); components read `doc` and `version`
// and subscribe. The store validates nothing itself: every document reaches
// it through the wasm `Sim`, which already did.

/** @typedef {(doc: Scenario) => void} DocListener */

export class DocStore {
  constructor() {
    /** The scenario shown and edited; replaced, never mutated. @type {Scenario} */
    this.doc = null;
    /** Bumped by every `publish`, so caches can key on it. */
    this.version = 0;
    /** @type {Set<DocListener>} */
    this.listeners = new Set();
  }

  /** Puts a new document in, without telling anyone yet (see `publish`).
   * @param {Scenario} doc */
  set(doc) {
    this.doc = doc;
  }

  /** The document changed: bump the version and tell every subscriber, in
   *  the order they subscribed. A listener that throws is reported and does
   *  not stop the others. */
  publish() {
    this.version += 1;
    for (const f of [...this.listeners]) {
      try {
        f(this.doc);
      } catch (err) {
        console.error('a scenario listener failed:', err);
      }
    }
  }

  /** Calls `f(doc)` after every change; returns the function that stops it.
   * @param {DocListener} f
   * @returns {() => void} */
  subscribe(f) {
    this.listeners.add(f);
    return () => { this.listeners.delete(f); };
  }
}
