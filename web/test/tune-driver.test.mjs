// Unit tests of web/js/tune/driver.js (the page's side of the tuner's
// ask/tell loop). The wasm module and the worker pool are arguments, so
// small fakes of both stand in: a scripted Tuner and a pool that runs each
// task at once.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  limits, defaults, resolvedSymmetric, validate, run, rows, references, confidence, validation,
  bestFuzzy, bestObjective, improved,
} from '../js/tune/driver.js';
import { CancelledError } from '../js/batch/pool.js';

const LIMITS = {
  max_episodes: 2000, max_budget: 500, max_finalists: 8, params: ['consequents', 'sets'], fields: ['random', 'file'],
  starts: ['current', 'default'], validation_offset: 1_000_000, default_episodes: 200, default_budget: 60, default_params: 'consequents',
};

/**
 * A wasm module whose Tuner hands out `rounds` of jobs, one round per ask,
 * logs what it is told, and adds a candidate per told job. `refuse(options)`
 * returns an error message to throw from the constructor, if any.
 */
function fakeWasm({ rounds = [], refuse = () => null, symmetric = true } = {}) {
  const log = { created: [], freed: 0, told: [], stops: 0, asks: 0 };
  class Tuner {
    constructor(scenario, options) {
      const why = refuse(options);
      if (why) throw new Error(why);
      log.created.push({ scenario, options });
      this.rounds = rounds.map((r) => r.map((j) => ({ ...j })));
      this.cands = [];
      this.stopped = false;
    }
    options() { return { symmetric: this.constructor.symmetric }; }
    free() { log.freed += 1; }
    stop() { log.stops += 1; this.stopped = true; }
    /** After a stop, only the last round (the validation) is left. */
    ask() {
      log.asks += 1;
      if (this.stopped) this.rounds = this.rounds.slice(-1);
      return this.rounds.shift() ?? [];
    }
    tell(id, outcomes) {
      log.told.push({ id, outcomes });
      const n = this.cands.length;
      this.cands.push({
        evaluation: n, fuzzy: { id },
        training: { objective: 10 - n, excess: n / 10, collision_rate: 0.1 * n, timeouts: n, episodes: outcomes.length, mean_omega_total_variation: 2 * n },
      });
    }
    candidates(seen) { return this.cands.slice(seen); }
    progress() { return { evaluations: this.cands.length, best_objective: this.cands.length ? 10 - this.cands.length + 1 : undefined, phase: 'search' }; }
    report() { return { told: log.told.length }; }
  }
  Tuner.symmetric = symmetric;
  return { log, w: { Tuner, tuneLimits: () => LIMITS } };
}

/** A pool that runs every task `{fn, args: [job, start, end]}` to one
 *  outcome per episode `{job, i}`, and logs the calls; `fail(call)` may throw. */
function fakePool(fail = () => {}) {
  const calls = [];
  return {
    calls,
    async map(tasks, n, progress, opts) {
      calls.push({ tasks, n, opts });
      fail(calls.length);
      return tasks.map(({ args: [job, start, end] }) => Array.from({ length: end - start }, (_, k) => ({ job: job.id, i: start + k })));
    },
  };
}

const hooksLog = () => {
  const h = { evaluations: [], progress: [] };
  h.onEvaluation = (c) => h.evaluations.push(c);
  h.onProgress = (...a) => h.progress.push(a);
  return h;
};

const OPTIONS = { seed: 3, episodes: 10, budget: 4, params: 'consequents', workers: 2 };

describe('limits and defaults', () => {
  it('limits: the façade\'s, the seed capped so seed + validation offset stays exact', () => {
    const { w } = fakeWasm();
    assert.deepEqual(limits(w), {
      max_episodes: 2000, max_budget: 500, max_seed: Number.MAX_SAFE_INTEGER - 1_000_000, max_finalists: 8,
      params: ['consequents', 'sets'], fields: ['random', 'file'], starts: ['current', 'default'],
    });
    assert.ok(Number.isSafeInteger(limits(w).max_seed + LIMITS.validation_offset));
  });

  it('defaults: seed 1 and the CLI\'s episodes, budget and params; symmetric left to the tuner', () => {
    const { w } = fakeWasm();
    const d = defaults(w);
    assert.deepEqual(d, { seed: 1, episodes: 200, budget: 60, params: 'consequents', symmetric: undefined });
    assert.ok('symmetric' in d);
  });
});

