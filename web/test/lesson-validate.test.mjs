// Unit tests of web/js/lesson/validate.js (reading a lesson file). The page
// reaches it only through `env` (presets, preset(name), validate(doc)), so a
// small stand-in for the wasm validator is enough.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { parseLesson, deepMerge, MAX_STEPS, MAX_LESSON_BYTES } from '../js/lesson/validate.js';
import { refuser } from './lesson-helpers.mjs';

/** A scenario document with the fields the lesson checks read. */
function scenario(name = 'basic') {
  return {
    name,
    start: { x: 0, y: 0, heading: 0 },
    goal: { x: 10, y: 0 },
    goal_tolerance: 0.3,
    obstacles: [{ x: 5, y: 0, radius: 1 }, { x: 7, y: 2, radius: 0.5 }],
    robot: { radius: 0.3, speed: 1 },
    planner: { mode: 'gap', safety_margin: 0.1 },
    dt: 0.05,
    t_max: 30,
    controllers: ['fuzzy', 'sign', 'saturation'],
    fuzzy: { sets: [{ label: 'N', shape: 'tri', a: -1, b: -0.5, c: 0 }], consequents: [-1, 0, 1] },
  };
}

/** The wasm functions: two presets; the validator refuses a negative t_max
 *  and an empty controller list, and marks what it accepted. */
const env = {
  presets: ['basic', 'maze'],
  preset: (name) => ({ ...scenario(name), validated: true }),
  validate(doc) {
    if (!(doc.t_max > 0)) throw new Error('t_max: must be > 0');
    if (!doc.controllers?.length) throw new Error('controllers: must not be empty');
    return { ...structuredClone(doc), validated: true };
  },
};

const step = (over = {}) => ({ title: 'Step', text: 'Watch.', setup: { preset: 'basic' }, task: { kind: 'none' }, ...over });
const lesson = (over = {}) => ({ format: 'fuzzynav-lesson', version: 1, title: 'A lesson', steps: [step()], ...over });

/** Asserts that parsing throws a one-line message starting with `path: `. */
const refuses = refuser(env);

describe('parseLesson: the whole file', () => {
  it('a minimal lesson: defaults filled in, the preset through the validator', () => {
    const l = parseLesson(lesson(), env);
    assert.equal(l.title, 'A lesson');
    assert.equal(l.description, null);
    assert.equal(l.steps.length, 1);
    const s = l.steps[0];
    assert.equal(s.id, 'step-1');
    assert.deepEqual(s.parts, ['Watch.']);
    assert.deepEqual(s.setup, {
      preset: 'basic', doc: { ...scenario('basic'), validated: true }, explain: 'fuzzy', editor: null, seek: 0,
      highlight: [], view: 'fit', speed: null, overlay: true,
    });
    assert.deepEqual(s.task, { kind: 'none' });
  });

  it('reads JSON text the same as the parsed object', () => {
    const obj = lesson({ description: 'About gaps.', steps: [step(), step({ id: 'two' })] });
    assert.deepEqual(parseLesson(JSON.stringify(obj), env), parseLesson(obj, env));
  });

  it('refuses text that is not JSON, or too long, or not an object', () => {
    refuses('{"format":', 'lesson', /not valid JSON/);
    refuses(' '.repeat(MAX_LESSON_BYTES + 1), 'lesson', /at most/);
    for (const v of ['[]', '"x"', 'null', '3']) refuses(v, 'lesson', /must be a JSON object/);
    refuses(null, 'lesson');
  });

  it('tells a scenario file from a lesson', () => {
    refuses(scenario(), 'lesson', /this is a scenario file/);
    refuses(lesson({ format: 'fuzzynav-scenario' }), 'format', /must be "fuzzynav-lesson"/);
    refuses({ title: 'x' }, 'format');
  });

  it('refuses unknown top-level fields, another version, a missing title', () => {
    refuses(lesson({ extra: 1 }), 'extra', /unknown field/);
    refuses(lesson({ version: 2 }), 'version', /must be 1, got 2/);
    refuses(lesson({ version: '1' }), 'version');
    refuses(lesson({ title: undefined }), 'title', /got nothing/);
    refuses(lesson({ title: '   ' }), 'title', /must not be empty/);
    refuses(lesson({ title: 'x'.repeat(201) }), 'title', /at most 200/);
    refuses(lesson({ description: 5 }), 'description', /must be a string/);
  });

  it('needs 1 to MAX_STEPS steps', () => {
    refuses(lesson({ steps: [] }), 'steps', /non-empty/);
    refuses(lesson({ steps: {} }), 'steps', /non-empty/);
    refuses(lesson({ steps: Array.from({ length: MAX_STEPS + 1 }, () => step()) }), 'steps', new RegExp(`at most ${MAX_STEPS}`));
    assert.equal(parseLesson(lesson({ steps: Array.from({ length: MAX_STEPS }, () => step()) }), env).steps.length, MAX_STEPS);
  });
});

