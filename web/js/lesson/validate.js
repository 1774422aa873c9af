// @ts-check
// Reading a lesson file (docs/lesson.md): JSON text or an object → a checked,
// normalised lesson whose every step carries the scene it sets up, already
// through the core's validator. Every error is one line that starts with the
// field's path, e.g. `steps[2].setup.preset: unknown preset "x"`.
//
// The checks need the page only through `env`: `presets` (names), `preset(name)`
// and `validate(doc)` (the wasm functions of the same names), so this module
// has no other dependency.

import { CONTROLLERS } from '../shared/theme.js';
import { ctlName, ctlKind } from '../shared/controllers.js';
import { parseText, checkSource } from './placeholders.js';
import { checkTask } from './tasks.js';

/**
 * What a lesson is checked with: the module's preset names, a preset by
 * name, and the scenario validator (the wasm functions of those names).
 * @typedef {object} LessonEnv
 * @property {string[]} presets
 * @property {(name: string) => Scenario} preset
 * @property {(doc: unknown) => Scenario} validate
 */

/**
 * A step's setup, checked and normalised (docs/lesson.md, "setup").
 * @typedef {object} LessonSetup
 * @property {string | null} preset the preset it starts from, if any
 * @property {Scenario} doc the scene, through the validator
 * @property {string} explain the robot explained
 * @property {string | null} editor the fuzzy robot the fuzzy editor shows
 * @property {number | 'end'} seek the time shown, s
 * @property {string[]} highlight the panels outlined (HIGHLIGHTS)
 * @property {'fit' | {x: number, y: number, span: number}} view
 * @property {number | null} speed one of SPEEDS, or null: left as it is
 * @property {boolean} overlay
 */

/**
 * A checked step: its text's parts, its setup and its task.
 * @typedef {object} LessonStep
 * @property {string} id its own id, or `step-N` / `optional-N`
 * @property {string} title
 * @property {string} text
 * @property {import('./placeholders.js').TextPart[]} parts
 * @property {LessonSetup} setup
 * @property {import('./tasks.js').Task} task
 */

/** An optional step: a step, and the index of the main step it follows.
 * @typedef {LessonStep & {after: number}} OptionalStep */

/**
 * A checked lesson (what `parseLesson` returns).
 * @typedef {object} Lesson
 * @property {string} title
 * @property {string | null} description
 * @property {LessonStep[]} steps
 * @property {OptionalStep[]} optional
 */

export const LESSON_FORMAT = 'fuzzynav-lesson';
export const LESSON_VERSION = 1;
export const MAX_STEPS = 40;
export const MAX_LESSON_BYTES = 512 * 1024;

/** Panels a step may highlight (their elements are looked up in panel.js). */
export const HIGHLIGHTS = [
  'scene', 'legend', 'explain', 'transport', 'timeline', 'metrics', 'warnings',
  'omega-plot', 'x-plot', 'y-plot', 'e-plot',
  'planner', 'controllers', 'fuzzy', 'memberships', 'consequents', 'eq9', 'rules', 'curve',
  'surface', 'batch', 'tune',
];

/** The page's speed choices (the transport's select). */
export const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];

const TOP = ['format', 'version', 'title', 'description', 'steps', 'optional'];
/** Fields only a scenario document has (spec §6): a scenario given as a lesson is recognised by them. */
const SCENARIO_FIELDS = ['start', 'goal', 'obstacles', 'robot', 'planner', 'dt', 't_max', 'controllers', 'fuzzy'];
const STEP = ['id', 'title', 'text', 'setup', 'task'];
/** An optional step has a step's fields and names the step it branches from. */
const OPTIONAL_STEP = [...STEP, 'after'];
const SETUP = ['preset', 'scenario', 'patch', 'controllers', 'explain', 'editor', 'seek', 'highlight', 'view', 'speed', 'overlay'];

class LessonError extends Error {}

/** @param {string} path @param {string} msg @returns {never} */
function fail(path, msg) {
  throw new LessonError(`${path}: ${msg}`);
}

/** @param {unknown} v */
const isObj = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

/** @param {object} obj @param {string[]} allowed @param {string} path */
function only(obj, allowed, path) {
  for (const k of Object.keys(obj)) if (!allowed.includes(k)) fail(`${path}.${k}`.replace(/^\./, ''), `unknown field (allowed: ${allowed.join(', ')})`);
}

/** `v`, checked to be a non-empty string of at most `max` characters
 *  (undefined, when it is not required and absent).
 * @param {unknown} v a field of the lesson file, not checked yet
 * @param {string} path
 * @param {{max?: number, required?: boolean}} [options]
 * @returns {string | undefined} */
