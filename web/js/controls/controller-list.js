// @ts-check
// The controls panel's list of controllers (spec §12): one row per entry of
// the document's `controllers`, each a robot, with its name (an input: rename),
// its kind, a saturation object's own boundary, Duplicate and Remove; and an
// Add button with a kind menu. The kinds come from the core (wasm `limits()`'s
// `controller_kinds`), so a kind added to the core appears here unedited.
//
// Every change is one App.edit (so Undo/Redo take it back, and it is saved
// and put in the link) through the wasm validator, which judges names (1 to 40
// characters of a-z 0-9 - _ ., unique) and the count (1 to 8): a refusal is its
// message, naming the field, next to the control; what the user typed is left
// as typed. The editing rules themselves are in controllers.js.

import {
  addController, boundaryOf, ctlKind, ctlName, duplicateController, removeController, renameController,
} from '../shared/controllers.js';
import { h } from '../shared/dom.js';
import { DEG, fmt } from '../shared/number-format.js';
import { fieldNote } from '../shared/field-note.js';

export class ControllerList {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.list = /** @type {HTMLOListElement} */ (document.getElementById('ctl-list'));
    this.kind = /** @type {HTMLSelectElement} */ (document.getElementById('ctl-add-kind'));
    this.addButton = /** @type {HTMLButtonElement} */ (document.getElementById('ctl-add'));
    const kinds = app.limits.controller_kinds;
    this.kind.replaceChildren(...kinds.map((k) => h('option', { value: k, text: k })));
    this.addButton.addEventListener('click', () => this.add(/** @type {ControllerKind} */ (this.kind.value)));
    this.key = '';
  }

  get maxName() { return this.app.limits.max_controller_name; }

  /** Adds a controller of `kind` at the end; whether the edit was taken.
   * @param {ControllerKind} kind */
  add(kind) {
    let at = -1;
    const ok = this.app.edit((d) => { at = addController(d, kind, this.maxName); }, { field: this.addButton });
    if (ok) this.focusAfter(`ctl-name-${at}`);
    return ok;
  }

  /** @param {number} i */
  duplicate(i) {
    let at = -1;
    const ok = this.app.edit((d) => { at = duplicateController(d, i, this.maxName); }, { field: document.getElementById(`ctl-dup-${i}`) });
    if (ok) this.focusAfter(`ctl-name-${at}`);
    return ok;
  }

  /** @param {number} i */
  remove(i) {
    const ok = this.app.edit((d) => removeController(d, i), { field: document.getElementById(`ctl-remove-${i}`) });
    // Focus stays in the list: on the row that took this one's place, or the last.
    if (ok) this.focusAfter(`ctl-remove-${Math.min(i, this.app.doc.controllers.length - 1)}`);
    return ok;
  }

  /**
   * @param {number} i
   * @param {string} name as typed
   * @param {HTMLInputElement | null} [input] where a refusal is said
   */
  rename(i, name, input = null) {
    return this.app.edit((d) => renameController(d, i, name), { field: input });
  }

  /** A saturation object's own boundary, in degrees as typed.
   * @param {number} i
   * @param {HTMLInputElement} input */
  setBoundary(i, input) {
    const v = input.valueAsNumber;
    if (!Number.isFinite(v)) {
      fieldNote(input, `${input.getAttribute('aria-label')} not changed: enter a number of degrees, got ${JSON.stringify(input.value)}`, { invalid: true });
      return false;
    }
    return this.app.edit((d) => {
      const c = d.controllers[i];
      if (typeof c !== 'string') c.boundary = v / DEG;
    }, { field: input });
  }

  /** Moves the focus, after the rebuild the edit causes, to the control `id`.
   * @param {string} id */
  focusAfter(id) {
    this.sync();
    /** @type {HTMLElement | null} */ (document.getElementById(id))?.focus();
  }

  /** Rebuilds the rows when the list changed (names, kinds, own parameters). */
  sync() {
    const app = this.app;
    const doc = app.doc;
    const list = doc.controllers;
    const key = JSON.stringify(list) + '|' + doc.saturation.boundary;
    if (key === this.key) return;
    this.key = key;
    const focused = document.activeElement?.id ?? '';
    const full = list.length >= app.limits.max_controllers;
    this.addButton.disabled = full;
    this.addButton.title = full ? `A document has at most ${app.limits.max_controllers} controllers` : 'Add a robot running a controller of the chosen kind (with the top-level parameters)';
    const styles = app.robotStyles();
    const rows = list.map((c, i) => {
      const name = ctlName(c);
      const kind = ctlKind(c);
      const input = h('input', {
        id: `ctl-name-${i}`, type: 'text', class: 'ctl-name', value: name, spellcheck: 'false', autocomplete: 'off',
        maxlength: String(this.maxName * 2), 'aria-label': `Name of controller ${i + 1} (${kind})`,
        title: 'Rename: 1 to 40 characters of a-z 0-9 - _ . , unique in the list (Enter applies, Escape restores)',
      });
      input.addEventListener('change', () => this.rename(i, input.value, input));
      input.addEventListener('keydown', (ev) => {
        if (ev.key === 'Escape') { input.value = ctlName(this.app.doc.controllers[i]); }
      });
      const dot = h('span', { class: `dot dot-${kind}`, 'aria-hidden': 'true' });
      if (styles[i]) dot.style.background = styles[i].color;
      const parts = [dot, input, h('span', { class: 'ctl-kind', text: kind })];
      if (kind === 'saturation' && typeof c !== 'string') {
        const b = h('input', {
          id: `ctl-boundary-${i}`, type: 'number', step: '1', class: 'ctl-boundary',
          'aria-label': `Boundary b of ${name} [°]`, value: fmt(boundaryOf(doc, i) * DEG, 6),
          title: c.boundary ? 'This controller\'s own boundary layer, degrees' : 'Runs the top-level boundary until set here',
        });
        b.addEventListener('change', () => this.setBoundary(i, b));
        parts.push(h('label', { class: 'ctl-b' }, h('span', { text: 'b [°]' }), b));
      }
      const dup = h('button', {
        id: `ctl-dup-${i}`, type: 'button', class: 'ctl-btn', text: 'Duplicate', disabled: full,
        'aria-label': `Duplicate ${name}`, title: 'Copy this controller, its own parameters included, under a new name',
      });
      dup.addEventListener('click', () => this.duplicate(i));
      const del = h('button', {
        id: `ctl-remove-${i}`, type: 'button', class: 'ctl-btn', text: 'Remove', disabled: list.length <= 1,
        'aria-label': `Remove ${name}`, title: list.length <= 1 ? 'A document runs at least one controller' : 'Remove this robot',
      });
      del.addEventListener('click', () => this.remove(i));
      parts.push(dup, del);
      return h('li', { class: 'ctl-row', 'data-kind': kind, 'data-name': name }, ...parts);
    });
    this.list.replaceChildren(...rows);
    if (focused.startsWith('ctl-')) /** @type {HTMLElement | null} */ (document.getElementById(focused))?.focus();
  }
}
