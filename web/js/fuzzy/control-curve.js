// @ts-check
// The control curve of the fuzzy editor: e → ω of every controller kind
// (wasm's curves), the live marker of each at the explained robot's e, a
// curve previewed from elsewhere (the store's `view.overlays.curve`), and the legend.

import { ctlKind } from '../shared/controllers.js';
import { fmt, niceStep, ticks as tickValues } from '../shared/number-format.js';
import { COLORS, CONTROLLERS, PALETTE } from '../shared/theme.js';
import { ticksAt } from '../shared/chart.js';
import { E_TICKS, HALF_PI, M, PlotFrame } from './plot-frame.js';

export class ControlCurve {
  /**
   * @param {import('./editor.js').FuzzyEditor} ed the editor whose data it draws
   * @param {HTMLCanvasElement} canvas
   */
  constructor(ed, canvas) {
    this.ed = ed;
    this.frame = new PlotFrame(canvas);
    /** The legend entries' x offsets, measured once. @type {number[] | null} */
    this.legendX = null;
  }

  draw() {
    const f = this.frame;
    const d = this.ed.view();
    const W = d.robot.omega_max * 1.15;
    f.x0 = -HALF_PI; f.x1 = HALF_PI; f.y0 = -W; f.y1 = W;
    const ctx = f.cached(`${this.ed.curveKey}|${JSON.stringify(d.controllers)}`, (c) => this.drawStatic(c));
    const act = this.ed.app.frame.act;
    const om = this.ed.app.frame.omegas;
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
    this.ed.store.view.overlays.curve?.(ctx, f, { l: M.l, t: M.t, r: f.w - M.r, b: f.h - M.b });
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
  /** @param {CanvasRenderingContext2D} ctx */
  drawStatic(ctx) {
    const f = this.frame;
    const d = this.ed.view();
    const W = d.robot.omega_max * 1.15;
    const st = niceStep(W / 2);
    const ticks = ticksAt(tickValues(-W, W, st), (v) => fmt(v, 3).replace('-', '−'));
    f.axes(E_TICKS, ticks, 'e [rad]', 'ω [rad/s]');
    const data = this.ed.curveData;
    ctx.save();
    ctx.beginPath(); ctx.rect(M.l, M.t, f.w - M.l - M.r, f.h - M.t - M.b); ctx.clip();
    for (const kind of CONTROLLERS) {
      const ys = data[kind];
      const on = d.controllers.some((c) => ctlKind(c) === kind);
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
}
