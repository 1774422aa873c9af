// Unit tests of the lesson's optional side steps and of the `answer` task
// (docs/lesson.md): web/js/lesson/validate.js reads `optional` and a step's
// named robots, web/js/lesson/tasks.js checks an answer, and
// web/js/lesson/placeholders.js quotes a named robot's figures. The page is
// reached only through `env`, so a stand-in for the wasm validator is enough.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { parseLesson, MAX_STEPS } from '../js/lesson/validate.js';
import { checkAnswer, readAnswer, taskDone } from '../js/lesson/tasks.js';
import { checkSource, resolve, isRunSource } from '../js/lesson/placeholders.js';
import { refuser } from './lesson-helpers.mjs';

const FLL = 'Engine: pd\n';

/** A scene like the mamdani preset: the three kinds and a named general controller. */
function scenario(name) {
  const named = name === 'two' ? [{ name: 'mamdani', kind: 'fuzzy', fll: FLL }] : [];
  return {
    name,
    obstacles: [{ x: 5, y: 0, radius: 1 }],
    robot: { radius: 0.3, speed: 1, omega_max: 0.3 },
    dt: 0.1,
    t_max: 30,
    controllers: ['fuzzy', 'sign', 'saturation', ...named],
    fuzzy: { sets: [{ label: 'Z', center: 0, width: 0.3 }], consequents: [0] },
  };
}

const env = {
  presets: ['basic', 'two'],
  preset: (name) => scenario(name),
  validate: (doc) => structuredClone(doc),
};

const step = (over = {}) => ({ title: 'Step', text: 'Watch.', setup: { preset: 'basic' }, task: { kind: 'none' }, ...over });
const answer = (over = {}) => ({ kind: 'answer', prompt: 'How much?', done: 'Yes.', value: 0.3, tolerance: 0.005, wrong: 'Look at the peak.', ...over });
const side = (over = {}) => step({ id: 'side', after: 'b', setup: { preset: 'two', controllers: ['fuzzy', 'mamdani'], explain: 'mamdani', editor: 'mamdani' }, task: answer(), ...over });
const lesson = (over = {}) => ({
  format: 'fuzzynav-lesson', version: 1, title: 'A lesson',
  steps: [step({ id: 'a' }), step({ id: 'b' }), step({ id: 'c' })], ...over,
});

/** Asserts that parsing throws a one-line message starting with `path: `. */
const refuses = refuser(env);