describe('parseLesson: steps', () => {
  it('names the step in every error', () => {
    refuses(lesson({ steps: [step(), 'x'] }), 'steps[1]', /must be an object/);
    refuses(lesson({ steps: [step(), step({ colour: 'red' })] }), 'steps[1].colour', /unknown field/);
    refuses(lesson({ steps: [step({ title: '' })] }), 'steps[0].title');
    refuses(lesson({ steps: [step({ text: 7 })] }), 'steps[0].text');
  });

  it('ids: given ones checked and unique, missing ones numbered', () => {
    const l = parseLesson(lesson({ steps: [step({ id: 'intro' }), step(), step({ id: 'step-9' })] }), env);
    assert.deepEqual(l.steps.map((s) => s.id), ['intro', 'step-2', 'step-9']);
    refuses(lesson({ steps: [step({ id: 'Intro' })] }), 'steps[0].id', /lowercase/);
    refuses(lesson({ steps: [step({ id: '-x' })] }), 'steps[0].id');
    refuses(lesson({ steps: [step({ id: 'a'.repeat(42) })] }), 'steps[0].id');
    refuses(lesson({ steps: [step({ id: 'a' }), step({ id: 'a' })] }), 'steps[1].id', /used by an earlier step/);
  });

  it('placeholders in the text are checked against the step\'s scene', () => {
    const l = parseLesson(lesson({ steps: [step({ text: 'At {t:1} s, {{literal}} {scenario.obstacles.0.radius}' })] }), env);
    assert.deepEqual(l.steps[0].parts, [
      'At ', { source: 't', format: '1', raw: '{t:1}' }, ' s, {literal} ', { source: 'scenario.obstacles.0.radius', format: '', raw: '{scenario.obstacles.0.radius}' },
    ]);
    refuses(lesson({ steps: [step({ text: 'a { b' })] }), 'steps[0].text', /unmatched/);
    refuses(lesson({ steps: [step({ text: '{t:pc}' })] }), 'steps[0].text', /unknown format/);
    refuses(lesson({ steps: [step({ text: '{nope.x}' })] }), 'steps[0].text', /unknown source/);
    // The sign robot is not in this step's scene.
    refuses(lesson({ steps: [step({ text: '{sign.steps}', setup: { preset: 'basic', controllers: ['fuzzy'] } })] }), 'steps[0].text', /\{sign\.steps\}: the sign robot does not run/);
  });
});

