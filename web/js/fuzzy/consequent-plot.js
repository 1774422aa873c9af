// @ts-check
// The consequent plot of the fuzzy editor (the rule viewer): each Sugeno
// consequent y as a draggable stem on the ω axis, its height the strongest
// activation now of a rule that concludes it, ±ω_max, and ω now.

import { fmt, niceStep, ticks as tickValues } from '../shared/number-format.js';
import { COLORS, PALETTE, setColor } from '../shared/theme.js';
import { clamp } from '../shared/number-fields.js';
import { ticksAt } from '../shared/chart.js';
import { M, PlotFrame, shown } from './plot-frame.js';

export class ConsequentPlot {
  /**
   * @param {import('./editor.js').FuzzyEditor} ed the editor whose selection, data and edits it shares
   * @param {HTMLCanvasElement} canvas
   */
  constructor(ed, canvas) {
    this.ed = ed;
    this.frame = new PlotFrame(canvas);
    /** The ω range shown, ±range: fixed while a stem is dragged. */
    this.range = 0.36;
    /** The ±ω_max label boxes drawn last (a test hook).
     *  @type {{text: string, x: number, y: number, w: number, h: number}[]} */
    this.labels = [];
  }

  /** The consequent stem at canvas point (sx, sy), CSS px, if any.
   * @param {number} sx
   * @param {number} sy
   * @returns {{kind: 'cons', index: number} | null} */
  hit(sx, sy) {
    const d = this.ed.view();
    const f = this.frame;
    let best = null; let bestD = 10;
    d.fuzzy.consequents.forEach((y, i) => {
      const dx = Math.abs(f.px(y) - sx);
      const bonus = i === this.ed.selected ? 3 : 0;
      if (dx - bonus < bestD && sy > M.t - 8 && sy < f.h - M.b + 4) { bestD = dx - bonus; best = { kind: 'cons', index: i }; }
    });
    return best;
  }

  /** @param {PointerEvent} e */
  down(e) {
    const [sx, sy] = this.frame.pos(e);
    const hit = this.hit(sx, sy);
    if (!hit) return;
    if (hit.index < this.ed.view().fuzzy.sets.length) this.ed.select(hit.index);
    this.ed.drag = { frame: 'cons', index: hit.index, range: this.range };
  }

  /** @param {PointerEvent} e */
  move(e) {
    const dr = this.ed.drag;
    if (!dr || dr.frame !== 'cons') return;
    const [sx] = this.frame.pos(e);
    const y = clamp(this.frame.ix(sx), -dr.range, dr.range);
    this.ed.editFuzzy((d) => { d.fuzzy.consequents[dr.index] = y; }, { transient: true });
  }

  /** Each consequent's stem height now: the strongest rule that concludes it
   *  (without explicit rules, μ of its set).
   * @param {Activations | null} act
   * @returns {number[]} */
  levels(act) {
    const d = this.ed.view();
    const levels = d.fuzzy.consequents.map(() => 0);
    if (!act) return levels;
    this.ed.rules().forEach((r, k) => {
      const s = act.strength?.[k] ?? act.mu[r.if] ?? 0;
      if (r.then < levels.length) levels[r.then] = Math.max(levels[r.then], s);
    });
    return levels;
  }

  draw() {
    const f = this.frame;
    const d = this.ed.view();
    const wmax = d.robot.omega_max;
    if (!this.ed.drag) {
      const big = Math.max(wmax, ...d.fuzzy.consequents.map(Math.abs));
      this.range = big * 1.2;
    }
    const W = this.range;
    f.x0 = -W; f.x1 = W; f.y0 = 0; f.y1 = 1.1;
    const ctx = f.cached(`${W}|${wmax}|${d.fuzzy.consequents.join(',')}|${this.ed.selected}`, (c) => this.drawStatic(c));
    const n = d.fuzzy.sets.length;
    const act = this.ed.app.frame.act;
    const levels = this.levels(act);
    d.fuzzy.consequents.forEach((y, i) => {
      const color = setColor(i, Math.max(n, d.fuzzy.consequents.length));
      const sel = i === this.ed.selected;
      const x = f.px(y);
      ctx.beginPath(); ctx.moveTo(x, f.py(0)); ctx.lineTo(x, f.py(levels[i]));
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
      ctx.fillText(` ω = ${shown(act.omega, 4)} `, x + (x > f.w / 2 ? -8 : 8), f.py(0.55));
    }
  }

  /** Axes, ±ω_max and the faint full-height stems (cached until the consequents change). */
  /** @param {CanvasRenderingContext2D} ctx */
  drawStatic(ctx) {
    const f = this.frame;
    const d = this.ed.view();
    const wmax = d.robot.omega_max;
    const W = this.range;
    const st = niceStep(W / 3);
    const ticks = ticksAt(tickValues(-W, W, st), (v) => fmt(v, 3).replace('-', '−'));
    f.axes(ticks, [[0, '0'], [1, '1']], 'ω [rad/s]', 'μ');
    const n = Math.max(d.fuzzy.sets.length, d.fuzzy.consequents.length);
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
    ctx.textBaseline = 'top';
    // Each label sits outside its line (−ω_max to the left, +ω_max to the
    // right); when the lines are too close for both, one "±ω_max" label
    // between them (a consequent far beyond ω_max squeezes the lines
    // together).
    const y = M.t - 11;
    const lw = ctx.measureText('−ω_max').width;
    const xl = f.px(-wmax), xr = f.px(wmax);
    /** @param {number} x @param {number} w */
    const fit = (x, w) => clamp(x, 0, f.w - w);
    let boxes;
    if (xr - xl >= 6) {
      boxes = [{ text: '−ω_max', x: fit(xl - lw - 3, lw), y, w: lw, h: 10 }, { text: '+ω_max', x: fit(xr + 3, lw), y, w: lw, h: 10 }];
    }
    if (!boxes || boxes[0].x + boxes[0].w + 4 > boxes[1].x) {
      const tw = ctx.measureText('±ω_max').width;
      boxes = [{ text: '±ω_max', x: fit((xl + xr) / 2 - tw / 2, tw), y, w: tw, h: 10 }];
    }
    ctx.textAlign = 'left';
    for (const b of boxes) ctx.fillText(b.text, b.x, b.y);
    this.labels = boxes;
    d.fuzzy.consequents.forEach((v, i) => {
      const x = f.px(v);
      ctx.beginPath(); ctx.moveTo(x, f.py(0)); ctx.lineTo(x, f.py(1));
      ctx.strokeStyle = setColor(i, n); ctx.globalAlpha = 0.25; ctx.lineWidth = 1; ctx.stroke();
      ctx.globalAlpha = 1;
    });
  }
}
