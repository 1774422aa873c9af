// @ts-check
// The sets table of the fuzzy editor: one row per set (label, shape, the
// shape's parameters as the core names them, its consequent, μ now), and
// adding and removing sets.

import { h } from '../shared/dom.js';
import { fmt } from '../shared/number-format.js';
import { setColor } from '../shared/theme.js';
import { clamp } from '../shared/number-fields.js';
import { HALF_PI, shown } from './plot-frame.js';

const SHAPE_NOTES = {
  gaussian: ['Width is Eq. 8\'s σ in μ = exp(−((e − c)/σ)²), ', 'without', ' the factor 2 of MATLAB\'s ', 'gaussmf', ': MATLAB σ = width/√2.'],
  triangle: ['Triangle a ≤ b ≤ c: 0 outside [a, c], 1 at b (MATLAB ', 'trimf', ', fuzzylite Triangle). Drag a vertex.'],
  trapezoid: ['Trapezoid a ≤ b ≤ c ≤ d: 1 on [b, c] (MATLAB ', 'trapmf', ', fuzzylite Trapezoid). Drag a vertex.'],
  bell: ['Bell 1/(1 + |(e − c)/w|^(2·slope)): μ = ½ at c ± w (MATLAB ', 'gbellmf', ' [w slope c], fuzzylite Bell). The diamond at μ = 0.9 sets the slope.'],
};

/** Shows μ in a table cell's bar and number, touching the DOM only when
 *  what it shows changes (a run plays at 60 frames a second).
 * @param {MuCell} c
 * @param {number} mu */
export function showMu(c, mu) {
  const width = `${(clamp(mu, 0, 1) * 100).toFixed(1)}%`;
  if (width !== c.width) { c.width = width; c.fill.style.width = width; }
  const text = mu >= 0.0005 ? mu.toFixed(3) : '0';
  if (text !== c.text) { c.text = text; c.num.textContent = text; }
  const firing = mu >= 0.05;
  if (firing !== c.firing) { c.firing = firing; c.tr.classList.toggle('firing', firing); }
}

/** @typedef {{tr: HTMLElement, fill: HTMLElement, num: HTMLElement, width: string | null, text: string | null, firing: boolean | null}} MuCell */

/** The μ cells of a table's rows, for showMu.
 * @param {Element} tbody
 * @returns {MuCell[]} */
export function muCells(tbody) {
  return [...tbody.querySelectorAll('tr')].map((tr) => /** @type {MuCell} */ ({
    tr, fill: /** @type {HTMLElement} */ (tr.querySelector('.mu-fill')), num: /** @type {HTMLElement} */ (tr.querySelector('.mu-num')), width: null, text: null, firing: null,
  }));
}

export class SetsTable {
  /**
   * @param {import('./editor.js').FuzzyEditor} ed the editor whose selection, data and edits it shares
   * @param {HTMLElement} tbody
   */
  constructor(ed, tbody) {
    this.ed = ed;
    this.tbody = tbody;
    this.builtShape = '';
    this.key = '';
    this.active = null;
    this.muCells = null;
  }