describe('parseLesson: setup', () => {
  const withSetup = (setup) => lesson({ steps: [step({ setup })] });
  const setupOf = (setup) => parseLesson(withSetup(setup), env).steps[0].setup;

  it('exactly one of preset and scenario', () => {
    refuses(withSetup({}), 'steps[0].setup.preset', /exactly one/);
    refuses(withSetup({ preset: 'basic', scenario: scenario() }), 'steps[0].setup.preset', /exactly one/);
    refuses(withSetup({ preset: 'nope' }), 'steps[0].setup.preset', /unknown preset "nope" \(one of basic, maze\)/);
    refuses(withSetup({ preset: 3 }), 'steps[0].setup.preset', /unknown preset/);
    refuses(withSetup('basic'), 'steps[0].setup', /must be an object/);
    refuses(withSetup({ preset: 'basic', zoom: 2 }), 'steps[0].setup.zoom', /unknown field/);
  });

  it('a whole scenario goes through the validator; its error is named after the field', () => {
    const s = setupOf({ scenario: scenario('own') });
    assert.equal(s.preset, null);
    assert.equal(s.doc.name, 'own');
    assert.equal(s.doc.validated, true);
    refuses(withSetup({ scenario: [] }), 'steps[0].setup.scenario', /must be a scenario document/);
    refuses(withSetup({ scenario: { ...scenario(), t_max: -1 } }), 'steps[0].setup.scenario', /t_max: must be > 0/);
  });

  it('a patch merges into the base and is validated', () => {
    const s = setupOf({ preset: 'basic', patch: { robot: { speed: 2 }, obstacles: [] } });
    assert.deepEqual(s.doc.robot, { radius: 0.3, speed: 2 }, 'objects merge key by key');
    assert.deepEqual(s.doc.obstacles, [], 'arrays replace');
    refuses(withSetup({ preset: 'basic', patch: [1] }), 'steps[0].setup.patch', /must be an object/);
    refuses(withSetup({ preset: 'basic', patch: { t_max: 0 } }), 'steps[0].setup.patch', /t_max/);
  });

  it('controllers: known, once each, kept in the page\'s order', () => {
    assert.deepEqual(setupOf({ preset: 'basic', controllers: ['saturation', 'fuzzy'] }).doc.controllers, ['fuzzy', 'saturation']);
    refuses(withSetup({ preset: 'basic', controllers: [] }), 'steps[0].setup.controllers', /non-empty/);
    refuses(withSetup({ preset: 'basic', controllers: 'fuzzy' }), 'steps[0].setup.controllers', /non-empty/);
    refuses(withSetup({ preset: 'basic', controllers: ['fuzzy', 'pid'] }), 'steps[0].setup.controllers[1]', /unknown controller "pid"/);
    refuses(withSetup({ preset: 'basic', controllers: ['sign', 'sign'] }), 'steps[0].setup.controllers', /twice/);
  });

  it('explain: one of the step\'s robots, the first by default', () => {
    assert.equal(setupOf({ preset: 'basic', controllers: ['sign', 'saturation'] }).explain, 'sign');
    assert.equal(setupOf({ preset: 'basic', explain: 'saturation' }).explain, 'saturation');
    refuses(withSetup({ preset: 'basic', controllers: ['sign'], explain: 'fuzzy' }), 'steps[0].setup.explain', /one of this step's robots \(sign\)/);
  });

  it('seek: "end" or a time within the scene', () => {
    assert.equal(setupOf({ preset: 'basic', seek: 'end' }).seek, 'end');
    assert.equal(setupOf({ preset: 'basic', seek: 30 }).seek, 30);
    assert.equal(setupOf({ preset: 'basic', seek: 0 }).seek, 0);
    assert.equal(setupOf({ preset: 'basic', seek: null }).seek, 0, 'null is the default, t = 0');
    for (const bad of [-0.1, 'start', NaN, Infinity, '1']) refuses(withSetup({ preset: 'basic', seek: bad }), 'steps[0].setup.seek');
    refuses(withSetup({ preset: 'basic', seek: 30.01 }), 'steps[0].setup.seek', /t_max \(30\)/);
  });

  it('highlight: a list of known panels, copied', () => {
    const highlight = ['scene', 'rules'];
    const s = setupOf({ preset: 'basic', highlight });
    assert.deepEqual(s.highlight, highlight);
    assert.notEqual(s.highlight, highlight);
    refuses(withSetup({ preset: 'basic', highlight: 'scene' }), 'steps[0].setup.highlight', /list of panel names/);
    refuses(withSetup({ preset: 'basic', highlight: ['scene', 'sky'] }), 'steps[0].setup.highlight[1]', /unknown panel "sky"/);
  });

  it('view: "fit" or a finite centre and a positive span, nothing else', () => {
    assert.deepEqual(setupOf({ preset: 'basic', view: { x: 1, y: -2, span: 8 } }).view, { x: 1, y: -2, span: 8 });
    refuses(withSetup({ preset: 'basic', view: 'zoom' }), 'steps[0].setup.view');
    refuses(withSetup({ preset: 'basic', view: { x: 1, y: 2 } }), 'steps[0].setup.view.span', /must be a number/);
    refuses(withSetup({ preset: 'basic', view: { x: 1, y: 2, span: 0 } }), 'steps[0].setup.view.span', /> 0/);
    refuses(withSetup({ preset: 'basic', view: { x: Infinity, y: 2, span: 1 } }), 'steps[0].setup.view.x');
    refuses(withSetup({ preset: 'basic', view: { x: 1, y: 2, span: 1, zoom: 2 } }), 'steps[0].setup.view.zoom', /unknown field/);
  });

  it('speed: one of the page\'s speeds; overlay: a boolean', () => {
    assert.equal(setupOf({ preset: 'basic', speed: 0.25 }).speed, 0.25);
    refuses(withSetup({ preset: 'basic', speed: 3 }), 'steps[0].setup.speed');
    refuses(withSetup({ preset: 'basic', speed: '1' }), 'steps[0].setup.speed');
    assert.equal(setupOf({ preset: 'basic', overlay: false }).overlay, false);
    refuses(withSetup({ preset: 'basic', overlay: 'no' }), 'steps[0].setup.overlay', /true or false/);
  });
});

describe('parseLesson: tasks', () => {
  const withTask = (task, setup = { preset: 'basic' }) => lesson({ steps: [step({ task, setup })] });

  it('a task needs an object with a kind', () => {
    refuses(withTask(undefined), 'steps[0].task', /must be an object/);
    refuses(withTask({ prompt: 'x' }), 'steps[0].task.kind', /must be a string/);
    refuses(withTask({ kind: 'dance', prompt: 'p', done: 'd' }), 'steps[0].task.kind', /unknown task kind/);
  });

  it('a task other than "none" needs a prompt and a done text, both checked', () => {
    const t = parseLesson(withTask({ kind: 'play', prompt: 'Play {t}.', done: 'Done.' }), env).steps[0].task;
    assert.equal(t.kind, 'play');
    assert.equal(t.until, 'end');
    assert.deepEqual(t.promptParts, ['Play ', { source: 't', format: '', raw: '{t}' }, '.']);
    assert.deepEqual(t.doneParts, ['Done.']);
    refuses(withTask({ kind: 'play', done: 'Done.' }), 'steps[0].task.prompt');
    refuses(withTask({ kind: 'play', prompt: 'Play.' }), 'steps[0].task.done');
    refuses(withTask({ kind: 'play', prompt: '{bad', done: 'Done.' }), 'steps[0].task.prompt', /unmatched/);
  });

  it('a "none" task may have a prompt but no done text', () => {
    const t = parseLesson(withTask({ kind: 'none', prompt: 'Look.' }), env).steps[0].task;
    assert.deepEqual(t.promptParts, ['Look.']);
    refuses(withTask({ kind: 'none', done: 'x' }), 'steps[0].task.done', /never done/);
  });

  it('kind-specific fields are checked against the step\'s scene and seek', () => {
    const base = { prompt: 'p', done: 'd' };
    refuses(withTask({ ...base, kind: 'play' }, { preset: 'basic', seek: 'end' }), 'steps[0].task.until', /already seeks to the end/);
    refuses(withTask({ ...base, kind: 'play', until: 5 }, { preset: 'basic', seek: 5 }), 'steps[0].task.until', /after the time the step seeks to/);
    refuses(withTask({ ...base, kind: 'move-obstacle', obstacle: 2 }), 'steps[0].task.obstacle', /it has 2/);
    refuses(withTask({ ...base, kind: 'explain', controller: 'sign' }, { preset: 'basic', controllers: ['fuzzy'] }), 'steps[0].task.controller');
    const t = parseLesson(withTask({ ...base, kind: 'move-obstacle', obstacle: 1 }), env).steps[0].task;
    assert.deepEqual([t.obstacle, t.distance], [1, 0.3]);
  });
});

describe('deepMerge', () => {
  it('merges objects key by key and replaces everything else', () => {
    assert.deepEqual(deepMerge({ a: { b: 1, c: 2 }, d: [1, 2] }, { a: { c: 3 }, d: [9], e: null }), { a: { b: 1, c: 3 }, d: [9], e: null });
    assert.deepEqual(deepMerge({ a: 1 }, [1]), [1]);
    assert.deepEqual(deepMerge([1, 2], { a: 1 }), { a: 1 });
    assert.deepEqual(deepMerge({ a: { b: 1 } }, { a: 5 }), { a: 5 });
    assert.deepEqual(deepMerge({ a: 5 }, { a: { b: 1 } }), { a: { b: 1 } });
  });

  it('copies: neither input is changed, nor shared with the result', () => {
    const base = { a: { b: 1 }, keep: { k: 1 } };
    const patch = { a: { c: [1] } };
    const out = deepMerge(base, patch);
    out.a.c.push(2);
    out.keep.k = 2;
    assert.deepEqual(base, { a: { b: 1 }, keep: { k: 1 } });
    assert.deepEqual(patch, { a: { c: [1] } });
  });
});
