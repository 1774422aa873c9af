// Unit tests of web/js/tune/options.js (the Tune panel's options, checked
// in one place for the form and for playground.tune) and of a report's
// verdict in words (web/js/tune/driver.js). Pure functions: no wasm, no DOM.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { checkInt, checkOptions, MAX_WORKERS, OPTION_NAMES } from '../js/tune/options.js';
import { verdictOf, num, pct } from '../js/tune/driver.js';

const L = {
  max_episodes: 2000, max_budget: 500, max_seed: 1e9, max_finalists: 8,
  params: ['all', 'consequents'], fields: ['mixed', 'batch'], starts: ['saturation', 'current'],
};
const D = { seed: 1, episodes: 600, budget: 150, params: 'all', symmetric: undefined };
const check = (o) => checkOptions(o, L, D, 2);

describe('checkInt', () => {
  it('accepts whole numbers in range, as text or numbers', () => {
    assert.equal(checkInt('seed', '7', 0, 10), null);
    assert.equal(checkInt('seed', 10, 0, 10), null);
    assert.equal(checkInt('seed', ' 0 ', 0, 10), null);
  });
  it('names the field for text, fractions, blanks and out-of-range values', () => {
    assert.equal(checkInt('seed', 'x', 0, 10), 'seed must be a whole number, got "x"');
    assert.equal(checkInt('seed', '1.5', 0, 10), 'seed must be a whole number, got "1.5"');
    assert.equal(checkInt('budget', '', 1, 10), 'budget must be a whole number, got ""');
    assert.equal(checkInt('budget', 11, 1, 10), 'budget must be between 1 and 10, got 11');
    assert.equal(checkInt('budget', 0, 1, 10), 'budget must be between 1 and 10, got 0');
  });
});

describe('checkOptions', () => {
  it('fills in the defaults, the worker count given, and leaves symmetry to the tuner', () => {
    assert.deepEqual(check({}), { options: { params: 'all', episodes: 600, budget: 150, seed: 1, workers: 2 } });
  });
  it('turns the form\'s texts into numbers and keeps what was set', () => {
    const { options } = check({ episodes: '40', budget: '12', seed: '3', workers: '1', margin: '0.02', z: '2', tolerance: '0.1', fields: 'batch', start: 'current', finalists: '0', symmetric: false, controller: 'mamdani' });
    assert.deepEqual(options, { params: 'all', controller: 'mamdani', symmetric: false, margin: 0.02, z: 2, tolerance: 0.1, fields: 'batch', start: 'current', episodes: 40, budget: 12, seed: 3, workers: 1, finalists: 0 });
  });
  it('answers each bad field with one line naming it', () => {
    const cases = [
      [{ params: 'weights' }, 'params must be one of all, consequents, got "weights"'],
      [{ symmetric: 'yes' }, 'symmetric must be true or false, got "yes"'],
      [{ episodes: 2001 }, 'episodes must be between 1 and 2000, got 2001'],
      [{ budget: 'lots' }, 'budget must be a whole number, got "lots"'],
      [{ seed: -1 }, 'seed must be between 0 and 1000000000, got -1'],
      [{ workers: MAX_WORKERS + 1 }, `workers must be between 1 and ${MAX_WORKERS}, got ${MAX_WORKERS + 1}`],
      [{ margin: '0.6' }, 'margin must be a number between 0 and 0.5, got "0.6"'],
      [{ margin: '' }, 'margin must be a number between 0 and 0.5, got ""'],
      [{ z: 6 }, 'z must be a number between 0 and 5, got "6"'],
      [{ tolerance: 'NaN' }, 'tolerance must be a number between 0 and 0.5, got "NaN"'],
      [{ fields: 'open' }, 'fields must be one of mixed, batch, got "open"'],
      [{ start: 'zero' }, 'start must be one of saturation, current, got "zero"'],
      [{ finalists: 9 }, 'finalists must be between 0 and 8, got 9'],
      [{ controller: 3 }, 'controller must be a controller\'s name, got 3'],
      [{ episode: 10 }, 'unknown tune option "episode"'],
    ];
    for (const [o, why] of cases) assert.deepEqual(check(o), { error: why }, JSON.stringify(o));
  });
  it('knows every option it checks by name', () => {
    for (const k of OPTION_NAMES) assert.ok(!('error' in check({ [k]: undefined })), k);
  });
});

describe('verdictOf', () => {
  const report = (sign, sat) => ({ confidence: { best_vs_sign: sign, best_vs_saturation: sat, summary: '' } });
  const p = (worse, better, p_value, verdict) => ({ worse, better, p_value, verdict });
  it('is none without a report or its confidence', () => {
    assert.deepEqual(verdictOf(null), { verdict: 'none', text: '' });
    assert.deepEqual(verdictOf({}), { verdict: 'none', text: '' });
  });
  it('is worse when less safe than either reference, and says so first', () => {
    const v = verdictOf(report(p(20, 5, 0.004, 'less safe'), p(3, 3, 1, 'not distinguishable')));
    assert.equal(v.verdict, 'worse');
    assert.match(v.text, /^Worse than sign: the tuned controller collides more often \(it collided alone in 20 validation episodes, sign alone in 5; exact McNemar p = 0\.004\)\./);
    assert.match(v.text, /Not distinguishable from saturation in safety/);
  });
  it('is indistinguishable only when both are', () => {
    assert.equal(verdictOf(report(p(7, 13, 0.26, 'not distinguishable'), p(3, 2, 1, 'not distinguishable'))).verdict, 'indistinguishable');
    assert.equal(verdictOf(report(p(3, 12, 0.035, 'safer'), p(2, 2, 1, 'not distinguishable'))).verdict, 'safer');
  });
});

describe('numbers as shown', () => {
  it('gives a dash for what is missing', () => {
    assert.equal(num(null, 2), '—');
    assert.equal(num(1 / 3, 2), '0.33');
    assert.equal(num(NaN, 2), 'NaN');
    assert.equal(pct(0.0983), '9.8 %');
    assert.equal(pct(undefined), '—');
  });
});
