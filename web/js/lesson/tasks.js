// @ts-check
// What a lesson step asks the student to do, and how the page notices that
// they did it. Each kind has: the fields it takes (checked when the lesson is
// loaded, against the scene the step sets up), a `done` test run on every
// refresh against the live page, and `neutral`, which undoes the task's own
// edit on a copy of the document, so that "you changed the scene" means a
// change other than the one the step asked for.

import { getPath, checkSource } from './placeholders.js';
import { ctlName } from '../shared/controllers.js';

/** Task kinds, in the order the docs list them. */
export const TASK_KINDS = ['play', 'move-obstacle', 'edit-set', 'edit-consequent', 'set-field', 'explain', 'run-batch', 'answer', 'none'];

/**
 * A step's task as `checkTask` normalises it: its kind and the fields that
 * kind takes (docs/lesson.md); validate.js adds the prompt's and the done
 * text's parts.
 * @typedef {object} Task
 * @property {string} kind one of TASK_KINDS
 * @property {number | 'end'} [until] play: the time to play to
 * @property {number} [obstacle] move-obstacle: which obstacle
 * @property {number} [distance] move-obstacle: how far, m
 * @property {number} [set] edit-set: which fuzzy set
 * @property {string} [field] edit-set: which of its parameters
 * @property {number} [change] edit-set, edit-consequent, set-field: how much it must change
 * @property {number[]} [consequents] edit-consequent: which consequents
 * @property {'out' | 'in' | 'any'} [direction] edit-consequent: which way
 * @property {string[]} [path] set-field: the scenario path, split at the dots
 * @property {string | number | boolean} [value] set-field: the value to reach; answer: the number that answers
 * @property {string} [source] answer: the live figure that answers
 * @property {number} [tolerance] answer
 * @property {string} [wrong] answer: what a wrong answer is told
 * @property {ControllerKind} [controller] explain: which robot (an entry of
 *   the scene's list, so a kind's name: a named robot is not one)
 * @property {import('./placeholders.js').TextPart[]} [promptParts]
 * @property {import('./placeholders.js').TextPart[]} [doneParts]
 */

/**
 * What `taskDone` reads of the live page.
 * @typedef {object} LiveState
 * @property {Scenario} doc the document now
 * @property {Scenario} setup the step's document
 * @property {number} t the time shown
 * @property {boolean} finished whether the run has ended
 * @property {Scenario['controllers'][number]} explainKind the explained robot's entry
 * @property {number} batchRuns completed batch runs since the step was set up
 * @property {boolean} answered whether the checker accepted an answer since then
 */

/** The longest refusal text of an `answer` task. */
const MAX_WRONG = 600;

/**
 * Reads a typed answer as a number: a decimal point or comma, an optional
 * sign (− too) and exponent, and an optional unit after it ("0.3 rad/s").
 * Returns NaN for anything else.
 * @param {string} text
 */
export function readAnswer(text) {
  const m = String(text).trim().replace(/\u2212/g, '-').match(/^([+-]?(?:\d+(?:[.,]\d*)?|[.,]\d+)(?:e[+-]?\d+)?)\s*(?:rad\/s|rad|m|s)?$/i);
  return m ? Number(m[1].replace(',', '.')) : NaN;
}

/**
 * The checker of an `answer` task: is `text` the answer? `expected` is the
 * number to compare with (the task's `value`, or its `source` read live).
 * Returns {ok, message}: a refusal says why in one line (the lesson's own
 * `wrong` text for a wrong number).
 * @param {Pick<Task, 'tolerance' | 'wrong'>} task an `answer` task (checkTask gives it both)
 * @param {string} text
 * @param {number | undefined} expected
 * @returns {{ok: boolean, message: string}}
 */
