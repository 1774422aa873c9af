// @ts-check
// The first-frame module (web/README.md, "Three wasm modules"): which
// module the page boots on, and the hand-over from the first-frame module
// to the lean one.
//
// The build has three wasm modules (scripts/post-build.mjs): the whole one,
// the lean one (without the `lazy` feature) and the first-frame one (with
// `first-frame-only`: it serialises but reads no document, so it has no
// validator, no `new Sim(doc)` and no `Sim.update`, and is ~40 % lighter
// than the lean one). A first visit, or a return to an unedited preset,
// boots on the first-frame module: `Sim.fromPreset(name)` builds the run
// in Rust, and the first frame is drawn from it. Right after that frame
// the lean module is loaded and the running page moves onto it
// (App.swapToLean). Any other start (a link, an edited saved scenario, a
// general controller) boots on the lean or whole module as before.
//
// Nothing a user does between the first frame and the swap is lost or
// refused, and nothing of it reaches the first-frame module, which cannot
// edit: one gate, installed before the app binds any listener, holds every
// input event (capture phase on window, so before any of the app's
// listeners) and the console API's calls, and lets them through in their
// order once the lean module runs the page. Each then happens once, as it
// would have (an edit goes on the undo stack as usual).

import { readStorage, readPresetMark, DEFAULT_PRESET } from '../shared/persist.js';

/**
 * Whether the page may start on the first-frame module, before any wasm is
 * loaded: only with no URL hash at all (a link, a lesson or a time) and
 * either nothing saved or a saved scenario noted as an unedited preset
 * (persist.js's `writePresetMark`). The note is checked against the preset
 * itself once the module is in (`confirmStart`).
 * @param {{hash: string, storage: Storage}} [where] the page's, or a test's
 * @returns {{preset: string, stored: string | null} | null}
 */
