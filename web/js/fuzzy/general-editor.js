// @ts-check
// The fuzzy editor for a general fuzzy controller (spec §16, a controller
// object with `fll`): a menu of its variables (every input, every output),
// a plot of the picked variable's terms, one field per term parameter, and
// the rule viewer (general-rules.js). Shown in place of the paper-shaped
// editor while such a controller is picked in the editor's Editing menu.
//
// The page knows no term formula and no FLL syntax: the variables, terms
// and parameter names come from wasm `generalDescribe`, the curves from
// `generalSample` (the engine's own Term::membership), and an edit is
// wasm `generalSetParameter`, which rewrites that one number of the FLL
// text (every other byte kept) or refuses in one line naming the field.
// The new text goes through App.edit like every edit (undo, persistence,
// the link, the Sim updated with the edited controller).

import { isGeneral } from '../shared/controllers.js';
import { gridStep } from '../shared/number-fields.js';
import { h } from '../shared/dom.js';
import { fieldNote, clearFieldNote } from '../shared/field-note.js';
import { beginPlot, drawAxes, ticksAt, tickLabel } from '../shared/chart.js';
import { niceStep, ticks } from '../shared/number-format.js';
import { PALETTE, setColor } from '../shared/theme.js';
import { GeneralRules } from './general-rules.js';

const M = { l: 40, r: 10, t: 18, b: 32 };
/** Samples per plotted curve. */
const SAMPLES = 241;

/** A parameter as its field shows it: the exact number (the shortest text
 *  that reads back the same), `inf`/`-inf` for open shoulders.
 * @param {number} v */
function exact(v) {
  if (v === Infinity) return 'inf';
  if (v === -Infinity) return '-inf';
  return String(v);
}

/** `x` on the grid of `step`, without binary noise (0.1 + 0.2 → 0.3).
 * @param {number} x
 * @param {number} step
 * @returns {number} */
function round(x, step) {
  const digits = Math.max(0, Math.min(12, -Math.floor(Math.log10(step))));
  return Number((Math.round(x / step) * step).toFixed(digits));
}

