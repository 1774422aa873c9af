// @ts-check
// Path-length histogram of a batch summary: one group of bars per bin, one bar
// per controller, on a canvas. Axes are labelled; the bins are the core's
// (summary.controllers[k].path_length_histogram), nothing is re-binned here.

import { ticks as tickValues } from '../shared/number-format.js';
import { beginPlot, drawAxes, niceStepUp, placeholder, ticksAt } from '../shared/chart.js';
import { COLORS, PALETTE } from '../shared/theme.js';

/**
 * @param {HTMLCanvasElement} canvas
 * @param {import('./panel.js').BatchSummary | null} summary
 * @param {string[] | null} [colors] each controller's colour (the renderer's,
 *   so two fuzzy controllers are told apart); else its kind's
 */
export function drawHistogram(canvas, summary, colors = null) {
  const { ctx, w, h } = beginPlot(canvas);
  const pad = { l: 46, r: 10, t: 10, b: 36 };
  const pw = w - pad.l - pad.r, ph = h - pad.t - pad.b;
  if (!summary || !summary.controllers.length || pw < 20 || ph < 20) {
    placeholder(ctx, w, h, 'Run a batch to see the path lengths of the reached episodes');
    return;
  }
  const ctls = summary.controllers;
  const h0 = ctls[0].path_length_histogram;
  const bins = h0.counts.length;
  const x0 = h0.min, x1 = h0.min + bins * h0.bin_width;
  const maxCount = Math.max(1, ...ctls.flatMap((c) => c.path_length_histogram.counts));
  const yStep = niceStepUp(maxCount / 5);
  const yMax = Math.max(yStep, Math.ceil(maxCount / yStep) * yStep);
  /** @param {number} v */
  const X = (v) => pad.l + ((v - x0) / (x1 - x0)) * pw;
  /** @param {number} v */
  const Y = (v) => pad.t + ph - (v / yMax) * ph;

  // Axes under the bars: y grid lines, x ticks every 2 m from the first bin.
  drawAxes(ctx, w, h, pad, {
    xTicks: ticksAt(tickValues(0, x1 - x0, 2).map((v) => x0 + v), String),
    yTicks: ticksAt(tickValues(0, yMax, yStep), String),
    X, Y, xTitle: 'path length [m] (reached episodes)', yTitle: 'episodes',
    yGrid: PALETTE.gridMajor, xMarks: true, frame: false, xTitleAt: 'center',
  });
  // Bars.
  const bw = pw / bins;
  const gap = Math.min(2, bw * 0.15);
  const each = Math.max(1, (bw - gap) / ctls.length);
  ctls.forEach((c, j) => {
    // A named controller's name is no key of COLORS: it falls through to ink.
    ctx.fillStyle = colors?.[j] || /** @type {Record<string, string>} */ (COLORS)[c.kind ?? c.controller] || PALETTE.ink;
    c.path_length_histogram.counts.forEach((n, k) => {
      if (!n) return;
      const x = X(x0 + k * h0.bin_width) + gap / 2 + j * each;
      ctx.fillRect(x, Y(n), Math.max(1, each - 0.5), Y(0) - Y(n));
    });
  });
}