export function checkAnswer(task, text, expected) {
  if (!String(text).trim()) return { ok: false, message: 'Type a number first.' };
  const x = readAnswer(text);
  if (!Number.isFinite(x)) return { ok: false, message: `“${String(text).trim()}” is not a number: type one, e.g. 0.25.` };
  if (typeof expected !== 'number' || !Number.isFinite(expected)) return { ok: false, message: 'The answer cannot be checked yet: the figure it is checked against has no value now.' };
  if (Math.abs(x - expected) <= task.tolerance + 1e-12) return { ok: true, message: '' };
  return { ok: false, message: `Not ${String(text).trim()}. ${task.wrong}` };
}

const COMMON = ['kind', 'prompt', 'done'];

/**
 * Validates the kind-specific fields of `task` (a plain object) for the scene
 * `doc`; `at(field)` builds the error path. Returns the normalised task.
 * Throws an Error whose message starts with the field's path.
 * @param {any} task the lesson file's task as parsed from JSON, not checked
 *   yet: what this function checks, field by field
 * @param {Scenario} doc
 * @param {number | null} seekT the time the step seeks to (null: the end)
 * @param {(field: string) => string} at
 * @returns {Task}
 */
export function checkTask(task, doc, seekT, at) {
  /** @param {string} field @param {string} msg */
  const fail = (field, msg) => { throw new Error(`${at(field)}: ${msg}`); };
  /** @param {...string} extra */
  const allowed = (...extra) => {
    for (const k of Object.keys(task)) if (!COMMON.includes(k) && !extra.includes(k)) fail(k, `unknown field for a "${task.kind}" task`);
  };
  /** @param {string} field @param {number} n @param {string} what @returns {number} */
  const index = (field, n, what) => {
    const v = task[field];
    if (!Number.isInteger(v) || v < 0) fail(field, `must be a ${what} index (an integer ≥ 0), got ${JSON.stringify(v)}`);
    if (v >= n) fail(field, `no ${what} ${v} in this step's scene (it has ${n})`);
    return v;
  };
  /** @param {string} field @param {number} [def] @returns {number} */
  const positive = (field, def) => {
    const v = task[field] ?? def;
    if (typeof v !== 'number' || !Number.isFinite(v) || v <= 0) fail(field, `must be a number > 0, got ${JSON.stringify(task[field])}`);
    return v;
  };
  /** @type {Task} */
  const out = { kind: task.kind };
  switch (task.kind) {
    case 'play': {
      allowed('until');
      const u = task.until ?? 'end';
      if (u !== 'end') {
        if (typeof u !== 'number' || !Number.isFinite(u) || u <= 0) fail('until', `must be "end" or a time in seconds > 0, got ${JSON.stringify(task.until)}`);
        if (u > doc.t_max) fail('until', `must be ≤ the scene's t_max (${doc.t_max}), got ${u}`);
        if (seekT !== null && u <= seekT) fail('until', `must be after the time the step seeks to (${seekT} s), got ${u}`);
      }
      if (u === 'end' && seekT === null) fail('until', 'the step already seeks to the end, so there is nothing left to play');
      out.until = u;
      break;
    }
    case 'move-obstacle':
      allowed('obstacle', 'distance');
      out.obstacle = index('obstacle', doc.obstacles.length, 'obstacle');
      out.distance = positive('distance', 0.3);
      break;
    case 'edit-set': {
      allowed('set', 'field', 'change');
      out.set = index('set', doc.fuzzy.sets.length, 'fuzzy set');
      const set = doc.fuzzy.sets[out.set];
      const f = task.field;
      if (typeof f !== 'string' || f === 'label' || f === 'shape' || typeof set[f] !== 'number') {
        const fields = Object.keys(set).filter((k) => typeof set[k] === 'number');
        fail('field', `must name a parameter of set ${out.set} (${fields.join(', ')}), got ${JSON.stringify(f)}`);
      }
      out.field = f;
      out.change = positive('change', 0.05);
      break;
    }
    case 'edit-consequent': {
      allowed('consequents', 'change', 'direction');
      const n = doc.fuzzy.consequents.length;
      const list = task.consequents;
      if (!Array.isArray(list) || !list.length) fail('consequents', `must be a non-empty list of consequent indices, got ${JSON.stringify(list)}`);
      // An entry of the file's list, not checked yet (hence any).
      list.forEach((/** @type {any} */ v, /** @type {number} */ i) => {
        if (!Number.isInteger(v) || v < 0 || v >= n) fail(`consequents[${i}]`, `no consequent ${JSON.stringify(v)} in this step's scene (it has ${n})`);
      });
      out.consequents = [...new Set(list)];
      out.change = positive('change', 0.05);
      const dir = task.direction ?? 'any';
      if (!['out', 'in', 'any'].includes(dir)) fail('direction', `must be "out" (away from 0), "in" or "any", got ${JSON.stringify(dir)}`);
      out.direction = dir;
      break;
    }
    case 'set-field': {
      allowed('path', 'value', 'change');
      if (typeof task.path !== 'string' || !task.path) fail('path', `must be a dotted path into the scenario, e.g. "planner.mode", got ${JSON.stringify(task.path)}`);
      const path = task.path.split('.');
      const cur = getPath(doc, path);
      if (cur === undefined || (cur !== null && typeof cur === 'object')) fail('path', `the scenario has no single value at "${task.path}"`);
      out.path = path;
      if ((task.value === undefined) === (task.change === undefined)) fail('value', 'give exactly one of "value" (the value to reach) and "change" (how much it must change)');
      if (task.value !== undefined) {
        if (typeof task.value !== typeof cur) fail('value', `must be a ${typeof cur} like the scenario's ${task.path}, got ${JSON.stringify(task.value)}`);
        if (task.value === cur) fail('value', `${task.path} is already ${JSON.stringify(cur)} in this step's scene`);
        out.value = task.value;
      } else {
        if (typeof cur !== 'number') fail('change', `${task.path} is not a number`);
        out.change = positive('change');
      }
      break;
    }
    case 'explain':
      allowed('controller');
      // A robot by its name, as setup.explain names it: a named entry's
      // name, or a plain entry's kind (shared/controllers.js, ctlName).
      if (!doc.controllers.map(ctlName).includes(task.controller)) fail('controller', `must be one of this step's robots (${doc.controllers.map(ctlName).join(', ')}), got ${JSON.stringify(task.controller)}`);
      out.controller = task.controller;
      break;
    case 'answer': {
      // A question the student answers with a number, which the checker
      // compares with `value` (a number) or with the live figure `source`
      // names (e.g. "run.mamdani.omega_sign_flips"), to within `tolerance`.
      allowed('value', 'source', 'tolerance', 'wrong');
      if ((task.value === undefined) === (task.source === undefined)) fail('value', 'give exactly one of "value" (the number that answers the question) and "source" (a figure whose live value does)');
      if (task.value !== undefined) {
        if (typeof task.value !== 'number' || !Number.isFinite(task.value)) fail('value', `must be a number, got ${JSON.stringify(task.value)}`);
        out.value = task.value;
      } else {
        if (typeof task.source !== 'string') fail('source', `must be a figure's source, e.g. "run.fuzzy.omega_sign_flips", got ${JSON.stringify(task.source)}`);
        const why = checkSource(task.source, doc);
        if (why) fail('source', why);
        out.source = task.source;
      }
      const tol = task.tolerance ?? 0;
      if (typeof tol !== 'number' || !Number.isFinite(tol) || tol < 0) fail('tolerance', `must be a number ≥ 0, got ${JSON.stringify(task.tolerance)}`);
      out.tolerance = tol;
      if (typeof task.wrong !== 'string' || !task.wrong.trim()) fail('wrong', 'must say, in a sentence, what to look at again when the answer is wrong');
      if (task.wrong.length > MAX_WRONG) fail('wrong', `must be at most ${MAX_WRONG} characters, got ${task.wrong.length}`);
      out.wrong = task.wrong.trim();
      break;
    }
    case 'run-batch':
    case 'none':
      allowed();
      break;
    default:
      fail('kind', `unknown task kind ${JSON.stringify(task.kind)} (one of ${TASK_KINDS.join(', ')})`);
  }
  return out;
}

