// @ts-check
// Live figures in a lesson's text. A step never types a number: it writes a
// placeholder such as `{sign.omega_sign_flips}` or `{plan.e:deg}`, and the
// panel fills it from the running simulation every time the scene changes.
// This module knows the grammar of placeholders, which sources exist (so a
// lesson file naming an unknown one is refused when it is loaded), how to read
// each source from a snapshot of the live state, and how to format it.
//
// Grammar: `{source}` or `{source:format}`; `{{` and `}}` are literal braces.
//   source  t                              time shown, s
//           CTL.METRIC                     robot CTL's metrics now (metrics()); CTL is a kind
//                                          (fuzzy, sign, saturation) or a named robot of the step's scene
//           CTL.STATE                      robot CTL's last command/pose (state())
//           run.CTL.METRIC                 the current scene run from t = 0 to the end (wasm runMetrics)
//           setup.CTL.METRIC               the scene as the step set it up, run to the end
//           plan.FIELD                     the explained robot's planner now (what its next step uses)
//           rules.FIELD                    the fuzzy rule viewer at that plan's e (Eq. 9)
//           scenario.PATH                  a value of the scenario document (e.g. scenario.fuzzy.consequents.4)
//           batch.CTL.FIELD, batch.FIELD   the batch panel's last summary
//   format  0 … 6   fixed decimals          deg, deg0   radians shown in degrees (1 or 0 decimals)
//           pct     a rate as a percentage  yesno       a boolean as yes/no
//           times   a count of events: "once", "twice", "3 times" (so a text
//                   never says "switched sign 1 times")
//   (none)  integers as they are, other numbers to 3 decimals, null as "—".

import { CONTROLLERS } from '../shared/theme.js';
import { ctlName } from '../shared/controllers.js';

/**
 * One robot's metrics, as `Sim.metrics()`, wasm `runMetrics` and a batch
 * episode give them (the core's Metrics; the CLI's `robots`).
 * @typedef {object} RobotMetrics
 * @property {string} controller the robot's controller's name
 * @property {ControllerKind} [kind] given only for a controller written as an object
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
 * One robot in `Sim.state()`: its trace row at the time shown (ω, e and
 * case null once it has stopped) and its status.
 * @typedef {object} RobotState
 * @property {string} controller
 * @property {number} x
 * @property {number} y
 * @property {number} heading
 * @property {number | null} omega
 * @property {number | null} e
 * @property {number | null} case
 * @property {string} status
 */

/**
 * A placeholder of a lesson's text: `{source:format}` as written (`raw`).
 * @typedef {{source: string, format: string, raw: string}} Placeholder
 */

/** A piece of a lesson's text: literal text, or a live figure.
 * @typedef {string | Placeholder} TextPart */

/**
 * What a figure can read (`resolve`): a snapshot of the live state.
 * @typedef {object} Snapshot
 * @property {number} t the time shown
 * @property {Scenario} doc the document shown
 * @property {number} explain the explained robot's index
 * @property {RobotMetrics[]} metrics every robot's metrics now
 * @property {{robots?: RobotState[]} | null} state `Sim.state()`
 * @property {Plan | null} plan the explained robot's plan
 * @property {Activations | null} act the rule viewer at the plan's e
 * @property {RobotMetrics[] | null} run the current scene run to the end
 * @property {RobotMetrics[] | null} setup the step's own scene run to the end
 * @property {{summary: import('../batch/panel.js').BatchSummary, config: import('../batch/panel.js').BatchConfig | null} | null} batch the batch panel's last summary
 */

export const METRIC_FIELDS = ['reached', 'time_to_goal', 'path_length', 'min_clearance', 'collided', 'omega_total_variation', 'omega_sign_flips', 'steps'];
export const STATE_FIELDS = ['x', 'y', 'heading', 'omega', 'e', 'case', 'status'];
export const PLAN_FIELDS = ['case', 'e', 'phi', 'gamma', 'index', 'edges', 'blocked', 'unseen', 'robot'];
export const RULE_FIELDS = ['e', 'omega', 'sum_mu', 'top', 'top_mu', 'firing'];
export const BATCH_CTL_FIELDS = ['episodes', 'reached', 'success_rate', 'collisions', 'timeouts', 'mean_path_length', 'mean_time_to_goal', 'mean_omega_total_variation', 'mean_omega_sign_flips'];
export const BATCH_FIELDS = ['episodes', 'mean_obstacles', 'seed'];
export const FORMATS = ['0', '1', '2', '3', '4', '5', '6', 'deg', 'deg0', 'pct', 'yesno', 'times'];

/** The sources that are not a robot's name. */
const HEADS = ['t', 'run', 'setup', 'plan', 'rules', 'scenario', 'batch'];

/** The names of the robots a scene runs, and the kinds' names beside them:
 *  what CTL may be in its figures. */
