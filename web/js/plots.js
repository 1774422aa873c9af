// @ts-check
// Time plots on a shared time axis: ω(t) (the paper's Figs. 14–15), x(t) and
// y(t) of robots and obstacles (Fig. 13), and e(t). Each plot keeps an
// offscreen data layer; each frame redraws only its strip from just before
// the previous "now" to the right edge (as a full redraw would draw it
// there); it is redrawn in full when an axis changes, after an edit, or when
// the run is reset.

import { fitCanvas } from './dom.js';
import { niceStep, niceCeil, piLabel, fmt, ticks as tickValues } from './format.js';
import { COLORS, PALETTE } from './theme.js';
import { drawAxes, ticksAt } from './plot.js';

const M = { l: 48, r: 10, t: 8, b: 24 };

class TimePlot {
  constructor(canvas, kind, yTitle) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.kind = kind;
    this.yTitle = yTitle;
    this.layer = document.createElement('canvas');
    this.lctx = this.layer.getContext('2d');
    this.key = '';
    this.prevT = NaN;
    this.y0 = -1;
    this.y1 = 1;
    this.w = 1; this.h = 1; this.dpr = 1;
  }

  column(hs) {
    return hs[this.kind];
  }

  px(t, tAxis) {
    return M.l + (t / tAxis) * (this.w - M.l - M.r);
  }

  py(v) {
    return M.t + (1 - (v - this.y0) / (this.y1 - this.y0)) * (this.h - M.t - M.b);
  }

  /** Symmetric or padded range that contains [lo, hi]; grows only, until reset. */
  wantRange(lo, hi) {
    if (this.kind === 'omega' || this.kind === 'e') return;
    if (lo < this.y0 || hi > this.y1) {
      const pad = Math.max(0.5, 0.08 * (hi - lo));
      const step = niceStep((hi - lo + 2 * pad) / 4);
      this.y0 = Math.floor((lo - pad) / step) * step;
      this.y1 = Math.ceil((hi + pad) / step) * step;
    }
  }

  redrawAxes(ctx, tAxis) {
    const w = this.w, h = this.h;
    ctx.fillStyle = PALETTE.plotBg;
    ctx.fillRect(0, 0, w, h);
    let yTicks;
    if (this.kind === 'e') {
      const q = this.y1 >= Math.PI - 1e-9 ? Math.PI / 2 : this.y1 >= Math.PI / 2 - 1e-9 ? Math.PI / 4 : this.y1 / 2;
      yTicks = ticksAt(tickValues(-this.y1, this.y1, q), piLabel);
    } else {
      const st = niceStep((this.y1 - this.y0) / 4);
      yTicks = ticksAt(tickValues(this.y0, this.y1, st), (v) => fmt(v, 3).replace('-', '−'));
    }
    // The t axis title sits in the bottom-left corner, under the y labels,
    // so no tick label can run into it (issue 14, defect 12).
    const ts = niceStep(tAxis / Math.max(2, Math.floor((w - M.l - M.r) / 70)));
    const xTicks = ticksAt(tickValues(0, tAxis, ts), (t) => fmt(t, 2));
    drawAxes(ctx, w, h, M, {
      xTicks, yTicks, X: (t) => this.px(t, tAxis), Y: (v) => this.py(v),
      xTitle: 't [s]', yTitle: this.yTitle, yGrid: PALETTE.gridMajor, xTitleAt: 'corner',
    });
    if (this.kind === 'omega' && this.omegaMax) {
      // The ±ω_max saturation levels.
      ctx.setLineDash([4, 4]);
      ctx.strokeStyle = PALETTE.gridAxis;
      ctx.beginPath();
      for (const v of [this.omegaMax, -this.omegaMax]) { ctx.moveTo(M.l, this.py(v)); ctx.lineTo(w - M.r, this.py(v)); }
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }

  /** Folds `visit` over every history row into [lo, hi], visiting only rows
   *  added since the last call (all of them again after a reset). */
  scanned(hist, visit, init) {
    const versions = hist.map((hs) => hs.version).join(',');
    const stale = versions !== this.scanVersions || hist.some((hs, i) => hs.len < (this.scanLen[i] ?? 0));
    if (stale) {
      this.scanVersions = versions;
      this.scanLen = hist.map(() => 0);
      this.scanRange = [init, init === Infinity ? -Infinity : init];
    }
    const r = this.scanRange;
    hist.forEach((hs, i) => {
      for (let k = this.scanLen[i]; k < hs.len; k += 1) visit(hs, k, r);
      this.scanLen[i] = hs.len;
    });
    return r;
  }

  /** Draws rows [from, to) of a history onto the data layer (from ≥ 1 joins the previous point). */
  segment(hs, from, to, tAxis, color) {
    const ctx = this.lctx;
    const col = this.column(hs);
    if (to - from < 1) return;
    const start = Math.max(0, from - 1);
    ctx.beginPath();
    ctx.moveTo(this.px(hs.t[start], tAxis), this.py(col[start]));
    for (let k = start + 1; k < to; k += 1) ctx.lineTo(this.px(hs.t[k], tAxis), this.py(col[k]));
    if (to - start === 1) ctx.lineTo(this.px(hs.t[start], tAxis) + 0.5, this.py(col[start]));
    ctx.strokeStyle = color;
    ctx.lineWidth = 1.4;
    ctx.lineJoin = 'round';
    ctx.stroke();
  }

  /** @param {App} app */
  update(app, tAxis, force) {
    const { w, h, dpr } = fitCanvas(this.canvas);
    const d = app.doc;
    const hist = app.histories;
    if (this.kind === 'omega') {
      this.omegaMax = d.robot.omega_max;
      const m = Math.max(d.robot.omega_max, 1e-6) * 1.15;
      this.y0 = -m; this.y1 = m;
    } else if (this.kind === 'e') {
      const [, mx] = this.scanned(hist, (hs, k, r) => { r[1] = Math.max(r[1], Math.abs(hs.e[k])); }, 0);
      const want = [Math.PI / 8, Math.PI / 4, Math.PI / 2, Math.PI].find((v) => v >= mx * 1.05) || Math.PI;
      if (want > this.y1 || force) { this.y1 = want; this.y0 = -want; }
    } else {
      const fd = app.frame;
      const key = this.kind === 'x' ? 0 : 1;
      let lo = this.kind === 'x' ? Math.min(d.start.x, d.goal.x) : Math.min(d.start.y, d.goal.y);
      let hi = this.kind === 'x' ? Math.max(d.start.x, d.goal.x) : Math.max(d.start.y, d.goal.y);
      for (let i = 0; i < d.obstacles.length; i += 1) {
        for (const a of [fd.obs0, fd.obs, fd.obsHead ?? fd.obs]) { lo = Math.min(lo, a[2 * i + key]); hi = Math.max(hi, a[2 * i + key]); }
      }
      const col = this.kind;
      const [hlo, hhi] = this.scanned(hist, (hs, k, r) => { const v = hs[col][k]; if (v < r[0]) r[0] = v; if (v > r[1]) r[1] = v; }, Infinity);
      lo = Math.min(lo, hlo); hi = Math.max(hi, hhi);
      if (force) { this.y0 = Infinity; this.y1 = -Infinity; }
      this.wantRange(lo, hi);
    }
    const versions = hist.map((hs) => hs.version).join(',');
    const key = [w, h, dpr, tAxis, this.y0, this.y1, versions, app.docVersion].join('|');
    const fd = app.frame;
    // The data layer holds the whole recorded run, up to the head; only the
    // cursor follows the step shown, so seeking redraws no data.
    const tHead = fd.tHead ?? fd.t;
    const obsHead = fd.obsHead ?? fd.obs;
    const full = force || key !== this.key || !(this.prevT <= tHead);
    this.w = w; this.h = h; this.dpr = dpr;
    // What is drawn on the data layer must be what was simulated, whatever
    // the frame rate (issue 14, defect 2: at ×16 on a long axis each frame
    // adds a fraction of a pixel, and stroking those slivers one by one
    // left the near-flat ω lines of fuzzy and saturation faint to
    // invisible). So each update redraws, from scratch, the strip from a
    // little before the previous "now" to the right edge: background,
    // grid, and every robot's and obstacle's line within it, exactly as a
    // full redraw would draw them there.
    let x0 = M.l;
    if (full) {
      this.key = key;
      this.layer.width = this.canvas.width;
      this.layer.height = this.canvas.height;
      this.lctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      this.redrawAxes(this.lctx, tAxis);
    } else {
      x0 = Math.max(M.l, Math.floor(this.px(this.prevT, tAxis)) - 2);
    }
    const ctx = this.lctx;
    ctx.save();
    ctx.beginPath();
    ctx.rect(x0, M.t, w - M.r - x0, h - M.t - M.b);
    ctx.clip();
    if (!full) this.redrawAxes(ctx, tAxis);
    // Time at the strip's left edge; rows before it are already drawn.
    const tFrom = ((x0 - M.l) / (w - M.l - M.r)) * tAxis;
    hist.forEach((hs, i) => {
      if (hs.len === 0) return;
      const k0 = full ? 0 : firstAtOrAfter(hs.t, hs.len, tFrom);
      if (k0 < hs.len) this.segment(hs, k0, hs.len, tAxis, COLORS[d.controllers[i]]);
    });
    if ((this.kind === 'x' || this.kind === 'y') && d.obstacles.length && tHead > 0) {
      // Obstacles move in straight lines from t = 0: one dashed subpath each
      // (the dash pattern restarts at every subpath, so each line's dashes
      // are the same whichever strip draws them).
      // Only the part of each line inside the strip is stroked, with the
      // dash offset of its distance from the line's start, so the dashes
      // fall where a full redraw puts them: stroking the whole lines
      // clipped to the strip rasterised every dash of 100 lines each frame
      // (most of the frame's time on a 100-obstacle scene).
      const k = this.kind === 'x' ? 0 : 1;
      const xa = this.px(0, tAxis), xc = this.px(tHead, tAxis);
      const f = full ? 0 : Math.min(1, Math.max(0, tFrom / tHead));
      ctx.setLineDash([2, 3]);
      ctx.strokeStyle = PALETTE.obstacleStroke;
      ctx.lineWidth = 1.2;
      for (let i = 0; i < d.obstacles.length; i += 1) {
        const ya = this.py(fd.obs0[2 * i + k]), yc = this.py(obsHead[2 * i + k]);
        const xs = xa + (xc - xa) * f, ys = ya + (yc - ya) * f;
        ctx.lineDashOffset = Math.hypot(xs - xa, ys - ya);
        ctx.beginPath();
        ctx.moveTo(xs, ys);
        ctx.lineTo(xc, yc);
        ctx.stroke();
      }
      ctx.setLineDash([]);
      ctx.lineDashOffset = 0;
    }
    ctx.restore();
    this.prevT = tHead;
    const dirtyFrom = x0;
    const xHead = this.px(tHead, tAxis);

    // Compose: data layer, then what changes every frame. After a full
    // redraw the whole layer is copied; otherwise only the strip from the
    // previous "now" line and the new segments to the current one.
    const mctx = this.ctx;
    const xNow = this.px(fd.t, tAxis);
    mctx.setTransform(1, 0, 0, 1, 0, 0);
    if (full || !this.composed) {
      mctx.drawImage(this.layer, 0, 0);
      this.composed = true;
    } else {
      const W = this.canvas.width, H = this.canvas.height;
      // The redrawn data strip (up to the head) and the old and new cursors.
      const x0 = Math.max(0, Math.floor((Math.min(dirtyFrom, xNow, this.prevNowX ?? xNow) - 3) * dpr));
      const x1 = Math.min(W, Math.ceil((Math.max(this.prevNowX ?? xNow, xNow, xHead) + 3) * dpr));
      if (x1 > x0) mctx.drawImage(this.layer, x0, 0, x1 - x0, H, x0, 0, x1 - x0, H);
    }
    this.prevNowX = xNow;
    mctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    mctx.save();
    mctx.beginPath();
    mctx.rect(M.l, M.t, w - M.l - M.r, h - M.t - M.b);
    mctx.clip();
    mctx.beginPath(); mctx.moveTo(xNow, M.t); mctx.lineTo(xNow, h - M.b);
    mctx.strokeStyle = 'rgba(27,35,48,0.35)'; mctx.lineWidth = 1; mctx.stroke();
    mctx.restore();
  }
}

/** Index of the first of the first `len` (ascending) times that is ≥ t, or len. */
function firstAtOrAfter(ts, len, t) {
  let lo = 0, hi = len;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (ts[mid] < t) lo = mid + 1; else hi = mid;
  }
  return lo;
}

export class TimePlots {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.plots = [
      new TimePlot(document.getElementById('plot-omega'), 'omega', 'ω [rad/s]'),
      new TimePlot(document.getElementById('plot-x'), 'x', 'x [m]'),
      new TimePlot(document.getElementById('plot-y'), 'y', 'y [m]'),
      new TimePlot(document.getElementById('plot-e'), 'e', 'e [rad]'),
    ];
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
      if (p.kind === 'e' && !this.showE) { p.composed = false; continue; }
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

/** The plots' margins, for the figure exporter (figures.js). */
export const PLOT_MARGINS = M;