  /** One row per set: label, shape selector, the shape's parameters (whose
   *  names come from the core), the consequent y_i and μ now. */
  build() {
    const d = this.ed.view();
    const L = this.ed.app.limits;
    const n = d.fuzzy.sets.length;
    this.builtShape = this.shape(d);
    const rows = d.fuzzy.sets.map((s, i) => {
      const shape = s.shape ?? 'gaussian';
      const params = this.ed.shapes.find((x) => x.name === shape)?.params ?? [];
      const select = h('select', { 'aria-label': `shape of set ${i + 1}`, 'data-field': 'shape', 'data-index': String(i) },
        ...this.ed.shapes.map((x) => h('option', { value: x.name, text: x.name })));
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
      tr.addEventListener('pointerdown', () => this.ed.select(i));
      tr.addEventListener('focusin', () => this.ed.select(i));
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

  /** What the sets table's structure depends on: the count and every shape.
   * @param {Scenario} d */
  shape(d) {
    return `${d.fuzzy.sets.map((s) => s.shape ?? 'gaussian').join(',')}|${d.fuzzy.consequents.length}`;
  }

  /** @param {HTMLSelectElement} sel a set's shape selector */
  shapeInput(sel) {
    const i = Number(sel.dataset.index);
    const next = this.ed.app.wasm.setWithShape(this.ed.view().fuzzy.sets[i], sel.value);
    this.ed.editFuzzy((d) => { d.fuzzy.sets[i] = next; });
    this.ed.syncRows(true);
  }

  /** A set's field typed in: applied as one edit (sealed when `final`).
   * @param {HTMLInputElement} input
   * @param {boolean} final */
  fieldInput(input, final) {
    const i = Number(input.dataset.index);
    const field = input.dataset.field;
    const L = this.ed.app.limits;
    if (field === 'label') {
      const text = input.value.slice(0, L.max_name_chars);
      this.ed.editFuzzy((d) => { d.fuzzy.sets[i].label = text; });
      return;
    }
    const v = input.valueAsNumber;
    if (!Number.isFinite(v)) { if (final) this.ed.syncRows(true); return; }
    // Parameters go to the core as typed: a value it refuses (a vertex past
    // its neighbour, a width ≤ 0) is answered by its message naming the field.
    this.ed.editFuzzy((d) => {
      if (input.dataset.param) d.fuzzy.sets[i][field] = v;
      else d.fuzzy.consequents[i] = clamp(v, -L.max_omega, L.max_omega);
    }, { field: input });
    if (final) this.ed.syncRows(true);
  }

  /** Brings the rows up to date with the document `d` and the activations
   *  `act`. Returns whether the rows' values were written (the document,
   *  the selection or the focus changed, or `force`); otherwise only the μ
   *  cells were touched, which is all a run playing changes.
   * @param {Scenario} d the document as the editor shows it
   * @param {Activations | null} act
   * @param {boolean} force */
  sync(d, act, force) {
    if (this.shape(d) !== this.builtShape) this.build();
    const active = document.activeElement;
    const key = `${this.ed.store.version}|${this.ed.selected}|${this.builtShape}`;
    if (!force && key === this.key && active === this.active) {
      this.syncMu(act);
      return false;
    }
    this.key = key;
    this.active = active;
    this.muCells = null;
    this.tbody.querySelectorAll('tr').forEach((tr, i) => {
      const s = d.fuzzy.sets[i];
      tr.classList.toggle('selected', i === this.ed.selected);
      const out = this.ed.outside(i);
      if (out) tr.dataset.outside = 'true'; else delete tr.dataset.outside;
      for (const input of tr.querySelectorAll('input')) {
        if (input === active && !force) continue;
        const f = input.dataset.field;
        const value = f === 'label' ? s.label : f === 'y' ? fmt(d.fuzzy.consequents[i], 4) : fmt(/** @type {number} */ (s[f]), 4);
        if (input.value !== value) input.value = value;
        if (input.dataset.param) {
          const exact = String(s[f]);
          input.title = out ? `${exact} — the centre ${shown(this.ed.geo[i].center, 3)} rad is outside the input universe [−π/2, π/2]: e never reaches it, so this set fires only near the edge or through the fallback` : exact;
        }
      }
      const sel = tr.querySelector('select');
      if (sel && sel !== active && sel.value !== (s.shape ?? 'gaussian')) sel.value = s.shape ?? 'gaussian';
    });
    this.syncMu(act);
    this.syncButtons();
    this.syncNote(d);
    return true;
  }

  /** The note under the table: what the selected set's shape means, and
   *  MATLAB's σ for a Gaussian.
   * @param {Scenario} d */
  syncNote(d) {
    const s = d.fuzzy.sets[this.ed.selected];
    const note = document.getElementById('width-note');
    if (!s) return;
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

  /** The μ-now column.
   * @param {Activations | null} act */
  syncMu(act) {
    if (!this.muCells) this.muCells = muCells(this.tbody);
    this.muCells.forEach((c, i) => showMu(c, act ? act.mu[i] ?? 0 : 0));
  }

  /** A new set in the middle of the widest gap between the centres inside
   *  the input universe (a centre outside it counts as its edge), so it lands
   *  where it can be seen and used, not off the plot; in the selected
   *  set's shape, with the spread of a Gaussian of width π/12. */
  addSet() {
    const d = this.ed.view();
    if (d.fuzzy.sets.length >= this.ed.app.limits.max_sets) return;
    const inside = this.ed.geo.map((g) => clamp(g.center, -HALF_PI, HALF_PI));
    const cs = [-HALF_PI, ...inside, HALF_PI].sort((a, b) => a - b);
    let at = 0; let gap = -1;
    for (let k = 1; k < cs.length; k += 1) if (cs[k] - cs[k - 1] > gap) { gap = cs[k] - cs[k - 1]; at = (cs[k] + cs[k - 1]) / 2; }
    const n = d.fuzzy.sets.length;
    const shape = d.fuzzy.sets[this.ed.selected]?.shape ?? 'gaussian';
    /** @type {FuzzySet} */
    let set = { label: `S${n + 1}`, center: at, width: Math.PI / 12 };
    if (shape !== 'gaussian') set = this.ed.app.wasm.setWithShape(set, shape);
    this.ed.editFuzzy((doc) => {
      const m = doc.fuzzy.consequents.length;
      doc.fuzzy.sets.push(set);
      doc.fuzzy.consequents.push(0);
      if (doc.fuzzy.rules) doc.fuzzy.rules.push({ if: n, then: m, weight: 1 });
    });
    this.ed.selected = n;
    this.syncButtons();
    this.ed.app.invalidate('fuzzy');
  }

  /** Add and Remove follow the set count at once, not at the next frame, so
   *  a click faster than the frame rate never meets a stale button. */
  syncButtons() {
    const n = this.ed.view().fuzzy.sets.length;
    /** @type {HTMLButtonElement} */ (document.getElementById('btn-remove-set')).disabled = n <= 1;
    /** @type {HTMLButtonElement} */ (document.getElementById('btn-add-set')).disabled = n >= this.ed.app.limits.max_sets;
  }

  /** Removes the selected set, its consequent (same index) and the rules
   *  that use either; the other rules are renumbered. */
  removeSet() {
    const d = this.ed.view();
    if (d.fuzzy.sets.length <= 1) return;
    const i = this.ed.selected;
    this.ed.editFuzzy((doc) => {
      const dropY = i < doc.fuzzy.consequents.length;
      doc.fuzzy.sets.splice(i, 1);
      if (dropY) doc.fuzzy.consequents.splice(i, 1);
      if (doc.fuzzy.rules) {
        doc.fuzzy.rules = doc.fuzzy.rules
          .filter((r) => r.if !== i && !(dropY && r.then === i))
          .map((r) => ({ ...r, if: r.if > i ? r.if - 1 : r.if, then: dropY && r.then > i ? r.then - 1 : r.then }));
      }
    });
    this.ed.selected = Math.max(0, i - 1);
    this.syncButtons();
    this.ed.app.invalidate('fuzzy');
  }
}
