// @ts-check
// What every chart the page draws in JavaScript draws the same way: the
// fuzzy editor's three plots (fuzzy/), the batch histogram
// (batch/histogram.js) and the tuner's convergence and scatter plots
// (tune/plots.js). The scene, the time plots and the exported figures are the
// Rust renderer's (time-plots.js, figure-export.js). A chart is a
// canvas with margins `m` ({l, r, t, b}, CSS pixels) around its plot area;
// each module keeps its own data-to-pixel mapping and hands drawAxes the
// ticks, already placed.

import { fitCanvas } from './dom.js';
import { PALETTE } from './theme.js';

/** @typedef {{l: number, r: number, t: number, b: number}} Margins */
/** A tick: its value and its label. @typedef {[number, string]} Tick */

const FONT = '11px system-ui, sans-serif';
const TITLE_FONT = '600 11px system-ui, sans-serif';

/**
 * Starts a chart: sizes the canvas's backing store to its CSS size, sets the
 * device-pixel transform and fills the background.
 * @param {HTMLCanvasElement} canvas
 * @param {CanvasRenderingContext2D} [ctx] where to draw (an offscreen layer of the same size), else the canvas
 * @returns {{ctx: CanvasRenderingContext2D, w: number, h: number, dpr: number}} w, h in CSS pixels
 */
export function beginPlot(canvas, ctx = canvas.getContext('2d')) {
  const { w, h, dpr } = fitCanvas(canvas);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = PALETTE.plotBg;
  ctx.fillRect(0, 0, w, h);
  return { ctx, w, h, dpr };
}

/**
 * A "nice" step (1, 2, 5 × 10^k) at least `raw`: tick steps that keep the
 * labels at least as far apart as asked.
 * @param {number} raw
 * @returns {number}
 */
export function niceStepUp(raw) {
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const p = 10 ** Math.floor(Math.log10(raw));
  const f = raw / p;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * p;
}

/**
 * A tick label for `v` on an axis stepped by `step`: as many decimals as
 * the step needs, compact thousands ("12k") when the step is that coarse,
 * and a real minus sign.
 * @param {number} v
 * @param {number} step
 * @returns {string}
 */
export function tickLabel(v, step) {
  if (Math.abs(v) >= 10000 && step >= 1000) return `${(v / 1000).toFixed(step >= 10000 ? 0 : 1).replace(/\.0$/, '')}k`.replace('-', '−');
  const digits = Math.max(0, Math.min(6, -Math.floor(Math.log10(step) + 1e-9)));
  return v.toFixed(digits).replace('-', '−');
}

/**
 * Ticks at `values`, labelled by `label`.
 * @param {number[]} values
 * @param {(v: number) => string} label
 * @returns {Tick[]}
 */
export function ticksAt(values, label) {
  return values.map((v) => [v, label(v)]);
}

/**
 * Grid, ticks, frame and axis titles of a chart of w × h CSS pixels.
 * Vertical grid lines and labels for `xTicks` (a label that would leave the
 * canvas is moved in, one that would touch its left neighbour is left out),
 * horizontal ones for `yTicks`; the line at value 0 is drawn as an axis.
 * @param {CanvasRenderingContext2D} ctx
 * @param {number} w
 * @param {number} h
 * @param {Margins} m
 * @param {object} o
 * @param {Tick[]} o.xTicks
 * @param {Tick[]} o.yTicks
 * @param {(v: number) => number} o.X value → canvas x
 * @param {(v: number) => number} o.Y value → canvas y
 * @param {string} o.xTitle
 * @param {string} o.yTitle
 * @param {string} [o.xGrid] colour of the vertical grid lines
 * @param {string} [o.yGrid] colour of the horizontal grid lines
 * @param {boolean} [o.xMarks] short tick marks under the plot instead of vertical grid lines
 * @param {boolean} [o.frame] a box around the plot area (default true)
 * @param {'right' | 'center' | 'corner'} [o.xTitleAt] under the plot's right end (default), its middle, or in the bottom-left corner under the y labels
 */
