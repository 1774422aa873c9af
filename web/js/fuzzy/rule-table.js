// @ts-check
// The rule table of the fuzzy editor: one row per rule in force (if e is
// [set] then ω = [consequent], weight, strength now, remove). The rules in
// force are the core's (effectiveRules): without explicit rules, set i →
// consequent i; the first edit writes them out as explicit rules.

import { h } from '../shared/dom.js';
import { fmt } from '../shared/number-format.js';
import { clamp } from '../shared/number-fields.js';
import { muCells, showMu } from './sets-table.js';

export class RuleTable {
  /**
   * @param {import('./editor.js').FuzzyEditor} ed the editor whose selection, data and edits it shares
   * @param {HTMLElement} tbody
   */
  constructor(ed, tbody) {
    this.ed = ed;
    this.tbody = tbody;
    this.builtShape = '';
    this.cells = null;
  }

  /** What the table's rows were built for: a change rebuilds them.
   * @param {Scenario} d */
  shape(d) {
    return `${this.ed.rules().length}|${d.fuzzy.sets.map((s) => s.label).join('\u0001')}|${d.fuzzy.consequents.join(',')}|${!!d.fuzzy.rules}`;
  }

  /** One row per rule in force: if e is [set] then ω = [consequent], weight,
   *  strength now, remove. Without explicit rules it shows set i → y_i; the
   *  first edit writes them out as explicit rules. */
  build() {
    const d = this.ed.view();
    this.builtShape = this.shape(d);
    const rules = this.ed.rules();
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
      ifSel.addEventListener('change', () => this.input(k, 'if', Number(ifSel.value)));
      thenSel.addEventListener('change', () => this.input(k, 'then', Number(thenSel.value)));
      weight.addEventListener('change', () => {
        const v = weight.valueAsNumber;
        if (Number.isFinite(v)) this.input(k, 'weight', clamp(v, 0, 1)); else this.values(this.ed.view(), true);
      });
      remove.addEventListener('click', () => this.remove(k));
      return tr;
    });
    this.tbody.replaceChildren(...rows);
    this.cells = null;
    this.values(d, true);
  }

  /** Brings the rule rows up to date: rebuilt when the rules' shape
   *  changed, their values written when `full` (the sets table wrote its
   *  own), and the strength column from `act` every time.
   * @param {Scenario} d the document as the editor shows it
   * @param {Activations | null} act
   * @param {boolean} full
   * @param {boolean} force write even into the focused field */
  sync(d, act, full, force) {
    if (this.shape(d) !== this.builtShape) this.build();
    else if (full) this.values(d, force);
    if (full) this.cells = null;
    if (!this.cells) this.cells = muCells(this.tbody);
    this.cells.forEach((c, k) => showMu(c, act ? act.strength?.[k] ?? 0 : 0));
  }

  /** Writes the rules' values into the rows (not into the focused one
   *  unless `force`), and the table's heading and buttons.
   * @param {Scenario} d
   * @param {boolean} force */
  values(d, force) {
    const rules = this.ed.rules();
    const active = document.activeElement;
    this.tbody.querySelectorAll('tr').forEach((tr, k) => {
      const r = rules[k];
      if (!r) return;
      for (const el of /** @type {NodeListOf<HTMLInputElement | HTMLSelectElement>} */ (tr.querySelectorAll('select, input'))) {
        if (el === active && !force) continue;
        const v = el.dataset.field === 'weight' ? fmt(r.weight, 4) : String(r[/** @type {keyof Rule} */ (el.dataset.field)]);
        if (el.value !== v) el.value = v;
      }
    });
    const head = document.getElementById('rules-mode');
    if (head) head.textContent = d.fuzzy.rules ? `${rules.length} explicit rules (spec §8's weighted average)` : 'one rule per set (the paper\'s): edit one to write them out';
    /** @type {HTMLButtonElement} */ (document.getElementById('btn-implicit-rules')).disabled = !d.fuzzy.rules || d.fuzzy.sets.length !== d.fuzzy.consequents.length;
    /** @type {HTMLButtonElement} */ (document.getElementById('btn-add-rule')).disabled = rules.length >= (this.ed.app.wasm.fuzzyLimits?.().max_rules ?? 1024);
  }

  /** Applies `mutate` to the explicit rules (written out first if implicit).
   * @param {(rules: Rule[], d: Scenario) => void} mutate */
  edit(mutate) {
    this.ed.editFuzzy((d) => {
      // A fresh copy of the rules in force, to edit and write out.
      const rules = this.ed.app.wasm.effectiveRules(d);
      mutate(rules, d);
      d.fuzzy.rules = rules;
    });
    this.ed.syncRows(true);
  }

  /** @param {number} k the rule @param {keyof Rule} field @param {number} v */
  input(k, field, v) {
    this.edit((rules) => { rules[k][field] = v; });
  }

  add() {
    const i = this.ed.selected;
    this.edit((rules, d) => { rules.push({ if: i, then: Math.min(i, d.fuzzy.consequents.length - 1), weight: 1 }); });
  }

  /** @param {number} k the rule */
  remove(k) {
    this.edit((rules) => { rules.splice(k, 1); });
  }

  /** Back to the paper's one rule per set (only when sets and consequents pair up). */
  implicit() {
    this.ed.editFuzzy((d) => { delete d.fuzzy.rules; });
    this.ed.syncRows(true);
  }
}
