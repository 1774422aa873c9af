// @ts-check
// Number fields: a decimal comma, saying so when a value is clamped, and
// spinners and ↑/↓ that step to round values.
//
// Chromium's <input type="number"> reads "1,5" as 15 in an English locale
// (the comma is taken for a thousands separator). The page's numbers are
// always decimal, so a comma typed into any number field is entered as a
// decimal point instead.

import { fmt } from './number-format.js';

/** The visible name of a field: its label's first text (e.g. "t_max [s]").
 * @param {HTMLElement} input
 * @returns {string}
 */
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

/** "15 is above the maximum 10, so 10 is used."
 * @param {number} typed
 * @param {number} used
 * @param {number} lo
 * @param {number} hi
 * @returns {string}
 */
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

/** Decimals of a step such as 0.05 (2) or 10 (0).
 * @param {number} step
 * @returns {number}
 */
function stepDecimals(step) {
  const text = String(step);
  const e = text.match(/e-(\d+)$/);
  if (e) return Number(e[1]);
  return (text.split('.')[1] ?? '').length;
}

/** The smallest multiple of `step` that is ≥ v, without float noise
 *  (gridCeil(0.001, 0.05) = 0.05, gridCeil(0.1, 10) = 10).
 * @param {number} v
 * @param {number} step
 * @returns {number}
 */
export function gridCeil(v, step) {
  if (!(step > 0) || !Number.isFinite(v)) return v;
  const k = Math.ceil(v / step - 1e-9);
  return Number((k * step).toFixed(stepDecimals(step)));
}

/** The next multiple of `step` above (dir 1) or below (dir −1) v, kept in
 *  [lo, hi]: from −1.5708 with step 0.01, ↑ gives −1.57 and ↓ −1.58.
 * @param {number} v
 * @param {number} step
 * @param {1 | -1} dir
 * @param {number} lo
 * @param {number} hi
 * @returns {number}
 */
export function gridStep(v, step, dir, lo = -Infinity, hi = Infinity) {
  const base = Number.isFinite(v) ? v : 0;
  const q = base / step;
  const k = dir > 0 ? Math.floor(q + 1e-9) + 1 : Math.ceil(q - 1e-9) - 1;
  return clamp(Number((k * step).toFixed(stepDecimals(step))), lo, hi);
}

let stepping = false;

/**
 * ↑/↓ on number fields whose values are real numbers off any round grid
 * (the fuzzy sets' centres and widths, which are π/6 and π/12 in the paper):
 * such a field has `step="any"`, so the browser's own validity check never
 * fails on its value, and `data-step` says what ↑/↓ step by. The browser
 * would step "any" by 1; this goes to the next multiple of `data-step`
 * instead, within the field's min/max, and fires `input` and `change` as the
 * browser's own stepping does.
 */
export function installGridStepping() {
  if (stepping) return;
  stepping = true;
  document.addEventListener('keydown', (e) => {
    const t = e.target;
    if (!(t instanceof HTMLInputElement) || t.type !== 'number' || !t.dataset.step) return;
    if ((e.key !== 'ArrowUp' && e.key !== 'ArrowDown') || e.ctrlKey || e.metaKey || e.altKey) return;
    e.preventDefault();
    const step = Number(t.dataset.step);
    if (!(step > 0)) return;
    const lo = t.min === '' ? -Infinity : Number(t.min);
    const hi = t.max === '' ? Infinity : Number(t.max);
    const next = gridStep(t.valueAsNumber, step, e.key === 'ArrowUp' ? 1 : -1, lo, hi);
    if (next === t.valueAsNumber) return;
    t.value = String(next);
    t.dispatchEvent(new Event('input', { bubbles: true }));
    t.dispatchEvent(new Event('change', { bubbles: true }));
  }, true);
}