function str(v, path, { max = 4000, required = true } = {}) {
  if (v === undefined && !required) return undefined;
  if (typeof v !== 'string') fail(path, `must be a string, got ${v === undefined ? 'nothing' : JSON.stringify(v)}`);
  if (!v.trim()) fail(path, 'must not be empty');
  if (v.length > max) fail(path, `must be at most ${max} characters, got ${v.length}`);
  return v;
}

/** Objects merge key by key; anything else (arrays included) replaces.
 * @param {unknown} base
 * @param {unknown} patch
 * @returns {unknown} the merge, not validated */
export function deepMerge(base, patch) {
  if (!isObj(base) || !isObj(patch)) return structuredClone(patch);
  const out = /** @type {Record<string, unknown>} */ (structuredClone(base));
  for (const [k, v] of Object.entries(/** @type {Record<string, unknown>} */ (patch))) out[k] = isObj(v) && isObj(out[k]) ? deepMerge(out[k], v) : structuredClone(v);
  return out;
}

/** The parts of a text whose figures all name sources of the scene `doc`.
 * @param {string} text
 * @param {string} path
 * @param {Scenario} doc
 * @returns {import('./placeholders.js').TextPart[]} */
function checkFigures(text, path, doc) {
  let parts;
  try {
    parts = parseText(text);
  } catch (err) {
    fail(path, err.message);
  }
  for (const p of parts) {
    if (typeof p === 'string') continue;
    const why = checkSource(p.source, doc);
    if (why) fail(path, `${p.raw}: ${why}`);
  }
  return parts;
}

/**
 * @param {any} setup the step's setup as parsed from JSON, not checked yet:
 *   what this function checks
 * @param {string} path
 * @param {LessonEnv} env
 * @returns {LessonSetup}
 */
