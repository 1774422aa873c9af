// Time plots on a shared time axis: ω(t) (the paper's Figs. 14–15), x(t) and
// y(t) of robots and obstacles (Fig. 13), and e(t). Each plot keeps an
// offscreen data layer that only gets the new segments each frame; it is
// redrawn in full only when an axis changes or the run is reset.

import { fitCanvas } from './dom.js';
import { niceStep, niceCeil, piLabel, fmt, ticks as tickValues } from './format.js';
import { COLORS, PALETTE } from './theme.js';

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
    this.drawn = [];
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
    ctx.font = '11px system-ui, sans-serif';
    ctx.lineWidth = 1;
    // y ticks
    const ticks = [];
    if (this.kind === 'e') {
      const q = this.y1 >= Math.PI - 1e-9 ? Math.PI / 2 : this.y1 >= Math.PI / 2 - 1e-9 ? Math.PI / 4 : this.y1 / 2;
      for (const v of tickValues(-this.y1, this.y1, q)) ticks.push([v, piLabel(v)]);
    } else {
      const st = niceStep((this.y1 - this.y0) / 4);
      for (const v of tickValues(this.y0, this.y1, st)) ticks.push([v, fmt(v, 3).replace('-', '−')]);
    }
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    for (const [v, text] of ticks) {
      const y = Math.round(this.py(v)) + 0.5;
      ctx.beginPath(); ctx.moveTo(M.l, y); ctx.lineTo(w - M.r, y);
      ctx.strokeStyle = Math.abs(v) < 1e-12 ? PALETTE.gridAxis : PALETTE.gridMajor; ctx.stroke();
      ctx.fillStyle = PALETTE.inkMuted;
      ctx.fillText(text, M.l - 5, y);
    }
    // t ticks
    const ts = niceStep(tAxis / Math.max(2, Math.floor((w - M.l - M.r) / 70)));
    ctx.textAlign = 'center'; ctx.textBaseline = 'top';
    for (const t of tickValues(0, tAxis, ts)) {
      const x = Math.round(this.px(t, tAxis)) + 0.5;
      ctx.beginPath(); ctx.moveTo(x, M.t); ctx.lineTo(x, h - M.b);
      ctx.strokeStyle = PALETTE.gridMinor; ctx.stroke();
      ctx.fillStyle = PALETTE.inkMuted;
      ctx.fillText(fmt(t, 2), x, h - M.b + 4);
    }
    if (this.kind === 'omega' && this.omegaMax) {
      // The ±ω_max saturation levels.
      ctx.setLineDash([4, 4]);
      ctx.strokeStyle = PALETTE.gridAxis;
      ctx.beginPath();
      for (const v of [this.omegaMax, -this.omegaMax]) { ctx.moveTo(M.l, this.py(v)); ctx.lineTo(w - M.r, this.py(v)); }
      ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.strokeStyle = PALETTE.gridAxis;
    ctx.strokeRect(M.l + 0.5, M.t + 0.5, w - M.l - M.r - 1, h - M.t - M.b - 1);
    ctx.fillStyle = PALETTE.ink;
    ctx.font = '600 11px system-ui, sans-serif';
    ctx.textAlign = 'right'; ctx.textBaseline = 'bottom';
    ctx.fillText('t [s]', w - M.r, h - 1);
    ctx.save();
    ctx.translate(11, M.t + (h - M.t - M.b) / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
    ctx.fillText(this.yTitle, 0, 0);
    ctx.restore();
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
        for (const a of [fd.obs0, fd.obs]) { lo = Math.min(lo, a[2 * i + key]); hi = Math.max(hi, a[2 * i + key]); }
      }
      const col = this.kind;
      const [hlo, hhi] = this.scanned(hist, (hs, k, r) => { const v = hs[col][k]; if (v < r[0]) r[0] = v; if (v > r[1]) r[1] = v; }, Infinity);
      lo = Math.min(lo, hlo); hi = Math.max(hi, hhi);
      if (force) { this.y0 = Infinity; this.y1 = -Infinity; }
      this.wantRange(lo, hi);
    }
    const versions = hist.map((hs) => hs.version).join(',');
    const key = [w, h, dpr, tAxis, this.y0, this.y1, versions, app.docVersion].join('|');
    const full = force || key !== this.key;
    this.w = w; this.h = h; this.dpr = dpr;
    // Left edge (CSS px) of what changes on the data layer this frame: the
    // new segments start at the last drawn point, the obstacles' at lastT.
    let dirtyFrom = this.prevNowX ?? 0;
    if (full) {
      this.key = key;
      this.layer.width = this.canvas.width;
      this.layer.height = this.canvas.height;
      this.lctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      this.redrawAxes(this.lctx, tAxis);
      this.drawn = hist.map(() => 0);
    }
    // Clip data to the plot area.
    this.lctx.save();
    this.lctx.beginPath();
    this.lctx.rect(M.l, M.t, w - M.l - M.r, h - M.t - M.b);
    this.lctx.clip();
    hist.forEach((hs, i) => {
      const from = this.drawn[i] ?? 0;
      if (hs.len > from) {
        dirtyFrom = Math.min(dirtyFrom, this.px(hs.t[Math.max(0, from - 1)], tAxis));
        this.segment(hs, from, hs.len, tAxis, COLORS[d.controllers[i]]);
      }
      this.drawn[i] = hs.len;
    });
    const fd = app.frame;
    if ((this.kind === 'x' || this.kind === 'y') && d.obstacles.length) {
      // Obstacles move in straight lines, so the part from the last frame to
      // this one is one more piece of a straight line from t = 0; its dash
      // offset continues the pattern. Any edit redraws the layer (docVersion).
      const k = this.kind === 'x' ? 0 : 1;
      const n = d.obstacles.length;
      // Each obstacle's line is drawn up to its own lastT: while playing, a
      // piece shorter than about a pixel waits for the next frames (each
      // stroke is a dashed path of its own, 2 × 100 of them a frame
      // otherwise); paused or stepped, everything is drawn up to now.
      if (full || !this.lastT || this.lastT.length !== n) {
        this.lastT = new Float64Array(n);
        this.lastObs = Float64Array.from(fd.obs0);
      }
      const lazy = app.playing && !full;
      const xa = this.px(0, tAxis), xc = this.px(fd.t, tAxis);
      const ctx = this.lctx;
      let styled = false;
      for (let i = 0; i < n; i += 1) {
        const t0 = this.lastT[i];
        if (!(fd.t > t0)) continue;
        const xb = this.px(t0, tAxis);
        if (lazy && xc - xb < 1 + (i % 4) * 0.25) continue;
        if (!styled) {
          styled = true;
          ctx.setLineDash([2, 3]);
          ctx.strokeStyle = PALETTE.obstacleStroke;
          ctx.lineWidth = 1.2;
        }
        dirtyFrom = Math.min(dirtyFrom, xb);
        const ya = this.py(fd.obs0[2 * i + k]), yb = this.py(this.lastObs[2 * i + k]), yc = this.py(fd.obs[2 * i + k]);
        ctx.lineDashOffset = -Math.hypot(xb - xa, yb - ya);
        ctx.beginPath();
        ctx.moveTo(xb, yb);
        ctx.lineTo(xc, yc);
        ctx.stroke();
        this.lastT[i] = fd.t;
        this.lastObs[2 * i] = fd.obs[2 * i];
        this.lastObs[2 * i + 1] = fd.obs[2 * i + 1];
      }
      if (styled) {
        ctx.setLineDash([]);
        ctx.lineDashOffset = 0;
      }
    }
    this.lctx.restore();

    // Compose: data layer, then what changes every frame. After a full
    // redraw the whole layer is copied; otherwise only the strip from the
    // previous "now" line and the new segments to the current one.
    const ctx = this.ctx;
    const xNow = this.px(fd.t, tAxis);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (full || !this.composed) {
      ctx.drawImage(this.layer, 0, 0);
      this.composed = true;
    } else {
      const W = this.canvas.width, H = this.canvas.height;
      const x0 = Math.max(0, Math.floor((Math.min(dirtyFrom, xNow) - 3) * dpr));
      const x1 = Math.min(W, Math.ceil((Math.max(this.prevNowX ?? xNow, xNow) + 3) * dpr));
      if (x1 > x0) ctx.drawImage(this.layer, x0, 0, x1 - x0, H, x0, 0, x1 - x0, H);
    }
    this.prevNowX = xNow;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.save();
    ctx.beginPath();
    ctx.rect(M.l, M.t, w - M.l - M.r, h - M.t - M.b);
    ctx.clip();
    ctx.beginPath(); ctx.moveTo(xNow, M.t); ctx.lineTo(xNow, h - M.b);
    ctx.strokeStyle = 'rgba(27,35,48,0.35)'; ctx.lineWidth = 1; ctx.stroke();
    ctx.restore();
  }
}

export class TimePlots {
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
    const t = app.frame.t;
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