/**
 * Whether the task is done. `live` = {doc, setup (the step's document),
 * t, finished, explainKind, batchRuns (completed batch runs since the step
 * was set up), answered (the checker accepted an answer since then)}.
 * @param {Task} task
 * @param {LiveState} live
 * @returns {boolean}
 */
export function taskDone(task, live) {
  const { doc, setup } = live;
  switch (task.kind) {
    case 'play':
      return task.until === 'end' ? live.finished : live.t >= task.until - 1e-9 || live.finished;
    case 'move-obstacle': {
      const a = doc.obstacles[task.obstacle], b = setup.obstacles[task.obstacle];
      return !!a && Math.hypot(a.x - b.x, a.y - b.y) >= task.distance;
    }
    case 'edit-set': {
      // checkTask made sure the step's set has a number there.
      const a = doc.fuzzy.sets[task.set]?.[task.field], b = /** @type {number} */ (setup.fuzzy.sets[task.set][task.field]);
      return typeof a === 'number' && Math.abs(a - b) >= task.change - 1e-12;
    }
    case 'edit-consequent':
      return task.consequents.every((i) => {
        const a = doc.fuzzy.consequents[i], b = setup.fuzzy.consequents[i];
        if (typeof a !== 'number') return false;
        const d = task.direction === 'out' ? Math.abs(a) - Math.abs(b) : task.direction === 'in' ? Math.abs(b) - Math.abs(a) : Math.abs(a - b);
        return d >= task.change - 1e-12;
      });
    case 'set-field': {
      // With `change`, checkTask made sure the step's value is a number.
      const a = getPath(doc, task.path), b = /** @type {number} */ (getPath(setup, task.path));
      return task.value !== undefined ? a === task.value : typeof a === 'number' && Math.abs(a - b) >= task.change - 1e-12;
    }
    case 'explain':
      return ctlName(live.explainKind) === task.controller;
    case 'run-batch':
      return live.batchRuns > 0;
    case 'answer':
      return live.answered === true;
    default:
      return false;
  }
}

