// The fuzzy controller editor, after MATLAB's Fuzzy Logic Designer: the
// membership-function editor (drag a set's centre and width on the plot), the
// Sugeno consequents as draggable stems on the ω axis whose heights are the
// rules' activations now (the rule viewer), Eq. 9 with its numbers, the rule
// table, and the control curve e → ω of every controller. The curves come
// from wasm (memberships, curves, Sim.activations, Sim.omegas).

import { fitCanvas, h } from './dom.js';
import { fmt, fmtDeg, piLabel, niceStep, ticks as tickValues } from './format.js';
import { COLORS, CONTROLLERS, PALETTE, setColor } from './theme.js';

const HALF_PI = Math.PI / 2;
const M = { l: 44, r: 12, t: 12, b: 24 };

function clamp(v, lo, hi) {
  return Math.min(hi, Math.max(lo, v));
}

class PlotFrame {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.w = 1; this.h = 1; this.dpr = 1;
    this.x0 = -HALF_PI; this.x1 = HALF_PI; this.y0 = 0; this.y1 = 1;
  }

  begin() {
    const { w, h, dpr } = fitCanvas(this.canvas);
    this.w = w; this.h = h; this.dpr = dpr;
    const ctx = this.ctx;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = PALETTE.plotBg;
    ctx.fillRect(0, 0, w, h);
    return ctx;
  }

  /** Draws the parts that only change with `key` (axes, curves) once into an
   *  offscreen layer, then copies that layer to the canvas: each frame only
   *  the live markers are drawn on top. Returns the canvas's context with the
   *  plot's transform. */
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

  px(x) { return M.l + ((x - this.x0) / (this.x1 - this.x0)) * (this.w - M.l - M.r); }
  py(y) { return M.t + (1 - (y - this.y0) / (this.y1 - this.y0)) * (this.h - M.t - M.b); }
  ix(px) { return this.x0 + ((px - M.l) / (this.w - M.l - M.r)) * (this.x1 - this.x0); }
  iy(py) { return this.y0 + (1 - (py - M.t) / (this.h - M.t - M.b)) * (this.y1 - this.y0); }

  axes(xTicks, yTicks, xTitle, yTitle) {
    const ctx = this.ctx;
    ctx.font = '11px system-ui, sans-serif';
    ctx.lineWidth = 1;
    ctx.textAlign = 'center'; ctx.textBaseline = 'top';
    for (const [v, text] of xTicks) {
      const x = Math.round(this.px(v)) + 0.5;
      ctx.beginPath(); ctx.moveTo(x, M.t); ctx.lineTo(x, this.h - M.b);
      ctx.strokeStyle = Math.abs(v) < 1e-12 ? PALETTE.gridAxis : PALETTE.gridMinor; ctx.stroke();
      ctx.fillStyle = PALETTE.inkMuted; ctx.fillText(text, x, this.h - M.b + 4);
    }
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    for (const [v, text] of yTicks) {
      const y = Math.round(this.py(v)) + 0.5;
      ctx.beginPath(); ctx.moveTo(M.l, y); ctx.lineTo(this.w - M.r, y);
      ctx.strokeStyle = Math.abs(v) < 1e-12 ? PALETTE.gridAxis : PALETTE.gridMinor; ctx.stroke();
      ctx.fillStyle = PALETTE.inkMuted; ctx.fillText(text, M.l - 5, y);
    }
    ctx.strokeStyle = PALETTE.gridAxis;
    ctx.strokeRect(M.l + 0.5, M.t + 0.5, this.w - M.l - M.r - 1, this.h - M.t - M.b - 1);
    ctx.font = '600 11px system-ui, sans-serif';
    ctx.fillStyle = PALETTE.ink;
    ctx.textAlign = 'right'; ctx.textBaseline = 'bottom';
    ctx.fillText(xTitle, this.w - M.r, this.h - 1);
    ctx.save();
    ctx.translate(11, M.t + (this.h - M.t - M.b) / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
    ctx.fillText(yTitle, 0, 0);
    ctx.restore();
  }

  pos(e) {
    const c = this.canvas;
    const r = c.getBoundingClientRect();
    return [e.clientX - r.left - c.clientLeft, e.clientY - r.top - c.clientTop];
  }

  /** Client coordinates of a plot point (test hook). */
  toClient(x, y) {
    const c = this.canvas;
    const r = c.getBoundingClientRect();
    return { x: r.left + c.clientLeft + this.px(x), y: r.top + c.clientTop + this.py(y) };
  }
}

