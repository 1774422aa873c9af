// @ts-check
// The Tune panel's two canvases: the convergence plot (best objective so far
// against evaluations) and the safety–smoothness scatter (collision rate
// against mean ω total variation of every evaluated candidate, with the
// non-dominated front and the reference controllers labelled). Nothing is
// computed here but screen positions: the numbers are the tuner's.

import { COLORS, PALETTE } from '../shared/theme.js';
import { ticks as tickValues } from '../shared/number-format.js';
import { LabelPlacer } from '../shared/labels.js';
import { beginPlot, drawAxes, logTicks, niceStepUp, placeholder, tickLabel, ticksAt } from '../shared/chart.js';

const PAD = { l: 52, r: 12, t: 12, b: 34 };

/** A candidate on the scatter: `x` its mean ω total variation, `y` its
 *  collision rate, `id` its index among the evaluations.
 *  @typedef {{id: number, x: number, y: number}} ScatterPoint */
/** Where a candidate was drawn, in canvas CSS pixels (for hit-testing clicks).
 *  @typedef {{id: number, sx: number, sy: number}} ScreenPoint */
/** A reference point's marker.
 *  @typedef {'square' | 'diamond' | 'triangle' | 'star' | 'circle'} MarkerShape */

/** Starts a plot: sizes the canvas, clears it, returns the drawing context and the plot area.
 * @param {HTMLCanvasElement} canvas
 * @returns {{ctx: CanvasRenderingContext2D, w: number, h: number, pw: number, ph: number}}
 */
function begin(canvas) {
  const { ctx, w, h } = beginPlot(canvas);
  return { ctx, w, h, pw: w - PAD.l - PAD.r, ph: h - PAD.t - PAD.b };
}

/** A label on a log axis whose values are log10 of the data.
 * @param {number} v
 * @returns {string}
 */
const logLabel = (v) => {
  const x = 10 ** v;
  if (x >= 10000 || x < 0.01) {
    const k = Math.floor(v + 1e-9);
    const m = Math.round(10 ** (v - k));
    return `${m === 10 ? 1 : m}e${m === 10 ? k + 1 : k}`;
  }
  return String(Number(x.toPrecision(2)));
};

/** Axes with nice ticks over [x0, x1] × [y0, y1]; returns the mapping.
 * @param {CanvasRenderingContext2D} ctx
 * @param {number} w
 * @param {number} h
 * @param {number} pw the plot area's width
 * @param {number} ph the plot area's height
 * @param {[number, number]} xRange
 * @param {[number, number]} yRange
 * @param {string} xTitle
 * @param {string} yTitle
 * @param {boolean} [log] the y values are log10 of the data
 * @param {boolean} [logX] the x values are log10 of the data
 * @returns {{X: (v: number) => number, Y: (v: number) => number}} value → canvas pixels
 */
function axes(ctx, w, h, pw, ph, [x0, x1], [y0, y1], xTitle, yTitle, log = false, logX = false) {
  /** @param {number} v */
  const X = (v) => PAD.l + ((v - x0) / (x1 - x0)) * pw;
  /** @param {number} v */
  const Y = (v) => PAD.t + ph - ((v - y0) / (y1 - y0)) * ph;
  const xn = Math.max(2, Math.floor(pw / 70)), yn = Math.max(2, Math.floor(ph / 40));
  const xs = niceStepUp((x1 - x0) / xn);
  const ys = niceStepUp((y1 - y0) / yn);
  // A log axis ticks at 1-2-5 within a decade when it spans too few decades
  // for whole ones (a single "10" tick said nothing of the scale).
  const xTicks = logX ? ticksAt(logTicks(x0, x1, xn), logLabel) : ticksAt(tickValues(x0, x1, xs), (v) => tickLabel(v, xs));
  const yTicks = log ? ticksAt(logTicks(y0, y1, yn), logLabel) : ticksAt(tickValues(y0, y1, ys), (v) => tickLabel(v, ys));
  drawAxes(ctx, w, h, PAD, { xTicks, yTicks, X, Y, xTitle, yTitle });
  // Test hook: the tick labels drawn on each axis.
  const canvas = ctx.canvas;
  if (canvas?.dataset) {
    canvas.dataset.xTicks = JSON.stringify(xTicks.map(([, t]) => t));
    canvas.dataset.yTicks = JSON.stringify(yTicks.map(([, t]) => t));
    canvas.dataset.logX = String(logX);
    canvas.dataset.logY = String(log);
  }
  return { X, Y };
}

/**
 * A padded data range `[lo, hi]` of the finite values (from 0 with `zero`).
 * @param {number[]} values
 * @param {{zero?: boolean, pad?: number}} [options]
 * @returns {[number, number]}
 */
