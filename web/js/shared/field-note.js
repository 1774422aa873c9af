// @ts-check
// Messages next to the control they are about. A refused or clamped value is
// said where the user is looking, not in the notice stack at the top of the
// page: a small note floats just under the field (or button), the field points
// to it with `aria-describedby`, and a refused value also sets
// `aria-invalid="true"`, so a screen reader reads the reason with the field.
//
// The note is positioned over the page (absolutely, in document coordinates)
// rather than inserted into it, so it never moves the layout under a pointer;
// while it is shown it follows the field on every animation frame (a table
// that scrolls sideways, a panel that reflows). It goes when the user types
// into the field again, or after NOTE_MS.

import { h } from './dom.js';

/** How long a note stays when the field is left alone, ms. */
const NOTE_MS = 12000;

/** @type {Map<HTMLElement, {note: HTMLElement, timer: number, invalid: boolean, onInput: () => void}>} */
const shown = new Map();
let frame = 0;
let counter = 0;

/** The id of the note of `el`, made once per element.
 * @param {HTMLElement} el
 * @returns {string}
 */
function noteId(el) {
  if (!el.dataset.noteId) {
    counter += 1;
    el.dataset.noteId = `${el.id || 'field'}-note-${counter}`;
  }
  return el.dataset.noteId;
}

/** Puts `note` just under `el` (or above it), or hides it while `el` is.
 * @param {HTMLElement} el
 * @param {HTMLElement} note
 */
function place(el, note) {
  const r = el.getBoundingClientRect();
  const visible = r.width > 0 || r.height > 0;
  note.hidden = !visible;
  if (!visible) return;
  const width = note.offsetWidth;
  const left = Math.max(4, Math.min(r.left, document.documentElement.clientWidth - width - 4));
  note.style.left = `${left + window.scrollX}px`;
  // Under the field, or above it when there is no room left below.
  const h = note.offsetHeight;
  const below = r.bottom + 4 + h <= window.innerHeight || r.top - 4 - h < 0;
  note.style.top = `${(below ? r.bottom + 4 : r.top - 4 - h) + window.scrollY}px`;
}

function follow() {
  frame = 0;
  for (const [el, s] of shown) {
    if (!el.isConnected) { clearFieldNote(el); continue; }
    place(el, s.note);
  }
  if (shown.size) frame = requestAnimationFrame(follow);
}

/**
 * Shows `text` under `el` (an input, select, button or label); replaces its
 * previous note. `invalid`: the value was refused (sets aria-invalid).
 * `kind` colours it: 'error' (refused), 'warn', 'info' (clamped, noted).
 * @param {HTMLElement} el
 * @param {string} text
 * @param {{invalid?: boolean, kind?: 'error' | 'warn' | 'info'}} [options]
 * @returns {HTMLElement} the note
 */
export function fieldNote(el, text, { invalid = false, kind = invalid ? 'error' : 'info' } = {}) {
  clearFieldNote(el);
  const id = noteId(el);
  const note = h('div', { id, class: `field-note field-note-${kind}`, role: kind === 'error' ? 'alert' : 'status', text });
  note.dataset.for = el.id || '';
  document.body.append(note);
  const described = (el.getAttribute('aria-describedby') || '').split(/\s+/).filter(Boolean);
  if (!described.includes(id)) el.setAttribute('aria-describedby', [...described, id].join(' '));
  // aria-invalid belongs to form controls only (not to a button or label).
  invalid = invalid && el.matches('input, select, textarea');
  if (invalid) el.setAttribute('aria-invalid', 'true');
  const onInput = () => clearFieldNote(el);
  el.addEventListener('input', onInput);
  const timer = window.setTimeout(() => clearFieldNote(el), NOTE_MS);
  shown.set(el, { note, timer, invalid, onInput });
  place(el, note);
  if (!frame) frame = requestAnimationFrame(follow);
  return note;
}

/** Removes `el`'s note, if any, and what pointed to it.
 * @param {HTMLElement} el
 */
export function clearFieldNote(el) {
  const s = shown.get(el);
  if (!s) return;
  shown.delete(el);
  clearTimeout(s.timer);
  el.removeEventListener('input', s.onInput);
  s.note.remove();
  const rest = (el.getAttribute('aria-describedby') || '').split(/\s+/).filter((t) => t && t !== s.note.id);
  if (rest.length) el.setAttribute('aria-describedby', rest.join(' ')); else el.removeAttribute('aria-describedby');
  if (s.invalid) el.removeAttribute('aria-invalid');
}