export function firstFrameStart(where = undefined) {
  const hash = where ? where.hash : location.hash;
  // (boot/preload.js makes the same choice to preload the module.)
  if (hash.replace(/^#/, '') !== '') return null;
  const stored = readStorage(where);
  if (stored === null) return { preset: DEFAULT_PRESET, stored: null };
  const preset = readPresetMark(where);
  return preset ? { preset, stored } : null;
}

/** Whether two JSON values are equal (objects key by key, in any order).
 * @param {unknown} a
 * @param {unknown} b
 * @returns {boolean} */
export function jsonEqual(a, b) {
  if (a === b) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  const oa = /** @type {Record<string, unknown>} */ (a);
  const ob = /** @type {Record<string, unknown>} */ (b);
  const ka = Object.keys(oa);
  const kb = Object.keys(ob);
  if (ka.length !== kb.length) return false;
  return ka.every((k) => Object.prototype.hasOwnProperty.call(ob, k) && jsonEqual(oa[k], ob[k]));
}

/**
 * The start on the first-frame module `first`, if it holds: the saved
 * scenario (when there is one) deep-equal to the preset's own document,
 * which this module serialises. Returns the App's `startWith` argument, or
 * null (the page then boots on the lean module as before).
 * @param {any} first the first-frame module's bindings
 * @param {{preset: string, stored: string | null}} start
 * @returns {{doc: Scenario, source: string, problems: any[], sim: Sim} | null}
 */
export function confirmStart(first, start) {
  try {
    if (start.stored !== null && !jsonEqual(JSON.parse(start.stored), first.preset(start.preset))) return null;
    const sim = first.Sim.fromPreset(start.preset);
    return { doc: sim.scenario(), source: start.stored === null ? 'default' : 'storage', problems: [], sim };
  } catch {
    // Unreadable text or an unknown preset name: the lean module reads it.
    return null;
  }
}

/** The input events the gate holds: those the app acts on. Focus, hover
 *  enter/leave, wheel (zoom draws only) and dragover (which only accepts a
 *  drop) pass, as they change no document. */
const HELD = ['keydown', 'keyup', 'click', 'dblclick', 'input', 'change', 'pointerdown', 'pointermove', 'pointerup', 'pointercancel', 'drop', 'hashchange', 'popstate'];

/** Whether a key goes to a control the browser acts on itself (typing into
 *  a field, a button's click): then only the app's handler is held. A key
 *  anywhere else (the scene, a plot, the page) is held whole, so that
 *  arrows and space do not scroll the page meanwhile. */
/** @param {EventTarget | null} target */
function browserHandlesKey(target) {
  if (!(target instanceof Element)) return false;
  if (target instanceof HTMLElement && target.isContentEditable) return true;
  return target instanceof HTMLInputElement || target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement
    || target instanceof HTMLButtonElement || (target instanceof HTMLAnchorElement && target.hasAttribute('href'));
}

/** Whether the browser's own action of a held event waits for its copy:
 *  a click (a checkbox's toggle, a label's click on its control), since
 *  the copy, dispatched again, does it once; a drop (or the browser would
 *  open the file); a key the page acts on (above). */
/** @param {Event} e */
function deferDefault(e) {
  if (e.type === 'click' || e.type === 'dblclick' || e.type === 'drop') return true;
  return e.type === 'keydown' && /** @type {KeyboardEvent} */ (e).key !== 'Tab' && !browserHandlesKey(e.target);
}

/** The same event again, for its target's listeners. A drop's files are
 *  read while it is dispatched (a DataTransfer is unreadable afterwards). */
/** @param {Event} e @param {File[]} files */
function copyOf(e, files) {
  if (e.type === 'drop') {
    const drop = /** @type {DragEvent} */ (e);
    const dt = new DataTransfer();
    for (const f of files) dt.items.add(f);
    return new DragEvent('drop', { bubbles: true, cancelable: true, clientX: drop.clientX, clientY: drop.clientY, dataTransfer: dt });
  }
  // An event is a valid init dictionary for its own constructor: every
  // field (key, clientX, pointerId, modifiers, bubbles, …) is read from it.
  const Ctor = /** @type {any} */ (e.constructor);
  return new Ctor(e.type, e);
}

/**
 * The gate between the first frame and the swap. `hold(api)` wraps the
 * console API so that a call made while it is closed waits (returns a
 * promise of its result); `open()` lets the held events through, in order,
 * and from then on nothing waits.
 */
export class Gate {
  constructor() {
    /** @type {{target: EventTarget, event: Event, files: File[]}[]} */
    this.queue = [];
    this.closed = true;
    /** @type {() => void} */
    let resolve;
    /** Resolves once the gate is open. @type {Promise<void>} */
    this.opened = new Promise((r) => { resolve = r; });
    this.resolveOpened = resolve;
    /** @param {Event} e */
    this.onEvent = (e) => {
      if (!this.closed || !e.isTrusted) return;
      e.stopImmediatePropagation();
      if (deferDefault(e)) e.preventDefault();
      const files = e.type === 'drop' ? [...(/** @type {DragEvent} */ (e).dataTransfer?.files ?? [])] : [];
      this.queue.push({ target: e.target, event: e, files });
    };
    for (const type of HELD) window.addEventListener(type, this.onEvent, { capture: true });
  }

  /** The console API with every function held while the gate is closed.
   *  @param {Record<string, any>} api
   *  @returns {Record<string, any>} */
  hold(api) {
    /** @type {Record<string, any>} */
    const out = {};
    for (const [name, v] of Object.entries(api)) {
      out[name] = typeof v !== 'function' ? v : (/** @type {unknown[]} */ ...args) => (this.closed ? this.opened.then(() => v(...args)) : v(...args));
    }
    return out;
  }

  /** Opens the gate: the held events are dispatched again to their
   *  targets, in the order they came, then the held API calls run. */
  open() {
    for (const type of HELD) window.removeEventListener(type, this.onEvent, { capture: true });
    this.closed = false;
    const queue = this.queue;
    this.queue = [];
    for (const { target, event, files } of queue) {
      // A target no longer in the page (re-rendered since) is skipped;
      // window and document always are.
      if (target instanceof Node && !target.isConnected) continue;
      target.dispatchEvent(copyOf(event, files));
    }
    this.resolveOpened();
  }
}

/** Resolves right after the next frame has been painted (the way main.js
 *  defers the batch panel, without waiting for the page to be idle). */
export function afterNextFrame() {
  return new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
}
