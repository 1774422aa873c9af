// @ts-check
// Number fields: a decimal comma, and saying so when a value is clamped
// (issue 14: "typing 1,5 becomes 15 and is then clamped to 10 without a word").
//
// Chromium's <input type="number"> reads "1,5" as 15 in an English locale
// (the comma is taken for a thousands separator). The page's numbers are
// always decimal, so a comma typed into any number field is entered as a
// decimal point instead.

import { fmt } from './format.js';

/** The visible name of a field: its label's first text (e.g. "t_max [s]"). */
export function fieldName(input) {
  const label = input.closest('label');
  const span = label?.querySelector('span');
  const text = (span ?? label)?.textContent?.replace(/\s+/g, ' ').trim();
  return text || input.id || 'value';
}

/** `v` limited to [lo, hi].
 * @param {number} v
 * @param {number} lo
 * @param {number} hi
 * @returns {number}
 */
export function clamp(v, lo, hi) {
  return Math.min(hi, Math.max(lo, v));
}

/** "15 is above the maximum 10, so 10 is used." */
export function clampNote(typed, used, lo, hi) {
  const why = typed > hi ? `above the maximum ${fmt(hi, 6)}` : typed < lo ? `below the minimum ${fmt(lo, 6)}` : 'out of range';
  return `${fmt(typed, 6)} is ${why}, so ${fmt(used, 6)} is used.`;
}

let installed = false;

/** Turns a typed ',' in any number field into '.', and says so once.
 * @param {App} app
 */
export function installDecimalComma(app) {
  if (installed) return;
  installed = true;
  let told = false;
  document.addEventListener('keydown', (e) => {
    const t = e.target;
    if (!(t instanceof HTMLInputElement) || t.type !== 'number' || e.key !== ',' || e.ctrlKey || e.metaKey || e.altKey) return;
    e.preventDefault();
    // insertText goes through the field's own editing, so the caret, the
    // selection and the input event behave as if '.' had been typed.
    const ok = document.execCommand('insertText', false, '.');
    if (!ok || !told) {
      told = true;
      app.notice('info', 'Decimal point', ok ? 'A comma in a number field is read as a decimal point: 1,5 is 1.5.'
        : 'Type a decimal point, not a comma: 1.5, not 1,5.', { id: 'decimal-comma', timeout: 6000 });
    }
  }, true);
}
