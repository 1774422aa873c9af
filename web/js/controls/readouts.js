// @ts-check
// Two components of the frame loop (shared/frame-loop.js) that are text:
// the metrics table with the legend's status line, and the time readout
// beside the transport with the timeline's scrubber.

import { fmtFixed } from '../shared/number-format.js';

/** While a run plays, the metrics are rewritten at most this often (ms). */
const METRICS_EVERY_MS = 200;

/** The metrics table and the legend's status, at most five times a second
 *  while a run plays: they are text, and rewriting them every frame is
 *  what a screen reader would hear. */
export class MetricsReadout {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.last = 0;
  }

  /** @param {import('../shared/contracts.js').Frame} frame
   *  @param {ReadonlySet<import('../shared/frame-loop.js').Part>} _dirty
   *  @param {number} ts
   *  @returns {boolean} false while held back (the metrics stay dirty) */
  render(frame, _dirty, ts) {
    const app = this.app;
    if (app.playing && ts - this.last <= METRICS_EVERY_MS) return false;
    this.last = ts;
    const metrics = app.sim.metrics();
    app.panels.syncMetrics(metrics, frame);
    app.panels.syncLegendStatus(frame, metrics);
    return true;
  }
}

/** "t = … s / … s" and the timeline, every frame (both change only when
 *  their text does). */
export class TimeReadout {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
  }

  /** @param {import('../shared/contracts.js').Frame} frame */
  render(frame) {
    const app = this.app;
    const out = document.getElementById('time-readout');
    const text = `t = ${fmtFixed(frame.t, 1)} s / ${fmtFixed(app.doc.t_max, 0)} s`;
    if (out.textContent !== text) out.textContent = text;
    app.timeline?.sync();
  }
}