const E_TICKS = [-HALF_PI, -Math.PI / 4, 0, Math.PI / 4, HALF_PI].map((v) => [v, piLabel(v)]);

export class FuzzyEditor {
  constructor(app) {
    this.app = app;
    this.mf = new PlotFrame(document.getElementById('mf-canvas'));
    this.cons = new PlotFrame(document.getElementById('cons-canvas'));
    this.curve = new PlotFrame(document.getElementById('curve-canvas'));
    this.tbody = document.querySelector('#rules tbody');
    this.eq = document.getElementById('eq9');
    this.selected = 0;
    this.drag = null;
    this.mfKey = '';
    this.mfData = null;
    this.curveKey = '';
    this.curveData = null;
    this.rowCount = -1;
    this.consRange = 0.36;
    this.bindPointer(this.mf, (e) => this.mfDown(e), (e) => this.mfMove(e));
    this.bindPointer(this.cons, (e) => this.consDown(e), (e) => this.consMove(e));
    this.mf.canvas.addEventListener('keydown', (e) => this.key(e, 'mf'));
    this.cons.canvas.addEventListener('keydown', (e) => this.key(e, 'cons'));
    document.getElementById('btn-add-set').addEventListener('click', () => this.addSet());
    document.getElementById('btn-remove-set').addEventListener('click', () => this.removeSet());
    const ro = new ResizeObserver(() => app.invalidate('fuzzy'));
    for (const f of [this.mf, this.cons, this.curve]) ro.observe(f.canvas);
  }

  bindPointer(frame, down, move) {
    const c = frame.canvas;
    c.addEventListener('pointerdown', (e) => {
      if (this.app.failed) return;
      c.focus({ preventScroll: true });
      try { c.setPointerCapture(e.pointerId); } catch { /* synthetic */ }
      down(e);
      if (this.drag) e.preventDefault();
    });
    c.addEventListener('pointermove', (e) => {
      if (this.drag) { e.preventDefault(); move(e); } else this.hover(frame, e);
    });
    const up = () => {
      if (this.drag) this.app.persistSoon();
      this.drag = null;
    };
    c.addEventListener('pointerup', up);
    c.addEventListener('pointercancel', up);
  }

  hover(frame, e) {
    if (e.pointerType !== 'mouse') return;
    const [sx, sy] = frame.pos(e);
    const hit = frame === this.mf ? this.mfHit(sx, sy) : this.consHit(sx, sy);
    frame.canvas.style.cursor = hit ? 'ew-resize' : 'default';
  }

  // ---- data -------------------------------------------------------------

  refreshData() {
    const app = this.app;
    const d = app.doc;
    // The document only changes through afterDocChange, which bumps docVersion.
    if (this.dataVersion === app.docVersion && this.mfData) {
      if (this.selected >= d.fuzzy.sets.length) this.selected = d.fuzzy.sets.length - 1;
      return;
    }
    this.dataVersion = app.docVersion;
    const mfKey = JSON.stringify(d.fuzzy);
    if (mfKey !== this.mfKey) {
      this.mfKey = mfKey;
      this.mfData = app.w.memberships(d, -HALF_PI, HALF_PI, 241);
    }
    const curveKey = mfKey + '|' + d.robot.omega_max + '|' + d.saturation.boundary;
    if (curveKey !== this.curveKey) {
      this.curveKey = curveKey;
      this.curveData = app.w.curves(d, -HALF_PI, HALF_PI, 361);
    }
    if (this.selected >= d.fuzzy.sets.length) this.selected = d.fuzzy.sets.length - 1;
  }

  // ---- membership editor ----------------------------------------------------

  mfHit(sx, sy) {
    const sets = this.app.doc.fuzzy.sets;
    const f = this.mf;
    let best = null;
    let bestD = 12;
    const order = [...sets.keys()].sort((a, b) => (a === this.selected ? -1 : b === this.selected ? 1 : 0));
    for (const i of order) {
      const s = sets[i];
      const cands = [
        ['center', s.center, 1],
        ['width+', s.center + s.width, Math.exp(-1)],
        ['width-', s.center - s.width, Math.exp(-1)],
      ];
      for (const [kind, x, y] of cands) {
        if (x < f.x0 - 0.05 || x > f.x1 + 0.05) continue;
        const dd = Math.hypot(f.px(x) - sx, f.py(y) - sy);
        if (dd < bestD) { bestD = dd; best = { kind, index: i }; }
      }
    }
    return best;
  }

