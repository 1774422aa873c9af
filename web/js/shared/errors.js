// @ts-check
// The failure banner: any uncaught error, rejected promise or wasm panic (the
// panic hook logs "fuzzynav panicked: …" to console.error) shows a visible
// banner and pauses the simulation, instead of leaving a frozen canvas.

import { h } from './dom.js';

/** @type {((err: unknown) => void)[]} */
const listeners = [];
let shown = 0;

/** Registers a callback run on every failure (the app pauses itself).
 * @param {(err: unknown) => void} fn called with what failed
 */
export function onFailure(fn) {
  listeners.push(fn);
}

/** The banner's one-line message and its details, from whatever was thrown.
 * @param {unknown} err
 * @returns {{message: string, detail: string}}
 */
function describe(err) {
  if (err instanceof Error) return { message: err.message || String(err), detail: err.stack || String(err) };
  if (err && typeof err === 'object' && 'message' in err) return { message: String(err.message), detail: String(err.message) };
  return { message: String(err), detail: String(err) };
}

/** Shows the failure banner (idempotent: later failures are appended).
 * @param {unknown} err what was thrown or rejected (an Error, a message, anything)
 * @param {string} [context] the banner's title
 */
export function showFailure(err, context = 'Something went wrong') {
  const { message, detail } = describe(err);
  const box = document.getElementById('failure');
  if (!box) return;
  shown += 1;
  document.body.dataset.failed = 'true';
  box.hidden = false;
  box.replaceChildren(
    h('strong', { text: `${context}: ` }),
    h('span', { class: 'failure-message', text: message }),
    h('span', { class: 'failure-after', text: ' The simulation is paused; the page may be in a bad state.' }),
    h('div', { class: 'banner-actions' },
      h('button', { type: 'button', text: 'Reload page', onclick: () => location.reload() }),
      h('button', {
        type: 'button', text: 'Copy details',
        onclick: () => navigator.clipboard?.writeText(detail).catch(() => {}),
      }),
      h('button', { type: 'button', text: 'Dismiss', onclick: () => { box.hidden = true; } }),
    ),
    h('details', {}, h('summary', { text: `Details (${shown})` }), h('pre', { text: detail })),
  );
  for (const fn of listeners) {
    try { fn(err); } catch { /* a listener must not hide the banner */ }
  }
}

/** Wires window errors, unhandled rejections and panic messages to the banner. */
export function installFailureHandlers() {
  window.addEventListener('error', (e) => {
    // The browser reports a ResizeObserver whose callback changed the layout
    // again as an error event, but nothing failed: the notifications come on
    // the next frame (the HTML spec's "loop limit"). Not a failure.
    if (!e.error && /^ResizeObserver loop/.test(String(e.message))) return;
    // Resource load errors do not bubble to window; this is a script error.
    showFailure(e.error || e.message || 'unknown error', 'Unexpected error');
  });
  window.addEventListener('unhandledrejection', (e) => {
    showFailure(e.reason ?? 'unhandled promise rejection', 'Unexpected error');
  });
  const original = console.error.bind(console);
  console.error = (...args) => {
    original(...args);
    const text = args.map((a) => (a instanceof Error ? a.message : String(a))).join(' ');
    if (text.includes('panicked')) showFailure(new Error(text), 'The simulation core crashed');
  };
}
