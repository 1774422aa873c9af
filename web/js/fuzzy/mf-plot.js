// @ts-check
// The membership-function plot of the fuzzy editor: every set's curve, the
// selected set's drag handles (their geometry is the core's, setHandles and
// moveHandle), the set labels, and the live marker at the explained robot's e.

import { PALETTE, setColor } from '../shared/theme.js';
import { clamp } from '../shared/number-fields.js';
import { E_TICKS, HALF_PI, M, PlotFrame } from './plot-frame.js';

/** How far inside the plot's edge a handle off the plot is drawn, px. */
const PIN_INSET = 7;
/** The plot's top: μ = 1 sits low enough for two rows of labels above it. */
const MF_TOP = 1.34;
const LABEL_FONT = 11;
const LABEL_MAX_PX = 84;

/** @typedef {import('../types/generated/index.js').Handle} Handle */
/** A set label's box on the MF plot, canvas CSS px.
 *  @typedef {{text: string, x: number, y: number, w: number, h: number, outside: boolean, index: number}} LabelBox */

export class MfPlot {
  /**
   * @param {import('./editor.js').FuzzyEditor} ed the editor whose selection, data and edits it shares
   * @param {HTMLCanvasElement} canvas
   */
  constructor(ed, canvas) {
    this.ed = ed;
    this.frame = new PlotFrame(canvas);
    /** The label boxes drawn last, in canvas pixels (a test hook).
     *  @type {LabelBox[]} */
    this.labels = [];
  }

  /** The handle under the pointer: every handle of the selected set, the
   *  peaks (μ = 1) of the others.
   * @param {number} sx canvas x, CSS px
   * @param {number} sy canvas y, CSS px
   * @returns {{index: number, handle: number, kind: string, param: string, e: number, pinned: boolean} | null} */
  hit(sx, sy) {
    const f = this.frame;
    let best = null;
    let bestD = 12;
    const order = [...this.ed.geo.keys()].sort((a, b) => (a === this.ed.selected ? -1 : b === this.ed.selected ? 1 : 0));
    for (const i of order) {
      this.ed.geo[i].handles.forEach((hd, k) => {
        if (i !== this.ed.selected && hd.mu < 1) return;
        // A handle outside the plot (a triangle's foot beyond ±π/2) is
        // drawn, and grabbed, pinned to the plot's edge.
        const at = this.handleAt(hd);
        const dd = Math.hypot(at.x - sx, f.py(hd.mu) - sy) - (i === this.ed.selected ? 2 : 0);
        if (dd < bestD) { bestD = dd; best = { index: i, handle: k, kind: hd.kind, param: hd.param, e: hd.e, pinned: at.out !== 0 }; }
      });
    }
    return best;
  }

  /** Where handle `hd` is drawn on the MF plot: at its e, or pinned just
   *  inside the plot's edge (`out` −1 or 1) when e is off the plot.
   * @param {Handle} hd
   * @returns {{x: number, out: number}} */
  handleAt(hd) {
    const f = this.frame;
    const out = hd.e < f.x0 - 1e-9 ? -1 : hd.e > f.x1 + 1e-9 ? 1 : 0;
    const x = out < 0 ? f.px(f.x0) + PIN_INSET : out > 0 ? f.px(f.x1) - PIN_INSET : f.px(hd.e);
    return { x, out };
  }

  /** @param {PointerEvent} e */
  down(e) {
    const [sx, sy] = this.frame.pos(e);
    const hit = this.hit(sx, sy);
    if (hit) {
      this.ed.select(hit.index);
      // A pinned handle moves only once the pointer has moved a few pixels,
      // so grabbing it does not bring it in from off the plot by itself.
      this.ed.drag = { frame: 'mf', ...hit, sx0: sx, armed: !hit.pinned };
      return;
    }
    // Otherwise select the set whose curve passes closest under the pointer.
    const data = this.ed.mfData;
    if (!data) return;
    const ex = this.frame.ix(sx);
    const k = Math.round(((ex + HALF_PI) / Math.PI) * (data.e.length - 1));
    if (k < 0 || k >= data.e.length) return;
    let best = -1; let bestD = 14;
    data.mu.forEach((row, i) => {
      const dd = Math.abs(this.frame.py(row[k]) - sy);
      if (dd < bestD) { bestD = dd; best = i; }
    });
    if (best >= 0) this.ed.select(best);
  }