describe('optional steps', () => {
  it('leave the main steps as they are, and name the step they follow', () => {
    const plain = parseLesson(lesson(), env);
    const l = parseLesson(lesson({ optional: [side()] }), env);
    assert.deepEqual(l.steps, plain.steps, 'the main steps, their order and ids, unchanged');
    assert.deepEqual(plain.optional, []);
    assert.equal(l.optional.length, 1);
    const o = l.optional[0];
    assert.equal(o.id, 'side');
    assert.equal(o.after, 1, 'the index of step "b"');
    assert.deepEqual(o.setup.doc.controllers, ['fuzzy', { name: 'mamdani', kind: 'fuzzy', fll: FLL }]);
    assert.equal(o.setup.explain, 'mamdani');
    assert.equal(o.setup.editor, 'mamdani');
    assert.deepEqual(o.task, { kind: 'answer', value: 0.3, tolerance: 0.005, wrong: 'Look at the peak.', promptParts: ['How much?'], doneParts: ['Yes.'] });
  });

  it('are refused with one line naming the field', () => {
    refuses(lesson({ optional: {} }), 'optional', /must be a list/);
    refuses(lesson({ optional: [side({ after: 'zz' })] }), 'optional[0].after', /must be the id of a step it follows \(a, b, c\), got "zz"/);
    refuses(lesson({ optional: [side({ after: undefined })] }), 'optional[0].after');
    refuses(lesson({ optional: [side({ id: 'a' })] }), 'optional[0].id', /used by an earlier step/);
    refuses(lesson({ optional: [side({ colour: 1 })] }), 'optional[0].colour', /unknown field/);
    refuses(lesson({ optional: [side({ setup: { preset: 'two', controllers: ['fuzzy', 'mandami'] } })] }), 'optional[0].setup.controllers[1]', /unknown controller "mandami" \(one of fuzzy, sign, saturation, mamdani\)/);
    refuses(lesson({ optional: [side({ setup: { preset: 'two', editor: 'sign' } })] }), 'optional[0].setup.editor', /one of this step's fuzzy robots \(fuzzy, mamdani\), got "sign"/);
    // A robot the step's controllers leave out is not among its figures' sources.
    refuses(lesson({ optional: [side({ text: '{mamdani.omega}', setup: { preset: 'two', controllers: ['fuzzy'] } })] }), 'optional[0].text', /unknown source "mamdani"/);
    refuses(lesson({ optional: Array.from({ length: MAX_STEPS - 2 }, (_, k) => side({ id: `s${k}` })) }), 'optional', new RegExp(`at most ${MAX_STEPS}`));
    // `after` belongs to optional steps only.
    refuses(lesson({ steps: [step({ after: 'a' })] }), 'steps[0].after', /unknown field/);
  });
});

describe('the answer task', () => {
  const withTask = (task) => lesson({ steps: [step({ setup: { preset: 'two' }, task })] });
  it('takes a number or a live figure, a tolerance and a refusal text', () => {
    const t = parseLesson(withTask(answer({ value: undefined, source: 'run.mamdani.omega_sign_flips', tolerance: undefined })), env).steps[0].task;
    assert.equal(t.source, 'run.mamdani.omega_sign_flips');
    assert.equal(t.tolerance, 0);
    refuses(withTask(answer({ value: undefined })), 'steps[0].task.value', /exactly one of "value"/);
    refuses(withTask(answer({ source: 't' })), 'steps[0].task.value', /exactly one of "value"/);
    refuses(withTask(answer({ value: '0.3' })), 'steps[0].task.value', /must be a number/);
    refuses(withTask(answer({ value: undefined, source: 'run.nobody.steps' })), 'steps[0].task.source', /"nobody" is not a controller/);
    refuses(withTask(answer({ tolerance: -1 })), 'steps[0].task.tolerance', /≥ 0/);
    refuses(withTask(answer({ wrong: ' ' })), 'steps[0].task.wrong', /what to look at again/);
    refuses(withTask(answer({ wrong: undefined })), 'steps[0].task.wrong');
    refuses(withTask(answer({ until: 3 })), 'steps[0].task.until', /unknown field for a "answer" task/);
  });

  it('reads a typed number: point or comma, − or -, an optional unit', () => {
    for (const [text, v] of [['0.3', 0.3], ['0,3', 0.3], [' .3 ', 0.3], ['3e-1', 0.3], ['\u22120.3 rad/s', -0.3], ['+2', 2]]) assert.equal(readAnswer(text), v, text);
    for (const text of ['', 'abc', '0.3.1', '0.3 m/s²', '1/3', 'NaN', 'Infinity']) assert.ok(Number.isNaN(readAnswer(text)), text);
  });

  it('accepts the right answer within the tolerance and refuses a wrong one with the lesson\'s text', () => {
    const task = { tolerance: 0.005, wrong: 'Look at the peak.' };
    assert.deepEqual(checkAnswer(task, '0.3', 0.3), { ok: true, message: '' });
    assert.deepEqual(checkAnswer(task, '0.304', 0.3), { ok: true, message: '' });
    assert.deepEqual(checkAnswer(task, '0.2', 0.3), { ok: false, message: 'Not 0.2. Look at the peak.' });
    assert.equal(checkAnswer(task, '0.306', 0.3).ok, false);
    assert.match(checkAnswer(task, 'lots', 0.3).message, /“lots” is not a number/);
    assert.match(checkAnswer(task, '  ', 0.3).message, /Type a number first/);
    assert.match(checkAnswer(task, '0.3', undefined).message, /cannot be checked yet/);
  });

  it('is done once the checker has accepted an answer, not before', () => {
    const task = { kind: 'answer' };
    assert.equal(taskDone(task, { answered: false }), false);
    assert.equal(taskDone(task, { answered: true }), true);
  });
});

describe('figures of a named robot', () => {
  const doc = { ...scenario('two'), controllers: ['fuzzy', { name: 'mamdani', kind: 'fuzzy', fll: FLL }] };
  it('are checked against the step\'s robots by name', () => {
    assert.equal(checkSource('mamdani.omega', doc), null);
    assert.equal(checkSource('run.mamdani.omega_total_variation', doc), null);
    assert.match(checkSource('sign.omega', doc), /the sign robot does not run/);
    assert.match(checkSource('mamdami.omega', doc), /unknown source "mamdami" \(t, fuzzy, sign, saturation, mamdani, run/);
  });

  it('are read by name, and count as the run\'s', () => {
    const snap = {
      doc, explain: 1,
      metrics: [{ controller: 'fuzzy', steps: 3 }, { controller: 'mamdani', steps: 4 }],
      state: { robots: [{ controller: 'fuzzy', omega: 0.1 }, { controller: 'mamdani', omega: 0.3 }] },
      run: [{ controller: 'mamdani', omega_sign_flips: 63 }],
      plan: { theta: [], blocked: [], e: 1 },
    };
    assert.equal(resolve('mamdani.steps', snap), 4);
    assert.equal(resolve('mamdani.omega', snap), 0.3);
    assert.equal(resolve('run.mamdani.omega_sign_flips', snap), 63);
    assert.equal(resolve('plan.robot', snap), 'mamdani', 'the explained robot by its name, not its entry');
    assert.equal(isRunSource('mamdani.omega'), true);
    assert.equal(isRunSource('run.mamdani.steps'), false);
  });
});

describe('an explain task of a named robot', () => {
  const task = { kind: 'explain', prompt: 'Explain it.', done: 'Done.', controller: 'mamdani' };
  it('names the robot as setup.explain does, and a wrong name is refused with the robots by name', () => {
    const l = parseLesson(lesson({ optional: [side({ task })] }), env);
    assert.equal(l.optional[0].task.controller, 'mamdani');
    refuses(lesson({ optional: [side({ task: { ...task, controller: 'mamdami' } })] }), 'optional[0].task.controller', /one of this step's robots \(fuzzy, mamdani\), got "mamdami"/);
  });

  it('is done when that robot is the explained one', () => {
    const named = { name: 'mamdani', kind: 'fuzzy', fll: FLL };
    assert.equal(taskDone({ kind: 'explain', controller: 'mamdani' }, { explainKind: named }), true);
    assert.equal(taskDone({ kind: 'explain', controller: 'mamdani' }, { explainKind: 'fuzzy' }), false);
    assert.equal(taskDone({ kind: 'explain', controller: 'sign' }, { explainKind: 'sign' }), true);
  });
});