function checkSetup(setup, path, env) {
  if (!isObj(setup)) fail(path, `must be an object, got ${JSON.stringify(setup)}`);
  only(setup, SETUP, path);
  /** @type {Scenario} */
  let base;
  if ((setup.preset === undefined) === (setup.scenario === undefined)) fail(`${path}.preset`, 'give exactly one of "preset" (a preset name) and "scenario" (a whole scenario document)');
  if (setup.preset !== undefined) {
    if (typeof setup.preset !== 'string' || !env.presets.includes(setup.preset)) {
      fail(`${path}.preset`, `unknown preset ${JSON.stringify(setup.preset)} (one of ${env.presets.join(', ')})`);
    }
    base = env.preset(setup.preset);
  } else {
    if (!isObj(setup.scenario)) fail(`${path}.scenario`, 'must be a scenario document (an object)');
    base = setup.scenario;
    try {
      base = env.validate(base);
    } catch (err) {
      fail(`${path}.scenario`, err.message || String(err));
    }
  }
  let doc = base;
  if (setup.patch !== undefined) {
    if (!isObj(setup.patch)) fail(`${path}.patch`, 'must be an object of scenario fields to change');
    // Not a scenario until the validator below has said so.
    doc = /** @type {Scenario} */ (deepMerge(doc, setup.patch));
    try {
      doc = env.validate(doc);
    } catch (err) {
      fail(`${path}.patch`, err.message || String(err));
    }
  }
  if (setup.controllers !== undefined) {
    const c = setup.controllers;
    // A robot is one of the kinds (run with the scene's parameters) or a
    // named entry of the scene's own list (e.g. the mamdani preset's
    // general controller), kept as the scene has it.
    const kinds = /** @type {string[]} */ (CONTROLLERS);
    const own = doc.controllers.filter((e) => !kinds.includes(ctlName(e)));
    const names = [...kinds, ...own.map(ctlName)];
    if (!Array.isArray(c) || !c.length) fail(`${path}.controllers`, `must be a non-empty list of robots (${names.join(', ')})`);
    c.forEach((k, i) => { if (!names.includes(k)) fail(`${path}.controllers[${i}]`, `unknown controller ${JSON.stringify(k)} (one of ${names.join(', ')})`); });
    if (new Set(c).size !== c.length) fail(`${path}.controllers`, 'lists a robot twice');
    // The page keeps the canonical order (fuzzy, sign, saturation, then the
    // scene's named entries in its order).
    // A name that is none of the scene's own entries is a kind's.
    /** @param {string} k @returns {Scenario['controllers'][number]} */
    const entry = (k) => doc.controllers.find((e) => ctlName(e) === k) ?? /** @type {ControllerKind} */ (k);
    doc = { ...doc, controllers: names.filter((k) => c.includes(k)).map(entry) };
    try {
      doc = env.validate(doc);
    } catch (err) {
      fail(`${path}.controllers`, err.message || String(err));
    }
  }
  const robots = doc.controllers.map(ctlName);
  const explain = setup.explain ?? robots[0];
  if (!robots.includes(explain)) fail(`${path}.explain`, `must be one of this step's robots (${robots.join(', ')}), got ${JSON.stringify(setup.explain)}`);
  // The fuzzy editor's Editing menu: which fuzzy robot it shows (its heat
  // map, for a two-input general controller).
  const editor = setup.editor ?? null;
  if (editor !== null) {
    const fuzzy = doc.controllers.filter((e) => ctlKind(e) === 'fuzzy').map(ctlName);
    if (!fuzzy.includes(editor)) fail(`${path}.editor`, `must be one of this step's fuzzy robots (${fuzzy.join(', ') || 'none'}), got ${JSON.stringify(editor)}`);
  }

  let seek = setup.seek ?? 0;
  if (seek !== 'end') {
    if (typeof seek !== 'number' || !Number.isFinite(seek) || seek < 0) fail(`${path}.seek`, `must be "end" or a time in seconds ≥ 0, got ${JSON.stringify(setup.seek)}`);
    if (seek > doc.t_max) fail(`${path}.seek`, `must be ≤ the scene's t_max (${doc.t_max}), got ${seek}`);
  }

  const highlight = setup.highlight ?? [];
  if (!Array.isArray(highlight)) fail(`${path}.highlight`, `must be a list of panel names (${HIGHLIGHTS.join(', ')})`);
  highlight.forEach((h, i) => { if (!HIGHLIGHTS.includes(h)) fail(`${path}.highlight[${i}]`, `unknown panel ${JSON.stringify(h)} (one of ${HIGHLIGHTS.join(', ')})`); });

  let view = setup.view ?? 'fit';
  if (view !== 'fit') {
    if (!isObj(view)) fail(`${path}.view`, 'must be "fit" or {"x", "y", "span"} (the scene centre and the metres the shorter side shows)');
    only(view, ['x', 'y', 'span'], `${path}.view`);
    for (const k of ['x', 'y', 'span']) {
      const v = view[k];
      if (typeof v !== 'number' || !Number.isFinite(v)) fail(`${path}.view.${k}`, `must be a number, got ${JSON.stringify(v)}`);
    }
    if (view.span <= 0) fail(`${path}.view.span`, `must be > 0, got ${view.span}`);
    view = { x: view.x, y: view.y, span: view.span };
  }
  if (setup.speed !== undefined && !SPEEDS.includes(setup.speed)) fail(`${path}.speed`, `must be one of ${SPEEDS.join(', ')}, got ${JSON.stringify(setup.speed)}`);
  if (setup.overlay !== undefined && typeof setup.overlay !== 'boolean') fail(`${path}.overlay`, `must be true or false, got ${JSON.stringify(setup.overlay)}`);
  return {
    preset: setup.preset ?? null,
    doc,
    explain,
    editor,
    seek,
    highlight: [...highlight],
    view,
    speed: setup.speed ?? null,
    overlay: setup.overlay ?? true,
  };
}

/**
 * Parses and checks a lesson. `input` is JSON text or an already parsed
 * object. Returns {title, description, steps: [{id, title, text, parts,
 * setup, task}], optional: [the same, and `after`: the index of the step
 * it follows]}; throws an Error with a one-line message naming the field.
 * @param {unknown} input
 * @param {LessonEnv} env
 * @returns {Lesson}
 */
