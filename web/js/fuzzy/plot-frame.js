// @ts-check
// What the fuzzy editor's three plots share: a plot's frame (its canvas,
// margins, data-to-pixel mapping and a cached static layer), the e axis's
// ticks, and how a number is shown.

import { fitCanvas } from '../shared/dom.js';
import { piLabel } from '../shared/number-format.js';
import { beginPlot, drawAxes, ticksAt } from '../shared/chart.js';

export const HALF_PI = Math.PI / 2;
/** The plots' margins, px. */
export const M = { l: 44, r: 12, t: 12, b: 24 };

/** A plot's canvas and its mapping between data and pixels. */
export class PlotFrame {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    /** The offscreen layer of the static parts, made on first use. @type {HTMLCanvasElement | undefined} */
    this.layer = undefined;
    /** What the layer was drawn for. @type {string} */
    this.layerKey = '';
    this.w = 1; this.h = 1; this.dpr = 1;
    this.x0 = -HALF_PI; this.x1 = HALF_PI; this.y0 = 0; this.y1 = 1;
  }

  begin() {
    const { w, h, dpr } = beginPlot(this.canvas, this.ctx);
    this.w = w; this.h = h; this.dpr = dpr;
    return this.ctx;
  }

  /** Draws the parts that only change with `key` (axes, curves) once into an
   *  offscreen layer, then copies that layer to the canvas: each frame only
   *  the live markers are drawn on top. Returns the canvas's context with the
   *  plot's transform.
   * @param {string} key
   * @param {(ctx: CanvasRenderingContext2D) => void} drawStatic
   * @returns {CanvasRenderingContext2D} */
  cached(key, drawStatic) {
    const { w, h, dpr } = fitCanvas(this.canvas);
    this.w = w; this.h = h; this.dpr = dpr;
    const full = `${w}|${h}|${dpr}|${key}`;
    if (!this.layer) {
      this.layer = document.createElement('canvas');
      this.layerKey = '';
    }
    const main = this.ctx;
    if (full !== this.layerKey) {
      this.layerKey = full;
      this.layer.width = this.canvas.width;
      this.layer.height = this.canvas.height;
      // The static parts draw through this.ctx, so point it at the layer.
      this.ctx = this.layer.getContext('2d');
      try {
        drawStatic(this.begin());
      } finally {
        this.ctx = main;
      }
    }
    main.setTransform(1, 0, 0, 1, 0, 0);
    main.drawImage(this.layer, 0, 0);
    main.setTransform(dpr, 0, 0, dpr, 0, 0);
    return main;
  }

  /** @param {number} x data @returns {number} px */
  px(x) { return M.l + ((x - this.x0) / (this.x1 - this.x0)) * (this.w - M.l - M.r); }
  /** @param {number} y data @returns {number} px */
  py(y) { return M.t + (1 - (y - this.y0) / (this.y1 - this.y0)) * (this.h - M.t - M.b); }
  /** @param {number} px @returns {number} data */
  ix(px) { return this.x0 + ((px - M.l) / (this.w - M.l - M.r)) * (this.x1 - this.x0); }
  /** @param {number} py @returns {number} data */
  iy(py) { return this.y0 + (1 - (py - M.t) / (this.h - M.t - M.b)) * (this.y1 - this.y0); }

  /**
   * @param {import('../shared/chart.js').Tick[]} xTicks
   * @param {import('../shared/chart.js').Tick[]} yTicks
   * @param {string} xTitle
   * @param {string} yTitle
   */
  axes(xTicks, yTicks, xTitle, yTitle) {
    drawAxes(this.ctx, this.w, this.h, M, { xTicks, yTicks, X: (v) => this.px(v), Y: (v) => this.py(v), xTitle, yTitle });
  }

  /** A pointer event's position on the canvas, CSS px.
   * @param {MouseEvent} e
   * @returns {[number, number]} */
  pos(e) {
    const c = this.canvas;
    const r = c.getBoundingClientRect();
    return [e.clientX - r.left - c.clientLeft, e.clientY - r.top - c.clientTop];
  }

  /** Client coordinates of a plot point (test hook).
   * @param {number} x
   * @param {number} y */
  toClient(x, y) {
    const c = this.canvas;
    const r = c.getBoundingClientRect();
    return { x: r.left + c.clientLeft + this.px(x), y: r.top + c.clientTop + this.py(y) };
  }
}

/** The e axis's ticks, at multiples of π/4 over the input universe. */
export const E_TICKS = ticksAt([-HALF_PI, -Math.PI / 4, 0, Math.PI / 4, HALF_PI], piLabel);

/** A number as shown: values below the display precision read 0 (their
 *  exact value goes in a tooltip), so rounding noise such as 2.2e-16 never
 *  looks like a result.
 * @param {number | null | undefined} v
 * @param {number} [digits]
 * @returns {string} */
export function shown(v, digits = 4) {
  if (v === null || v === undefined) return '—';
  if (!Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  if (a < 0.5 * 10 ** -digits) return '0';
  if (a >= 1e5) return v.toExponential(2);
  return String(Number(v.toFixed(digits)));
}

