// @ts-check
// The HTML panels around the canvases: planner/robot/controller fields, the
// robot legend, the selection inspector, the planner's explanation in words,
// warnings and the metrics table. Every input is clamped to the validator's
// limits (wasm `limits()`) before it reaches the document, so the UI's own
// controls cannot produce an invalid scenario.

import { ctlKind, ctlName, hasNamed } from '../shared/controllers.js';
import { h, installScrollHints } from '../shared/dom.js';
import { DEG, fmt, fmtDeg, fmtFixed } from '../shared/number-format.js';
import { COLORS } from '../shared/theme.js';
import { clamp, fieldName, clampNote, installDecimalComma, installGridStepping, gridCeil } from '../shared/number-fields.js';
import { fieldNote } from '../shared/field-note.js';
import { ControllerList } from './controller-list.js';

/** @typedef {import('../app.js').Frame} Frame */

/**
 * One robot's row of wasm `Sim.metrics()` (crates/fuzzynav/src/metrics.rs
 * `Metrics`, as serde writes it).
 * @typedef {object} RobotMetrics
 * @property {string} controller the controller's name (a kind's name in a version-1 or -2 document)
 * @property {ControllerKind} [kind] given only where the controller is written as an object
 * @property {boolean} reached
 * @property {number | null} time_to_goal
 * @property {number} path_length
 * @property {number | null} min_clearance null when there are no obstacles
 * @property {boolean} collided
 * @property {number} omega_total_variation
 * @property {number} omega_sign_flips
 * @property {number} steps
 */

/**
 * How a number input is bound to a document field (bindNumber).
 * @typedef {object} NumberBinding
 * @property {(doc: Scenario) => number} get the value to display
 * @property {(doc: Scenario, v: number) => void} set writes the clamped value
 * @property {number | (() => number)} min
 * @property {number | (() => number)} max
 * @property {boolean} [resets] the field resets the run (so it applies on commit)
 * @property {boolean} [commit] apply on Enter/blur only
 * @property {((v: number) => string | null) | null} [check] a reason to refuse v, or null
 */

/** Gives the `selector` part of each robot's element (`els[i]` is robot i)
 *  the renderer's colour of that robot as its `prop`, so a second fuzzy
 *  controller is not shown in the first one's colour; set through the CSSOM,
 *  which the page's content security policy allows.
 * @param {App} app
 * @param {Element[]} els
 * @param {string} selector
 * @param {'background' | 'borderTopColor'} prop */
function paintRobots(app, els, selector, prop) {
  const styles = app.robotStyles();
  els.forEach((el, i) => {
    const part = /** @type {HTMLElement | null} */ (el.querySelector(selector));
    if (part && styles[i]) part.style[prop] = styles[i].color;
  });
}

/** Binds a number input to a document field. `get(doc)` → display value;
 *  `set(doc, v)` writes the clamped value. `commit`: apply on Enter/blur
 *  only, not on each keystroke. `check(v)`: a reason to refuse v, or null.
 *  A committed value outside [min, max] is clamped and says so.
 * @param {App} app
 * @param {string} id the input's id
 * @param {NumberBinding} binding
 * @returns {(force?: boolean) => void} puts the document's value in the field
 */
