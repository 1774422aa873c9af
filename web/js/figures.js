// @ts-check
// Figures to keep: the scene and each time plot as PNG at 2× and as SVG,
// with axes, labels and a legend, and the run's trace CSV. Both formats are
// drawn by the page's own drawing functions (scene-draw.js, plots.js) from the
// same data as the screen: PNG on a 2× canvas, SVG on the recording context
// of svg.js. The figure shows the step shown (the scene) or the whole
// recorded run (the plots), at the view on screen.

import { download, safeFileName } from './dom.js';
import { fmtFixed } from './format.js';
import { COLORS, PALETTE } from './theme.js';
import { PLOT_MARGINS as M } from './plots.js';
import { SvgContext, SvgPath2D } from './svg.js';
import { drawLegend } from './plot.js';
import { drawAxesTitles, drawGrid, drawItems } from './scene-draw.js';

/** Line styles per controller in figures, so they stay apart in greyscale print. */
export const FIGURE_DASH = { fuzzy: [], sign: [7, 3], saturation: [2, 2, 7, 2] };

const PNG_SCALE = 2;

export const FIGURES = [
  { id: 'scene', label: 'Scene' },
  { id: 'omega', label: 'ω(t)' },
  { id: 'x', label: 'x(t)' },
  { id: 'y', label: 'y(t)' },
  { id: 'e', label: 'e(t)' },
];

/** Runs `draw` with window.Path2D replaced by the SVG stand-in (drawing code builds Path2D objects). */
function withSvgPaths(draw) {
  const real = window.Path2D;
  // The stand-in has the subset of Path2D the drawing code calls.
  window.Path2D = /** @type {typeof Path2D} */ (/** @type {unknown} */ (SvgPath2D));
  try {
    return draw();
  } finally {
    window.Path2D = real;
  }
}

/** @typedef {import('./plot.js').LegendEntry} LegendEntry */

/**
 * @param {Scenario} doc
 * @returns {LegendEntry[]}
 */
function controllerEntries(doc) {
  return doc.controllers.map((c) => [COLORS[c], FIGURE_DASH[c] ?? [], c]);
}

/** Draws the scene as shown into `ctx` (w × h CSS px, transform already set).
 * @param {App} app
 */
function drawScene(app, ctx, w, h) {
  const scene = app.scene;
  const keep = { ctx: scene.ctx, cssWidth: scene.cssWidth, cssHeight: scene.cssHeight };
  scene.ctx = ctx; scene.cssWidth = w; scene.cssHeight = h;
  try {
    const d = app.doc, fd = app.frame;
    ctx.fillStyle = PALETTE.sceneBg;
    ctx.fillRect(0, 0, w, h);
    // As scene-draw.js's drawScene draws the screen, minus the selection
    // and the cached background layer.
    drawGrid(scene);
    drawItems(scene, d, fd, app.showOverlay ? fd.plan : null);
    drawAxesTitles(scene);
    /** @type {LegendEntry[]} */
    const entries = [
      ...d.controllers.map((c) => /** @type {LegendEntry} */ ([COLORS[c], [], `${c} robot and trail`])),
      [PALETTE.obstacleStroke, [], 'obstacle'],
    ];
    if (app.showInflated) entries.push([PALETTE.inflated, [4, 4], 'inflated radius', 1]);
    drawLegend(ctx, entries, w - 8, 8);
    ctx.font = '600 12px system-ui, sans-serif';
    ctx.fillStyle = PALETTE.ink;
    ctx.textAlign = 'left'; ctx.textBaseline = 'top';
    ctx.fillText(`${d.name} · t = ${fmtFixed(fd.t, 2)} s`, 42, 8);
  } finally {
    Object.assign(scene, keep);
  }
}

/** Draws time plot `kind` (the whole recorded run) into `ctx`.
 * @param {App} app
 */