  mfDown(e) {
    const [sx, sy] = this.mf.pos(e);
    const hit = this.mfHit(sx, sy);
    if (hit) {
      this.select(hit.index);
      this.drag = { frame: 'mf', ...hit };
      return;
    }
    // Otherwise select the set whose curve passes closest under the pointer.
    const data = this.mfData;
    if (!data) return;
    const ex = this.mf.ix(sx);
    const k = Math.round(((ex + HALF_PI) / Math.PI) * (data.e.length - 1));
    if (k < 0 || k >= data.e.length) return;
    let best = -1; let bestD = 14;
    data.mu.forEach((row, i) => {
      const dd = Math.abs(this.mf.py(row[k]) - sy);
      if (dd < bestD) { bestD = dd; best = i; }
    });
    if (best >= 0) this.select(best);
  }

  mfMove(e) {
    const dr = this.drag;
    if (!dr || dr.frame !== 'mf') return;
    const [sx] = this.mf.pos(e);
    const x = this.mf.ix(sx);
    const i = dr.index;
    if (dr.kind === 'center') {
      const c = clamp(x, -HALF_PI, HALF_PI);
      this.app.edit((d) => { d.fuzzy.sets[i].center = c; }, { transient: true });
    } else {
      const c = this.app.doc.fuzzy.sets[i].center;
      const w = clamp(Math.abs(x - c), 0.005, Math.PI);
      this.app.edit((d) => { d.fuzzy.sets[i].width = w; }, { transient: true });
    }
  }

  drawMf() {
    const f = this.mf;
    f.x0 = -HALF_PI; f.x1 = HALF_PI; f.y0 = 0; f.y1 = 1.08;
    const ctx = f.cached(`${this.mfKey}|${this.selected}`, (c) => this.drawMfStatic(c));
    const n = this.app.doc.fuzzy.sets.length;
    const act = this.app.frame.act;
    // The live marker: e of the explained robot and each rule's μ at it.
    if (act) {
      ctx.save();
      ctx.beginPath(); ctx.rect(M.l, M.t - 6, f.w - M.l - M.r, f.h - M.t - M.b + 6); ctx.clip();
      const x = f.px(act.e);
      ctx.beginPath(); ctx.moveTo(x, M.t - 4); ctx.lineTo(x, f.h - M.b);
      ctx.strokeStyle = PALETTE.ink; ctx.lineWidth = 1.5; ctx.setLineDash([5, 3]); ctx.stroke(); ctx.setLineDash([]);
      act.mu.forEach((m, i) => {
        if (m < 0.005) return;
        ctx.beginPath(); ctx.arc(x, f.py(m), 3.5, 0, 2 * Math.PI);
        ctx.fillStyle = setColor(i, n); ctx.fill();
        ctx.strokeStyle = '#fff'; ctx.lineWidth = 1; ctx.stroke();
      });
      ctx.restore();
    }
  }