function bindNumber(app, id, { get, set, min, max, resets = false, commit = resets, check = null }) {
  const input = /** @type {HTMLInputElement} */ (document.getElementById(id));
  const lo = typeof min === 'function' ? min : () => min;
  const hi = typeof max === 'function' ? max : () => max;
  // The `min` attribute is also the origin of the browser's step grid, so it
  // is the validator's minimum rounded up to a multiple of the step: then a
  // round value is valid and the spinners and ↑/↓ go 300 → 310 and
  // 0.3 → 0.35, not 300.1 and 0.301. A smaller value that the validator
  // allows can still be typed; the page clamps to the validator's limits.
  const step = Number(input.step) || 1;
  const minAttr = () => String(gridCeil(lo(), step));
  input.min = minAttr();
  input.max = String(hi());
  /** @param {boolean} final the field committed its value (change), not a keystroke */
  const apply = (final) => {
    const v = input.valueAsNumber;
    if (!Number.isFinite(v)) { if (final) sync(true); return; }
    const c = clamp(v, lo(), hi());
    const refused = final && check ? check(c) : null;
    // Said next to the field, where the user is looking (field-note.js).
    if (refused) {
      sync(true);
      fieldNote(input, `${fieldName(input)} not changed: ${refused}`, { invalid: true });
      return;
    }
    const ok = app.edit((d) => set(d, c), { field: input });
    if (final) {
      sync(true);
      if (ok && c !== v) fieldNote(input, `${fieldName(input)} clamped: ${clampNote(v, c, lo(), hi())}`);
    }
  };
  // Fields that reset the run, or end it (t_max), apply on commit
  // (Enter/blur), not on each keystroke: typing "120" must not pass through 1.
  if (!commit) input.addEventListener('input', () => apply(false));
  input.addEventListener('change', () => apply(true));
  const sync = (force = false) => {
    if (document.activeElement === input && !force) return;
    input.min = minAttr();
    input.max = String(hi());
    const value = fmt(get(app.doc), 6);
    if (input.value !== value) input.value = value;
  };
  return sync;
}

export class Panels {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    installDecimalComma(app);
    installGridStepping();
    installScrollHints();
    const L = app.limits;
    /** What puts the document's values in the panel's fields, after each change.
     * @type {(() => void)[]} */
    const syncs = [];
    this.syncs = syncs;
    syncs.push(bindNumber(app, 'in-disc', {
      get: (d) => d.planner.disc_radius, set: (d, v) => { d.planner.disc_radius = v; }, min: 0.05, max: L.max_disc_radius,
    }));
    syncs.push(bindNumber(app, 'in-margin', {
      get: (d) => d.planner.safety_margin, set: (d, v) => { d.planner.safety_margin = v; }, min: 0, max: 100,
    }));
    syncs.push(bindNumber(app, 'in-speed', {
      get: (d) => d.robot.speed, set: (d, v) => { d.robot.speed = v; }, min: 0, max: L.max_speed,
    }));
    syncs.push(bindNumber(app, 'in-omega', {
      get: (d) => d.robot.omega_max, set: (d, v) => { d.robot.omega_max = v; }, min: 0.001, max: L.max_omega,
    }));
    syncs.push(bindNumber(app, 'in-robot-radius', {
      get: (d) => d.robot.radius, set: (d, v) => { d.robot.radius = v; }, min: 0, max: 100,
    }));
    syncs.push(bindNumber(app, 'in-dt', {
      get: (d) => d.dt,
      set: (d, v) => { d.dt = v; d.t_max = Math.min(d.t_max, v * L.max_steps); },
      min: 0.001, max: L.max_dt, resets: true,
    }));
    syncs.push(bindNumber(app, 'in-tmax', {
      get: (d) => d.t_max, set: (d, v) => { d.t_max = v; },
      min: 0.1, max: () => Math.min(L.max_t_max, app.doc.dt * L.max_steps),
      commit: true,
      // A t_max below "now" would end the run on the spot: refused, with a
      // note saying what to choose instead.
      check: (v) => {
        const t = app.sim.time();
        return v < t ? `t_max = ${fmt(v, 4)} s is below the current time t = ${fmtFixed(t, 1)} s and would end the run at once. Choose at least ${fmtFixed(Math.ceil(t * 10) / 10, 1)} s, or Reset to t = 0 first.` : null;
      },
    }));
    const boundary = document.getElementById('in-boundary');
    boundary.title = 'The top-level boundary layer: what "saturation" runs, and every saturation controller without a boundary of its own (set in its row below)';
    syncs.push(bindNumber(app, 'in-boundary', {
      get: (d) => d.saturation.boundary * DEG, set: (d, v) => { d.saturation.boundary = v / DEG; },
      min: 0.5, max: L.max_boundary * DEG,
    }));
    const mode = /** @type {HTMLSelectElement} */ (document.getElementById('in-mode'));
    mode.addEventListener('change', () => app.edit((d) => { d.planner.mode = /** @type {'paper' | 'extent'} */ (mode.value); }));
    syncs.push(() => { mode.value = app.doc.planner.mode; });

