// @ts-check
// The Eq. 9 readout of the fuzzy editor: e now, each firing rule's term,
// the weighted average and ω (or the fallback when no rule fires), built
// once per shape; each frame only its texts change.

import { ctlName } from '../shared/controllers.js';
import { h } from '../shared/dom.js';
import { fmt, fmtDeg } from '../shared/number-format.js';
import { shown } from './plot-frame.js';

export class Eq9Readout {
  /**
   * @param {import('./editor.js').FuzzyEditor} ed the editor whose data it shows
   * @param {HTMLElement} el
   */
  constructor(ed, el) {
    this.ed = ed;
    this.el = el;
    /** What the lines were built for (their count and kinds). @type {string | null} */
    this.eqShape = null;
    /** The text nodes the numbers go in, one per line. @type {Text[]} */
    this.eqNodes = [];
    /** The readout's lines. @type {HTMLElement[]} */
    this.eqLines = [];
  }

  draw() {
    const act = this.ed.app.frame.act;
    const d = this.ed.view();
    if (!act) { this.el.replaceChildren(); this.eqShape = null; return; }
    const robot = ctlName(d.controllers[this.ed.app.explain] ?? d.controllers[0]);
    const rules = this.ed.rules();
    const explicit = !!d.fuzzy.rules;
    /** @type {string[]} */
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
      this.el.replaceChildren(...this.eqLines);
    }
    texts.forEach((text, i) => { if (this.eqNodes[i].data !== text) this.eqNodes[i].data = text; });
    this.eqLines.forEach((line, i) => {
      const title = exact[Math.min(i, exact.length - 1)];
      if (line.title !== title) line.title = title;
    });
  }
}