/** @param {Scenario} doc */
function robotNames(doc) {
  const own = doc.controllers.map(ctlName);
  const kinds = /** @type {string[]} */ (CONTROLLERS);
  return [...CONTROLLERS, ...own.filter((n) => !kinds.includes(n) && !HEADS.includes(n))];
}

/** A rule's μ at or above this counts as firing (the rule table's highlight). */
export const FIRING_MU = 0.05;

const PLACEHOLDER = /\{\{|\}\}|\{([^{}]*)\}|[{}]/g;

/**
 * Splits a text into literal strings and placeholders
 * `{source, format, raw}`. Throws a message (no field path; the caller adds
 * it) on a malformed placeholder.
 * @param {string} text
 * @returns {TextPart[]}
 */
export function parseText(text) {
  /** @type {TextPart[]} */
  const parts = [];
  let last = 0;
  let lit = '';
  for (const m of text.matchAll(PLACEHOLDER)) {
    lit += text.slice(last, m.index);
    last = m.index + m[0].length;
    if (m[0] === '{{') { lit += '{'; continue; }
    if (m[0] === '}}') { lit += '}'; continue; }
    if (m[1] === undefined) throw new Error(`unmatched "${m[0]}" at character ${m.index + 1} (write {{ or }} for a literal brace)`);
    const body = m[1].trim();
    const colon = body.indexOf(':');
    const source = (colon < 0 ? body : body.slice(0, colon)).trim();
    const format = colon < 0 ? '' : body.slice(colon + 1).trim();
    if (!/^[a-z_][a-z0-9_]*(\.[a-z0-9_]+)*$/.test(source)) throw new Error(`"{${m[1]}}" is not a figure (expected {source} or {source:format}, e.g. {sign.omega_sign_flips})`);
    if (format && !FORMATS.includes(format)) throw new Error(`"{${m[1]}}": unknown format "${format}" (one of ${FORMATS.join(', ')})`);
    if (lit) parts.push(lit);
    lit = '';
    parts.push({ source, format, raw: m[0] });
  }
  lit += text.slice(last);
  if (lit) parts.push(lit);
  return parts;
}

/** Follows a dotted path (array indices as numbers) into a plain object.
 * @param {unknown} obj
 * @param {string[]} path
 * @returns {unknown} whatever is there (undefined if nothing is) */
export function getPath(obj, path) {
  /** @type {unknown} */
  let v = obj;
  for (const key of path) {
    if (v === null || typeof v !== 'object') return undefined;
    if (Array.isArray(v)) {
      if (!/^\d+$/.test(key)) return undefined;
      v = v[Number(key)];
    } else {
      if (!Object.prototype.hasOwnProperty.call(v, key)) return undefined;
      v = /** @type {Record<string, unknown>} */ (v)[key];
    }
  }
  return v;
}

/**
 * Checks a placeholder's source against a step's scene (`doc`, the document
 * the step sets up). Returns null if it is fine, else why not.
 * @param {string} source
 * @param {Scenario} doc
 * @returns {string | null}
 */
export function checkSource(source, doc) {
  const p = source.split('.');
  const names = robotNames(doc);
  const running = doc.controllers.map(ctlName);
  /** @param {string} c */
  const ctlOk = (c) => {
    if (!names.includes(c)) return `"${c}" is not a controller (${names.join(', ')})`;
    if (!running.includes(c)) return `the ${c} robot does not run in this step (controllers: ${running.join(', ')})`;
    return null;
  };
  /** @param {string} name @param {string[]} list @param {string} what */
  const field = (name, list, what) => (list.includes(name) ? null : `"${name}" is not ${what} (${list.join(', ')})`);
  switch (p[0]) {
    case 't':
      return p.length === 1 ? null : 'use {t} for the time shown';
    case 'run':
    case 'setup':
      if (p.length !== 3) return `expected {${p[0]}.CONTROLLER.METRIC}`;
      return ctlOk(p[1]) ?? field(p[2], METRIC_FIELDS, 'a metric');
    case 'plan':
      return p.length === 2 ? field(p[1], PLAN_FIELDS, 'a planner field') : 'expected {plan.FIELD}';
    case 'rules':
      if (p.length !== 2) return 'expected {rules.FIELD}';
      if (!doc.controllers.length) return 'no robot runs';
      return field(p[1], RULE_FIELDS, 'a rule-viewer field');
    case 'scenario': {
      const v = getPath(doc, p.slice(1));
      if (v === undefined) return `the scenario has no value at "${p.slice(1).join('.')}"`;
      if (v !== null && typeof v === 'object') return `"${p.slice(1).join('.')}" is not a single value`;
      return null;
    }
    case 'batch':
      if (p.length === 2) return field(p[1], BATCH_FIELDS, 'a batch field');
      if (p.length === 3) return ctlOk(p[1]) ?? field(p[2], BATCH_CTL_FIELDS, 'a batch controller field');
      return 'expected {batch.FIELD} or {batch.CONTROLLER.FIELD}';
    default:
      if (names.includes(p[0])) {
        if (p.length !== 2) return `expected {${p[0]}.METRIC}`;
        if (!METRIC_FIELDS.includes(p[1]) && !STATE_FIELDS.includes(p[1])) {
          return `"${p[1]}" is not a metric or state field (${[...METRIC_FIELDS, ...STATE_FIELDS].join(', ')})`;
        }
        return ctlOk(p[0]);
      }
      return `unknown source "${p[0]}" (t, ${names.join(', ')}, run, setup, plan, rules, scenario, batch)`;
  }
}