/** A copy of `doc` with the task's own edit put back to the step's value.
 * @param {Task} task
 * @param {Scenario} doc
 * @param {Scenario} setup
 * @returns {Scenario} */
export function neutral(task, doc, setup) {
  const d = structuredClone(doc);
  /** @param {string[]} path @param {unknown} v */
  const put = (path, v) => {
    /** @type {unknown} */
    let o = d;
    for (const k of path.slice(0, -1)) { if (o === null || typeof o !== 'object') return; o = /** @type {Record<string, unknown>} */ (o)[k]; }
    if (o !== null && typeof o === 'object') /** @type {Record<string, unknown>} */ (o)[path[path.length - 1]] = v;
  };
  switch (task.kind) {
    case 'move-obstacle':
      if (d.obstacles[task.obstacle]) {
        d.obstacles[task.obstacle].x = setup.obstacles[task.obstacle].x;
        d.obstacles[task.obstacle].y = setup.obstacles[task.obstacle].y;
      }
      break;
    case 'edit-set':
      if (d.fuzzy.sets[task.set]) d.fuzzy.sets[task.set][task.field] = setup.fuzzy.sets[task.set][task.field];
      break;
    case 'edit-consequent':
      for (const i of task.consequents) if (i < d.fuzzy.consequents.length) d.fuzzy.consequents[i] = setup.fuzzy.consequents[i];
      break;
    case 'set-field':
      put(task.path, getPath(setup, task.path));
      break;
    default:
      break;
  }
  return d;
}