describe('validate and resolvedSymmetric', () => {
  it('validate: null when the tuner takes the options, its message when not, and frees what it made', () => {
    const { w, log } = fakeWasm({ refuse: (o) => (o.budget > 100 ? 'budget: at most 100' : null) });
    assert.equal(validate(w, { name: 's' }, OPTIONS), null);
    assert.equal(log.freed, 1);
    assert.equal(validate(w, { name: 's' }, { ...OPTIONS, budget: 101 }), 'budget: at most 100');
    assert.equal(log.created.length, 1);
  });

  it('validate: a build without the tuner says so', () => {
    assert.equal(validate({}, {}, OPTIONS), 'this build of the page has no tuner');
    assert.equal(resolvedSymmetric({}, {}, OPTIONS), null);
  });

  it('the tuner gets only its own options: no workers, nothing undefined', () => {
    const { w, log } = fakeWasm();
    validate(w, { name: 's' }, { ...OPTIONS, margin: 0.2, z: undefined, fields: 'file', start: 'default', finalists: 3, tolerance: 0.01, symmetric: false });
    assert.deepEqual(log.created[0], {
      scenario: { name: 's' },
      options: { seed: 3, episodes: 10, budget: 4, params: 'consequents', symmetric: false, margin: 0.2, tolerance: 0.01, fields: 'file', start: 'default', finalists: 3 },
    });
  });

  it('resolvedSymmetric asks the tuner with symmetric left out, and frees it', () => {
    for (const symmetric of [true, false, 1, 0]) {
      const { w, log } = fakeWasm({ symmetric });
      assert.equal(resolvedSymmetric(w, {}, { ...OPTIONS, symmetric: true }), Boolean(symmetric));
      assert.ok(!('symmetric' in log.created[0].options));
      assert.equal(log.freed, 1);
    }
  });

  it('resolvedSymmetric: null when the options are not valid', () => {
    const { w } = fakeWasm({ refuse: () => 'episodes: must be > 0' });
    assert.equal(resolvedSymmetric(w, {}, OPTIONS), null);
  });
});

describe('run', () => {
  const rounds = [
    [{ id: 'a', config: { episodes: 10 } }, { id: 'b', config: { episodes: 3 } }],
    [{ id: 'c', config: { episodes: 5 } }],
  ];

  it('cuts each job into a few ranges per worker and tells every job its outcomes in index order', async () => {
    const { w, log } = fakeWasm({ rounds });
    const pool = fakePool();
    const report = await run(w, pool, { name: 's' }, OPTIONS, hooksLog());
    assert.deepEqual(report, { told: 3 });
    // Two tasks per worker and job: ceil(10 / 4) = 3 episodes a task for a, 1 for b.
    const ranges = pool.calls[0].tasks.map((t) => [t.job, t.args[1], t.args[2]]);
    assert.deepEqual(ranges, [[0, 0, 3], [0, 3, 6], [0, 6, 9], [0, 9, 10], [1, 0, 1], [1, 1, 2], [1, 2, 3]]);
    assert.ok(pool.calls[0].tasks.every((t) => t.fn === 'evaluateJob' && t.args[0].id === rounds[0][t.job].id));
    assert.deepEqual(pool.calls.map((c) => [c.n, c.opts]), [[2, { what: 'tune' }], [2, { what: 'tune' }]]);
    assert.deepEqual(log.told.map((t) => t.id), ['a', 'b', 'c']);
    for (const { id, outcomes } of log.told) {
      const n = rounds.flat().find((j) => j.id === id).config.episodes;
      assert.deepEqual(outcomes, Array.from({ length: n }, (_, i) => ({ job: id, i })), id);
    }
    assert.equal(log.freed, 1);
    assert.equal(log.stops, 0);
  });

  it('one worker: the ranges still cover every episode once', async () => {
    const { w, log } = fakeWasm({ rounds: [[{ id: 'a', config: { episodes: 7 } }]] });
    const pool = fakePool();
    await run(w, pool, {}, { ...OPTIONS, workers: 1 }, hooksLog());
    assert.deepEqual(pool.calls[0].tasks.map((t) => t.args.slice(1)), [[0, 4], [4, 7]]);
    assert.equal(log.told[0].outcomes.length, 7);
  });

  it('publishes every new candidate once, in evaluation order, and the progress after each round', async () => {
    const { w } = fakeWasm({ rounds });
    const hooks = hooksLog();
    await run(w, fakePool(), {}, OPTIONS, hooks);
    assert.deepEqual(hooks.evaluations.map((c) => c.index), [0, 1, 2]);
    assert.deepEqual(hooks.evaluations[1], {
      index: 1, objective: 9, excess: 0.1, collision_rate: 0.1, timeout_rate: 1 / 3, omega_tv: 2, fuzzy: { id: 'b' },
    });
    assert.deepEqual(hooks.progress, [[2, 9, 'search'], [3, 8, 'search']]);
  });

  it('a candidate of no episodes has a timeout rate, not NaN; no best yet is null', async () => {
    const { w } = fakeWasm({ rounds: [[{ id: 'a', config: { episodes: 0 } }]] });
    const hooks = hooksLog();
    const Base = w.Tuner;
    w.Tuner = class extends Base { progress() { return { ...super.progress(), best_objective: undefined }; } };
    await run(w, fakePool(), {}, OPTIONS, hooks);
    assert.equal(hooks.evaluations[0].timeout_rate, 0);
    assert.equal(hooks.progress[0][1], null);
  });

  it('stop: the tuner is told before it is asked again', async () => {
    const { w, log } = fakeWasm({ rounds: [...rounds, [{ id: 'd', config: { episodes: 2 } }]] });
    const control = { stop: false };
    const hooks = hooksLog();
    hooks.onProgress = () => { control.stop = true; };
    await run(w, fakePool(), {}, OPTIONS, hooks, control);
    assert.ok(log.stops >= 1);
    assert.deepEqual(log.told.map((t) => t.id), ['a', 'b', 'd'], 'after the stop, the tuner skips to its last round (the validation)');
  });

  it('stop while a round is running: the cancelled round is dropped and the loop goes on', async () => {
    const { w, log } = fakeWasm({ rounds });
    const control = { stop: false };
    const pool = fakePool((call) => {
      if (call === 1) { control.stop = true; throw new CancelledError('tune'); }
    });
    const report = await run(w, pool, {}, OPTIONS, hooksLog(), control);
    assert.deepEqual(log.told.map((t) => t.id), ['c'], 'the first round was never told');
    assert.deepEqual(report, { told: 1 });
    assert.equal(log.freed, 1);
  });

  it('a cancel without a stop, or any other error, rejects, and the tuner is freed', async () => {
    for (const err of [new CancelledError('tune'), new Error('worker crashed')]) {
      const { w, log } = fakeWasm({ rounds });
      const pool = fakePool(() => { throw err; });
      await assert.rejects(run(w, pool, {}, OPTIONS, hooksLog(), { stop: false }), err);
      assert.equal(log.freed, 1);
    }
    const { w, log } = fakeWasm({ rounds });
    await assert.rejects(run(w, fakePool(() => { throw new Error('x'); }), {}, OPTIONS, hooksLog(), { stop: true }), /x/);
    assert.equal(log.freed, 1, 'only a CancelledError is the stop\'s own');
  });

  it('no jobs at all: the report at once', async () => {
    const { w, log } = fakeWasm({ rounds: [] });
    const pool = fakePool();
    assert.deepEqual(await run(w, pool, {}, OPTIONS, hooksLog()), { told: 0 });
    assert.equal(pool.calls.length, 0);
    assert.equal(log.freed, 1);
  });
});