export class GeneralEditor {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.root = document.getElementById('general-editor');
    this.panel = /** @type {HTMLElement} */ (this.root?.closest('.fuzzy-panel'));
    /** The variable shown: an index into inputs then outputs. */
    this.var = 0;
    this.selected = 0;
    this.fll = null;
    /** @type {GeneralDescription | null} */
    this.desc = null;
    this.sampleKey = '';
    /** @type {GeneralSamples | null} */
    this.samples = null;
    this.fireKey = '';
    /** @type {GeneralFired | null} */
    this.fired = null;
    this.error = '';
    this.forceSync = false;
    if (!this.root) return;
    this.picker = /** @type {HTMLSelectElement} */ (h('select', { id: 'gen-var', 'aria-describedby': 'gen-var-note' }));
    this.picker.addEventListener('change', () => this.pickVar(Number(this.picker.value)));
    this.note = h('p', { class: 'note', id: 'gen-var-note' });
    this.canvas = /** @type {HTMLCanvasElement} */ (h('canvas', { id: 'gen-canvas', class: 'mini-plot', tabindex: '0', 'aria-label': 'Terms of the picked variable: drag a handle to move that point; ←/→ move the selected term, [ and ] pick the previous or next term' }));
    this.canvas.addEventListener('keydown', (e) => this.key(e));
    /** The handle being dragged: {term, param}, or null. */
    this.drag = null;
    this.canvas.addEventListener('pointerdown', (e) => this.down(e));
    this.canvas.addEventListener('pointermove', (e) => { if (this.drag) { e.preventDefault(); this.move(e); } });
    const up = () => { if (this.drag) this.app.persistSoon(); this.drag = null; };
    this.canvas.addEventListener('pointerup', up);
    this.canvas.addEventListener('pointercancel', up);
    this.caption = h('figcaption');
    this.tbody = h('tbody');
    const rulesRoot = h('div', { class: 'gen-rules' });
    this.root.append(
      h('div', { class: 'gen-head' },
        h('label', { class: 'field inline' }, h('span', { text: 'Variable' }), this.picker)),
      this.note,
      h('figure', { class: 'plot-fig' }, this.caption, this.canvas),
      h('div', { class: 'rules-head' }, h('h3', { text: 'Terms and their parameters' })),
      h('p', { class: 'note', text: 'Type a number and press Enter (or leave the field); ↑/↓ step by 0.01 (Shift: 0.1). A term\'s points stay in order; widths stay > 0; inf and -inf are open shoulders. Only that number of the controller\'s FLL text changes.' }),
      h('div', { class: 'table-wrap', tabindex: '0', role: 'region', 'aria-label': 'Terms of the picked variable (scrolls sideways on narrow screens)' },
        h('table', { class: 'rules gen-terms', id: 'gen-terms' },
          h('thead', {}, h('tr', {}, h('th', { scope: 'col', text: 'term' }), h('th', { scope: 'col', text: 'parameters' }))),
          this.tbody)),
      rulesRoot,
    );
    this.rules = new GeneralRules(rulesRoot);
    new ResizeObserver(() => app.invalidate('fuzzy')).observe(this.canvas);
  }

  /** The whole wasm module, which alone has the general engine: the editor
   *  is shown only once the page runs on it (render).
   *  @returns {Wasm} */
  wasm() {
    const w = this.app.wholeWasm;
    if (!w) throw new Error('a general controller needs the whole wasm module');
    return w;
  }

  /** The variable `v` of the description (inputs first, then outputs). */
  variable(v = this.var) {
    const d = this.desc;
    if (!d) return null;
    return v < d.inputs.length ? d.inputs[v] : d.outputs[v - d.inputs.length] ?? null;
  }

  /** Shows the editor for fuzzy entry `target` if it is a general
   *  controller (and hides it, giving the paper editor back, otherwise).
   * @param {number | null} target the fuzzy entry's index in `controllers` */
  render(target) {
    if (!this.root) return;
    const app = this.app;
    const c = target === null ? undefined : app.doc.controllers[target];
    // A general controller runs on the whole module only (App.wholeWasm).
    const sim = app.wholeSim();
    const on = !!c && isGeneral(c) && !!sim;
    this.root.hidden = !on;
    if (this.panel) this.panel.dataset.general = on ? 'true' : 'false';
    if (!on || typeof c === 'string') { this.target = null; return; }
    this.target = target;
    if (c.fll !== this.fll) this.load(c.fll);
    if (!this.desc) return;
    const v = this.variable();
    const plot = v && v.terms.some((t) => t.plot);
    const sampleKey = `${this.fll}|${this.var}`;
    if (sampleKey !== this.sampleKey) {
      this.sampleKey = sampleKey;
      try {
        this.samples = plot ? this.wasm().generalSample(this.fll, this.var, SAMPLES) : null;
      } catch {
        this.samples = null; // an unbounded range: fields only
      }
    }
    // The rules fired at what the robot's controller read at its latest step.
    const signals = sim.signals(target);
    const inputs = this.desc.inputs.map((x) => (x.signal === null ? NaN : signals[x.signal]));
    const fireKey = `${this.fll}|${inputs.join(',')}`;
    if (fireKey !== this.fireKey) {
      this.fireKey = fireKey;
      this.fired = this.wasm().generalFire(this.fll, inputs);
    }
    this.draw();
    this.syncFields(this.forceSync);
    this.forceSync = false;
    this.rules.sync(this.desc, this.fired);
  }

  /** Reads a new FLL text (a new controller, an edit, an undo).
   * @param {string} fll */
  load(fll) {
    this.fll = fll;
    this.fireKey = '';
    try {
      this.desc = this.wasm().generalDescribe(fll);
      this.error = '';
    } catch (err) {
      this.desc = null;
      this.error = err.message || String(err);
      this.note.textContent = this.error;
      return;
    }
    const d = this.desc;
    const n = d.inputs.length + d.outputs.length;
    if (this.var >= n) this.var = 0;
    const options = [
      ...d.inputs.map((v, i) => h('option', { value: String(i), text: `input ${v.name} (${v.terms.length} terms)` })),
      ...d.outputs.map((o, k) => h('option', { value: String(d.inputs.length + k), text: `output ${o.name} (${o.integral ? 'Mamdani' : 'weighted'}, ${o.terms.length} terms)${k === d.omega ? ' = ω' : ''}` })),
    ];
    const labels = options.map((o) => o.textContent).join('|');
    if (labels !== /** @type {string | undefined} */ (this.pickerLabels)) {
      this.pickerLabels = labels;
      this.picker.replaceChildren(...options);
    }
    this.picker.value = String(this.var);
    this.buildRows();
  }

  /** @param {number} v */
  pickVar(v) {
    if (!this.desc || !(v >= 0 && v < this.desc.inputs.length + this.desc.outputs.length)) return false;
    this.var = v;
    this.selected = 0;
    this.picker.value = String(v);
    this.buildRows();
    this.app.invalidate('fuzzy');
    return true;
  }

  /** What the term table's structure depends on. */
  rowsShape() {
    const v = this.variable();
    return v ? `${this.var}|${v.name}|${v.terms.map((t) => `${t.name}:${t.class}:${t.names.join(',')}`).join('|')}` : '';
  }

  buildRows() {
    const v = this.variable();
    if (!v) { this.tbody.replaceChildren(); return; }
    const shape = this.rowsShape();
    if (shape === /** @type {string | undefined} */ (this.shape)) return;
    this.shape = shape;
    const n = v.terms.length;
    const rows = v.terms.map((t, k) => {
      const fields = t.names.map((name, p) => {
        const input = /** @type {HTMLInputElement} */ (h('input', {
          type: 'text', spellcheck: 'false', autocomplete: 'off',
          'aria-label': `${name} of term ${t.name} of ${v.name}`,
          'data-var': String(this.var), 'data-term': String(k), 'data-param': String(p),
        }));
        input.addEventListener('change', () => this.commit(input));
        input.addEventListener('keydown', (e) => this.fieldKey(e, input));
        return h('label', { class: 'param' }, h('span', { class: 'param-name', text: name }), input);
      });
      const swatch = h('span', { class: 'swatch' });
      swatch.style.background = setColor(k, n); // CSSOM, which the CSP allows (no style attribute)
      const tr = h('tr', { 'data-term': String(k) },
        h('td', {}, swatch, t.name,
          h('div', { class: 'muted gen-class', text: t.class + (t.height !== 1 ? ` × ${t.height}` : '') })),
        h('td', {}, h('span', { class: 'params gen-params' }, ...fields)));
      tr.addEventListener('pointerdown', () => this.select(k));
      tr.addEventListener('focusin', () => this.select(k));
      return tr;
    });
    this.tbody.replaceChildren(...rows);
    this.syncFields(true);
  }

  /** Puts the document's values into the fields (not the one being typed in). */
  syncFields(force = false) {
    const v = this.variable();
    if (!v) return;
    const active = document.activeElement;
    for (const input of /** @type {NodeListOf<HTMLInputElement>} */ (this.tbody.querySelectorAll('input'))) {
      if (input === active && !force) continue;
      const t = v.terms[Number(input.dataset.term)];
      const value = t ? exact(t.params[Number(input.dataset.param)]) : '';
      if (input.value !== value) input.value = value;
    }
    this.tbody.querySelectorAll('tr').forEach((/** @type {HTMLTableRowElement} */ tr, /** @type {number} */ k) => tr.classList.toggle('selected', k === this.selected));
    const kind = this.var < this.desc.inputs.length
      ? `Input ${v.name}, range [${exact(v.min)}, ${exact(v.max)}]${v.signal === null ? '' : `, reads ${['e (heading error, rad)', 'ė (its rate, rad/s)', 'the obstacle distance (m)', 'the goal distance (m)'][v.signal]}`}.`
      : `Output ${v.name}, range [${exact(v.min)}, ${exact(v.max)}], ${v.integral ? 'Mamdani (its terms are aggregated and integrated)' : 'weighted (Takagi–Sugeno or Tsukamoto: its terms are values, not sets to plot)'}.`;
    if (this.note.textContent !== kind) this.note.textContent = kind;
  }

  /** @param {number} k */
  select(k) {
    if (k === this.selected) return;
    this.selected = k;
    this.tbody.querySelectorAll('tr').forEach((/** @type {HTMLTableRowElement} */ tr, /** @type {number} */ i) => tr.classList.toggle('selected', i === k));
    this.app.invalidate('fuzzy');
  }

  /** Applies a field's value: wasm rewrites that one number of the FLL
   *  text, or says in one line why not (the document is then unchanged
   *  and the field shows its value again).
   * @param {HTMLInputElement} input */
  commit(input) {
    const c = this.target === null ? undefined : this.app.doc.controllers[this.target];
    if (!c || typeof c === 'string' || !isGeneral(c)) return false;
    const [v, t, p] = ['var', 'term', 'param'].map((k) => Number(input.dataset[k]));
    let next;
    try {
      next = this.wasm().generalSetParameter(c.fll, v, t, p, input.value);
    } catch (err) {
      fieldNote(input, `Refused: ${err.message || String(err)}`, { invalid: true });
      this.syncFields(true);
      return false;
    }
    if (next === c.fll) { this.syncFields(true); return true; }
    clearFieldNote(input);
    const target = this.target;
    const ok = this.app.edit((doc) => {
      const entry = doc.controllers[target];
      if (typeof entry !== 'string') entry.fll = next;
    }, { field: input });
    if (!ok) this.syncFields(true);
    else this.forceSync = true; // the field shows the number as stored (0,25 → 0.25)
    this.app.invalidate('fuzzy');
    return ok;
  }

  /** ↑/↓ step the field's number to the next multiple of 0.01 (Shift: 0.1)
   *  and apply it; Escape puts the document's value back.
   * @param {KeyboardEvent} e
   * @param {HTMLInputElement} input */
  fieldKey(e, input) {
    if (e.key === 'Escape') { this.syncFields(true); return; }
    if (e.key === 'Enter') { input.dispatchEvent(new Event('change', { bubbles: true })); e.preventDefault(); return; }
    if (e.key !== 'ArrowUp' && e.key !== 'ArrowDown') return;
    const x = Number(input.value.replace(',', '.'));
    if (!Number.isFinite(x)) return;
    e.preventDefault();
    input.value = String(gridStep(x, e.shiftKey ? 0.1 : 0.01, e.key === 'ArrowUp' ? 1 : -1));
    this.commit(input);
  }

  /** The plot's keys: [ and ] pick the previous or next term; ←/→ move
   *  the selected term (every point of it on the axis) by a hundredth of
   *  the range (Shift: a tenth), as one edit.
   * @param {KeyboardEvent} e */
  key(e) {
    const v = this.variable();
    if (!v) return;
    if (e.key === '[' || e.key === ']') {
      e.preventDefault();
      const n = v.terms.length;
      this.select((this.selected + (e.key === ']' ? 1 : n - 1)) % n);
    } else if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
      e.preventDefault();
      const t = v.terms[this.selected];
      if (!t) return;
      const d = (e.key === 'ArrowRight' ? 1 : -1) * this.step(v) * (e.shiftKey ? 10 : 1);
      // Every point moves by d; the last point first when moving right, so
      // each step keeps the term's points in order.
      const order = t.params.map((_, p) => p).filter((p) => t.positions[p] && Number.isFinite(t.params[p]));
      if (d > 0) order.reverse();
      this.apply(order.map((p) => [p, String(round(t.params[p] + d, this.step(v)))]), this.canvas, false);
    }
  }

  /** The grid a dragged or moved point snaps to: a power of ten near a
   *  four-hundredth of the range (π/2 ranges: 0.001; [−2, 2]: 0.01).
   * @param {{min: number, max: number}} v the variable */
  step(v) {
    const span = v.max - v.min;
    return Number.isFinite(span) && span > 0 ? 10 ** Math.floor(Math.log10(span / 400)) : 0.01;
  }

  /** Applies parameters `[param, text]` of the selected term, one after
   *  the other, as one edit; a refusal is said next to `field` and changes
   *  nothing. `transient`: a drag's move (folded into one undo step).
   * @param {[number, string][]} changes
   * @param {HTMLElement | null} field
   * @param {boolean} [transient] */
  apply(changes, field, transient) {
    const c = this.target === null ? undefined : this.app.doc.controllers[this.target];
    if (!c || typeof c === 'string' || !isGeneral(c) || !changes.length) return false;
    let next = c.fll;
    try {
      for (const [p, text] of changes) next = this.wasm().generalSetParameter(next, this.var, this.selected, p, text);
    } catch (err) {
      if (!transient) fieldNote(field, `Refused: ${err.message || String(err)}`, { invalid: true });
      return false;
    }
    if (next === c.fll) return true;
    const target = this.target;
    const ok = this.app.edit((doc) => {
      const entry = doc.controllers[target];
      if (typeof entry !== 'string') entry.fll = next;
    }, { field, transient });
    this.forceSync = true;
    this.app.invalidate('fuzzy');
    return ok;
  }

  /** Where the handles of every plotted term are, in canvas pixels: each
   *  point on the axis (`positions`) at the term's μ there (read off the
   *  engine's samples, so the page knows no term formula). */
  handles() {
    const v = this.variable(), s = this.samples, f = this.frame;
    if (!v || !s || !f) return [];
    /** @type {{term: number, param: number, x: number, mu: number, px: number, py: number}[]} */
    const out = [];
    v.terms.forEach((t, k) => {
      const mu = s.mu[k];
      if (!mu || !mu.length) return;
      t.params.forEach((x, p) => {
        if (!t.positions[p] || !(x >= v.min && x <= v.max)) return;
        const j = Math.min(s.x.length - 2, Math.max(0, Math.floor(((x - v.min) / (v.max - v.min)) * (s.x.length - 1))));
        const a = (x - s.x[j]) / (s.x[j + 1] - s.x[j]);
        const y = Number.isFinite(mu[j]) && Number.isFinite(mu[j + 1]) ? mu[j] + a * (mu[j + 1] - mu[j]) : 0;
        out.push({ term: k, param: p, x, mu: y, px: f.X(x), py: f.Y(y) });
      });
    });
    return out;
  }

  /** @param {PointerEvent} e */
  down(e) {
    if (this.app.failed) return;
    this.canvas.focus({ preventScroll: true });
    const r = this.canvas.getBoundingClientRect();
    const sx = e.clientX - r.left, sy = e.clientY - r.top;
    let best = null, dist = e.pointerType === 'mouse' ? 9 : 16;
    for (const hd of this.handles()) {
      // The selected term's handles win ties.
      const d = Math.hypot(hd.px - sx, hd.py - sy) - (hd.term === this.selected ? 2 : 0);
      if (d < dist) { dist = d; best = hd; }
    }
    if (!best) return;
    e.preventDefault();
    try { this.canvas.setPointerCapture(e.pointerId); } catch { /* synthetic */ }
    this.select(best.term);
    this.drag = { term: best.term, param: best.param };
  }

  /** @param {PointerEvent} e */
  move(e) {
    const v = this.variable(), f = this.frame;
    if (!v || !f || !this.drag) return;
    const r = this.canvas.getBoundingClientRect();
    const x = Math.min(v.max, Math.max(v.min, f.ix(e.clientX - r.left)));
    // Past a neighbouring point the engine refuses the value: the handle
    // stops where the last accepted one put it.
    this.apply([[this.drag.param, String(round(x, this.step(v)))]], this.canvas, true);
  }

  /** The value of the shown variable now: an input as the engine took it,
   *  an output as it gave it. */
  now() {
    const f = this.fired, d = this.desc;
    if (!f || !d) return NaN;
    return this.var < d.inputs.length ? f.inputs[this.var] : f.outputs[this.var - d.inputs.length];
  }

  draw() {
    const v = this.variable();
    const s = this.samples;
    const fig = /** @type {HTMLElement} */ (this.canvas.parentElement);
    fig.hidden = !s;
    if (!v || !s) return;
    this.caption.textContent = `Terms of ${v.name} (the engine's memberships): drag a point, or focus and use ←/→; dashed: ${v.name} now`;
    const { ctx, w, h: height } = beginPlot(this.canvas);
    if (!w || !height) return;
    const x0 = v.min, x1 = v.max;
    let top = 1;
    for (const mu of s.mu) for (const y of mu) if (y > top && Number.isFinite(y)) top = y;
    const y1 = top * 1.15;
    /** @param {number} x */
    const X = (x) => M.l + ((x - x0) / (x1 - x0)) * (w - M.l - M.r);
    /** @param {number} y */
    const Y = (y) => M.t + (1 - y / y1) * (height - M.t - M.b);
    this.frame = { X, Y, ix: (/** @type {number} */ px) => x0 + ((px - M.l) / (w - M.l - M.r)) * (x1 - x0) };
    const step = niceStep((x1 - x0) / Math.max(2, Math.floor((w - M.l - M.r) / 60)));
    const xTicks = ticksAt(ticks(x0, x1, step), (x) => tickLabel(x, step));
    const yTicks = ticksAt([0, 0.5, 1], (y) => String(y));
    drawAxes(ctx, w, height, M, { xTicks, yTicks, X, Y, xTitle: v.name, yTitle: 'μ', xTitleAt: 'corner' });
    const n = v.terms.length;
    /** Each plotted term's peak, for its label. @type {{term: number, x: number, mu: number}[]} */
    this.peaks = [];
    ctx.save();
    ctx.beginPath(); ctx.rect(M.l, M.t - 2, w - M.l - M.r, height - M.t - M.b + 2); ctx.clip();
    s.mu.forEach((mu, k) => {
      if (!mu.length) return;
      ctx.beginPath();
      let started = false;
      let best = -1, bestAt = 0;
      mu.forEach((y, j) => {
        if (!Number.isFinite(y)) { started = false; return; }
        const px = X(s.x[j]), py = Y(y);
        if (started) ctx.lineTo(px, py); else ctx.moveTo(px, py);
        started = true;
        if (y > best) { best = y; bestAt = j; }
      });
      ctx.strokeStyle = setColor(k, n);
      ctx.lineWidth = k === this.selected ? 3 : 1.5;
      ctx.stroke();
      this.peaks.push({ term: k, x: s.x[bestAt], mu: best });
    });
    ctx.restore();
    // Term names above their peaks, left out where they would overlap.
    ctx.font = '11px system-ui, sans-serif';
    ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
    let right = -Infinity;
    for (const p of [...this.peaks].sort((a, b) => a.x - b.x)) {
      const name = v.terms[p.term].name;
      const tw = ctx.measureText(name).width;
      const cx = Math.min(w - M.r - tw / 2, Math.max(M.l + tw / 2, X(p.x)));
      if (cx - tw / 2 < right + 3 && p.term !== this.selected) continue;
      right = cx + tw / 2;
      ctx.fillStyle = setColor(p.term, n);
      ctx.fillText(name, cx, Math.max(12, Y(p.mu) - 2));
    }
    // The handles: every point of the selected term, the others' smaller.
    for (const hd of this.handles()) {
      const sel = hd.term === this.selected;
      ctx.beginPath(); ctx.arc(hd.px, hd.py, sel ? 4.5 : 2.5, 0, 2 * Math.PI);
      ctx.fillStyle = sel ? '#fff' : setColor(hd.term, n); ctx.fill();
      ctx.strokeStyle = setColor(hd.term, n); ctx.lineWidth = sel ? 2 : 1; ctx.stroke();
    }
    const x = this.now();
    if (Number.isFinite(x)) {
      const px = X(Math.min(x1, Math.max(x0, x)));
      ctx.setLineDash([4, 3]);
      ctx.strokeStyle = PALETTE.ink; ctx.lineWidth = 1;
      ctx.beginPath(); ctx.moveTo(px, M.t); ctx.lineTo(px, height - M.b); ctx.stroke();
      ctx.setLineDash([]);
    }
  }

  /** Test hook: what is shown (`null` when hidden). */
  hooks() {
    if (!this.root || this.root.hidden || !this.desc) return null;
    return {
      var: this.var, selected: this.selected, desc: this.desc, fired: this.fired,
      samples: this.samples, now: this.now(),
      handles: this.handles().map((hd) => {
        const r = this.canvas.getBoundingClientRect();
        return { term: hd.term, param: hd.param, x: hd.x, mu: hd.mu, client: { x: r.left + hd.px, y: r.top + hd.py } };
      }),
      rows: [...this.rules.tbody.querySelectorAll('tr[data-rule]')].map((tr) => ({
        text: tr.children[1].textContent, weight: tr.children[2].textContent,
        shown: tr.querySelector('.mu-num').textContent, degree: Number(/** @type {HTMLElement} */ (tr).dataset.degree),
        connectives: [...tr.querySelectorAll('.gen-conn')].map((e) => e.textContent),
        hedges: [...tr.querySelectorAll('.gen-hedge')].map((e) => e.textContent),
      })),
    };
  }
}
