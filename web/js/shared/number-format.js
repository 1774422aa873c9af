// @ts-check
// Number formatting for display only (the numbers themselves come from wasm).

export const DEG = 180 / Math.PI;

/**
 * @param {number | null | undefined} v
 * @param {number} [digits] significant decimals
 * @returns {string}
 */
export function fmt(v, digits = 3) {
  if (v === null || v === undefined) return '—';
  if (!Number.isFinite(v)) return String(v);
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e5 || a < 1e-4) return v.toExponential(2);
  return Number(v.toFixed(digits)).toString();
}

/**
 * @param {number | null | undefined} v
 * @param {number} [digits]
 * @returns {string}
 */
export function fmtFixed(v, digits = 2) {
  if (v === null || v === undefined) return '—';
  return Number.isFinite(v) ? v.toFixed(digits) : String(v);
}

/**
 * @param {number | null | undefined} rad
 * @param {number} [digits]
 * @returns {string}
 */
export function fmtDeg(rad, digits = 1) {
  if (rad === null || rad === undefined) return '—';
  return `${(rad * DEG).toFixed(digits)}°`;
}

/** A "nice" step (1, 2, 5 × 10^k) close to `raw`.
 * @param {number} raw
 * @returns {number}
 */
export function niceStep(raw) {
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

/** Smallest nice number ≥ v (1, 2, 2.5, 5 × 10^k).
 * @param {number} v
 * @returns {number}
 */
export function niceCeil(v) {
  if (!(v > 0)) return 1;
  const p = Math.pow(10, Math.floor(Math.log10(v)));
  for (const m of [1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10]) if (m * p >= v - 1e-12) return m * p;
  return 10 * p;
}

/** Label for multiples of π/4 (e.g. "−π/2"); otherwise a plain number.
 * @param {number} v
 * @returns {string}
 */
export function piLabel(v) {
  const q = v / (Math.PI / 4);
  const r = Math.round(q);
  if (Math.abs(q - r) > 1e-9) return fmt(v, 2);
  if (r === 0) return '0';
  const sign = r < 0 ? '−' : '';
  const n = Math.abs(r);
  /** @type {Record<number, string>} */
  const table = { 1: 'π/4', 2: 'π/2', 3: '3π/4', 4: 'π', 6: '3π/2', 8: '2π' };
  return sign + (table[n] || `${n}π/4`);
}

/** Multiples of `step` within [lo, hi], computed without accumulating error.
 * @param {number} lo
 * @param {number} hi
 * @param {number} step
 * @returns {number[]}
 */
export function ticks(lo, hi, step) {
  /** @type {number[]} */
  const out = [];
  if (!(step > 0) || !Number.isFinite(lo) || !Number.isFinite(hi)) return out;
  const k0 = Math.ceil(lo / step - 1e-9), k1 = Math.floor(hi / step + 1e-9);
  for (let k = k0; k <= k1 && out.length < 200; k += 1) out.push(k === 0 ? 0 : k * step);
  return out;
}
