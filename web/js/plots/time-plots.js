// @ts-check
// Time plots on a shared time axis: ω(t) (the paper's Figs. 14–15), x(t) and
// y(t) of robots and obstacles (Fig. 13), and e(t). The Rust renderer draws
// them (Sim.drawPlot, on the canvas through web-sys) from the run's
// recording; what stays here is each plot's canvas size, its y range (which
// only grows while the run plays, so lines do not jump), the shared time
// axis, and drawing only what changed: while a run plays, each frame redraws
// only the strip of pixel columns its new rows reach (Sim.drawPlotStrip); the plot is
// drawn whole only when its size, axes or document change; the cursor is on
// a canvas of its own over the plot, so a seek redraws no data.

import { fitCanvas } from '../shared/dom.js';
import { niceCeil } from '../shared/number-format.js';

/** The renderer's plot margins (crates/fuzzynav-draw/src/plot.rs, MARGINS). */
const M = { l: 48, r: 10, t: 8, b: 24 };

class TimePlot {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {string} kind the renderer's plot kind: omega, x, y or e
   */
  constructor(canvas, kind) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.kind = kind;
    // The cursor lives on a canvas of its own laid over the plot, so moving
    // it (every frame of a run, every seek) touches no data pixels, and the
    // plot canvas keeps what it drew: a playing run only adds its new rows.
    this.over = document.createElement('canvas');
    this.over.className = 'plot-cursor';
    this.over.setAttribute('aria-hidden', 'true');
    canvas.after(this.over);
    this.octx = this.over.getContext('2d');
    this.key = '';
    /** The head time the plot canvas has been drawn up to (NaN: nothing). */
    this.drawnTo = NaN;
    this.cursorKey = '';
    /** Where the overlay was last put (left|top|width|height). */
    this.placed = '';
    this.y0 = Infinity;
    this.y1 = -Infinity;
  }

  /**
   * @param {App} app
   * @param {number} tAxis the shared time axis's end, s
   * @param {boolean} force draw the plot whole
   */
  update(app, tAxis, force) {
    const { w, h, dpr } = fitCanvas(this.canvas);
    const fd = app.frame;
    const tHead = fd.tHead ?? fd.t;
    const [lo, hi] = app.sim.plotRange(this.kind, tHead);
    if (this.kind === 'omega' || force || !(this.y1 > this.y0)) {
      this.y0 = lo; this.y1 = hi;
    } else if (lo < this.y0 || hi > this.y1) {
      this.y0 = Math.min(lo, this.y0); this.y1 = Math.max(hi, this.y1);
    }
    // What the drawn pixels depend on besides the head's time: a change
    // means drawing the plot whole; a later head only adds rows.
    const key = [w, h, dpr, tAxis, this.y0, this.y1, app.docVersion].join('|');
    const ctx = this.ctx;
    if (force || key !== this.key || !(tHead >= this.drawnTo)) {
      this.key = key;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      app.sim.drawPlot(ctx, this.kind, w, h, tAxis, this.y0, this.y1, tHead, NaN);
      this.drawnTo = tHead;
    } else if (tHead > this.drawnTo) {
      // Redraw from the pixel column that held the last row drawn (it was
      // drawn part way) to just past the new head: whole columns, each as a
      // whole drawing gives it, so the layering of the robots' lines holds.
      // The recording's last row lags the head by a step (a step records
      // the state it started from), so the strip starts two steps back.
      /** @param {number} t */
      const px = (t) => M.l + (t / tAxis) * (w - M.l - M.r);
      const x0 = Math.floor(px(Math.max(0, this.drawnTo - 2 * app.doc.dt)));
      const x1 = Math.floor(px(tHead)) + 2;
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      app.sim.drawPlotStrip(ctx, this.kind, w, h, tAxis, this.y0, this.y1, tHead, x0, x1);
      this.drawnTo = tHead;
    }
    this.drawCursor(app, w, h, dpr, tAxis, fd.t);
  }

  /** The cursor at t on the overlay, placed over the plot canvas's drawing area.
   * @param {App} app
   * @param {number} w CSS px
   * @param {number} h CSS px
   * @param {number} dpr
   * @param {number} tAxis s
   * @param {number} t s */
  drawCursor(app, w, h, dpr, tAxis, t) {
    const c = this.canvas, o = this.over;
    // Placed only when the plot's box moved or resized (writing the
    // overlay's styles every frame cost more than drawing its line).
    const left = c.offsetLeft + c.clientLeft, top = c.offsetTop + c.clientTop;
    const place = [left, top, w, h].join('|');
    const ckey = [dpr, tAxis, t].join('|');
    if (ckey === this.cursorKey && place === this.placed) return;
    this.cursorKey = ckey;
    if (o.width !== c.width || o.height !== c.height) {
      o.width = c.width;
      o.height = c.height;
    }
    if (place !== this.placed) {
      this.placed = place;
      const st = o.style;
      st.left = `${left}px`;
      st.top = `${top}px`;
      st.width = `${w}px`;
      st.height = `${h}px`;
    }
    const ctx = this.octx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, o.width, o.height);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    app.sim.drawPlotCursor(ctx, w, h, tAxis, t);
  }
}

export class TimePlots {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.plots = ['omega', 'x', 'y', 'e'].map((k) => new TimePlot(/** @type {HTMLCanvasElement} */ (document.getElementById(`plot-${k}`)), k));
    this.tAxis = 20;
    this.showE = true;
    this.resetAxis();
    const ro = new ResizeObserver(() => app.invalidate('plots'));
    for (const p of this.plots) ro.observe(p.canvas);
  }

  resetAxis() {
    const d = this.app.doc;
    this.tAxis = d ? Math.min(d.t_max, 20) : 20;
    for (const p of this.plots) { p.y0 = Infinity; p.y1 = -Infinity; p.key = ''; p.cursorKey = ''; p.placed = ''; }
  }

  update(force = false) {
    const app = this.app;
    const t = app.frame.tHead ?? app.frame.t;
    let grown = false;
    if (t > this.tAxis) {
      this.tAxis = Math.min(app.doc.t_max, niceCeil(t * 1.5));
      if (this.tAxis < t) this.tAxis = niceCeil(t);
      grown = true;
    }
    for (const p of this.plots) {
      if (p.kind === 'e' && !this.showE) { p.key = ''; p.cursorKey = ''; p.placed = ''; continue; }
      p.update(app, this.tAxis, force || grown);
    }
  }

  /** The component contract (App.register): the plots follow the run when dirty. */
  render() {
    this.update();
  }

  /** The time under client x on a plot's canvas (the timeline seeks there).
   * @param {HTMLCanvasElement} canvas
   * @param {number} clientX
   * @returns {number} s */
  timeAt(canvas, clientX) {
    const r = canvas.getBoundingClientRect();
    const x = clientX - r.left - canvas.clientLeft;
    return ((x - M.l) / Math.max(1, r.width - M.l - M.r)) * this.tAxis;
  }
}