    // The on/off boxes, one per kind the core knows (limits().controller_kinds),
    // so a new kind gets its box without an edit here or in index.html.
    const kinds = app.limits.controller_kinds;
    document.getElementById('ctl-kind-boxes').replaceChildren(...kinds.map((kind) => h('label', { class: `check ctl-${kind}` },
      h('input', { id: `chk-${kind}`, type: 'checkbox' }), ` ${kind}`)));
    for (const kind of kinds) {
      const box = /** @type {HTMLInputElement} */ (document.getElementById(`chk-${kind}`));
      box.addEventListener('change', () => {
        // A list of named controllers (spec §12) is not the boxes' to edit:
        // they would replace its entries with kind names.
        if (hasNamed(app.doc.controllers)) { box.checked = app.doc.controllers.some((c) => ctlKind(c) === kind); return; }
        app.edit((d) => {
          const on = new Set(d.controllers);
          if (box.checked) on.add(kind); else on.delete(kind);
          // Keep the canonical order, and never an empty list (the validator refuses it).
          const list = kinds.filter((k) => on.has(k));
          if (list.length) d.controllers = list;
        });
      });
      syncs.push(() => {
        const list = app.doc.controllers;
        const named = hasNamed(list);
        const on = list.some((c) => ctlKind(c) === kind);
        box.checked = on;
        // The last controller cannot be switched off; named controllers are
        // the document's own (the boxes show which kinds run).
        box.disabled = named || (on && list.length === 1);
        box.title = named ? 'This document names its controllers (schema version 3): add, rename and remove them in the list below' : '';
      });
    }
    // The list of robots (spec §12): add, duplicate, rename, remove.
    this.controllerList = new ControllerList(app);
    syncs.push(() => this.controllerList.sync());

    const name = /** @type {HTMLInputElement} */ (document.getElementById('scenario-name'));
    name.maxLength = L.max_name_chars;
    name.addEventListener('input', () => {
      const text = name.value.slice(0, L.max_name_chars);
      app.edit((d) => { d.name = text; });
    });
    syncs.push(() => { if (document.activeElement !== name && name.value !== app.doc.name) name.value = app.doc.name; });

