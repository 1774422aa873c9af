// @ts-check
// The fuzzy controller editor, after MATLAB's Fuzzy Logic Designer: the
// membership-function editor (drag a set's centre and width on the plot), the
// Sugeno consequents as draggable stems on the ω axis whose heights are the
// rules' activations now (the rule viewer), Eq. 9 with its numbers, the rule
// table, and the control curve e → ω of every controller. The curves come
// from wasm (memberships, curves, Sim.activations, Sim.omegas).

import { ctlKind, ctlName, fuzzyEntries, isGeneral, resolveFuzzy, withFuzzyOf, writableFuzzy } from './controllers.js';
import { SurfaceMap } from './surface-map.js';
import { GeneralEditor } from './fuzzy/general-editor.js';
import { fitCanvas, h } from './dom.js';
import { fmt, fmtDeg, piLabel, niceStep, ticks as tickValues } from './number-format.js';
import { COLORS, CONTROLLERS, PALETTE, setColor } from './theme.js';
import { clamp } from './number-fields.js';
import { beginPlot, drawAxes, ticksAt } from './chart.js';

const HALF_PI = Math.PI / 2;
/** How far inside the MF plot's edge a handle off the plot is drawn, px. */
const PIN_INSET = 7;
const M = { l: 44, r: 12, t: 12, b: 24 };

class PlotFrame {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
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

