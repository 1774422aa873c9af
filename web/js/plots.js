// @ts-check
// Time plots on a shared time axis: ω(t) (the paper's Figs. 14–15), x(t) and
// y(t) of robots and obstacles (Fig. 13), and e(t). The Rust renderer draws
// them (Sim.drawPlot, on the canvas through web-sys) from the run's
// recording; what stays here is each plot's canvas size, its y range (which
// only grows while the run plays, so lines do not jump), the shared time
// axis, and redrawing only when something shown changed: the plot without
// its cursor is kept in a layer, and a seek only copies it and draws the
// cursor.

import { fitCanvas } from './dom.js';
import { niceCeil } from './format.js';

/** The renderer's plot margins (crates/fuzzynav-draw/src/plot.rs, MARGINS). */
const M = { l: 48, r: 10, t: 8, b: 24 };

class TimePlot {
  constructor(canvas, kind) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.kind = kind;
    // The plot without its cursor, redrawn only when its data or axes
    // change; the cursor is drawn over a copy of it, so seeking redraws no
    // data.
    this.layer = document.createElement('canvas');
    this.lctx = this.layer.getContext('2d');
    this.key = '';
    this.y0 = Infinity;
    this.y1 = -Infinity;
  }

  /** @param {App} app */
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
    const key = [w, h, dpr, tAxis, this.y0, this.y1, tHead, app.docVersion].join('|');
    if (force || key !== this.key) {
      this.key = key;
      // Reallocating the layer's bitmap every frame of a run cost more than
      // drawing the plot: resize it only when the canvas did, else clear it.
      if (this.layer.width !== this.canvas.width || this.layer.height !== this.canvas.height) {
        this.layer.width = this.canvas.width;
        this.layer.height = this.canvas.height;
      } else {
        this.lctx.setTransform(1, 0, 0, 1, 0, 0);
        this.lctx.clearRect(0, 0, this.layer.width, this.layer.height);
      }
      this.lctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      app.sim.drawPlot(this.lctx, this.kind, w, h, tAxis, this.y0, this.y1, tHead, NaN);
    } else if (fd.t === this.cursorT) {
      return;
    }
    this.cursorT = fd.t;
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.layer, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    app.sim.drawPlotCursor(ctx, w, h, tAxis, fd.t);
  }
}

export class TimePlots {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.plots = ['omega', 'x', 'y', 'e'].map((k) => new TimePlot(document.getElementById(`plot-${k}`), k));
    this.tAxis = 20;
    this.showE = true;
    this.resetAxis();
    const ro = new ResizeObserver(() => app.invalidate('plots'));
    for (const p of this.plots) ro.observe(p.canvas);
  }

  resetAxis() {
    const d = this.app.doc;
    this.tAxis = d ? Math.min(d.t_max, 20) : 20;
    for (const p of this.plots) { p.y0 = Infinity; p.y1 = -Infinity; p.key = ''; }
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
      if (p.kind === 'e' && !this.showE) { p.key = ''; continue; }
      p.update(app, this.tAxis, force || grown);
    }
  }

  /** The time under client x on a plot's canvas (the timeline seeks there). */
  timeAt(canvas, clientX) {
    const r = canvas.getBoundingClientRect();
    const x = clientX - r.left - canvas.clientLeft;
    return ((x - M.l) / Math.max(1, r.width - M.l - M.r)) * this.tAxis;
  }
}