    this.legend = document.getElementById('legend');
    this.legendKey = '';
    this.inspector = document.getElementById('inspector');
    this.inspectorKey = '';
    this.explain = document.getElementById('explain');
    this.warnings = document.getElementById('warnings');
    this.metricsBody = document.querySelector('#metrics tbody');
    this.plotLegend = document.getElementById('plot-legend');
  }

  /** After a document change: fields, legend, inspector, warnings. */
  syncDoc() {
    for (const s of this.syncs) s();
    this.buildLegend();
    this.syncInspector(true);
    this.showWarnings();
  }

  buildLegend() {
    const app = this.app;
    const key = JSON.stringify(app.doc.controllers) + '|' + app.explain;
    if (key === this.legendKey) return;
    this.legendKey = key;
    const chips = app.doc.controllers.map((c, i) => {
      const kind = ctlKind(c);
      const name = ctlName(c);
      const input = h('input', { type: 'radio', name: 'explain-robot', value: String(i), 'aria-label': `explain the ${name} robot` });
      input.checked = i === app.explain;
      input.addEventListener('change', () => { if (input.checked) app.setExplain(i); });
      return h('label', { class: `chip chip-${kind}` },
        input, h('span', { class: 'dot' }), h('span', { class: 'chip-name', text: name }), h('span', { class: 'chip-status', 'data-robot': String(i) }));
    });
    this.legend.replaceChildren(h('span', { class: 'legend-title', text: 'Explain:' }), ...chips);
    const keys = app.doc.controllers.map((c) => h('span', { class: `key key-${ctlKind(c)}` }, h('span', { class: 'key-line' }), ctlName(c)));
    this.plotLegend.replaceChildren(...keys, h('span', { class: 'key key-obstacle' }, h('span', { class: 'key-line' }), 'obstacles'));
    paintRobots(app, chips, '.dot', 'background');
    paintRobots(app, keys, '.key-line', 'borderTopColor');
  }

  /** Live text of the legend chips (status per robot).
   * @param {Frame} fd
   * @param {RobotMetrics[]} metrics
   */
  syncLegendStatus(fd, metrics) {
    for (const el of /** @type {NodeListOf<HTMLElement>} */ (this.legend.querySelectorAll('.chip-status'))) {
      const i = Number(el.dataset.robot);
      const status = fd.poses[4 * i + 3];
      const m = metrics?.[i];
      // A robot that touched an obstacle did not succeed, even if it arrived.
      const hit = m?.collided ? ' ✗ collided' : '';
      const text = status === 1 ? (hit ? `${hit}, arrived ${fmtFixed(m?.time_to_goal, 1)} s` : ` ✓ ${fmtFixed(m?.time_to_goal, 1)} s`)
        : status === 2 ? `${hit ? `${hit},` : ''} timed out` : hit;
      if (el.textContent !== text) el.textContent = text;
    }
  }

  showWarnings() {
    const list = this.app.warningsList;
    if (!list.length) { this.warnings.replaceChildren(); this.warnings.hidden = true; return; }
    this.warnings.hidden = false;
    this.warnings.replaceChildren(
      h('strong', { text: 'Warning' }),
      h('ul', {}, ...list.map((w) => h('li', { text: w }))),
    );
  }

  /** The selection inspector: numeric fields for the selected item. */
  syncInspector(force = false) {
    const app = this.app;
    const sel = app.selection;
    const d = app.doc;
    const L = app.limits;
    const key = sel ? `${sel.kind}:${sel.index ?? ''}:${d.obstacles.length}` : 'none';
    if (key !== this.inspectorKey) {
      this.inspectorKey = key;
      /** The inspector's inputs and what each shows. @type {{input: HTMLInputElement, get: (doc: Scenario) => number}[]} */
      this.fields = [];
      /**
       * A number field of the inspector.
       * @param {string} label
       * @param {(doc: Scenario) => number} get the value to display
       * @param {(doc: Scenario, v: number) => void} set writes the clamped value
       * @param {{min?: number, max?: number, step?: string}} [range]
       * @returns {HTMLLabelElement}
       */
      const field = (label, get, set, { min = -L.max_coord, max = L.max_coord, step = '0.05' } = {}) => {
        // The min attribute on the step grid, as in bindNumber (the browser's step base).
        const input = h('input', { type: 'number', step, min: String(gridCeil(min, Number(step))), max: String(max) });
        /** @param {boolean} final */
        const apply = (final) => {
          const v = input.valueAsNumber;
          const ok = Number.isFinite(v) && app.edit((doc) => set(doc, clamp(v, min, max)), { field: input });
          if (final) {
            input.value = fmt(get(app.doc), 5);
            if (ok && clamp(v, min, max) !== v) fieldNote(input, `${label} clamped: ${clampNote(v, clamp(v, min, max), min, max)}`);
          }
        };
        input.addEventListener('input', () => apply(false));
        input.addEventListener('change', () => apply(true));
        this.fields.push({ input, get });
        return h('label', { class: 'field' }, h('span', { text: label }), input);
      };
      let body;
      if (!sel) {
        body = [h('p', { class: 'muted', text: 'Click an obstacle, the start or the goal to edit it here. Drag the round handle at the start to turn its heading; on a selected obstacle, the square handle sets the radius and the round one the velocity.' })];
      } else if (sel.kind === 'obstacle') {
        const i = sel.index;
        body = [
          h('h3', { text: `Obstacle ${i}` }),
          h('div', { class: 'form-grid tight' },
            field('x now [m]', () => app.frame.obs[2 * i], (doc, v) => app.edits.placeObstacle(doc, i, v, app.frame.obs[2 * i + 1])),
            field('y now [m]', () => app.frame.obs[2 * i + 1], (doc, v) => app.edits.placeObstacle(doc, i, app.frame.obs[2 * i], v)),
            field('radius [m]', () => app.doc.obstacles[i].radius, (doc, v) => { doc.obstacles[i].radius = v; }, { min: 0.05, max: 100 }),
            field('speed [m/s]', () => app.doc.obstacles[i].speed, (doc, v) => app.edits.reVelocity(doc, i, doc.obstacles[i].heading, v), { min: 0, max: L.max_obstacle_speed, step: '0.01' }),
            field('heading [°]', () => app.doc.obstacles[i].heading * DEG, (doc, v) => app.edits.reVelocity(doc, i, v / DEG, doc.obstacles[i].speed), { min: -360, max: 360, step: '5' }),
          ),
          h('button', { type: 'button', text: 'Delete obstacle', onclick: () => app.edits.deleteSelected() }),
        ];
      } else if (sel.kind === 'start') {
        body = [
          h('h3', { text: 'Start pose (changing it resets)' }),
          h('div', { class: 'form-grid tight' },
            field('x [m]', () => app.doc.start.x, (doc, v) => { doc.start.x = v; }),
            field('y [m]', () => app.doc.start.y, (doc, v) => { doc.start.y = v; }),
            field('heading [°]', () => app.doc.start.heading * DEG, (doc, v) => { doc.start.heading = v / DEG; }, { min: -360, max: 360, step: '5' }),
          ),
        ];
      } else {
        body = [
          h('h3', { text: 'Goal' }),
          h('div', { class: 'form-grid tight' },
            field('x [m]', () => app.doc.goal.x, (doc, v) => { doc.goal.x = v; }),
            field('y [m]', () => app.doc.goal.y, (doc, v) => { doc.goal.y = v; }),
            field('tolerance [m]', () => app.doc.goal_tolerance, (doc, v) => { doc.goal_tolerance = v; }, { min: 0.01, max: 100, step: '0.05' }),
          ),
        ];
      }
      this.inspector.replaceChildren(...body);
      force = true;
    }
    const active = document.activeElement;
    for (const { input, get } of this.fields) {
      if (input === active) continue;
      const v = fmt(get(app.doc), 4);
      if (force || input.value !== v) input.value = v;
    }
    /** @type {HTMLButtonElement} */ (document.getElementById('btn-delete')).disabled = !(sel && sel.kind === 'obstacle');
  }

  /** The planner's decision in words, for the explained robot.
   * @param {Frame} fd
   */
  syncExplain(fd) {
    const app = this.app;
    const plan = fd.plan;
    const d = app.doc;
    const entry = d.controllers[app.explain];
    const kind = entry === undefined ? undefined : ctlKind(entry);
    if (!plan) { this.explain.replaceChildren(); return; }
    /** @param {number | null} v radians */
    const deg = (v) => fmtDeg(v);
    const th = plan.theta.map((v, k) => `θ${k + 1} = ${deg(v)}`).join(', ');
    /** @type {HTMLElement[]} */
    const lines = [h('h3', {}, h('span', { class: `dot dot-${kind}` }), `Why the ${entry === undefined ? kind : ctlName(entry)} robot turns`)];
    const I = plan.index;
    const n2 = plan.theta.length;
    let why;
    switch (plan.case) {
      case 0:
        why = plan.unseen.length
          ? `Case 0: no blocked interval, although ${unseenWhy(plan, d.planner.mode)}. So e is the bearing of the goal (Eq. 3 with atan2).`
          : 'Case 0: the sensing disc C meets no (inflated) obstacle, so e is the bearing of the goal (Eq. 3 with atan2).';
        break;
      case 1:
        why = `Case 1: the nearest edge to the heading is θ${I}, odd and the first one, so φ = −π/2 (S1 = α − π/2): the free side is to the right of everything sensed.`;
        break;
      case 2:
        why = `Case 2: the nearest edge is θ${I}, odd but not the first, so φ = θ${I - 1} (S2): aim into the gap between the previous obstacle and this one.`;
        break;
      case 3:
        why = `Case 3: the nearest edge is θ${I}, even and the last (${n2}), so φ = +π/2 (S3 = α + π/2): the free side is to the left.`;
        break;
      default:
        why = `Case 4: the nearest edge is θ${I}, even but not the last, so φ = θ${I + 1} (S4): aim into the gap to the next obstacle.`;
    }
    lines.push(h('p', { text: why }));
    const rows = [
      ['blocked intervals', plan.blocked.length ? plan.blocked.map((b) => `#${b.obstacle}: [${deg(b.lo)}, ${deg(b.hi)}]`).join('; ') : 'none'],
      ['θ_T (merged edges)', th || 'empty'],
    ];
    if (plan.case !== 0) rows.push(['φ', deg(plan.phi)], ['e = (θ_I + φ)/2', `${deg(plan.e)} (${fmt(plan.e, 4)} rad)`]);
    else rows.push(['e (goal bearing)', `${deg(plan.e)} (${fmt(plan.e, 4)} rad)`]);
    rows.push(['γ = α + e', deg(plan.gamma)]);
    if (plan.unseen.length) rows.push(['not seen', `obstacle ${plan.unseen.map((i) => `#${i}`).join(', ')} overlaps C but gives no interval`]);
    lines.push(h('dl', { class: 'kv' }, ...rows.flatMap(([k, v]) => [h('dt', { text: k }), h('dd', { text: v })])));
    this.explain.replaceChildren(...lines);
  }

  /** The metrics table, one row per robot.
   * @param {RobotMetrics[]} metrics
   * @param {Frame} fd
   */
  syncMetrics(metrics, fd) {
    const app = this.app;
    const statusText = ['running', 'arrived', 'timed out'];
    const rows = metrics.map((m, i) => {
      const status = statusText[fd.poses[4 * i + 3]] ?? '';
      return h('tr', { class: m.collided ? 'collided' : '' },
        h('th', { scope: 'row' }, h('span', { class: `dot dot-${m.kind ?? m.controller}` }), m.controller),
        h('td', { text: status }),
        h('td', { text: fmtFixed(m.path_length, 2) }),
        h('td', { text: m.time_to_goal === null ? '—' : fmtFixed(m.time_to_goal, 1) }),
        h('td', { text: m.min_clearance === null ? '—' : fmtFixed(m.min_clearance, 3) }),
        h('td', { class: m.collided ? 'bad' : 'good', text: m.collided ? 'yes' : 'no' }),
        h('td', { text: fmtFixed(m.omega_total_variation, 2) }),
        h('td', { text: String(m.omega_sign_flips) }),
      );
    });
    this.metricsBody.replaceChildren(...rows);
    paintRobots(app, rows, '.dot', 'background');
  }
}

/** Why each unseen obstacle gives no interval, in words (the core says
 *  which way it overlaps C: Sim.planNow's unseen_why).
 * @param {Plan} plan
 * @param {Scenario['planner']['mode']} mode
 * @returns {string}
 */
function unseenWhy(plan, mode) {
  /** Each reason, and the obstacles ('#2') it is the reason for. @type {Map<string, string[]>} */
  const groups = new Map();
  plan.unseen.forEach((i, k) => {
    const why = plan.unseen_why?.[k] ?? 'overlaps';
    if (!groups.has(why)) groups.set(why, []);
    groups.get(why).push(`#${i}`);
  });
  const parts = [];
  for (const [why, list] of groups) {
    const subject = `${list.length > 1 ? 'obstacles' : 'obstacle'} ${list.join(', ')}`;
    const verb = list.length > 1 ? 'lie' : 'lies';
    if (why === 'inside_c') {
      parts.push(mode === 'paper'
        ? `${subject} ${verb} wholly inside C, where the paper's Eq. 5 (C's boundary points only) cannot see it: the blind spot (extent mode sees it)`
        : `${subject} ${verb} wholly inside C`);
    } else if (why === 'contains_c') {
      parts.push(`${subject} ${list.length > 1 ? 'contain' : 'contains'} all of C, the robot included (inflated radius): C's boundary never crosses ${list.length > 1 ? 'their' : 'its'} edge, so there is no edge to steer by — the robot is inside an obstacle`);
    } else if (why === 'contains_robot') {
      parts.push(`the robot is inside the inflated radius of ${subject}, which gives no interval`);
    } else {
      parts.push(`${subject} ${list.length > 1 ? 'overlap' : 'overlaps'} C`);
    }
  }
  return parts.join('; ');
}

export { COLORS };