  /**
   * @param {import('./chart.js').Tick[]} xTicks
   * @param {import('./chart.js').Tick[]} yTicks
   * @param {string} xTitle
   * @param {string} yTitle
   */
  axes(xTicks, yTicks, xTitle, yTitle) {
    drawAxes(this.ctx, this.w, this.h, M, { xTicks, yTicks, X: (v) => this.px(v), Y: (v) => this.py(v), xTitle, yTitle });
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

const E_TICKS = ticksAt([-HALF_PI, -Math.PI / 4, 0, Math.PI / 4, HALF_PI], piLabel);

/** The MF plot's top: μ = 1 sits low enough for two rows of labels above it. */
const MF_TOP = 1.34;
const LABEL_FONT = 11;
const LABEL_MAX_PX = 84;

/** A number as shown: values below the display precision read 0 (their
 *  exact value goes in a tooltip), so rounding noise such as 2.2e-16 never
 *  looks like a result. */
export function shown(v, digits = 4) {
  if (v === null || v === undefined) return '—';
  if (!Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  if (a < 0.5 * 10 ** -digits) return '0';
  if (a >= 1e5) return v.toExponential(2);
  return String(Number(v.toFixed(digits)));
}

/** The rules in force: the explicit ones, or set i → consequent i, weight 1. */
function effectiveRules(fuzzy) {
  if (fuzzy.rules) return fuzzy.rules.map((r) => ({ if: r.if, then: r.then, weight: r.weight ?? 1 }));
  const n = Math.min(fuzzy.sets.length, fuzzy.consequents.length);
  return Array.from({ length: n }, (_, i) => ({ if: i, then: i, weight: 1 }));
}

const SHAPE_NOTES = {
  gaussian: ['Width is Eq. 8\'s σ in μ = exp(−((e − c)/σ)²), ', 'without', ' the factor 2 of MATLAB\'s ', 'gaussmf', ': MATLAB σ = width/√2.'],
  triangle: ['Triangle a ≤ b ≤ c: 0 outside [a, c], 1 at b (MATLAB ', 'trimf', ', fuzzylite Triangle). Drag a vertex.'],
  trapezoid: ['Trapezoid a ≤ b ≤ c ≤ d: 1 on [b, c] (MATLAB ', 'trapmf', ', fuzzylite Trapezoid). Drag a vertex.'],
  bell: ['Bell 1/(1 + |(e − c)/w|^(2·slope)): μ = ½ at c ± w (MATLAB ', 'gbellmf', ' [w slope c], fuzzylite Bell). The diamond at μ = 0.9 sets the slope.'],
};

export class FuzzyEditor {
  /**
   * @param {App} app what it edits through (edit, the Sim, the wasm, the frame)
   * @param {DocStore} store the scenario it shows: it reads the document and
   *   its version from here, not from the App
   */
  constructor(app, store) {
    this.app = app;
    this.store = store;
    this.mf = new PlotFrame(/** @type {HTMLCanvasElement} */ (document.getElementById('mf-canvas')));
    this.cons = new PlotFrame(/** @type {HTMLCanvasElement} */ (document.getElementById('cons-canvas')));
    this.curve = new PlotFrame(/** @type {HTMLCanvasElement} */ (document.getElementById('curve-canvas')));
    this.tbody = document.querySelector('#rules tbody');
    this.rbody = document.querySelector('#rule-table tbody');
    this.eq = document.getElementById('eq9');
    this.selected = 0;
    this.drag = null;
    this.mfKey = '';
    this.mfData = null;
    this.geo = [];
    this.curveKey = '';
    this.curveData = null;
    this.rowsShape = '';
    this.ruleShape = '';
    this.consRange = 0.36;
    /** A curve previewed from elsewhere (tune/preview.js), drawn over the control curve.
     *  @type {((ctx: CanvasRenderingContext2D, frame: PlotFrame, rect: {l: number, t: number, r: number, b: number}) => void) | null} */
    this.overlay = null;
    this.shapes = app.wasm.setShapes();
    /** Which fuzzy controller the editor edits (spec §12): an index into the
     *  document's `controllers` (a fuzzy entry), or null when none is fuzzy
     *  (then the top-level `fuzzy`, as before controllers had names). The
     *  name follows a rename; `resolveFuzzy` finds the entry again after any
     *  change of the list. */
    this.target = null;
    this.targetName = null;
    this.targetKey = '';
    this.picker = /** @type {HTMLSelectElement} */ (document.getElementById('fuzzy-target'));
    this.picker.addEventListener('change', () => this.pick(Number(this.picker.value)));
    /** A general two-input controller's heat map, under the curve (surface-map.js). */
    this.surfaceMap = new SurfaceMap(app);
    /** A general controller's variables, terms and rules (fuzzy/general-editor.js). */
    this.general = new GeneralEditor(app);
    this.syncTarget();
    this.bindPointer(this.mf, (e) => this.mfDown(e), (e) => this.mfMove(e));
    this.bindPointer(this.cons, (e) => this.consDown(e), (e) => this.consMove(e));
    this.mf.canvas.addEventListener('keydown', (e) => this.key(e, 'mf'));
    this.cons.canvas.addEventListener('keydown', (e) => this.key(e, 'cons'));
    document.getElementById('btn-add-set').addEventListener('click', () => this.addSet());
    document.getElementById('btn-remove-set').addEventListener('click', () => this.removeSet());
    document.getElementById('btn-add-rule').addEventListener('click', () => this.addRule());
    document.getElementById('btn-implicit-rules').addEventListener('click', () => this.implicitRules());
    const ro = new ResizeObserver(() => app.invalidate('fuzzy'));
    for (const f of [this.mf, this.cons, this.curve]) ro.observe(f.canvas);
  }

  // ---- which controller is edited ---------------------------------------------

  /** Finds the edited entry again in the store's document (after an edit, an
   *  undo, a new scenario) and refreshes the picker. The picker is shown only
   *  for a document that names its controllers (an object entry): a list of
   *  kind names has at most one fuzzy entry, `"fuzzy"`, and the editor edits
   *  the top-level `fuzzy` it runs, as it always has. */
  syncTarget() {
    const list = this.store.doc.controllers;
    this.target = resolveFuzzy(list, this.targetName, this.target);
    this.targetName = this.target === null ? null : ctlName(list[this.target]);
    const key = JSON.stringify(list.map((c) => [ctlName(c), ctlKind(c), typeof c !== 'string' && !!c.fuzzy])) + '|' + this.target;
    if (key === this.targetKey) return;
    this.targetKey = key;
    const fuzzy = fuzzyEntries(list);
    const field = /** @type {HTMLElement} */ (this.picker.closest('.fuzzy-target'));
    field.hidden = !(list.some((c) => typeof c !== 'string') && fuzzy.length > 0);
    const note = document.getElementById('fuzzy-target-note');
    if (note) note.hidden = field.hidden;
    this.picker.replaceChildren(...fuzzy.map((i) => {
      const c = list[i];
      const own = typeof c !== 'string' && !!c.fuzzy;
      // A general controller (spec §16) is its FLL: the general editor
      // (fuzzy/general-editor.js) shows and edits it instead.
      const note = typeof c === 'string' ? 'the top-level sets' : isGeneral(c) ? 'general, FLL' : own ? 'its own sets' : 'the top-level sets until edited';
      return h('option', { value: String(i), text: `${ctlName(c)} (${note})` });
    }));
    if (this.target !== null) this.picker.value = String(this.target);
  }

  /** Edits fuzzy entry `i` from now on.
   * @param {number} i */
  pick(i) {
    const list = this.store.doc.controllers;
    if (!fuzzyEntries(list).includes(i)) return false;
    this.target = i;
    this.targetName = ctlName(list[i]);
    this.syncTarget();
    this.selected = 0;
    this.dataVersion = -1;
    this.app.computeFrame();
    this.app.invalidate('fuzzy');
    return true;
  }

  /** The document as the editor shows it: the edited controller's sets and
   *  consequents in its `fuzzy` (the store's own document when that is the
   *  top-level controller), so every drawing below reads `view().fuzzy`. */
  view() {
    const doc = this.store.doc;
    const c = this.viewCache;
    if (c && c.doc === doc && c.target === this.target) return c.view;
    if (!c || c.doc !== doc) this.syncTarget();
    const view = withFuzzyOf(doc, this.target);
    this.viewCache = { doc, target: this.target, view };
    return view;
  }

  /** Whether the edited controller has sets of its own (not the top-level
   *  ones the Sim's queries read). */
  own() {
    return this.view() !== this.store.doc;
  }

  /** Applies an edit of the edited controller: `mutate` gets the copy of the
   *  document App.edit makes, whose `fuzzy` is where the edit goes (the named
   *  entry's own controller, made from the top-level one on its first edit,
   *  or the top-level `fuzzy` for a string entry).
   * @param {(doc: Scenario) => void} mutate
   * @param {{transient?: boolean, field?: HTMLElement | null}} [options] */
  editFuzzy(mutate, options) {
    const target = this.target;
    return this.app.edit((doc) => {
      const c = target === null ? undefined : doc.controllers[target];
      const fresh = c !== undefined && typeof c !== 'string' && !c.fuzzy;
      mutate({ ...doc, fuzzy: writableFuzzy(doc, target) });
      // An edit that changed nothing (a value typed again) gives no entry
      // a copy of the top-level sets it already runs.
      if (fresh && typeof c !== 'string' && JSON.stringify(c.fuzzy) === JSON.stringify(doc.fuzzy)) delete c.fuzzy;
    }, options);
  }

  /** The rule viewer at e for the edited controller (App.computeFrame). */
  activationsAt(e) {
    return this.own() ? this.app.wasm.activations(this.view(), e) : this.app.sim.activations(e);
  }

  /** ω of every kind at e, the fuzzy one the edited controller's. */
  omegasAt(e, act) {
    const om = Array.from(this.app.sim.omegas(e));
    if (this.own() && act) om[0] = act.omega;
    return om;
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
    if (frame === this.mf) frame.canvas.title = hit ? `${this.view().fuzzy.sets[hit.index].label}: ${hit.param} = ${shown(hit.e, 4)}` : '';
  }

  // ---- data -------------------------------------------------------------

  refreshData() {
    const app = this.app;
    const d = this.view();
    // The document only changes through the store, whose version every change bumps.
    if (this.dataVersion === this.store.version && this.mfData) {
      if (this.selected >= d.fuzzy.sets.length) this.selected = d.fuzzy.sets.length - 1;
      return;
    }
    this.dataVersion = this.store.version;
    const mfKey = JSON.stringify(d.fuzzy.sets);
    if (mfKey !== this.mfKey) {
      this.mfKey = mfKey;
      this.mfData = this.own() ? app.wasm.memberships(d, -HALF_PI, HALF_PI, 241) : app.sim.memberships(-HALF_PI, HALF_PI, 241);
      // Handle positions and centres come from the core: the page knows no
      // shape formula.
      this.geo = d.fuzzy.sets.map((s) => app.wasm.setHandles(s));
    }
    const curveKey = JSON.stringify(d.fuzzy) + '|' + d.robot.omega_max + '|' + d.saturation.boundary;
    if (curveKey !== this.curveKey) {
      this.curveKey = curveKey;
      this.curveData = this.own() ? app.wasm.curves(d, -HALF_PI, HALF_PI, 361) : app.sim.curves(-HALF_PI, HALF_PI, 361);
    }
    if (this.selected >= d.fuzzy.sets.length) this.selected = d.fuzzy.sets.length - 1;
  }

  /** Whether set i's centre lies outside the input universe [−π/2, π/2],
   *  beyond the tolerance within which the import reads ±1.571 or ±1.5708
   *  as ±π/2 (the core's `universe_tolerance`). */
  outside(i) {
    const g = this.geo[i];
    return !!g && Math.abs(g.center) > HALF_PI + this.app.limits.universe_tolerance;
  }

  // ---- membership editor ----------------------------------------------------

  /** The handle under the pointer: every handle of the selected set, the
   *  peaks (μ = 1) of the others. */
  mfHit(sx, sy) {
    const f = this.mf;
    let best = null;
    let bestD = 12;
    const order = [...this.geo.keys()].sort((a, b) => (a === this.selected ? -1 : b === this.selected ? 1 : 0));
    for (const i of order) {
      this.geo[i].handles.forEach((hd, k) => {
        if (i !== this.selected && hd.mu < 1) return;
        // A handle outside the plot (a triangle's foot beyond ±π/2) is
        // drawn, and grabbed, pinned to the plot's edge.
        const at = this.handleAt(hd);
        const dd = Math.hypot(at.x - sx, f.py(hd.mu) - sy) - (i === this.selected ? 2 : 0);
        if (dd < bestD) { bestD = dd; best = { index: i, handle: k, kind: hd.kind, param: hd.param, e: hd.e, pinned: at.out !== 0 }; }
      });
    }
    return best;
  }

  /** Where handle `hd` is drawn on the MF plot: at its e, or pinned just
   *  inside the plot's edge (`out` −1 or 1) when e is off the plot. */
  handleAt(hd) {
    const f = this.mf;
    const out = hd.e < f.x0 - 1e-9 ? -1 : hd.e > f.x1 + 1e-9 ? 1 : 0;
    const x = out < 0 ? f.px(f.x0) + PIN_INSET : out > 0 ? f.px(f.x1) - PIN_INSET : f.px(hd.e);
    return { x, out };
  }

  mfDown(e) {
    const [sx, sy] = this.mf.pos(e);
    const hit = this.mfHit(sx, sy);
    if (hit) {
      this.select(hit.index);
      // A pinned handle moves only once the pointer has moved a few pixels,
      // so grabbing it does not bring it in from off the plot by itself.
      this.drag = { frame: 'mf', ...hit, sx0: sx, armed: !hit.pinned };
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
    if (!dr.armed) {
      if (Math.abs(sx - dr.sx0) < 3) return;
      dr.armed = true;
    }
    const x = clamp(this.mf.ix(sx), -HALF_PI, HALF_PI);
    const i = dr.index;
    // The core moves the handle and keeps the set valid (vertex order,
    // positive widths and slopes).
    const moved = this.app.wasm.moveHandle(this.view().fuzzy.sets[i], dr.handle, x);
    this.editFuzzy((d) => { d.fuzzy.sets[i] = moved; }, { transient: true });
  }

  drawMf() {
    const f = this.mf;
    f.x0 = -HALF_PI; f.x1 = HALF_PI; f.y0 = 0; f.y1 = MF_TOP;
    const ctx = f.cached(`${this.mfKey}|${this.selected}`, (c) => this.drawMfStatic(c));
    const n = this.view().fuzzy.sets.length;
    const act = this.app.frame.act;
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
  drawMfStatic(ctx) {
    const f = this.mf;
    f.axes(E_TICKS, [[0, '0'], [0.5, '0.5'], [1, '1']], 'e [rad]', 'μ');
    const d = this.view();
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
    // Handles: the peaks of every set, all handles of the selected one.
    this.geo.forEach((g, i) => {
      const color = setColor(i, n);
      const sel = i === this.selected;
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
    this.drawMfLabels(ctx);
  }

  /** Set labels above μ = 1, at each set's centre: truncated to a readable
   *  width, placed in two rows so that none overruns another (long labels
   *  of close sets did), and pinned to the plot's edge with an arrow for a
   *  centre outside the input universe, so that such a set is still found
   *  and can be dragged back. Unplaceable labels of unselected
   *  sets are left out (the table names every set). */
  drawMfLabels(ctx) {
    const f = this.mf;
    const d = this.view();
    const n = d.fuzzy.sets.length;
    const lo = M.l + 2, hi = f.w - M.r - 2;
    const rowsY = [f.py(1) - 8, f.py(1) - 8 - (LABEL_FONT + 3)];
    const items = d.fuzzy.sets.map((s, i) => {
      const c = this.geo[i]?.center ?? 0;
      const tol = this.app.limits.universe_tolerance;
      const out = c < -HALF_PI - tol ? -1 : c > HALF_PI + tol ? 1 : 0;
      let text = s.label || String(i + 1);
      if (out < 0) text = `◂ ${text}`;
      if (out > 0) text = `${text} ▸`;
      return { i, text, x: f.px(clamp(c, -HALF_PI, HALF_PI)), sel: i === this.selected, outside: out !== 0 };
    });
    const order = [...items].sort((a, b) => (a.sel !== b.sel ? (a.sel ? -1 : 1) : a.x - b.x));
    const placed = [];
    this.mfLabels = [];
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
      this.mfLabels.push(spot);
    }
  }

  // ---- consequents -------------------------------------------------------------

  consHit(sx, sy) {
    const d = this.view();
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
    if (hit.index < this.view().fuzzy.sets.length) this.select(hit.index);
    this.drag = { frame: 'cons', index: hit.index, range: this.consRange };
  }

  consMove(e) {
    const dr = this.drag;
    if (!dr || dr.frame !== 'cons') return;
    const [sx] = this.cons.pos(e);
    const y = clamp(this.cons.ix(sx), -dr.range, dr.range);
    this.editFuzzy((d) => { d.fuzzy.consequents[dr.index] = y; }, { transient: true });
  }

  /** Each consequent's stem height now: the strongest rule that concludes it
   *  (without explicit rules, μ of its set). */
  consLevels(act) {
    const d = this.view();
    const levels = d.fuzzy.consequents.map(() => 0);
    if (!act) return levels;
    effectiveRules(d.fuzzy).forEach((r, k) => {
      const s = act.strength?.[k] ?? act.mu[r.if] ?? 0;
      if (r.then < levels.length) levels[r.then] = Math.max(levels[r.then], s);
    });
    return levels;
  }

  drawCons() {
    const f = this.cons;
    const d = this.view();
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
    const levels = this.consLevels(act);
    d.fuzzy.consequents.forEach((y, i) => {
      const color = setColor(i, Math.max(n, d.fuzzy.consequents.length));
      const sel = i === this.selected;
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
  drawConsStatic(ctx) {
    const f = this.cons;
    const d = this.view();
    const wmax = d.robot.omega_max;
    const W = this.consRange;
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
    this.consLabels = boxes;
    d.fuzzy.consequents.forEach((v, i) => {
      const x = f.px(v);
      ctx.beginPath(); ctx.moveTo(x, f.py(0)); ctx.lineTo(x, f.py(1));
      ctx.strokeStyle = setColor(i, n); ctx.globalAlpha = 0.25; ctx.lineWidth = 1; ctx.stroke();
      ctx.globalAlpha = 1;
    });
  }

  // ---- control curve ----------------------------------------------------------

  drawCurve() {
    const f = this.curve;
    const d = this.view();
    const W = d.robot.omega_max * 1.15;
    f.x0 = -HALF_PI; f.x1 = HALF_PI; f.y0 = -W; f.y1 = W;
    const ctx = f.cached(`${this.curveKey}|${JSON.stringify(d.controllers)}`, (c) => this.drawCurveStatic(c));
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
    const d = this.view();
    const W = d.robot.omega_max * 1.15;
    const st = niceStep(W / 2);
    const ticks = ticksAt(tickValues(-W, W, st), (v) => fmt(v, 3).replace('-', '−'));
    f.axes(E_TICKS, ticks, 'e [rad]', 'ω [rad/s]');
    const data = this.curveData;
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

  // ---- sets table -------------------------------------------------------------

  /** One row per set: label, shape selector, the shape's parameters (whose
   *  names come from the core), the consequent y_i and μ now. */
  buildRows() {
    const d = this.view();
    const L = this.app.limits;
    const n = d.fuzzy.sets.length;
    this.rowsShape = this.setsShape(d);
    const rows = d.fuzzy.sets.map((s, i) => {
      const shape = s.shape ?? 'gaussian';
      const params = this.shapes.find((x) => x.name === shape)?.params ?? [];
      const select = h('select', { 'aria-label': `shape of set ${i + 1}`, 'data-field': 'shape', 'data-index': String(i) },
        ...this.shapes.map((x) => h('option', { value: x.name, text: x.name })));
      select.value = shape;
      const fields = h('span', { class: 'params' }, ...params.map((p) => h('label', { class: 'param' },
        h('span', { class: 'param-name', text: p === 'center' ? 'c' : p === 'width' ? (shape === 'gaussian' ? 'σ' : 'w') : p }),
        // step "any": the paper's centres and widths (π/6, π/12) lie on no
        // round grid, and a field must not fail the browser's validity check
        // on them; ↑/↓ go to round values all the same (number-fields.js, data-step).
        h('input', { type: 'number', step: 'any', 'data-step': p === 'slope' ? '0.1' : '0.01', 'aria-label': `${p} of set ${i + 1}`, 'data-field': p, 'data-param': 'true', 'data-index': String(i) }))));
      const y = i < d.fuzzy.consequents.length
        ? h('input', { type: 'number', step: '0.01', min: -L.max_omega, max: L.max_omega, 'aria-label': `consequent y${i + 1} in rad/s`, 'data-field': 'y', 'data-index': String(i) })
        : h('span', { class: 'muted', text: '—' });
      const tr = h('tr', { 'data-index': String(i) },
        h('td', {}, h('span', { class: 'swatch', 'data-set': String(i) }), String(i + 1),
          h('span', { class: 'outside-flag', text: ' ⚠', title: 'centre outside the input universe [−π/2, π/2]' })),
        // Label and shape share a column, one above the other, so that the
        // parameters and "μ now" fit the side column at 1280 px.
        h('td', {}, h('div', { class: 'label-shape' }, h('input', { type: 'text', maxlength: String(L.max_name_chars), 'aria-label': `label of set ${i + 1}`, 'data-field': 'label', 'data-index': String(i), spellcheck: 'false' }), select)),
        h('td', {}, fields),
        h('td', {}, y),
        h('td', { class: 'mu-cell' }, h('span', { class: 'mu-bar' }, h('span', { class: 'mu-fill' })), h('span', { class: 'mu-num', text: '0' })),
      );
      tr.addEventListener('pointerdown', () => this.select(i));
      tr.addEventListener('focusin', () => this.select(i));
      return tr;
    });
    this.tbody.replaceChildren(...rows);
    for (const sw of /** @type {NodeListOf<HTMLElement>} */ (this.tbody.querySelectorAll('.swatch'))) sw.style.background = setColor(Number(sw.dataset.set), n);
    for (const input of this.tbody.querySelectorAll('input')) {
      if (input.dataset.field === 'label') input.addEventListener('input', () => this.fieldInput(input, false));
      input.addEventListener('change', () => this.fieldInput(input, true));
    }
    for (const sel of this.tbody.querySelectorAll('select')) sel.addEventListener('change', () => this.shapeInput(sel));
  }

  /** What the sets table's structure depends on: the count and every shape. */
  setsShape(d) {
    return `${d.fuzzy.sets.map((s) => s.shape ?? 'gaussian').join(',')}|${d.fuzzy.consequents.length}`;
  }

  shapeInput(sel) {
    const i = Number(sel.dataset.index);
    const next = this.app.wasm.setWithShape(this.view().fuzzy.sets[i], sel.value);
    this.editFuzzy((d) => { d.fuzzy.sets[i] = next; });
    this.syncRows(true);
  }

  fieldInput(input, final) {
    const i = Number(input.dataset.index);
    const field = input.dataset.field;
    const L = this.app.limits;
    if (field === 'label') {
      const text = input.value.slice(0, L.max_name_chars);
      this.editFuzzy((d) => { d.fuzzy.sets[i].label = text; });
      return;
    }
    const v = input.valueAsNumber;
    if (!Number.isFinite(v)) { if (final) this.syncRows(true); return; }
    // Parameters go to the core as typed: a value it refuses (a vertex past
    // its neighbour, a width ≤ 0) is answered by its message naming the field.
    this.editFuzzy((d) => {
      if (input.dataset.param) d.fuzzy.sets[i][field] = v;
      else d.fuzzy.consequents[i] = clamp(v, -L.max_omega, L.max_omega);
    }, { field: input });
    if (final) this.syncRows(true);
  }

  syncRows(force = false) {
    // An edit committed from a field syncs the rows at once, before the next
    // frame's refresh: the set geometry (the outside-the-universe flag's
    // centres) must be the edited document's already.
    this.refreshData();
    const d = this.view();
    if (this.setsShape(d) !== this.rowsShape) this.buildRows();
    if (this.rulesShape(d) !== this.ruleShape) this.buildRuleRows();
    const act = this.app.frame.act;
    const active = document.activeElement;
    // While only the activations change (a run playing), touch only the μ cells.
    const key = `${this.store.version}|${this.selected}|${this.rowsShape}`;
    if (!force && key === this.rowsKey && active === this.rowsActive) {
      this.syncMu(act);
      return;
    }
    this.rowsKey = key;
    this.rowsActive = active;
    this.muCells = null;
    this.ruleCells = null;
    this.tbody.querySelectorAll('tr').forEach((tr, i) => {
      const s = d.fuzzy.sets[i];
      tr.classList.toggle('selected', i === this.selected);
      const out = this.outside(i);
      if (out) tr.dataset.outside = 'true'; else delete tr.dataset.outside;
      for (const input of tr.querySelectorAll('input')) {
        if (input === active && !force) continue;
        const f = input.dataset.field;
        const value = f === 'label' ? s.label : f === 'y' ? fmt(d.fuzzy.consequents[i], 4) : fmt(/** @type {number} */ (s[f]), 4);
        if (input.value !== value) input.value = value;
        if (input.dataset.param) {
          const exact = String(s[f]);
          input.title = out ? `${exact} — the centre ${shown(this.geo[i].center, 3)} rad is outside the input universe [−π/2, π/2]: e never reaches it, so this set fires only near the edge or through the fallback` : exact;
        }
      }
      const sel = tr.querySelector('select');
      if (sel && sel !== active && sel.value !== (s.shape ?? 'gaussian')) sel.value = s.shape ?? 'gaussian';
    });
    this.syncRuleRows(force);
    this.syncMu(act);
    this.syncSetButtons();
    const s = d.fuzzy.sets[this.selected];
    const note = document.getElementById('width-note');
    if (s) {
      const shape = s.shape ?? 'gaussian';
      const parts = SHAPE_NOTES[shape] ?? [];
      const nodes = parts.map((t, k) => (k % 2 === 1 ? h(shape === 'gaussian' && k === 1 ? 'strong' : 'code', { text: t }) : t));
      if (shape === 'gaussian') {
        nodes.push(' ', h('span', { class: 'muted', text: `Selected “${s.label}”: width ${fmt(s.width, 4)} rad → gaussmf σ = ${fmt(s.width / Math.SQRT2, 4)} rad.` }));
      } else {
        nodes.push(' ', h('span', { class: 'muted', text: `Selected “${s.label}”.` }));
      }
      note.replaceChildren(...nodes);
    }
  }

  /** The μ-now column of the sets table and the strength column of the rule table. */
  syncMu(act) {
    if (!this.muCells) {
      this.muCells = [...this.tbody.querySelectorAll('tr')].map((tr) => ({
        tr, fill: tr.querySelector('.mu-fill'), num: tr.querySelector('.mu-num'), width: null, text: null, firing: null,
      }));
    }
    const bar = (c, mu) => {
      const width = `${(clamp(mu, 0, 1) * 100).toFixed(1)}%`;
      if (width !== c.width) { c.width = width; c.fill.style.width = width; }
      const text = mu >= 0.0005 ? mu.toFixed(3) : '0';
      if (text !== c.text) { c.text = text; c.num.textContent = text; }
      const firing = mu >= 0.05;
      if (firing !== c.firing) { c.firing = firing; c.tr.classList.toggle('firing', firing); }
    };
    this.muCells.forEach((c, i) => bar(c, act ? act.mu[i] ?? 0 : 0));
    if (!this.ruleCells) {
      this.ruleCells = [...this.rbody.querySelectorAll('tr')].map((tr) => ({
        tr, fill: tr.querySelector('.mu-fill'), num: tr.querySelector('.mu-num'), width: null, text: null, firing: null,
      }));
    }
    this.ruleCells.forEach((c, k) => bar(c, act ? act.strength?.[k] ?? 0 : 0));
  }

  // ---- rule table -------------------------------------------------------------

  rulesShape(d) {
    return `${effectiveRules(d.fuzzy).length}|${d.fuzzy.sets.map((s) => s.label).join('\u0001')}|${d.fuzzy.consequents.join(',')}|${!!d.fuzzy.rules}`;
  }

  /** One row per rule in force: if e is [set] then ω = [consequent], weight,
   *  strength now, remove. Without explicit rules it shows set i → y_i; the
   *  first edit writes them out as explicit rules. */
  buildRuleRows() {
    const d = this.view();
    this.ruleShape = this.rulesShape(d);
    const rules = effectiveRules(d.fuzzy);
    const rows = rules.map((r, k) => {
      const ifSel = h('select', { 'aria-label': `set of rule ${k + 1}`, 'data-field': 'if', 'data-rule': String(k) },
        ...d.fuzzy.sets.map((s, i) => h('option', { value: String(i), text: `${i + 1} ${s.label}` })));
      const thenSel = h('select', { 'aria-label': `consequent of rule ${k + 1}`, 'data-field': 'then', 'data-rule': String(k) },
        ...d.fuzzy.consequents.map((y, j) => h('option', { value: String(j), text: `y${j + 1} = ${fmt(y, 3)}` })));
      const weight = h('input', { type: 'number', step: '0.05', min: '0', max: '1', 'aria-label': `weight of rule ${k + 1}`, 'data-field': 'weight', 'data-rule': String(k) });
      const remove = h('button', { type: 'button', class: 'icon-btn', 'data-action': 'remove-rule', 'data-rule': String(k), 'aria-label': `remove rule ${k + 1}`, text: '×' });
      const tr = h('tr', { 'data-rule': String(k) },
        h('td', { text: String(k + 1) }),
        h('td', {}, ifSel),
        h('td', {}, thenSel),
        h('td', {}, weight),
        h('td', { class: 'mu-cell' }, h('span', { class: 'mu-bar' }, h('span', { class: 'mu-fill' })), h('span', { class: 'mu-num', text: '0' })),
        h('td', {}, remove),
      );
      ifSel.addEventListener('change', () => this.ruleInput(k, 'if', Number(ifSel.value)));
      thenSel.addEventListener('change', () => this.ruleInput(k, 'then', Number(thenSel.value)));
      weight.addEventListener('change', () => {
        const v = weight.valueAsNumber;
        if (Number.isFinite(v)) this.ruleInput(k, 'weight', clamp(v, 0, 1)); else this.syncRuleRows(true);
      });
      remove.addEventListener('click', () => this.removeRule(k));
      return tr;
    });
    this.rbody.replaceChildren(...rows);
    this.ruleCells = null;
    this.syncRuleRows(true);
  }

  syncRuleRows(force = false) {
    const d = this.view();
    const rules = effectiveRules(d.fuzzy);
    const active = document.activeElement;
    this.rbody.querySelectorAll('tr').forEach((tr, k) => {
      const r = rules[k];
      if (!r) return;
      for (const el of /** @type {NodeListOf<HTMLInputElement | HTMLSelectElement>} */ (tr.querySelectorAll('select, input'))) {
        if (el === active && !force) continue;
        const v = el.dataset.field === 'weight' ? fmt(r.weight, 4) : String(r[el.dataset.field]);
        if (el.value !== v) el.value = v;
      }
    });
    const head = document.getElementById('rules-mode');
    if (head) head.textContent = d.fuzzy.rules ? `${rules.length} explicit rules (spec §8's weighted average)` : 'one rule per set (the paper\'s): edit one to write them out';
    /** @type {HTMLButtonElement} */ (document.getElementById('btn-implicit-rules')).disabled = !d.fuzzy.rules || d.fuzzy.sets.length !== d.fuzzy.consequents.length;
    /** @type {HTMLButtonElement} */ (document.getElementById('btn-add-rule')).disabled = rules.length >= (this.app.wasm.fuzzyLimits?.().max_rules ?? 1024);
  }

  /** Applies `mutate` to the explicit rules (written out first if implicit). */
  editRules(mutate) {
    this.editFuzzy((d) => {
      const rules = effectiveRules(d.fuzzy);
      mutate(rules, d);
      d.fuzzy.rules = rules;
    });
    this.syncRows(true);
  }

  ruleInput(k, field, v) {
    this.editRules((rules) => { rules[k][field] = v; });
  }

  addRule() {
    const i = this.selected;
    this.editRules((rules, d) => { rules.push({ if: i, then: Math.min(i, d.fuzzy.consequents.length - 1), weight: 1 }); });
  }

  removeRule(k) {
    this.editRules((rules) => { rules.splice(k, 1); });
  }

  /** Back to the paper's one rule per set (only when sets and consequents pair up). */
  implicitRules() {
    this.editFuzzy((d) => { delete d.fuzzy.rules; });
    this.syncRows(true);
  }

  // ---- Eq. 9 readout -------------------------------------------------------------

  drawEq() {
    const act = this.app.frame.act;
    const d = this.view();
    if (!act) { this.eq.replaceChildren(); this.eqShape = null; return; }
    const robot = ctlName(d.controllers[this.app.explain] ?? d.controllers[0]);
    const rules = effectiveRules(d.fuzzy);
    const explicit = !!d.fuzzy.rules;
    const terms = [];
    rules.forEach((r, k) => {
      const st = act.strength?.[k] ?? 0;
      if (st >= 0.001) terms.push(`${st.toFixed(3)}·(${fmt(d.fuzzy.consequents[r.then], 3)})`);
    });
    const list = terms.length > 6 ? [...terms.slice(0, 6), `… ${terms.length - 6} more`] : terms;
    const raw = act.sum_mu > 0 ? act.sum_mu_y / act.sum_mu : NaN;
    const clamped = Number.isFinite(raw) && Math.abs(raw) > d.robot.omega_max + 1e-12;
    const near = act.nearest !== null && act.nearest !== undefined ? d.fuzzy.sets[act.nearest]?.label ?? '' : '';
    const texts = [`e = ${shown(act.e, 4)} rad (${fmtDeg(Math.abs(act.e) < 5e-5 ? 0 : act.e)}) — the ${robot} robot's planner, clamped to [−π/2, π/2]`];
    if (act.fallback) {
      texts.push(`Σ${explicit ? 'wμ' : 'μ'} = ${shown(act.sum_mu, 4)}: no rule fires, so ω comes from the set whose centre is nearest e (“${near}”)${explicit ? ', the weighted mean of its rules\' consequents (0 if it has none)' : ''}: ω = ${shown(act.omega, 4)} rad/s`);
    } else {
      texts.push(list.join(' + ') || '0', ` / ${shown(act.sum_mu, 4)} = ${shown(act.sum_mu_y, 4)} / ${shown(act.sum_mu, 4)}`,
        `ω = ${shown(act.omega, 4)} rad/s`, clamped ? ` (Eq. 9 gives ${shown(raw, 4)}, clamped to ±ω_max)` : '');
    }
    // Exact values, for the tooltips of the lines.
    const exact = [`e = ${act.e} rad`, `Σ = ${act.sum_mu}, Σ·y = ${act.sum_mu_y}`, `ω = ${act.omega} rad/s`];
    // The lines are built once per shape; each frame only their texts change.
    const shape = `${act.fallback ? 'fallback' : 'rules'}|${explicit}`;
    if (shape !== this.eqShape) {
      this.eqShape = shape;
      this.eqNodes = texts.map(() => document.createTextNode(''));
      const t = this.eqNodes;
      this.eqLines = [h('div', { class: 'eq-line' }, h('span', { class: 'eq-label', text: 'input ' }), t[0])];
      if (act.fallback) {
        this.eqLines.push(h('div', { class: 'eq-line' }, h('span', { class: 'eq-label', text: 'Eq. 9 ' }), t[1]));
      } else {
        const termsEl = h('span', { class: 'eq-terms' });
        termsEl.append(t[1]);
        const result = h('strong');
        result.append(t[3]);
        this.eqLines.push(h('div', { class: 'eq-line' }, h('span', { class: 'eq-label', text: explicit ? 'rules ' : 'Eq. 9 ' }),
          explicit ? 'ω = Σ wᵣμᵣyᵣ / Σ wᵣμᵣ = (' : 'ω = Σμᵢyᵢ / Σμᵢ = (', termsEl, ')', t[2]));
        this.eqLines.push(h('div', { class: 'eq-line eq-result' }, h('span', { class: 'eq-label', text: 'output ' }), result, t[4]));
      }
      this.eq.replaceChildren(...this.eqLines);
    }
    texts.forEach((text, i) => { if (this.eqNodes[i].data !== text) this.eqNodes[i].data = text; });
    this.eqLines.forEach((line, i) => {
      const title = exact[Math.min(i, exact.length - 1)];
      if (line.title !== title) line.title = title;
    });
  }

  // ---- editing ---------------------------------------------------------------------

  select(i) {
    if (i === this.selected) return;
    this.selected = i;
    this.app.invalidate('fuzzy');
  }

  key(e, which) {
    const i = this.selected;
    const d = this.view();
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
    const L = this.app.limits;
    if (which === 'cons') {
      if (i >= d.fuzzy.consequents.length) return;
      this.editFuzzy((doc) => { doc.fuzzy.consequents[i] = clamp(doc.fuzzy.consequents[i] + dir * 0.005 * big, -L.max_omega, L.max_omega); });
      return;
    }
    // Left/right move the set, up/down widen or narrow it (about its centre).
    const s = d.fuzzy.sets[i];
    const next = horizontal ? this.app.wasm.shiftSet(s, dir * 0.01 * big) : this.app.wasm.scaleSet(s, 1 + dir * 0.02 * big);
    this.editFuzzy((doc) => { doc.fuzzy.sets[i] = next; });
  }

  /** A new set in the middle of the widest gap between the centres inside
   *  the input universe (a centre outside it counts as its edge), so it lands
   *  where it can be seen and used, not off the plot; in the selected
   *  set's shape, with the spread of a Gaussian of width π/12. */
  addSet() {
    const d = this.view();
    if (d.fuzzy.sets.length >= this.app.limits.max_sets) return;
    const inside = this.geo.map((g) => clamp(g.center, -HALF_PI, HALF_PI));
    const cs = [-HALF_PI, ...inside, HALF_PI].sort((a, b) => a - b);
    let at = 0; let gap = -1;
    for (let k = 1; k < cs.length; k += 1) if (cs[k] - cs[k - 1] > gap) { gap = cs[k] - cs[k - 1]; at = (cs[k] + cs[k - 1]) / 2; }
    const n = d.fuzzy.sets.length;
    const shape = d.fuzzy.sets[this.selected]?.shape ?? 'gaussian';
    /** @type {FuzzySet} */
    let set = { label: `S${n + 1}`, center: at, width: Math.PI / 12 };
    if (shape !== 'gaussian') set = this.app.wasm.setWithShape(set, shape);
    this.editFuzzy((doc) => {
      const m = doc.fuzzy.consequents.length;
      doc.fuzzy.sets.push(set);
      doc.fuzzy.consequents.push(0);
      if (doc.fuzzy.rules) doc.fuzzy.rules.push({ if: n, then: m, weight: 1 });
    });
    this.selected = n;
    this.syncSetButtons();
    this.app.invalidate('fuzzy');
  }

  /** Add and Remove follow the set count at once, not at the next frame, so
   *  a click faster than the frame rate never meets a stale button. */
  syncSetButtons() {
    const n = this.view().fuzzy.sets.length;
    /** @type {HTMLButtonElement} */ (document.getElementById('btn-remove-set')).disabled = n <= 1;
    /** @type {HTMLButtonElement} */ (document.getElementById('btn-add-set')).disabled = n >= this.app.limits.max_sets;
  }

  /** Removes the selected set, its consequent (same index) and the rules
   *  that use either; the other rules are renumbered. */
  removeSet() {
    const d = this.view();
    if (d.fuzzy.sets.length <= 1) return;
    const i = this.selected;
    this.editFuzzy((doc) => {
      const dropY = i < doc.fuzzy.consequents.length;
      doc.fuzzy.sets.splice(i, 1);
      if (dropY) doc.fuzzy.consequents.splice(i, 1);
      if (doc.fuzzy.rules) {
        doc.fuzzy.rules = doc.fuzzy.rules
          .filter((r) => r.if !== i && !(dropY && r.then === i))
          .map((r) => ({ ...r, if: r.if > i ? r.if - 1 : r.if, then: dropY && r.then > i ? r.then - 1 : r.then }));
      }
    });
    this.selected = Math.max(0, i - 1);
    this.syncSetButtons();
    this.app.invalidate('fuzzy');
  }

  /** Test hooks: what the editor drew last (label boxes in canvas pixels)
   *  and where each handle of a set is on screen. */
  testHooks() {
    return {
      mfLabels: this.mfLabels ?? [], consLabels: this.consLabels ?? [],
      mfSize: { w: this.mf.w, h: this.mf.h }, consSize: { w: this.cons.w, h: this.cons.h },
      surface: this.surfaceMap.hooks(),
      general: this.general.hooks(),
      handleClients: (i) => (this.geo[i]?.handles ?? []).map((hd) => {
        // `drawn`: where it is drawn and grabbed (pinned to the edge when off the plot).
        const c = this.mf.toClient(hd.e, hd.mu);
        const at = this.handleAt(hd);
        return { ...hd, ...c, drawn: { x: c.x - this.mf.px(hd.e) + at.x, y: c.y }, pinned: at.out !== 0 };
      }),
    };
  }

  /** Test hook: client coordinates of set i's centre handle on the MF plot. */
  centerHandleClient(i) {
    return this.mf.toClient(this.geo[i]?.center ?? 0, 1);
  }

  render() {
    this.refreshData();
    this.drawMf();
    this.drawCons();
    this.drawCurve();
    this.surfaceMap.draw(this.target);
    this.general.render(this.target);
    this.syncRows();
    this.drawEq();
  }
}