describe('reading the report', () => {
  const t = (o, c, tv, timeouts = 2, episodes = 4) => ({ objective: o, collision_rate: c, mean_omega_total_variation: tv, timeouts, episodes });
  const report = {
    best: { sets: [] },
    improved: true,
    options: { episodes: 40 },
    training: { start: t(5, 0.5, 9), best: t(2, 0.1, 3, 0, 4), sign: t(7, 0.6, 20), saturation: t(6, 0.4, 12, 1, 0) },
    validation: { seed: 1_000_003, start: t(5.5, 0.45, 9.5), best: t(2.5, 0.15, 3.5), sign: t(7.5, 0.65, 21), saturation: t(6.5, 0.45, 13) },
    confidence: {
      collision_rate: { best: [0.05, 0.3], sign: [0.5, 0.8] },
      best_vs_sign: { worse: 1, better: 20, p_value: 0.001, verdict: 'better' },
      best_vs_saturation: { worse: 3, better: 9, p_value: 0.07, verdict: 'unclear' },
      summary: 'Tuned is safer than sign.',
    },
  };

  it('the four rows, training and validation, with intervals where the report has them', () => {
    const r = rows(report);
    assert.deepEqual(r.map((x) => [x.key, x.label]), [['start', 'fuzzy (start)'], ['best', 'fuzzy (tuned)'], ['sign', 'sign'], ['saturation', 'saturation']]);
    assert.deepEqual(r[1], {
      key: 'best', label: 'fuzzy (tuned)', objective: 2,
      training: { collision_rate: 0.1, timeout_rate: 0, omega_tv: 3, objective: 2 },
      validation: { collision_rate: 0.15, timeout_rate: 0.5, omega_tv: 3.5, objective: 2.5 },
      interval: [0.05, 0.3],
    });
    assert.equal(r[0].interval, null);
    assert.equal(r[3].training.timeout_rate, 1, 'no episodes: timeouts over 1, not NaN');
  });

  it('rows of a report without validation or confidence', () => {
    const r = rows({ training: { best: t(1, 0, 0) }, validation: {} });
    assert.equal(r[1].validation, null);
    assert.equal(r[0].training, null);
    assert.equal(r[0].objective, undefined);
    assert.ok(r.every((x) => x.interval === null));
  });

  it('references: the scatter\'s four points, ω variation against collisions', () => {
    assert.deepEqual(references(report), [
      { key: 'sign', label: 'sign', x: 20, y: 0.6 },
      { key: 'saturation', label: 'saturation', x: 12, y: 0.4 },
      { key: 'start', label: 'current (start)', x: 9, y: 0.5 },
      { key: 'best', label: 'tuned', x: 3, y: 0.1 },
    ]);
  });

  it('confidence, validation and the best', () => {
    assert.deepEqual(confidence(report), {
      vsSign: report.confidence.best_vs_sign, vsSaturation: report.confidence.best_vs_saturation, summary: 'Tuned is safer than sign.',
    });
    assert.deepEqual(validation(report), { seed: 1_000_003, episodes: 40 });
    assert.equal(bestFuzzy(report), report.best);
    assert.equal(bestObjective(report), 2);
    assert.equal(improved(report), true);
  });
});
