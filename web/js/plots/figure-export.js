// @ts-check
// Figures to keep: the scene and each time plot as SVG and as PNG at 2×,
// and the run's trace CSV. The SVG is the Rust renderer's (crates/
// fuzzynav-draw, through the whole wasm module's `figureSvg`): the same
// bytes as `fuzzynav figure` for the same document, kind, size and time
// (spec §15). The PNG is that SVG rasterised by the browser on a 2× canvas.
// A download is the figure at its on-screen size and the time shown.

import { download, safeFileName } from '../shared/dom.js';
import { fmtFixed } from '../shared/number-format.js';
import { loadFullWasm } from '../wasm-full.js';

const PNG_SCALE = 2;

export const FIGURES = [
  { id: 'scene', label: 'Scene' },
  { id: 'omega', label: 'ω(t)' },
  { id: 'x', label: 'x(t)' },
  { id: 'y', label: 'y(t)' },
  { id: 'e', label: 'e(t)' },
];

/** The CLI's default sizes (`fuzzynav figure` without --width/--height). */
const DEFAULT_SIZE = { scene: { w: 720, h: 540 }, plot: { w: 720, h: 260 } };

/** The figure's on-screen size (CSS px).
 * @param {App} app
 * @param {string} id the figure: `scene` or a time plot's kind
 * @returns {{w: number, h: number}}
 */
function sizeOf(app, id) {
  const canvas = id === 'scene' ? app.scene.canvas : document.getElementById(`plot-${id}`);
  const r = canvas ? canvas.getBoundingClientRect() : { width: 0, height: 0 };
  // A plot hidden on screen (e(t) switched off) is drawn at the CLI's size.
  const d = id === 'scene' ? DEFAULT_SIZE.scene : DEFAULT_SIZE.plot;
  return { w: Math.round(r.width) || d.w, h: Math.round(r.height) || d.h };
}

/**
 * The figure `kind` of the current document as SVG text: `width` × `height`
 * CSS pixels (default the CLI's, 720 × 540 for the scene, 720 × 260 for a
 * plot) at time `t` (default the end of the run), the same bytes as
 * `fuzzynav figure DOC --kind KIND --width W --height H [--t T]`.
 * @param {App} app
 * @param {string} kind scene, omega, x, y or e
 * @param {{width?: number, height?: number, t?: number | null}} [opts]
 * @returns {Promise<string>}
 */
export async function figureSvg(app, kind, opts = {}) {
  if (opts === null || typeof opts !== 'object') throw new Error('figureSvg options must be an object {width, height, t}');
  const w = await loadFullWasm();
  const d = kind === 'scene' ? DEFAULT_SIZE.scene : DEFAULT_SIZE.plot;
  return w.figureSvg(app.doc, String(kind), opts.width ?? d.w, opts.height ?? d.h, opts.t ?? undefined);
}

/** The figure as shown: on-screen size, the time shown.
 * @param {App} app
 * @param {string} id the figure: `scene` or a time plot's kind
 */
function shownFigure(app, id) {
  const { w, h } = sizeOf(app, id);
  return { width: w, height: h, t: app.sim.time() };
}

/** An SVG rasterised at PNG_SCALE× its size, as a PNG Blob.
 * @param {string} svg
 * @param {number} width CSS px
 * @param {number} height CSS px
 * @returns {Promise<Blob>} */
async function svgToPng(svg, width, height) {
  const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  try {
    const img = new Image();
    img.src = url;
    await img.decode();
    const canvas = document.createElement('canvas');
    canvas.width = width * PNG_SCALE;
    canvas.height = height * PNG_SCALE;
    const ctx = canvas.getContext('2d');
    ctx.drawImage(img, 0, 0, canvas.width, canvas.height);
    return await new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the PNG could not be encoded'))), 'image/png'));
  } finally {
    URL.revokeObjectURL(url);
  }
}

/** The console API's figure function (merged into window.playground).
 * @param {App} app
 */
export function figuresApi(app) {
  return {
    /** The figure `kind` as SVG text: {width, height, t}, as `fuzzynav figure`. */
    /** @param {string} kind @param {{width?: number, height?: number, t?: number}} [opts] */
    figureSvg: (kind, opts) => figureSvg(app, kind, opts),
  };
}

/** Says, once per download, that a figure of an edited run is of the document as it is now.
 * @param {App} app
 */
function noteEdited(app) {
  if (app.sim.editCount() > 0) {
    app.notice('info', 'Figure of the document as it is now',
      'This run was edited mid-run; a figure is drawn from the current document run from t = 0, as `fuzzynav figure` draws it, so it can differ from the run on screen.',
      { timeout: 8000, id: 'figure-edited' });
  }
}

/** @param {App} app @param {string} id the figure */
function fileBase(app, id) {
  const t = fmtFixed(app.sim.time(), 1);
  return safeFileName(`${app.doc.name}-${id}-t${t}`, '');
}

/** Wires the figure and trace controls (#fig-select, #btn-fig-png, #btn-fig-svg, #btn-trace-csv).
 * @param {App} app
 */
export function bindFigures(app) {
  /** @param {string} id */
  const $ = (id) => document.getElementById(id);
  const select = /** @type {HTMLSelectElement} */ ($('fig-select'));
  /** @param {() => Promise<void> | void} f */
  const busy = (f) => async () => {
    try {
      await f();
    } catch (err) {
      app.notice('error', 'Could not save the figure', err.message || String(err));
    }
  };
  $('btn-fig-png').addEventListener('click', busy(async () => {
    const id = select.value;
    const o = shownFigure(app, id);
    const svg = await figureSvg(app, id, o);
    const blob = await svgToPng(svg, o.width, o.height);
    download(fileBase(app, id) + '.png', blob, 'image/png');
    noteEdited(app);
  }));
  $('btn-fig-svg').addEventListener('click', busy(async () => {
    const id = select.value;
    const svg = await figureSvg(app, id, shownFigure(app, id));
    download(fileBase(app, id) + '.svg', svg, 'image/svg+xml');
    noteEdited(app);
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