function drawPlot(app, kind, ctx, w, h) {
  const plot = app.plots.plots.find((p) => p.kind === kind);
  const tAxis = app.plots.tAxis;
  const keep = { lctx: plot.lctx, w: plot.w, h: plot.h, y0: plot.y0, y1: plot.y1 };
  plot.lctx = ctx; plot.w = w; plot.h = h;
  // A plot switched off on screen has no range yet.
  if (!(plot.y1 > plot.y0)) { plot.y0 = -Math.PI / 2; plot.y1 = Math.PI / 2; }
  try {
    const d = app.doc;
    plot.redrawAxes(ctx, tAxis);
    ctx.save();
    ctx.beginPath();
    ctx.rect(M.l, M.t, w - M.l - M.r, h - M.t - M.b);
    ctx.clip();
    if ((kind === 'x' || kind === 'y') && d.obstacles.length) {
      // Obstacles move in straight lines: from t = 0 to the furthest time simulated.
      const k = kind === 'x' ? 0 : 1;
      const tEnd = app.sim.headTime();
      const a = app.sim.obstaclesAt(0), b = app.sim.obstaclesAt(tEnd);
      ctx.setLineDash([2, 3]);
      ctx.strokeStyle = PALETTE.obstacleStroke; ctx.lineWidth = 1.2;
      ctx.beginPath();
      for (let i = 0; i < d.obstacles.length; i += 1) {
        ctx.moveTo(plot.px(0, tAxis), plot.py(a[2 * i + k]));
        ctx.lineTo(plot.px(tEnd, tAxis), plot.py(b[2 * i + k]));
      }
      ctx.stroke();
      ctx.setLineDash([]);
    }
    // Last controller first, so the first (fuzzy, by default) is on top of
    // the others' chattering.
    for (let i = app.histories.length - 1; i >= 0; i -= 1) {
      const hs = app.histories[i];
      const c = d.controllers[i];
      ctx.setLineDash(FIGURE_DASH[c] ?? []);
      plot.segment(hs, 0, hs.len, tAxis, COLORS[c]);
    }
    ctx.setLineDash([]);
    ctx.restore();
    const entries = controllerEntries(d).map(([c, dash, text]) => /** @type {LegendEntry} */ ([c, dash, text, 1.6]));
    if ((kind === 'x' || kind === 'y') && d.obstacles.length) entries.push([PALETTE.obstacleStroke, [2, 3], 'obstacles', 1.2]);
    drawLegend(ctx, entries, w - M.r - 6, M.t + 6);
  } finally {
    Object.assign(plot, keep);
  }
}

/** The figure's on-screen size (CSS px).
 * @param {App} app
 */
function sizeOf(app, id) {
  const canvas = id === 'scene' ? app.scene.canvas : app.plots.plots.find((p) => p.kind === id).canvas;
  const r = canvas.getBoundingClientRect();
  // A plot hidden on screen (e(t) switched off) is drawn at a paper-friendly size.
  return { w: Math.round(r.width) || 720, h: Math.round(r.height) || 240 };
}

/** @param {App} app */
function draw(app, id, ctx, w, h) {
  if (id === 'scene') drawScene(app, ctx, w, h);
  else drawPlot(app, id, ctx, w, h);
}

/** The figure as SVG text.
 * @param {App} app
 */
export function figureSvg(app, id) {
  const { w, h } = sizeOf(app, id);
  const ctx = new SvgContext(w, h);
  withSvgPaths(() => draw(app, id, ctx, w, h));
  return ctx.toString();
}

/** The figure as a PNG Blob at PNG_SCALE× its on-screen size.
 * @param {App} app
 */
export function figurePng(app, id) {
  const { w, h } = sizeOf(app, id);
  const canvas = document.createElement('canvas');
  canvas.width = w * PNG_SCALE;
  canvas.height = h * PNG_SCALE;
  const ctx = canvas.getContext('2d');
  ctx.setTransform(PNG_SCALE, 0, 0, PNG_SCALE, 0, 0);
  draw(app, id, ctx, w, h);
  return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the PNG could not be encoded'))), 'image/png'));
}

/** @param {App} app */
function fileBase(app, id) {
  const t = fmtFixed(app.sim.time(), 1);
  return safeFileName(`${app.doc.name}-${id}${id === 'scene' ? `-t${t}` : ''}`, '');
}

/** Wires the figure and trace controls (#fig-select, #btn-fig-png, #btn-fig-svg, #btn-trace-csv).
 * @param {App} app
 */
export function bindFigures(app) {
  const $ = (id) => document.getElementById(id);
  const select = /** @type {HTMLSelectElement} */ ($('fig-select'));
  const busy = (f) => async () => {
    try {
      await f();
    } catch (err) {
      app.notice('error', 'Could not save the figure', err.message || String(err));
    }
  };
  $('btn-fig-png').addEventListener('click', busy(async () => {
    const blob = await figurePng(app, select.value);
    download(fileBase(app, select.value) + '.png', blob, 'image/png');
  }));
  $('btn-fig-svg').addEventListener('click', busy(() => {
    download(fileBase(app, select.value) + '.svg', figureSvg(app, select.value), 'image/svg+xml');
  }));
  $('btn-trace-csv').addEventListener('click', busy(() => {
    const edited = app.sim.editCount() > 0;
    download(safeFileName(`${app.doc.name}-trace`, '.csv'), app.sim.runTraceCsv(), 'text/csv');
    if (edited) {
      app.notice('info', 'Trace of the run as it happened',
        'This run was edited mid-run, so the file has each step as it was computed (edits in force from the step they were made at), completed to the end with the parameters now: `fuzzynav run --trace` of the current document alone would differ.',
        { timeout: 8000, id: 'trace-edited' });
    }
  }));
}
