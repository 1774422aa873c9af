// @ts-check
// The fuzzy controller editor, after MATLAB's Fuzzy Logic Designer. This
// module is its orchestrator: which controller is edited, the selected set,
// the data every view reads (memberships, handle geometry, curves, the rules
// in force, all from wasm), the one edit path, pointer and key input, and
// the order in which the views draw. The views are one module each:
//   mf-plot.js          membership functions, drag handles, labels
//   consequent-plot.js  Sugeno consequents as stems (the rule viewer)
//   control-curve.js    e → ω of every controller kind
//   surface-map.js      a general two-input controller's heat map
//   general-editor.js   a general controller's variables and terms (with
//                       general-rules.js, its rules and their firing)
//   sets-table.js       the sets table, adding and removing sets
//   rule-table.js       the rule table
//   eq9.js              the Eq. 9 readout

import { ctlKind, ctlName, fuzzyEntries, isGeneral, resolveFuzzy, withFuzzyOf, writableFuzzy } from '../shared/controllers.js';
import { h } from '../shared/dom.js';
import { clamp } from '../shared/number-fields.js';
import { HALF_PI, shown } from './plot-frame.js';
import { MfPlot } from './mf-plot.js';
import { ConsequentPlot } from './consequent-plot.js';
import { ControlCurve } from './control-curve.js';
import { SurfaceMap } from './surface-map.js';
import { GeneralEditor } from './general-editor.js';
import { SetsTable } from './sets-table.js';
import { RuleTable } from './rule-table.js';
import { Eq9Readout } from './eq9.js';

export class FuzzyEditor {
  /**
   * @param {App} app what it edits through (edit, the Sim, the wasm, the frame)
   * @param {PageStore} store the scenario it shows: it reads the document and
   *   its version from here, not from the App
   */
  constructor(app, store) {
    this.app = app;
    this.store = store;
    /** @param {string} id */
    const canvas = (id) => /** @type {HTMLCanvasElement} */ (document.getElementById(id));
    this.mfPlot = new MfPlot(this, canvas('mf-canvas'));
    this.consPlot = new ConsequentPlot(this, canvas('cons-canvas'));
    this.curvePlot = new ControlCurve(this, canvas('curve-canvas'));
    this.setsTable = new SetsTable(this, /** @type {HTMLElement} */ (document.querySelector('#rules tbody')));
    this.ruleTable = new RuleTable(this, /** @type {HTMLElement} */ (document.querySelector('#rule-table tbody')));
    this.eq9 = new Eq9Readout(this, /** @type {HTMLElement} */ (document.getElementById('eq9')));
    this.selected = 0;
    /** The drag in progress: a handle on the MF plot or a consequent stem. */
    this.drag = null;
    this.mfKey = '';
    this.mfData = null;
    /** Each set's centre and handles (wasm setHandles), with mfData.
     *  @type {import('../types/generated/index.js').SetHandles[]} */
    this.geo = [];
    this.curveKey = '';
    this.curveData = null;
    this.dataVersion = -1;
    this.shapes = app.wasm.setShapes();
    /** The rules in force of the fuzzy controller last asked for, by object. */
    this.rulesCache = { key: '', rules: [] };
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
    /** A general two-input controller's heat map, under the curve. */
    this.surfaceMap = new SurfaceMap(app);
    /** A general controller's variables, terms and rules (general-editor.js). */
    this.general = new GeneralEditor(app);
    this.syncTarget();
    this.bindPointer(this.mfPlot);
    this.bindPointer(this.consPlot);
    this.mf.canvas.addEventListener('keydown', (e) => this.key(e, 'mf'));
    this.consPlot.frame.canvas.addEventListener('keydown', (e) => this.key(e, 'cons'));
    document.getElementById('btn-add-set').addEventListener('click', () => this.setsTable.addSet());
    document.getElementById('btn-remove-set').addEventListener('click', () => this.setsTable.removeSet());
    document.getElementById('btn-add-rule').addEventListener('click', () => this.ruleTable.add());
    document.getElementById('btn-implicit-rules').addEventListener('click', () => this.ruleTable.implicit());
    const ro = new ResizeObserver(() => app.invalidate('fuzzy'));
    for (const v of [this.mfPlot, this.consPlot, this.curvePlot]) ro.observe(v.frame.canvas);
  }

  /** The membership plot's frame (where a test finds a point on it). */
  get mf() {
    return this.mfPlot.frame;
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
      // (general-editor.js) shows and edits it instead.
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
   *  top-level controller), so every view reads `view().fuzzy`. */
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

