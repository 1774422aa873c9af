// @ts-check
// The rule viewer of a general fuzzy controller (spec §16): each rule as
// written in its FLL (its `and`/`or`, parentheses, hedges such as `not` and
// `very`, `with WEIGHT`), its weight and its firing degree now, the
// degree drawn as the paper editor's rule table draws strengths. The
// degrees are the engine's (wasm `generalFire`, Engine::process_explained),
// at the inputs its robot's controller read at its latest step
// (`Sim.signals`); this module only writes them into the table.

import { h } from '../shared/dom.js';
import { clamp } from '../shared/number-fields.js';
import { fmt } from '../shared/number-format.js';

/** The words of the rule language shown as connectives and hedges. */
const CONNECTIVES = new Set(['and', 'or']);
const HEDGES = new Set(['not', 'very', 'somewhat', 'seldom', 'extremely', 'any']);
const KEYWORDS = new Set(['if', 'then', 'is', 'with']);

/** A rule's text as nodes: connectives and hedges emphasised, keywords muted.
 * @param {string} text */
function ruleNodes(text) {
  const out = [];
  for (const part of text.split(/(\s+|[()])/)) {
    if (!part) continue;
    if (CONNECTIVES.has(part)) out.push(h('strong', { class: 'gen-conn', text: part }));
    else if (HEDGES.has(part)) out.push(h('em', { class: 'gen-hedge', text: part }));
    else if (KEYWORDS.has(part)) out.push(h('span', { class: 'gen-kw', text: part }));
    else out.push(part);
  }
  return out;
}

export class GeneralRules {
  /** @param {HTMLElement} root where the viewer goes */
  constructor(root) {
    this.head = h('p', { class: 'note gen-rules-at' });
    this.tbody = h('tbody');
    const table = h('table', { class: 'rules rule-table gen-rule-table', id: 'gen-rule-table' },
      h('thead', {}, h('tr', {},
        h('th', { scope: 'col', text: '#' }), h('th', { scope: 'col', text: 'rule' }),
        h('th', { scope: 'col', text: 'weight' }), h('th', { scope: 'col', text: 'firing now' }))),
      this.tbody);
    root.append(
      h('div', { class: 'rules-head' }, h('h3', { text: 'Rules and their firing now' })),
      this.head,
      h('div', { class: 'table-wrap', tabindex: '0', role: 'region', 'aria-label': 'Rules of the general controller (scrolls sideways on narrow screens)' }, table),
    );
    this.key = '';
    /** The description the rows were last built from. @type {GeneralDescription | null} */
    this.builtFrom = null;
    /** @type {{fill: HTMLElement, num: HTMLElement, tr: HTMLElement, text: string}[]} */
    this.cells = [];
  }

  /** Rebuilds the rows when the rules change.
   * @param {GeneralDescription} desc */
  build(desc) {
    // A description is made anew only when the controller's text changes
    // (GeneralEditor.load): the same object needs no comparison at all.
    if (desc === this.builtFrom) return;
    this.builtFrom = desc;
    const key = JSON.stringify(desc.blocks);
    if (key === this.key) return;
    this.key = key;
    this.cells = [];
    /** @type {HTMLElement[]} */
    const rows = [];
    let k = 0;
    desc.blocks.forEach((b, bi) => {
      if (desc.blocks.length > 1 || b.name) {
        const ops = `and: ${b.conjunction ?? 'none'}, or: ${b.disjunction ?? 'none'}, activation: ${b.activation}${b.enabled ? '' : ', disabled'}`;
        rows.push(h('tr', { class: 'gen-block' }, h('td', { colspan: '4', text: `Block ${b.name || bi + 1} (${ops})` })));
      }
      for (const r of b.rules) {
        k += 1;
        const fill = h('span', { class: 'mu-fill' });
        const num = h('span', { class: 'mu-num', text: '0' });
        const tr = h('tr', { 'data-block': String(bi), 'data-rule': String(k - 1) },
          h('td', { text: String(k) }),
          h('td', { class: 'gen-rule-text' }, ...ruleNodes(r.text)),
          h('td', { text: fmt(r.weight, 4) }),
          h('td', { class: 'mu-cell' }, h('span', { class: 'mu-bar' }, fill), num));
        rows.push(tr);
        this.cells.push({ fill, num, tr, text: '' });
      }
    });
    this.tbody.replaceChildren(...rows);
  }

  /** Writes the degrees of `fired` (null: nothing to show) and says at
   *  which inputs, with the output values the engine gave there.
   * @param {GeneralDescription} desc
   * @param {GeneralFired | null} fired */
  sync(desc, fired) {
    this.build(desc);
    const degrees = fired ? fired.rules.flat() : [];
    this.cells.forEach((c, i) => {
      const f = degrees[i];
      const d = f && Number.isFinite(f.degree) ? f.degree : 0;
      const text = !f || Number.isNaN(f.degree) ? '—' : d >= 0.0005 ? d.toFixed(3) : '0';
      if (text === c.text) return;
      c.text = text;
      c.fill.style.width = `${(clamp(d, 0, 1) * 100).toFixed(1)}%`;
      c.num.textContent = text;
      c.tr.classList.toggle('firing', d >= 0.05);
      c.tr.dataset.degree = f ? String(f.degree) : '';
      c.tr.title = f && !f.triggered ? 'not triggered by the block\'s activation method' : '';
    });
    const at = fired
      ? desc.inputs.map((v, i) => `${v.name} = ${fmt(fired.inputs[i], 4)}`).join(', ')
      : '';
    const outs = fired
      ? desc.outputs.map((o, i) => `${o.name} = ${fmt(fired.outputs[i], 4)}`).join(', ')
      : '';
    const text = fired ? `At ${at} (what its robot's controller read at its latest step): ${outs}${desc.outputs.length ? ' (the engine\'s value; the robot clamps ω to ±ω_max)' : ''}.` : '';
    if (this.head.textContent !== text) this.head.textContent = text;
  }
}