export function drawAxes(ctx, w, h, m, { xTicks, yTicks, X, Y, xTitle, yTitle, xGrid = PALETTE.gridMinor, yGrid = PALETTE.gridMinor, xMarks = false, frame = true, xTitleAt = 'right' }) {
  const bottom = h - m.b;
  ctx.font = FONT;
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
  for (const [v, text] of yTicks) {
    const y = Math.round(Y(v)) + 0.5;
    ctx.beginPath(); ctx.moveTo(m.l, y); ctx.lineTo(w - m.r, y);
    ctx.strokeStyle = Math.abs(v) < 1e-12 ? PALETTE.gridAxis : yGrid; ctx.stroke();
    ctx.fillStyle = PALETTE.inkMuted; ctx.fillText(text, m.l - 5, y);
  }
  ctx.textAlign = 'left'; ctx.textBaseline = 'top';
  let lastRight = -Infinity;
  for (const [v, text] of xTicks) {
    const x = Math.round(X(v)) + 0.5;
    ctx.beginPath();
    if (xMarks) { ctx.moveTo(x, bottom); ctx.lineTo(x, bottom + 4); } else { ctx.moveTo(x, m.t); ctx.lineTo(x, bottom); }
    ctx.strokeStyle = xMarks || Math.abs(v) < 1e-12 ? PALETTE.gridAxis : xGrid; ctx.stroke();
    const tw = ctx.measureText(text).width;
    const left = Math.max(2, Math.min(x - tw / 2, w - 2 - tw));
    if (left < lastRight + 6) continue;
    lastRight = left + tw;
    ctx.fillStyle = PALETTE.inkMuted; ctx.fillText(text, left, bottom + (xMarks ? 6 : 4));
  }
  if (frame) {
    ctx.strokeStyle = PALETTE.gridAxis;
    ctx.strokeRect(m.l + 0.5, m.t + 0.5, w - m.l - m.r - 1, h - m.t - m.b - 1);
  }
  ctx.font = TITLE_FONT;
  ctx.fillStyle = PALETTE.ink;
  ctx.textBaseline = 'bottom';
  if (xTitleAt === 'center') { ctx.textAlign = 'center'; ctx.fillText(xTitle, (m.l + w - m.r) / 2, h - 1); }
  else if (xTitleAt === 'corner') { ctx.textAlign = 'right'; ctx.fillText(xTitle, m.l - 8, h - 1); }
  else { ctx.textAlign = 'right'; ctx.fillText(xTitle, w - m.r, h - 1); }
  ctx.save();
  ctx.translate(11, m.t + (h - m.t - m.b) / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
  ctx.fillText(yTitle, 0, 0);
  ctx.restore();
}

/**
 * Says why a chart is empty, in the middle of it.
 * @param {CanvasRenderingContext2D} ctx
 * @param {number} w
 * @param {number} h
 * @param {string} text
 */
export function placeholder(ctx, w, h, text) {
  ctx.font = FONT;
  ctx.fillStyle = PALETTE.inkMuted;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, w / 2, h / 2);
}

/**
 * A legend entry: line colour, dash pattern, text and line width (2).
 * @typedef {[string, number[], string, number?]} LegendEntry
 */

/**
 * A boxed legend, one row per entry, its top right corner at (x1, y0).
 * @param {CanvasRenderingContext2D} ctx
 * @param {LegendEntry[]} entries
 * @param {number} x1
 * @param {number} y0
 */
export function drawLegend(ctx, entries, x1, y0) {
  ctx.font = '12px system-ui, sans-serif';
  const w = Math.max(...entries.map(([, , text]) => ctx.measureText(text).width)) + 44;
  const h = entries.length * 17 + 8;
  const x0 = x1 - w;
  ctx.setLineDash([]);
  ctx.fillStyle = 'rgba(255,255,255,0.92)';
  ctx.fillRect(x0, y0, w, h);
  ctx.strokeStyle = PALETTE.gridAxis; ctx.lineWidth = 1;
  ctx.strokeRect(x0 + 0.5, y0 + 0.5, w - 1, h - 1);
  entries.forEach(([color, dash, text, width = 2], i) => {
    const y = y0 + 12 + i * 17;
    ctx.beginPath();
    ctx.moveTo(x0 + 8, y); ctx.lineTo(x0 + 34, y);
    ctx.setLineDash(dash);
    ctx.strokeStyle = color; ctx.lineWidth = width; ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = PALETTE.ink;
    ctx.textAlign = 'left'; ctx.textBaseline = 'middle';
    ctx.fillText(text, x0 + 40, y);
  });
}

/**
 * Ticks of a log axis whose values are log10 of the data, over [lo, hi]
 * (log10 units), at most about `max` of them: whole decades when the range
 * spans enough of them, else 1-2-5 (or every digit 1…9) within each decade,
 * so that an axis spanning less than two decades still gets several ticks
 * instead of one.
 * @param {number} lo
 * @param {number} hi
 * @param {number} max
 * @returns {number[]} tick positions, log10 units
 */
export function logTicks(lo, hi, max) {
  if (!Number.isFinite(lo) || !Number.isFinite(hi) || !(hi > lo)) return [];
  const cap = Math.max(2, Math.floor(max));
  /** Every multiple of `step` (in decades) within [lo, hi].
   * @param {number} step
   * @returns {number[]}
   */
  const decades = (step) => {
    const out = [];
    for (let k = Math.ceil(lo / step - 1e-9); k * step <= hi + 1e-9; k += 1) out.push(k * step);
    return out;
  };
  const whole = decades(1);
  if (whole.length >= 3 && whole.length <= cap) return whole;
  if (whole.length > cap) {
    for (const step of [2, 5, 10, 20, 50]) {
      const d = decades(step);
      if (d.length <= cap) return d;
    }
    return decades(100);
  }
  // Less than about two decades: 1-2-5 (or more digits) within each decade.
  // The densest that fits.
  let best = null;
  for (const mantissas of [[1, 3], [1, 2, 5], [1, 2, 3, 5], [1, 2, 3, 4, 5, 6, 7, 8, 9]]) {
    const out = [];
    for (let k = Math.floor(lo) - 1; k <= Math.ceil(hi); k += 1) {
      for (const m of mantissas) {
        const v = k + Math.log10(m);
        if (v >= lo - 1e-9 && v <= hi + 1e-9) out.push(v);
      }
    }
    if (out.length > cap) break;
    best = out;
  }
  if (best && best.length >= 3) return best;
  // Well inside one decade: plain nice steps of the data, placed on the log axis.
  const a = 10 ** lo, b = 10 ** hi;
  const step = niceStepUp((b - a) / cap);
  const out = [];
  for (let k = Math.ceil(a / step - 1e-9); k * step <= b * (1 + 1e-12); k += 1) if (k > 0) out.push(Math.log10(k * step));
  return out.length < 3 && best && best.length >= out.length ? best : out;
}