  /** Axes, curves, handles and labels of the MF plot (cached until the sets or the selection change). */
  drawMfStatic(ctx) {
    const f = this.mf;
    f.axes(E_TICKS, [[0, '0'], [0.5, '0.5'], [1, '1']], 'e [rad]', 'μ');
    const d = this.app.doc;
    const data = this.mfData;
    const n = d.fuzzy.sets.length;
    ctx.save();
    ctx.beginPath(); ctx.rect(M.l, M.t - 6, f.w - M.l - M.r, f.h - M.t - M.b + 6); ctx.clip();
    data.mu.forEach((row, i) => {
      const sel = i === this.selected;
      ctx.beginPath();
      for (let k = 0; k < row.length; k += 1) {
        const x = f.px(data.e[k]), y = f.py(row[k]);
        if (k === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
      }
      ctx.strokeStyle = setColor(i, n);
      ctx.lineWidth = sel ? 3 : 1.6;
      ctx.globalAlpha = sel ? 1 : 0.85;
      ctx.stroke();
      if (sel) {
        ctx.lineTo(f.px(data.e[row.length - 1]), f.py(0));
        ctx.lineTo(f.px(data.e[0]), f.py(0));
        ctx.closePath();
        ctx.globalAlpha = 0.08;
        ctx.fillStyle = setColor(i, n);
        ctx.fill();
      }
      ctx.globalAlpha = 1;
    });
    // Handles and labels.
    d.fuzzy.sets.forEach((s, i) => {
      const color = setColor(i, n);
      const sel = i === this.selected;
      const cx = f.px(s.center), cy = f.py(1);
      ctx.beginPath(); ctx.arc(cx, cy, sel ? 6 : 4.5, 0, 2 * Math.PI);
      ctx.fillStyle = sel ? color : '#fff'; ctx.fill();
      ctx.strokeStyle = color; ctx.lineWidth = 2; ctx.stroke();
      if (sel) {
        for (const x of [s.center - s.width, s.center + s.width]) {
          const hx = f.px(x), hy = f.py(Math.exp(-1));
          ctx.beginPath();
          ctx.moveTo(hx, hy - 6); ctx.lineTo(hx + 6, hy); ctx.lineTo(hx, hy + 6); ctx.lineTo(hx - 6, hy); ctx.closePath();
          ctx.fillStyle = '#fff'; ctx.fill(); ctx.strokeStyle = color; ctx.lineWidth = 2; ctx.stroke();
        }
        ctx.beginPath();
        ctx.moveTo(f.px(s.center - s.width), f.py(Math.exp(-1)));
        ctx.lineTo(f.px(s.center + s.width), f.py(Math.exp(-1)));
        ctx.setLineDash([3, 3]); ctx.strokeStyle = color; ctx.lineWidth = 1; ctx.stroke(); ctx.setLineDash([]);
      }
      if (n <= 12 || sel) {
        ctx.font = `${sel ? 700 : 600} 11px system-ui, sans-serif`;
        ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
        ctx.fillStyle = color;
        ctx.fillText(s.label || String(i + 1), clamp(cx, M.l + 8, f.w - M.r - 8), cy - 7);
      }
    });
    ctx.restore();
  }

  // ---- consequents -------------------------------------------------------------

  consHit(sx, sy) {
    const d = this.app.doc;
    const f = this.cons;
    let best = null; let bestD = 10;
    d.fuzzy.consequents.forEach((y, i) => {
      const dx = Math.abs(f.px(y) - sx);
      const bonus = i === this.selected ? 3 : 0;
      if (dx - bonus < bestD && sy > M.t - 8 && sy < f.h - M.b + 4) { bestD = dx - bonus; best = { kind: 'cons', index: i }; }
    });
    return best;
  }

  consDown(e) {
    const [sx, sy] = this.cons.pos(e);
    const hit = this.consHit(sx, sy);
    if (!hit) return;
    this.select(hit.index);
    this.drag = { frame: 'cons', index: hit.index, range: this.consRange };
  }

  consMove(e) {
    const dr = this.drag;
    if (!dr || dr.frame !== 'cons') return;
    const [sx] = this.cons.pos(e);
    const y = clamp(this.cons.ix(sx), -dr.range, dr.range);
    this.app.edit((d) => { d.fuzzy.consequents[dr.index] = y; }, { transient: true });
  }

  drawCons() {
    const f = this.cons;
    const d = this.app.doc;
    const wmax = d.robot.omega_max;
    if (!this.drag) {
      const big = Math.max(wmax, ...d.fuzzy.consequents.map(Math.abs));
      this.consRange = big * 1.2;
    }
    const W = this.consRange;
    f.x0 = -W; f.x1 = W; f.y0 = 0; f.y1 = 1.1;
    const ctx = f.cached(`${W}|${wmax}|${d.fuzzy.consequents.join(',')}|${this.selected}`, (c) => this.drawConsStatic(c));
    const n = d.fuzzy.sets.length;
    const act = this.app.frame.act;
    d.fuzzy.consequents.forEach((y, i) => {
      const color = setColor(i, n);
      const sel = i === this.selected;
      const x = f.px(y);
      const mu = act ? act.mu[i] : 0;
      ctx.beginPath(); ctx.moveTo(x, f.py(0)); ctx.lineTo(x, f.py(mu));
      ctx.strokeStyle = color; ctx.lineWidth = sel ? 4 : 3; ctx.stroke();
      ctx.beginPath(); ctx.arc(x, f.py(1), sel ? 6 : 4.5, 0, 2 * Math.PI);
      ctx.fillStyle = sel ? color : '#fff'; ctx.fill();
      ctx.strokeStyle = color; ctx.lineWidth = 2; ctx.stroke();
    });
    if (act) {
      const x = f.px(clamp(act.omega, -W, W));
      const y0 = f.py(0);
      ctx.beginPath(); ctx.moveTo(x, y0 - 2); ctx.lineTo(x - 6, y0 + 9); ctx.lineTo(x + 6, y0 + 9); ctx.closePath();
      ctx.fillStyle = COLORS.fuzzy; ctx.fill();
      ctx.font = '700 11px system-ui, sans-serif';
      ctx.textAlign = x > f.w / 2 ? 'right' : 'left'; ctx.textBaseline = 'middle';
      ctx.fillText(` ω = ${fmt(act.omega, 4)} `, x + (x > f.w / 2 ? -8 : 8), f.py(0.55));
    }
  }

  /** Axes, ±ω_max and the faint full-height stems (cached until the consequents change). */
  drawConsStatic(ctx) {
    const f = this.cons;
    const d = this.app.doc;
    const wmax = d.robot.omega_max;
    const W = this.consRange;
    const st = niceStep(W / 3);
    const ticks = tickValues(-W, W, st).map((v) => [v, fmt(v, 3).replace('-', '−')]);
    f.axes(ticks, [[0, '0'], [1, '1']], 'ω [rad/s]', 'μ');
    const n = d.fuzzy.sets.length;
    // ±ω_max (the output is clamped there).
    ctx.setLineDash([4, 4]);
    ctx.strokeStyle = PALETTE.inkMuted;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (const v of [-wmax, wmax]) { ctx.moveTo(f.px(v), M.t); ctx.lineTo(f.px(v), f.h - M.b); }
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.font = '10px system-ui, sans-serif';
    ctx.fillStyle = PALETTE.inkMuted;
    ctx.textAlign = 'center'; ctx.textBaseline = 'top';
    ctx.fillText('−ω_max', f.px(-wmax), M.t - 11);
    ctx.fillText('+ω_max', f.px(wmax), M.t - 11);
    d.fuzzy.consequents.forEach((y, i) => {
      const x = f.px(y);
      ctx.beginPath(); ctx.moveTo(x, f.py(0)); ctx.lineTo(x, f.py(1));
      ctx.strokeStyle = setColor(i, n); ctx.globalAlpha = 0.25; ctx.lineWidth = 1; ctx.stroke();
      ctx.globalAlpha = 1;
    });
  }

  // ---- control curve ----------------------------------------------------------

  drawCurve() {
    const f = this.curve;
    const d = this.app.doc;
    const W = d.robot.omega_max * 1.15;
    f.x0 = -HALF_PI; f.x1 = HALF_PI; f.y0 = -W; f.y1 = W;
    const ctx = f.cached(`${this.curveKey}|${d.controllers.join(',')}`, (c) => this.drawCurveStatic(c));
    const act = this.app.frame.act;
    const om = this.app.frame.omegas;
    if (act && om) {
      ctx.save();
      ctx.beginPath(); ctx.rect(M.l, M.t, f.w - M.l - M.r, f.h - M.t - M.b); ctx.clip();
      const x = f.px(act.e);
      ctx.beginPath(); ctx.moveTo(x, M.t); ctx.lineTo(x, f.h - M.b);
      ctx.strokeStyle = PALETTE.ink; ctx.lineWidth = 1.2; ctx.setLineDash([5, 3]); ctx.stroke(); ctx.setLineDash([]);
      CONTROLLERS.forEach((kind, k) => {
        ctx.beginPath(); ctx.arc(x, f.py(om[k]), 4, 0, 2 * Math.PI);
        ctx.fillStyle = COLORS[kind]; ctx.fill();
        ctx.strokeStyle = '#fff'; ctx.lineWidth = 1.2; ctx.stroke();
      });
      ctx.restore();
    }
    // A curve previewed from elsewhere (the Tune panel's scatter), drawn
    // over the live one without being an edit: `overlay(ctx, frame, plotRect)`.
    this.overlay?.(ctx, f, { l: M.l, t: M.t, r: f.w - M.r, b: f.h - M.b });
    // Legend (on top of the marker), at the offsets measured once.
    ctx.font = '600 11px system-ui, sans-serif';
    ctx.textBaseline = 'middle'; ctx.textAlign = 'left';
    if (!this.legendX) {
      this.legendX = [];
      let lx = M.l + 8;
      for (const kind of CONTROLLERS) { this.legendX.push(lx); lx += ctx.measureText(kind).width + 30; }
    }
    CONTROLLERS.forEach((kind, k) => {
      const lx = this.legendX[k];
      ctx.fillStyle = COLORS[kind];
      ctx.fillRect(lx, M.t + 9, 12, 3);
      ctx.fillStyle = PALETTE.ink;
      ctx.fillText(kind, lx + 16, M.t + 10);
    });
  }

  /** Axes and the three control curves (cached until their parameters change). */
  drawCurveStatic(ctx) {
    const f = this.curve;
    const d = this.app.doc;
    const W = d.robot.omega_max * 1.15;
    const st = niceStep(W / 2);
    const ticks = tickValues(-W, W, st).map((v) => [v, fmt(v, 3).replace('-', '−')]);
    f.axes(E_TICKS, ticks, 'e [rad]', 'ω [rad/s]');
    const data = this.curveData;
    ctx.save();
    ctx.beginPath(); ctx.rect(M.l, M.t, f.w - M.l - M.r, f.h - M.t - M.b); ctx.clip();
    for (const kind of CONTROLLERS) {
      const ys = data[kind];
      const on = d.controllers.includes(kind);
      ctx.beginPath();
      for (let k = 0; k < ys.length; k += 1) {
        const x = f.px(data.e[k]), y = f.py(ys[k]);
        // The sign curve jumps at 0: draw it as a step, not a slope.
        if (k === 0) ctx.moveTo(x, y);
        else if (kind === 'sign' && ys[k] !== ys[k - 1]) { ctx.lineTo(x, f.py(ys[k - 1])); ctx.lineTo(x, y); } else ctx.lineTo(x, y);
      }
      ctx.strokeStyle = COLORS[kind];
      ctx.lineWidth = kind === 'fuzzy' ? 2.5 : 1.8;
      ctx.globalAlpha = on ? 1 : 0.35;
      ctx.setLineDash(on ? [] : [4, 3]);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.globalAlpha = 1;
    }
    ctx.restore();
  }

  // ---- table and Eq. 9 -------------------------------------------------------------

  buildRows() {
    const d = this.app.doc;
    const L = this.app.limits;
    const n = d.fuzzy.sets.length;
    this.rowCount = n;
    const rows = d.fuzzy.sets.map((s, i) => {
      const num = (field, step, min, max, aria) => h('input', {
        type: 'number', step, min, max, 'aria-label': aria, 'data-field': field, 'data-index': String(i),
      });
      const tr = h('tr', { 'data-index': String(i) },
        h('td', {}, h('span', { class: 'swatch', 'data-set': String(i) }), String(i + 1)),
        h('td', {}, h('input', { type: 'text', maxlength: String(L.max_name_chars), 'aria-label': `label of set ${i + 1}`, 'data-field': 'label', 'data-index': String(i), spellcheck: 'false' })),
        h('td', {}, num('center', '0.01', -Math.PI, Math.PI, `centre of set ${i + 1} in radians`)),
        h('td', {}, num('width', '0.01', 0.005, Math.PI, `width of set ${i + 1} in radians`)),
        h('td', {}, num('y', '0.01', -L.max_omega, L.max_omega, `consequent of rule ${i + 1} in rad/s`)),
        h('td', { class: 'mu-cell' }, h('span', { class: 'mu-bar' }, h('span', { class: 'mu-fill' })), h('span', { class: 'mu-num', text: '0' })),
      );
      tr.addEventListener('pointerdown', () => this.select(i));
      tr.addEventListener('focusin', () => this.select(i));
      return tr;
    });
    this.tbody.replaceChildren(...rows);
    for (const sw of this.tbody.querySelectorAll('.swatch')) sw.style.background = setColor(Number(sw.dataset.set), n);
    for (const input of this.tbody.querySelectorAll('input')) {
      input.addEventListener('input', () => this.fieldInput(input, false));
      input.addEventListener('change', () => this.fieldInput(input, true));
    }
  }

  fieldInput(input, final) {
    const i = Number(input.dataset.index);
    const field = input.dataset.field;
    const L = this.app.limits;
    if (field === 'label') {
      const text = input.value.slice(0, L.max_name_chars);
      this.app.edit((d) => { d.fuzzy.sets[i].label = text; });
      return;
    }
    const v = input.valueAsNumber;
    if (!Number.isFinite(v)) { if (final) this.syncRows(true); return; }
    this.app.edit((d) => {
      if (field === 'center') d.fuzzy.sets[i].center = clamp(v, -Math.PI, Math.PI);
      else if (field === 'width') d.fuzzy.sets[i].width = clamp(v, 0.005, Math.PI);
      else d.fuzzy.consequents[i] = clamp(v, -L.max_omega, L.max_omega);
    });
    if (final) this.syncRows(true);
  }

  syncRows(force = false) {
    const d = this.app.doc;
    if (d.fuzzy.sets.length !== this.rowCount) this.buildRows();
    const act = this.app.frame.act;
    const active = document.activeElement;
    // While only the activations change (a run playing), touch only the μ cells.
    const key = `${this.app.docVersion}|${this.selected}|${this.rowCount}`;
    if (!force && key === this.rowsKey && active === this.rowsActive) {
      this.syncMu(act);
      return;
    }
    this.rowsKey = key;
    this.rowsActive = active;
    this.muCells = null;
    this.tbody.querySelectorAll('tr').forEach((tr, i) => {
      const s = d.fuzzy.sets[i];
      tr.classList.toggle('selected', i === this.selected);
      for (const input of tr.querySelectorAll('input')) {
        if (input === active && !force) continue;
        const f = input.dataset.field;
        const value = f === 'label' ? s.label : f === 'center' ? fmt(s.center, 4) : f === 'width' ? fmt(s.width, 4) : fmt(d.fuzzy.consequents[i], 4);
        if (input.value !== value) input.value = value;
      }
    });
    this.syncMu(act);
    document.getElementById('btn-remove-set').disabled = d.fuzzy.sets.length <= 1;
    document.getElementById('btn-add-set').disabled = d.fuzzy.sets.length >= this.app.limits.max_sets;
    const s = d.fuzzy.sets[this.selected];
    const note = document.getElementById('width-note');
    if (s) {
      note.replaceChildren(
        'Width is Eq. 8\'s σ in μ = exp(−((e − c)/σ)²), ', h('strong', { text: 'without' }),
        ' the factor 2 of MATLAB\'s ', h('code', { text: 'gaussmf' }), ': MATLAB σ = width/√2. ',
        h('span', { class: 'muted', text: `Selected “${s.label}”: width ${fmt(s.width, 4)} rad → gaussmf σ = ${fmt(s.width / Math.SQRT2, 4)} rad.` }),
      );
    }
  }

  /** The μ-now column of the rule table: bar, number, firing class. */
  syncMu(act) {
    if (!this.muCells) {
      this.muCells = [...this.tbody.querySelectorAll('tr')].map((tr) => ({
        tr, fill: tr.querySelector('.mu-fill'), num: tr.querySelector('.mu-num'), width: null, text: null, firing: null,
      }));
    }
    this.muCells.forEach((c, i) => {
      const mu = act ? act.mu[i] : 0;
      const width = `${(clamp(mu, 0, 1) * 100).toFixed(1)}%`;
      if (width !== c.width) { c.width = width; c.fill.style.width = width; }
      const text = mu >= 0.0005 ? mu.toFixed(3) : '0';
      if (text !== c.text) { c.text = text; c.num.textContent = text; }
      const firing = mu >= 0.05;
      if (firing !== c.firing) { c.firing = firing; c.tr.classList.toggle('firing', firing); }
    });
  }

  drawEq() {
    const act = this.app.frame.act;
    const d = this.app.doc;
    if (!act) { this.eq.replaceChildren(); this.eqShape = null; return; }
    const robot = d.controllers[this.app.explain] ?? d.controllers[0];
    const terms = [];
    act.mu.forEach((m, i) => {
      if (m >= 0.001) terms.push(`${m.toFixed(3)}·(${fmt(d.fuzzy.consequents[i], 3)})`);
    });
    const shown = terms.length > 6 ? [...terms.slice(0, 6), `… ${terms.length - 6} more`] : terms;
    const raw = act.sum_mu > 0 ? act.sum_mu_y / act.sum_mu : NaN;
    const clamped = Number.isFinite(raw) && Math.abs(raw) > d.robot.omega_max + 1e-12;
    const texts = [`e = ${fmt(act.e, 4)} rad (${fmtDeg(act.e)}) — the ${robot} robot's planner, clamped to [−π/2, π/2]`];
    if (act.fallback) {
      texts.push(`Σμ = ${fmt(act.sum_mu, 4)}: no rule fires, so ω is the consequent of the set whose centre is nearest e: ω = ${fmt(act.omega, 4)} rad/s`);
    } else {
      texts.push(shown.join(' + ') || '0', ` / ${fmt(act.sum_mu, 4)} = ${fmt(act.sum_mu_y, 4)} / ${fmt(act.sum_mu, 4)}`,
        `ω = ${fmt(act.omega, 4)} rad/s`, clamped ? ` (Eq. 9 gives ${fmt(raw, 4)}, clamped to ±ω_max)` : '');
    }
    // The lines are built once per shape; each frame only their texts change.
    const shape = act.fallback ? 'fallback' : 'rules';
    if (shape !== this.eqShape) {
      this.eqShape = shape;
      this.eqNodes = texts.map(() => document.createTextNode(''));
      const t = this.eqNodes;
      const lines = [h('div', { class: 'eq-line' }, h('span', { class: 'eq-label', text: 'input ' }), t[0])];
      if (act.fallback) {
        lines.push(h('div', { class: 'eq-line' }, h('span', { class: 'eq-label', text: 'Eq. 9 ' }), t[1]));
      } else {
        const terms = h('span', { class: 'eq-terms' });
        terms.append(t[1]);
        const result = h('strong');
        result.append(t[3]);
        lines.push(h('div', { class: 'eq-line' }, h('span', { class: 'eq-label', text: 'Eq. 9 ' }),
          'ω = Σμᵢyᵢ / Σμᵢ = (', terms, ')', t[2]));
        lines.push(h('div', { class: 'eq-line eq-result' }, h('span', { class: 'eq-label', text: 'output ' }), result, t[4]));
      }
      this.eq.replaceChildren(...lines);
    }
    texts.forEach((text, i) => { if (this.eqNodes[i].data !== text) this.eqNodes[i].data = text; });
  }


  // ---- editing ---------------------------------------------------------------------

  select(i) {
    if (i === this.selected) return;
    this.selected = i;
    this.app.invalidate('fuzzy');
  }

  key(e, which) {
    const i = this.selected;
    const d = this.app.doc;
    if (i < 0 || i >= d.fuzzy.sets.length) return;
    const big = e.shiftKey ? 10 : 1;
    if (e.key === 'Tab') return;
    if (e.key === '[' || e.key === ']') {
      this.select((i + (e.key === ']' ? 1 : d.fuzzy.sets.length - 1)) % d.fuzzy.sets.length);
      e.preventDefault();
      return;
    }
    const dir = { ArrowLeft: -1, ArrowRight: 1, ArrowDown: -1, ArrowUp: 1 }[e.key];
    if (!dir) return;
    e.preventDefault();
    const horizontal = e.key === 'ArrowLeft' || e.key === 'ArrowRight';
    this.app.edit((doc) => {
      if (which === 'cons') doc.fuzzy.consequents[i] = clamp(doc.fuzzy.consequents[i] + dir * 0.005 * big, -this.app.limits.max_omega, this.app.limits.max_omega);
      else if (horizontal) doc.fuzzy.sets[i].center = clamp(doc.fuzzy.sets[i].center + dir * 0.01 * big, -HALF_PI, HALF_PI);
      else doc.fuzzy.sets[i].width = clamp(doc.fuzzy.sets[i].width + dir * 0.005 * big, 0.005, Math.PI);
    });
  }

  addSet() {
    const d = this.app.doc;
    if (d.fuzzy.sets.length >= this.app.limits.max_sets) return;
    // New set in the middle of the widest gap between centres.
    const cs = [-HALF_PI, ...d.fuzzy.sets.map((s) => s.center), HALF_PI].sort((a, b) => a - b);
    let at = 0; let gap = -1;
    for (let k = 1; k < cs.length; k += 1) if (cs[k] - cs[k - 1] > gap) { gap = cs[k] - cs[k - 1]; at = (cs[k] + cs[k - 1]) / 2; }
    const n = d.fuzzy.sets.length;
    this.app.edit((doc) => {
      doc.fuzzy.sets.push({ label: `S${n + 1}`, center: at, width: Math.PI / 12 });
      doc.fuzzy.consequents.push(0);
    });
    this.selected = n;
    this.app.invalidate('fuzzy');
  }

  removeSet() {
    const d = this.app.doc;
    if (d.fuzzy.sets.length <= 1) return;
    const i = this.selected;
    this.app.edit((doc) => {
      doc.fuzzy.sets.splice(i, 1);
      doc.fuzzy.consequents.splice(i, 1);
    });
    this.selected = Math.max(0, i - 1);
    this.app.invalidate('fuzzy');
  }

  /** Test hook: client coordinates of set i's centre handle on the MF plot. */
  centerHandleClient(i) {
    const s = this.app.doc.fuzzy.sets[i];
    return this.mf.toClient(s.center, 1);
  }

  render() {
    this.refreshData();
    this.drawMf();
    this.drawCons();
    this.drawCurve();
    this.syncRows();
    this.drawEq();
  }
}
