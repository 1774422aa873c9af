// @ts-check
// The page's one store: the scenario document every component shows, its
// version, and the view state (what is playing, what is selected and shown,
// which preset the page came from, what it last saved), with one way to
// change them (`update`) and one way to hear of a change (`subscribe`).
//
// Why one store: the page's modules used to talk through App's fields,
// written from outside (the lesson swapped `app.doc`, set `app.ownHash`),
// through monkey-patched hooks and a global `change` listener, and the
// defects were at those seams (undo crossing the lesson, a stale status).
// Now a module that changes the view says so to the store, and a module
// that shows it subscribes to the slice it shows; the DOM controls (the
// speed menu, the overlay boxes) follow the store rather than being set
// by whoever changed the value.
//
// The store validates nothing itself: every document reaches it through the
// wasm `Sim`, which already did (always the validator's normalised form).
// App keeps a document change and its own bookkeeping together in one
// `batch`, so that subscribers hear of the new document only once App's
// state (the run, its histories, the frame) follows it.

/**
 * What a selection in the scene is: the start, the goal or obstacle `index`.
 * @typedef {{kind: 'start' | 'goal' | 'obstacle', index?: number}} Selection
 */

/**
 * A curve drawn over the fuzzy editor's control curve by a panel loaded
 * later (the tuner's preview, tune/preview.js): it is called with the plot's
 * context, the plot frame and the plot rectangle after the editor has drawn.
 * @typedef {(ctx: CanvasRenderingContext2D, frame: import('../fuzzy/plot-frame.js').PlotFrame, rect: {l: number, t: number, r: number, b: number}) => void} CurveOverlay
 */

/**
 * The view slice.
 * @typedef {object} View
 * @property {boolean} playing whether the run is playing
 * @property {number} speed simulated seconds per wall-clock second
 * @property {number} explain the robot whose planner is drawn and explained (index into doc.controllers)
 * @property {Selection | null} selection what is selected in the scene
 * @property {{planner: boolean, inflated: boolean, curve: CurveOverlay | null}} overlays
 *   what is drawn over the scene (the planner's overlay, the inflated radii) and over the control curve
 * @property {string} preset the preset the page last loaded (what Reset to preset loads)
 * @property {string} ownHash the URL hash the page itself last wrote
 * @property {boolean} persistSuspended set while a lesson shows its own scenes: nothing is saved
 */

/**
 * The whole state.
 * @typedef {object} State
 * @property {Scenario | null} doc the scenario shown and edited; replaced, never mutated
 * @property {number} version bumped by every `publish`, so caches can key on it
 * @property {View} view
 */

/**
 * What `update` may change: a new document, and any fields of the view.
 * @typedef {{doc?: Scenario, view?: Partial<View>}} Change
 */

/**
 * @template T
 * @typedef {{select: (state: State) => T, fn: (value: T, previous: T) => void, last: T}} Subscription
 */

/** The view a page starts with.
 * @param {string} preset
 * @returns {View} */
export function initialView(preset) {
  return {
    playing: false,
    speed: 4,
    explain: 0,
    selection: null,
    overlays: { planner: true, inflated: true, curve: null },
    preset,
    ownHash: '',
    persistSuspended: false,
  };
}

export class PageStore {
  /** @param {View} view */
  constructor(view) {
    /** @type {State} */
    this.state = { doc: null, version: 0, view };
    /** @type {Set<Subscription<any>>} */
    this.subscriptions = new Set();
    /** How deep `batch` calls are nested; subscribers hear at depth 0. */
    this.depth = 0;
  }

  /** The scenario (the validator's normalised form); replaced, never mutated. */
  get doc() { return this.state.doc; }

  /** Bumped by every `publish`. */
  get version() { return this.state.version; }

  /** The view slice (read-only: change it through `update`). */
  get view() { return this.state.view; }

  /** Changes the state: `fn` is handed the current state and returns what
   *  changes (a new `doc`, some fields of `view`); the view is replaced by a
   *  copy with those fields, so a subscriber's previous value stays as it
   *  was. Subscribers whose slice changed are told at once, or at the end of
   *  the enclosing `batch`.
   * @param {(state: State) => Change} fn */
  update(fn) {
    const change = fn(this.state);
    if (!change) return;
    const next = { ...this.state };
    if ('doc' in change) next.doc = change.doc;
    if (change.view) {
      for (const key of Object.keys(change.view)) {
        if (!(key in next.view)) throw new Error(`store: the view has no field “${key}”`);
      }
      next.view = { ...next.view, ...change.view };
    }
    this.state = next;
    this.notify();
  }

  /** Convenience for `update(() => ({ view }))`.
   * @param {Partial<View>} view */
  setView(view) {
    this.update(() => ({ view }));
  }

  /** Convenience for changing some of the overlays and keeping the others.
   * @param {Partial<View['overlays']>} overlays */
  setOverlays(overlays) {
    this.update((s) => ({ view: { overlays: { ...s.view.overlays, ...overlays } } }));
  }

  /** The document (or the module that reads it) changed: bump the version,
   *  so every subscriber of the version hears of it even when the document
   *  is the same object. */
  publish() {
    this.state = { ...this.state, version: this.state.version + 1 };
    this.notify();
  }

  /** Runs `fn` with notifications held back until it returns (nested
   *  batches wait for the outermost), so that subscribers see one change
   *  of several fields, and only the finished state.
   * @template T
   * @param {() => T} fn
   * @returns {T} */
  batch(fn) {
    this.depth += 1;
    try {
      return fn();
    } finally {
      this.depth -= 1;
      this.notify();
    }
  }

  /** Calls `fn(value, previous)` whenever `select(state)` gives another
   *  value than last time (compared with Object.is), in the order of
   *  subscription; returns the function that stops it. A listener that
   *  throws is reported and does not stop the others.
   * @template T
   * @param {(state: State) => T} select
   * @param {(value: T, previous: T) => void} fn
   * @returns {() => void} */
  subscribe(select, fn) {
    /** @type {Subscription<T>} */
    const sub = { select, fn, last: select(this.state) };
    this.subscriptions.add(sub);
    return () => { this.subscriptions.delete(sub); };
  }

  notify() {
    if (this.depth > 0) return;
    for (const sub of [...this.subscriptions]) {
      if (!this.subscriptions.has(sub)) continue;
      const value = sub.select(this.state);
      if (Object.is(value, sub.last)) continue;
      const previous = sub.last;
      sub.last = value;
      try {
        sub.fn(value, previous);
      } catch (err) {
        console.error('a store subscriber failed:', err);
      }
    }
  }
}

/** Selectors for the slices most subscribers want. */
export const select = {
  /** The document and its version: a change of either (a new document, or
   *  the same one read by another module). @param {State} s */
  docVersion: (s) => s.version,
  /** @param {State} s */
  playing: (s) => s.view.playing,
  /** @param {State} s */
  speed: (s) => s.view.speed,
  /** @param {State} s */
  explain: (s) => s.view.explain,
  /** @param {State} s */
  selection: (s) => s.view.selection,
  /** @param {State} s */
  overlays: (s) => s.view.overlays,
};