  /** @param {PointerEvent} e */
  move(e) {
    const dr = this.ed.drag;
    if (!dr || dr.frame !== 'mf') return;
    const [sx] = this.frame.pos(e);
    if (!dr.armed) {
      if (Math.abs(sx - dr.sx0) < 3) return;
      dr.armed = true;
    }
    const x = clamp(this.frame.ix(sx), -HALF_PI, HALF_PI);
    const i = dr.index;
    // The core moves the handle and keeps the set valid (vertex order,
    // positive widths and slopes).
    const moved = this.ed.app.wasm.moveHandle(this.ed.view().fuzzy.sets[i], dr.handle, x);
    this.ed.editFuzzy((d) => { d.fuzzy.sets[i] = moved; }, { transient: true });
  }

  draw() {
    const f = this.frame;
    f.x0 = -HALF_PI; f.x1 = HALF_PI; f.y0 = 0; f.y1 = MF_TOP;
    const ctx = f.cached(`${this.ed.mfKey}|${this.ed.selected}`, (c) => this.drawStatic(c));
    const n = this.ed.view().fuzzy.sets.length;
    const act = this.ed.app.frame.act;
    // The live marker: e of the explained robot and each set's μ at it.
    if (act) {
      ctx.save();
      ctx.beginPath(); ctx.rect(M.l, M.t - 6, f.w - M.l - M.r, f.h - M.t - M.b + 6); ctx.clip();
      const x = f.px(act.e);
      ctx.beginPath(); ctx.moveTo(x, f.py(1) - 2); ctx.lineTo(x, f.h - M.b);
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
  /** @param {CanvasRenderingContext2D} ctx */
  drawStatic(ctx) {
    const f = this.frame;
    f.axes(E_TICKS, [[0, '0'], [0.5, '0.5'], [1, '1']], 'e [rad]', 'μ');
    const d = this.ed.view();
    const data = this.ed.mfData;
    const n = d.fuzzy.sets.length;
    ctx.save();
    ctx.beginPath(); ctx.rect(M.l, M.t - 6, f.w - M.l - M.r, f.h - M.t - M.b + 6); ctx.clip();
    data.mu.forEach((row, i) => {
      const sel = i === this.ed.selected;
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
    // Handles: the peaks of every set, all handles of the selected one.
    this.ed.geo.forEach((g, i) => {
      const color = setColor(i, n);
      const sel = i === this.ed.selected;
      g.handles.forEach((hd) => {
        if (!sel && hd.mu < 1) return;
        const at = this.handleAt(hd);
        const hx = at.x, hy = f.py(hd.mu);
        ctx.beginPath();
        if (at.out !== 0) {
          // Off the plot: an arrowhead at the edge, pointing to where it is.
          const r = sel ? 7 : 5;
          ctx.moveTo(hx + at.out * r, hy); ctx.lineTo(hx - at.out * r, hy - r); ctx.lineTo(hx - at.out * r, hy + r); ctx.closePath();
          ctx.fillStyle = sel ? color : '#fff';
        } else if (hd.kind === 'width' || hd.kind === 'slope') {
          const r = hd.kind === 'slope' ? 5 : 6;
          ctx.moveTo(hx, hy - r); ctx.lineTo(hx + r, hy); ctx.lineTo(hx, hy + r); ctx.lineTo(hx - r, hy); ctx.closePath();
          ctx.fillStyle = hd.kind === 'slope' ? color : '#fff';
        } else {
          ctx.arc(hx, hy, sel ? 6 : 4.5, 0, 2 * Math.PI);
          ctx.fillStyle = sel ? color : '#fff';
        }
        ctx.fill(); ctx.strokeStyle = color; ctx.lineWidth = 2; ctx.stroke();
      });
      if (sel) {
        // A Gaussian's two width handles are joined by its ±σ bar.
        const ws = g.handles.filter((hd) => hd.kind === 'width');
        if (ws.length === 2) {
          ctx.beginPath();
          ctx.moveTo(f.px(ws[0].e), f.py(ws[0].mu)); ctx.lineTo(f.px(ws[1].e), f.py(ws[1].mu));
          ctx.setLineDash([3, 3]); ctx.strokeStyle = color; ctx.lineWidth = 1; ctx.stroke(); ctx.setLineDash([]);
        }
      }
    });
    ctx.restore();
    this.drawLabels(ctx);
  }

  /** Set labels above μ = 1, at each set's centre: truncated to a readable
   *  width, placed in two rows so that none overruns another (long labels
   *  of close sets did), and pinned to the plot's edge with an arrow for a
   *  centre outside the input universe, so that such a set is still found
   *  and can be dragged back. Unplaceable labels of unselected
   *  sets are left out (the table names every set).
   * @param {CanvasRenderingContext2D} ctx */
  drawLabels(ctx) {
    const f = this.frame;
    const d = this.ed.view();
    const n = d.fuzzy.sets.length;
    const lo = M.l + 2, hi = f.w - M.r - 2;
    const rowsY = [f.py(1) - 8, f.py(1) - 8 - (LABEL_FONT + 3)];
    const items = d.fuzzy.sets.map((s, i) => {
      const c = this.ed.geo[i]?.center ?? 0;
      const tol = this.ed.app.limits.universe_tolerance;
      const out = c < -HALF_PI - tol ? -1 : c > HALF_PI + tol ? 1 : 0;
      let text = s.label || String(i + 1);
      if (out < 0) text = `◂ ${text}`;
      if (out > 0) text = `${text} ▸`;
      return { i, text, x: f.px(clamp(c, -HALF_PI, HALF_PI)), sel: i === this.ed.selected, outside: out !== 0 };
    });
    const order = [...items].sort((a, b) => (a.sel !== b.sel ? (a.sel ? -1 : 1) : a.x - b.x));
    /** @type {LabelBox[]} */
    const placed = [];
    this.labels = [];
    for (const it of order) {
      ctx.font = `${it.sel ? 700 : 600} ${LABEL_FONT}px system-ui, sans-serif`;
      let text = it.text;
      if (ctx.measureText(text).width > LABEL_MAX_PX) {
        while (text.length > 1 && ctx.measureText(`${text}…`).width > LABEL_MAX_PX) text = text.slice(0, -1);
        text = `${text}…`;
      }
      const w = ctx.measureText(text).width;
      let spot = null;
      for (const y of rowsY) {
        const x = clamp(it.x - w / 2, lo, hi - w);
        const box = { text, x, y: y - LABEL_FONT, w, h: LABEL_FONT + 1, outside: it.outside, index: it.i };
        const pad = { ...box, x: box.x - 3, w: box.w + 6 };
        if (y - LABEL_FONT >= 0 && !placed.some((b) => b.x < pad.x + pad.w && pad.x < b.x + b.w && b.y < pad.y + pad.h && pad.y < b.y + b.h)) { spot = box; break; }
      }
      if (!spot) continue;
      placed.push(spot);
      ctx.fillStyle = setColor(it.i, n);
      ctx.textAlign = 'left'; ctx.textBaseline = 'alphabetic';
      ctx.fillText(text, spot.x, spot.y + LABEL_FONT);
      this.labels.push(spot);
    }
  }
}