  /** The rules in force of the edited controller (the core's
   *  `effective_rules`, through wasm). They follow from the explicit rules
   *  and the counts of sets and consequents alone, so wasm (which reads the
   *  whole document) is asked again only when one of those changes, not on
   *  every move of a drag. Read-only; an edit takes a fresh copy
   *  (rule-table.js).
   * @returns {Rule[]} */
  rules() {
    const view = this.view();
    const f = view.fuzzy;
    const key = JSON.stringify([f.rules ?? null, f.sets.length, f.consequents.length]);
    if (this.rulesCache.key !== key) this.rulesCache = { key, rules: this.firstFrameSim()?.effectiveRules() ?? this.app.wasm.effectiveRules(view) };
    return this.rulesCache.rules;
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

  /** The Sim when the page runs on the first-frame module, which reads no
   *  document from JavaScript and answers the two readings of the first
   *  render (handles, rules in force) about its loaded scenario, the one
   *  edited (web/js/boot/first-frame.js); else null.
   *  @returns {FirstSim | null} */
  firstFrameSim() {
    // App.sim is typed as the lean module's Sim; the first-frame one is
    // told apart by the method only it has.
    const sim = /** @type {Sim | FirstSim | null} */ (this.app.sim);
    return sim && 'setHandles' in sim && !this.own() ? sim : null;
  }

  /** The rule viewer at e for the edited controller (App.computeFrame).
   * @param {number} e
   * @returns {Activations} */
  activationsAt(e) {
    return this.own() ? this.app.wasm.activations(this.view(), e) : this.app.sim.activations(e);
  }

  /** ω of every kind at e, the fuzzy one the edited controller's.
   * @param {number} e
   * @param {Activations | null} act
   * @returns {number[]} */
  omegasAt(e, act) {
    const om = Array.from(this.app.sim.omegas(e));
    if (this.own() && act) om[0] = act.omega;
    return om;
  }

  // ---- input ----------------------------------------------------------------

  /** Pointer input on a plot view: `down` starts a drag (this.drag), `move`
   *  continues it; otherwise the pointer hovers.
   * @param {MfPlot | ConsequentPlot} view */
  bindPointer(view) {
    const c = view.frame.canvas;
    c.addEventListener('pointerdown', (e) => {
      if (this.app.failed) return;
      c.focus({ preventScroll: true });
      try { c.setPointerCapture(e.pointerId); } catch { /* synthetic */ }
      view.down(e);
      if (this.drag) e.preventDefault();
    });
    c.addEventListener('pointermove', (e) => {
      if (this.drag) { e.preventDefault(); view.move(e); } else this.hover(view, e);
    });
    const up = () => {
      if (this.drag) this.app.persistSoon();
      this.drag = null;
    };
    c.addEventListener('pointerup', up);
    c.addEventListener('pointercancel', up);
  }

  /** @param {MfPlot | ConsequentPlot} view @param {PointerEvent} e */
  hover(view, e) {
    if (e.pointerType !== 'mouse') return;
    const frame = view.frame;
    const [sx, sy] = frame.pos(e);
    const hit = view.hit(sx, sy);
    frame.canvas.style.cursor = hit ? 'ew-resize' : 'default';
    if (view === this.mfPlot) frame.canvas.title = hit && 'param' in hit ? `${this.view().fuzzy.sets[hit.index].label}: ${hit.param} = ${shown(hit.e, 4)}` : '';
  }

  /** @param {number} i the set to select */
  select(i) {
    if (i === this.selected) return;
    this.selected = i;
    this.app.invalidate('fuzzy');
  }

  /** Keys on a plot: [ and ] pick the set; on the MF plot left/right move
   *  the selected set and up/down widen or narrow it (about its centre), on
   *  the consequent plot the arrows move its consequent. Shift: ten times.
   * @param {KeyboardEvent} e
   * @param {'mf' | 'cons'} which */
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
    const s = d.fuzzy.sets[i];
    const next = horizontal ? this.app.wasm.shiftSet(s, dir * 0.01 * big) : this.app.wasm.scaleSet(s, 1 + dir * 0.02 * big);
    this.editFuzzy((doc) => { doc.fuzzy.sets[i] = next; });
  }

  // ---- data -------------------------------------------------------------

  /** Asks wasm again for what changed since the document's last version:
   *  the memberships and handle geometry when the sets changed, the curves
   *  when the controller or its limits did. */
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
      const ff = this.firstFrameSim();
      this.geo = d.fuzzy.sets.map((s, k) => (ff ? ff.setHandles(k) : app.wasm.setHandles(s)));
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
   *  as ±π/2 (the core's `universe_tolerance`).
   * @param {number} i */
  outside(i) {
    const g = this.geo[i];
    return !!g && Math.abs(g.center) > HALF_PI + this.app.limits.universe_tolerance;
  }

  /** Brings both tables up to date. An edit committed from a field calls
   *  this at once (`force`), before the next frame's refresh: the set
   *  geometry (the outside-the-universe flag's centres) must be the edited
   *  document's already. */
  syncRows(force = false) {
    this.refreshData();
    const d = this.view();
    const act = this.app.frame.act;
    const full = this.setsTable.sync(d, act, force);
    this.ruleTable.sync(d, act, full, force);
  }

  // ---- hooks and drawing ------------------------------------------------------

  /** Test hooks: what the editor drew last (label boxes in canvas pixels)
   *  and where each handle of a set is on screen. */
  testHooks() {
    const mf = this.mf;
    return {
      mfLabels: this.mfPlot.labels, consLabels: this.consPlot.labels,
      mfSize: { w: mf.w, h: mf.h }, consSize: { w: this.consPlot.frame.w, h: this.consPlot.frame.h },
      surface: this.surfaceMap.hooks(),
      general: this.general.hooks(),
      /** @param {number} i */
      handleClients: (i) => (this.geo[i]?.handles ?? []).map((hd) => {
        // `drawn`: where it is drawn and grabbed (pinned to the edge when off the plot).
        const c = mf.toClient(hd.e, hd.mu);
        const at = this.mfPlot.handleAt(hd);
        return { ...hd, ...c, drawn: { x: c.x - mf.px(hd.e) + at.x, y: c.y }, pinned: at.out !== 0 };
      }),
    };
  }

  /** Test hook: client coordinates of set i's centre handle on the MF plot.
   * @param {number} i */
  centerHandleClient(i) {
    return this.mf.toClient(this.geo[i]?.center ?? 0, 1);
  }

  render() {
    this.refreshData();
    this.mfPlot.draw();
    this.consPlot.draw();
    this.curvePlot.draw();
    this.surfaceMap.draw(this.target);
    this.general.render(this.target);
    this.syncRows();
    this.eq9.draw();
  }
}