export function parseLesson(input, env) {
  /** The lesson as parsed, checked field by field below (hence any). @type {any} */
  let obj = input;
  if (typeof input === 'string') {
    if (input.length > MAX_LESSON_BYTES) fail('lesson', `is ${input.length} characters long; at most ${MAX_LESSON_BYTES} are allowed`);
    try {
      obj = JSON.parse(input);
    } catch (err) {
      fail('lesson', `not valid JSON (${String(err.message || err).split('\n')[0]})`);
    }
  }
  if (!isObj(obj)) fail('lesson', 'must be a JSON object with "format", "version", "title" and "steps"');
  // The format comes first: a scenario file opened as a lesson is told so,
  // not that its first field ("name") is unknown.
  if (obj.format === undefined && SCENARIO_FIELDS.some((k) => k in obj)) {
    fail('lesson', 'this is a scenario file, not a lesson (it has no "format": "fuzzynav-lesson"); load it with Import JSON, or drop it on the page');
  }
  if (obj.format !== LESSON_FORMAT) fail('format', `must be "${LESSON_FORMAT}", got ${JSON.stringify(obj.format)} (is this a scenario file? Import it with Import JSON instead)`);
  only(obj, TOP, '');
  if (obj.version !== LESSON_VERSION) fail('version', `must be ${LESSON_VERSION}, got ${JSON.stringify(obj.version)}`);
  const title = str(obj.title, 'title', { max: 200 });
  const description = str(obj.description, 'description', { max: 2000, required: false });
  if (!Array.isArray(obj.steps) || !obj.steps.length) fail('steps', 'must be a non-empty list of steps');
  if (obj.steps.length > MAX_STEPS) fail('steps', `has ${obj.steps.length} steps; at most ${MAX_STEPS} are allowed`);
  const ids = new Set();
  /**
   * @param {any} s the step as parsed, not checked yet
   * @param {string} p its path
   * @param {string[]} fields the fields it may have
   * @param {string} n its id when it gives none
   * @returns {LessonStep}
   */
  const parseStep = (s, p, fields, n) => {
    if (!isObj(s)) fail(p, 'must be an object with "title", "text", "setup" and "task"');
    only(s, fields, p);
    let id = s.id;
    if (id !== undefined) {
      if (typeof id !== 'string' || !/^[a-z0-9][a-z0-9-]{0,40}$/.test(id)) fail(`${p}.id`, `must be lowercase letters, digits and dashes, got ${JSON.stringify(id)}`);
      if (ids.has(id)) fail(`${p}.id`, `"${id}" is used by an earlier step`);
    } else {
      id = n;
    }
    ids.add(id);
    const stitle = str(s.title, `${p}.title`, { max: 160 });
    const text = str(s.text, `${p}.text`);
    const setup = checkSetup(s.setup, `${p}.setup`, env);
    const parts = checkFigures(text, `${p}.text`, setup.doc);
    const t = s.task;
    if (!isObj(t)) fail(`${p}.task`, 'must be an object with "kind", "prompt" and "done" (kind "none" for a step without a task)');
    if (typeof t.kind !== 'string') fail(`${p}.task.kind`, `must be a string, got ${JSON.stringify(t.kind)}`);
    const task = checkTask(t, setup.doc, setup.seek === 'end' ? null : setup.seek, (f) => `${p}.task.${f}`);
    if (task.kind === 'none') {
      if (t.prompt !== undefined) task.promptParts = checkFigures(str(t.prompt, `${p}.task.prompt`), `${p}.task.prompt`, setup.doc);
      if (t.done !== undefined) fail(`${p}.task.done`, 'a "none" task is never done, so it has no "done" text');
    } else {
      task.promptParts = checkFigures(str(t.prompt, `${p}.task.prompt`), `${p}.task.prompt`, setup.doc);
      task.doneParts = checkFigures(str(t.done, `${p}.task.done`), `${p}.task.done`, setup.doc);
    }
    return { id, title: stitle, text, parts, setup, task };
  };
  /** @type {LessonStep[]} */
  const steps = obj.steps.map((/** @type {unknown} */ s, /** @type {number} */ i) => parseStep(s, `steps[${i}]`, STEP, `step-${i + 1}`));
  // Optional steps (docs/lesson.md): side steps off the main sequence, each
  // reached from the step it names in `after`; the main steps keep their
  // numbers, and Next / Back pass them by.
  /** @type {OptionalStep[]} */
  const optional = [];
  if (obj.optional !== undefined) {
    if (!Array.isArray(obj.optional)) fail('optional', 'must be a list of optional steps');
    if (steps.length + obj.optional.length > MAX_STEPS) fail('optional', `makes ${steps.length + obj.optional.length} steps; at most ${MAX_STEPS} are allowed`);
    // An optional step as parsed, not checked yet (hence any).
    obj.optional.forEach((/** @type {any} */ s, /** @type {number} */ k) => {
      const p = `optional[${k}]`;
      const host = isObj(s) ? steps.findIndex((m) => m.id === s.after) : -1;
      if (isObj(s) && host < 0) fail(`${p}.after`, `must be the id of a step it follows (${steps.map((m) => m.id).join(', ')}), got ${JSON.stringify(s.after)}`);
      const step = parseStep(s, p, OPTIONAL_STEP, `optional-${k + 1}`);
      optional.push({ ...step, after: host });
    });
  }
  return { title, description: description ?? null, steps, optional };
}