function range(values, { zero = false, pad = 0.06 } = {}) {
  const v = values.filter(Number.isFinite);
  let lo = v.length ? Math.min(...v) : 0;
  let hi = v.length ? Math.max(...v) : 1;
  if (zero) lo = Math.min(0, lo);
  if (hi - lo < 1e-9) { hi = lo + (Math.abs(lo) || 1) * 0.5; lo -= zero ? 0 : (Math.abs(lo) || 1) * 0.5; if (zero) lo = Math.min(0, lo); }
  const span = hi - lo;
  return [zero && lo >= 0 ? lo : lo - span * pad, hi + span * pad];
}

/**
 * Convergence: `history` is one number per evaluation, the best objective
 * found up to it (smaller is better), drawn as a step line; `all` (optional)
 * each evaluation's own objective, as faint dots.
 * @param {HTMLCanvasElement} canvas
 * @param {number[]} history
 * @param {number[]} [all]
 * @param {number | null} [budget] the x axis spans at least this many evaluations
 */
export function drawConvergence(canvas, history, all = [], budget = null) {
  const { ctx, w, h, pw, ph } = begin(canvas);
  if (!history.length || pw < 30 || ph < 30) {
    placeholder(ctx, w, h, 'Run the tuner to see its best objective per evaluation');
    return;
  }
  const n = Math.max(history.length, budget || 0);
  const finite = [...history, ...all].filter(Number.isFinite);
  // One episode of excess collisions or timeouts costs more than any
  // smoothness (the objective's penalty), so the values span decades: a log
  // axis when they are all positive and far apart.
  const lo = Math.min(...finite), hi = Math.max(...finite);
  const log = lo > 0 && hi / lo > 30;
  const t = log ? Math.log10 : (/** @type {number} */ v) => v;
  const [y0, y1] = range([t(lo), t(hi)]);
  const { X, Y: Yl } = axes(ctx, w, h, pw, ph, [0, n], [y0, y1], 'evaluations', log ? 'objective (log)' : 'objective', log);
  /** @param {number} v */
  const Y = (v) => Yl(t(v));
  ctx.save();
  ctx.beginPath(); ctx.rect(PAD.l, PAD.t, pw, ph); ctx.clip();
  ctx.fillStyle = 'rgba(86,97,115,0.35)';
  all.forEach((v, i) => {
    if (!Number.isFinite(v)) return;
    ctx.beginPath(); ctx.arc(X(i + 1), Math.max(PAD.t, Y(v)), 1.8, 0, 2 * Math.PI); ctx.fill();
  });
  ctx.beginPath();
  history.forEach((v, i) => {
    const x = X(i + 1), y = Y(v);
    if (i === 0) ctx.moveTo(X(0), y);
    else ctx.lineTo(x, Y(history[i - 1]));
    ctx.lineTo(x, y);
  });
  ctx.strokeStyle = COLORS.fuzzy; ctx.lineWidth = 2; ctx.stroke();
  ctx.restore();
}

/** The non-dominated subset of points (minimising both x and y), sorted by x.
 * @template {{x: number, y: number}} P
 * @param {P[]} points
 * @returns {P[]}
 */
export function front(points) {
  const sorted = points.filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y)).slice().sort((a, b) => a.x - b.x || a.y - b.y);
  const out = [];
  let best = Infinity;
  for (const p of sorted) if (p.y < best) { out.push(p); best = p.y; }
  return out;
}

/** @type {Record<string, {color: string, shape: MarkerShape}>} */
const REF_STYLE = {
  sign: { color: COLORS.sign, shape: 'square' },
  saturation: { color: COLORS.saturation, shape: 'diamond' },
  start: { color: PALETTE.ink, shape: 'triangle' },
  best: { color: '#138a4a', shape: 'star' },
};

/** Traces a marker of `shape` and size `r` at (x, y); the caller fills and strokes it.
 * @param {CanvasRenderingContext2D} ctx
 * @param {number} x
 * @param {number} y
 * @param {MarkerShape} shape
 * @param {number} r
 */
function marker(ctx, x, y, shape, r) {
  ctx.beginPath();
  if (shape === 'square') ctx.rect(x - r, y - r, 2 * r, 2 * r);
  else if (shape === 'diamond') { ctx.moveTo(x, y - r * 1.3); ctx.lineTo(x + r * 1.3, y); ctx.lineTo(x, y + r * 1.3); ctx.lineTo(x - r * 1.3, y); ctx.closePath(); }
  else if (shape === 'triangle') { ctx.moveTo(x, y - r * 1.3); ctx.lineTo(x + r * 1.2, y + r); ctx.lineTo(x - r * 1.2, y + r); ctx.closePath(); }
  else if (shape === 'star') {
    for (let k = 0; k < 10; k++) {
      const a = -Math.PI / 2 + (k * Math.PI) / 5, rr = k % 2 ? r * 0.5 : r * 1.5;
      if (k === 0) ctx.moveTo(x + rr * Math.cos(a), y + rr * Math.sin(a)); else ctx.lineTo(x + rr * Math.cos(a), y + rr * Math.sin(a));
    }
    ctx.closePath();
  } else ctx.arc(x, y, r, 0, 2 * Math.PI);
}