/** Whether a source is read from the run so far (and so goes stale when the
 *  scene is edited after the run began).
 * @param {string} source */
export function isRunSource(source) {
  return !HEADS.includes(source.split('.')[0]);
}

/**
 * Reads a source from a snapshot of the live state:
 * `{t, doc, metrics, state, plan, act, run, setup, batch}` where `run` and
 * `setup` are metrics arrays of whole runs and `batch` is {summary, config}.
 * Returns the raw value, or undefined when the source has no value now
 * (e.g. before the batch has run).
 * @param {string} source
 * @param {Snapshot} snap
 * @returns {unknown}
 */
export function resolve(source, snap) {
  const p = source.split('.');
  // The rows are read by a field name the lesson chose (checked by checkSource).
  /** @param {{controller: string}[] | null | undefined} rows @param {string} c
   *  @returns {Record<string, unknown> | undefined} */
  const byCtl = (rows, c) => rows?.find((r) => r.controller === c);
  switch (p[0]) {
    case 't':
      return snap.t;
    case 'run':
    case 'setup':
      return byCtl(snap[p[0]], p[1])?.[p[2]];
    case 'plan': {
      const plan = snap.plan;
      if (!plan) return undefined;
      switch (p[1]) {
        case 'edges': return plan.theta.length;
        case 'blocked': return plan.blocked.length;
        case 'unseen': return plan.unseen ? plan.unseen.length : 0;
        case 'robot': {
          const c = snap.doc.controllers[snap.explain];
          return c === undefined ? undefined : ctlName(c);
        }
        default: return /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (plan))[p[1]];
      }
    }
    case 'rules': {
      const act = snap.act;
      if (!act) return undefined;
      if (p[1] === 'firing') return act.mu.filter((m) => m >= FIRING_MU).length;
      if (p[1] === 'top' || p[1] === 'top_mu') {
        let best = 0;
        act.mu.forEach((m, i) => { if (m > act.mu[best]) best = i; });
        if (p[1] === 'top_mu') return act.mu[best];
        return snap.doc.fuzzy.sets[best]?.label ?? String(best);
      }
      return /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (act))[p[1]];
    }
    case 'scenario':
      return getPath(snap.doc, p.slice(1));
    case 'batch': {
      const s = snap.batch?.summary;
      if (!s) return undefined;
      if (p.length === 2) return p[1] === 'seed' ? snap.batch.config?.seed : /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (s))[p[1]];
      return byCtl(s.controllers, p[1])?.[p[2]];
    }
    default: {
      if (METRIC_FIELDS.includes(p[1])) return byCtl(snap.metrics, p[0])?.[p[1]];
      const r = snap.state?.robots?.find((x) => x.controller === p[0]);
      return /** @type {Record<string, unknown> | undefined} */ (r)?.[p[1]];
    }
  }
}

/** Formats a raw value for the text (see the module comment).
 * @param {unknown} v
 * @param {string} format */
export function formatValue(v, format) {
  if (v === undefined) return '…';
  if (v === null) return '—';
  if (typeof v === 'boolean') return format === 'yesno' || !format ? (v ? 'yes' : 'no') : String(v);
  if (typeof v === 'string') return v;
  if (typeof v !== 'number') return String(v);
  if (!Number.isFinite(v)) return String(v);
  /** @param {string} s */
  const minus = (s) => s.replace(/^-/, '−');
  switch (format) {
    case 'deg': return minus(((v * 180) / Math.PI).toFixed(1)) + '°';
    case 'deg0': return minus(((v * 180) / Math.PI).toFixed(0)) + '°';
    case 'pct': return minus((v * 100).toFixed(1)) + '%';
    case 'yesno': return v ? 'yes' : 'no';
    case 'times': return v === 1 ? 'once' : v === 2 ? 'twice' : `${minus(String(v))} times`;
    case '': return minus(Number.isInteger(v) ? String(v) : String(Number(v.toFixed(3))));
    default: return minus(v.toFixed(Number(format)));
  }
}
