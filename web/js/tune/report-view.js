// @ts-check
// What the Tune panel shows of a finished tune: the report table (training
// and validation, with each validation collision rate's 95 % interval), the
// verdict in words (the tuned controller against sign and saturation on the
// validation episodes, McNemar's exact test: driver.verdictOf), and the
// Compare table.

import { h } from '../shared/dom.js';
import * as driver from './driver.js';
import { num, pct } from './driver.js';

/** The part of a batch summary's row (wasm `summarize(…).controllers[i]`)
 *  the Compare table shows.
 *  @typedef {{success_rate: number, collisions: number, timeouts: number, mean_path_length: number | null, mean_omega_total_variation: number}} SummaryRow */

/**
 * Where Compare is: running on `seed`, done (with the `before` and `after`
 * rows, and `afterLabel`, what Apply put in), cancelled, or failed (`error`).
 * @typedef {object} CompareState
 * @property {'running' | 'done' | 'cancelled' | 'error'} state
 * @property {number} [seed]
 * @property {number} [episodes]
 * @property {string} [afterLabel]
 * @property {SummaryRow} [before]
 * @property {SummaryRow} [after]
 * @property {string} [error]
 */

/** The report table's rows: one per controller, or one row saying why there are none.
 * @param {import('./driver.js').Report | null} report the tuner's report, or null
 * @param {string} state the panel's state (`running`, `done`, …)
 * @returns {HTMLElement[]} */
export function reportRows(report, state) {
  const rows = report ? driver.rows(report) : [];
  if (!rows.length) return [h('tr', {}, h('td', { colspan: '8', class: 'tune-empty', text: state === 'running' ? 'Running…' : 'No tune yet.' }))];
  return rows.map((r) => {
    const t = r.training, v = r.validation;
    return h('tr', { 'data-row': r.key },
      h('th', { scope: 'row', text: r.label }),
      h('td', { text: num(r.objective, 4) }),
      h('td', { text: pct(t?.collision_rate) }), h('td', { text: pct(t?.timeout_rate) }), h('td', { text: num(t?.omega_tv, 3) }),
      h('td', { text: r.interval ? `${pct(v?.collision_rate)} (${(100 * r.interval[0]).toFixed(1)}–${(100 * r.interval[1]).toFixed(1)})` : pct(v?.collision_rate) }),
      h('td', { text: pct(v?.timeout_rate) }), h('td', { text: num(v?.omega_tv, 3) }));
  });
}

/** The Compare table's rows (before and after, on the validation seed), or
 *  one row saying where Compare is.
 * @param {CompareState | null} c the panel's compare state, or null
 * @returns {HTMLElement[]} */
export function compareRows(c) {
  if (!c || c.state !== 'done') {
    const text = !c ? 'Press Compare after a tune.' : c.state === 'running' ? `Running the batch on seed ${c.seed}…` : c.state === 'cancelled' ? 'Cancelled.' : `Error: ${c.error}`;
    return [h('tr', {}, h('td', { colspan: '6', class: 'tune-empty', text }))];
  }
  /** @type {['before' | 'after', string][]} */
  const named = [['before', `before (seed ${c.seed})`], ['after', `after: ${c.afterLabel} (seed ${c.seed})`]];
  return named.map(([key, label]) => {
    const s = c[key];
    return h('tr', { 'data-row': key },
      h('th', { scope: 'row', text: label }),
      h('td', { text: pct(s.success_rate) }),
      h('td', { text: String(s.collisions) }),
      h('td', { text: String(s.timeouts) }),
      h('td', { text: num(s.mean_path_length, 3) }),
      h('td', { text: num(s.mean_omega_total_variation, 3) }));
  });
}