/**
 * The scatter. `points`: `{x: mean ω TV, y: collision rate, id}` of every
 * candidate; `refs`: `{key, label, x, y}` reference points (sign, saturation,
 * start, best); `selected`: the id of the previewed candidate. Returns the
 * screen positions of the candidates, for hit-testing clicks.
 * @param {HTMLCanvasElement} canvas
 * @param {ScatterPoint[]} points
 * @param {import('./driver.js').Reference[]} [refs]
 * @param {number | null} [selected]
 * @returns {ScreenPoint[]}
 */
export function drawScatter(canvas, points, refs = [], selected = null) {
  const { ctx, w, h, pw, ph } = begin(canvas);
  if ((!points.length && !refs.length) || pw < 30 || ph < 30) {
    placeholder(ctx, w, h, 'Every evaluated candidate appears here');
    return [];
  }
  const all = [...points, ...refs];
  // sign's total variation is typically an order of magnitude above the
  // candidates': a log axis then, so the candidates do not huddle at 0.
  const xv = all.map((p) => p.x).filter(Number.isFinite);
  const xlo = Math.min(...xv), xhi = Math.max(...xv);
  const logX = xlo > 0 && xhi / xlo > 20;
  const tx = logX ? Math.log10 : (/** @type {number} */ v) => v;
  const xr = logX ? range([tx(xlo), tx(xhi)]) : range(xv, { zero: true });
  const yr = range(all.map((p) => p.y), { zero: true });
  if (yr[1] < 0.05) yr[1] = 0.05;
  const ax = axes(ctx, w, h, pw, ph, xr, yr, logX ? 'mean ω total variation [rad/s] (log)' : 'mean ω total variation [rad/s]', 'collision rate', false, logX);
  /** @param {number} v */
  const X = (v) => ax.X(tx(v));
  const Y = ax.Y;
  ctx.save();
  ctx.beginPath(); ctx.rect(PAD.l, PAD.t, pw, ph); ctx.clip();
  /** @type {ScreenPoint[]} */
  const screen = [];
  ctx.fillStyle = 'rgba(0,114,178,0.30)';
  for (const p of points) {
    const sx = X(p.x), sy = Y(p.y);
    screen.push({ id: p.id, sx, sy });
    ctx.beginPath(); ctx.arc(sx, sy, 3, 0, 2 * Math.PI); ctx.fill();
  }
  // The front: a staircase through the non-dominated candidates.
  const f = front(points);
  if (f.length) {
    ctx.beginPath();
    f.forEach((p, i) => {
      if (i === 0) ctx.moveTo(X(p.x), PAD.t);
      ctx.lineTo(X(p.x), Y(p.y));
      const next = f[i + 1];
      ctx.lineTo(next ? X(next.x) : PAD.l + pw, Y(p.y));
    });
    ctx.strokeStyle = COLORS.fuzzy; ctx.lineWidth = 1.6; ctx.stroke();
    ctx.fillStyle = COLORS.fuzzy;
    for (const p of f) { ctx.beginPath(); ctx.arc(X(p.x), Y(p.y), 3.6, 0, 2 * Math.PI); ctx.fill(); }
  }
  const sel = points.find((p) => p.id === selected);
  if (sel) {
    ctx.beginPath(); ctx.arc(X(sel.x), Y(sel.y), 7, 0, 2 * Math.PI);
    ctx.strokeStyle = '#009E73'; ctx.lineWidth = 2.5; ctx.stroke(); // the preview's colour (preview.js)
  }
  ctx.restore();
  ctx.font = '600 11px system-ui, sans-serif';
  ctx.textBaseline = 'middle';
  // Reference points can sit close together (the start and the tuned
  // controller often do): their labels are kept apart.
  const labels = new LabelPlacer();
  labels.clear(w, h);
  for (const r of refs) {
    if (!Number.isFinite(r.x) || !Number.isFinite(r.y)) continue;
    const st = REF_STYLE[r.key] ?? REF_STYLE.start;
    const sx = X(r.x), sy = Y(r.y);
    marker(ctx, sx, sy, st.shape, 5);
    ctx.fillStyle = st.color; ctx.fill();
    ctx.strokeStyle = '#fff'; ctx.lineWidth = 1.2; ctx.stroke();
    const right = sx < PAD.l + pw - 90;
    ctx.textAlign = right ? 'left' : 'right';
    ctx.fillStyle = st.color;
    const at = labels.place(r.label, sx + (right ? 9 : -9), sy - 8, ctx.measureText(r.label).width, 14, right ? 'left' : 'right');
    ctx.fillText(r.label, at.x, at.y);
  }
  return screen;
}
