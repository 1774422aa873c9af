// @ts-check
// The page's side of the tuner's ask/tell loop (crates/fuzzynav-tune through
// the wasm façade, /work/notes/TUNE_API.md): the wasm `Tuner` on this thread
// says which jobs to evaluate (a job is one controller on one seed's
// episodes), the worker pool runs them cut into episode ranges (the pure
// export `evaluateJob(job, start, end)`), and the outcomes are told back job
// by job in the order they were asked. The tuner reduces each job's outcomes
// in index order, so the report does not depend on the number of workers or
// on which worker ran which range, and equals `fuzzynav tune`'s.
//
// Everything about the report's shape that the panel needs is read here, in
// one place: rows, references, validation seed, best controller.

import { ranges } from '../batch/pool.js';

/** Tasks per worker and job: enough to even out episodes of unequal length. */
const TASKS_PER_WORKER = 2;

// ---- the page's limits, defaults and options

/**
 * The limits the page checks a tune's options against (`limits`).
 * @typedef {object} TuneLimits
 * @property {number} max_episodes
 * @property {number} max_budget
 * @property {number} max_seed
 * @property {number} max_finalists
 * @property {string[]} params
 * @property {string[]} fields
 * @property {string[]} starts
 */

/**
 * The CLI's defaults (`defaults`).
 * @typedef {object} TuneDefaults
 * @property {number} seed
 * @property {number} episodes
 * @property {number} budget
 * @property {string} params
 * @property {boolean | undefined} symmetric undefined: the tuner decides
 */

/**
 * The options this module takes: checked ones (options.js) without the
 * page-only `controller`, and with the page-only `general` (the index of a
 * general controller to tune with Tuner.forGeneral). `workers` is read by
 * `run` only.
 * @typedef {object} DriverOptions
 * @property {number} seed
 * @property {number} episodes
 * @property {number} budget
 * @property {string} params
 * @property {number} [workers]
 * @property {boolean} [symmetric]
 * @property {number} [margin]
 * @property {number} [z]
 * @property {number} [tolerance]
 * @property {string} [fields]
 * @property {string} [start]
 * @property {number} [finalists]
 * @property {number | null} [general]
 */

// ---- the shapes the façade hands over: generated from the Rust
// (web/js/types/generated/; crates/fuzzynav-web/src/tune.rs and
// crates/fuzzynav-tune), named here as this module uses them

/** @typedef {import('../types/generated/index.js').Phase} Phase where the tuner is */
/** @typedef {import('../types/generated/index.js').Subject} Subject the paper's controller (a scenario's `fuzzy`) or a general controller's FLL text */
/** @typedef {import('../types/generated/index.js').Terms} Terms a score on a set of episodes and its objective */
/** @typedef {import('../types/generated/index.js').Table} Table a table of the report: the seed and each controller's terms */
/** @typedef {import('../types/generated/index.js').Paired} Paired the tuned controller against another, episode by episode */
/** @typedef {import('../types/generated/index.js').Confidence} Confidence */
/** @typedef {import('../types/generated/index.js').TuneOptions} ReportOptions the options as the report gives them (every default filled in) */
/** The CLI's report, and, where the document names its controllers, which
 *  one was tuned (`controller`, added by the panel).
 *  @typedef {import('../types/generated/index.js').Report & {controller?: string}} Report */
/** @typedef {import('../types/generated/index.js').Candidate} TunerCandidate a candidate as `Tuner.candidates` gives it */
/** @typedef {import('../types/generated/index.js').Progress} Progress `Tuner.progress()` */
/** @typedef {import('../types/generated/index.js').Job} Job a job of `Tuner.ask()`: one controller on one seed's episodes */
/** @typedef {import('../types/generated/index.js').Outcome} Outcome one episode's outcome (`evaluateJob`'s answer is a list of them) */

/** The report's row names.
 *  @typedef {'start' | 'best' | 'sign' | 'saturation'} RowKey */

// ---- what this module hands the panel

/**
 * An evaluated candidate, as `run` reports it.
 * @typedef {object} Evaluation
 * @property {number} index
 * @property {number} objective
 * @property {number} excess
 * @property {number} collision_rate
 * @property {number} timeout_rate
 * @property {number} omega_tv
 * @property {Subject} fuzzy
 */

/**
 * What `run` tells its caller as the tune goes.
 * @typedef {object} RunHooks
 * @property {(candidate: Evaluation) => void} onEvaluation
 * @property {(done: number, best: number | null, phase: Phase) => void} onProgress
 */

/** A row's terms in the panel's words (`rows`).
 *  @typedef {{collision_rate: number, timeout_rate: number, omega_tv: number, objective: number}} RowTerms */

/**
 * A row of the report table (`rows`).
 * @typedef {object} ReportRow
 * @property {RowKey} key
 * @property {string} label
 * @property {number | undefined} objective
 * @property {RowTerms | null} training
 * @property {RowTerms | null} validation
 * @property {[number, number] | null} interval the validation collision rate's 95 % interval
 */

/** A labelled reference point of the scatter (`references`).
 *  @typedef {{key: RowKey, label: string, x: number, y: number}} Reference */

/** The façade's limits (the CLI's): `{max_episodes, max_budget, max_seed,
 *  max_finalists, params, fields, starts}`. The seed's limit is the largest a JS number holds exactly (the
 *  validation seed, seed + validation_offset, must be exact too).
 * @param {Wasm} w
 * @returns {TuneLimits}
 */
export function limits(w) {
  const l = w.tuneLimits();
  return {
    max_episodes: l.max_episodes,
    max_budget: l.max_budget,
    max_seed: Number.MAX_SAFE_INTEGER - l.validation_offset,
    max_finalists: l.max_finalists,
    params: l.params,
    fields: l.fields,
    starts: l.starts,
  };
}

/** The CLI's defaults: `{seed, episodes, budget, params, symmetric}`;
 *  `symmetric` is undefined: the tuner decides from the scenario's controller
 *  (see `resolvedSymmetric`).
 * @param {Wasm} w
 * @returns {TuneDefaults}
 */
export function defaults(w) {
  const l = w.tuneLimits();
  return { seed: 1, episodes: l.default_episodes, budget: l.default_budget, params: l.default_params, symmetric: undefined };
}

/** Whether the tuner keeps ω odd in e for this scenario when `symmetric` is
 *  not given (it does whenever the search's start is mirrored); null if the
 *  options are not valid for it.
 * @param {Wasm} w
 * @param {Scenario} scenario
 * @param {DriverOptions} options
 * @returns {boolean | null}
 */
export function resolvedSymmetric(w, scenario, options) {
  if (typeof w.Tuner !== 'function') return null;
  try {
    const t = new w.Tuner(scenario, tunerOptions({ ...options, symmetric: undefined }));
    try {
      return Boolean(t.options().symmetric);
    } finally {
      t.free();
    }
  } catch {
    return null;
  }
}

/** The core's own check of the options on this scenario (params it lacks, …): one line, or null.
 * @param {Wasm} w
 * @param {Scenario} scenario
 * @param {DriverOptions} options
 * @returns {string | null}
 */
export function validate(w, scenario, options) {
  if (typeof w.Tuner !== 'function') return 'this build of the page has no tuner';
  try {
    makeTuner(w, scenario, options).free();
    return null;
  } catch (err) {
    return String(err.message || err);
  }
}

/** The wasm tuner for `scenario`: of its general fuzzy controller at index
 *  `options.general` (a page-only option; spec §16, `Tuner.forGeneral`, as
 *  `fuzzynav tune --controller NAME` of a general one), else of its
 *  top-level `fuzzy`.
 * @param {Wasm} w
 * @param {Scenario} scenario
 * @param {DriverOptions} options
 * @returns {InstanceType<Wasm['Tuner']>}
 */
function makeTuner(w, scenario, options) {
  const o = tunerOptions(options);
  if (options.general !== undefined && options.general !== null) return w.Tuner.forGeneral(scenario, options.general, o);
  return new w.Tuner(scenario, o);
}

/** The options the wasm tuner takes: the page-only `workers` left out, and
 *  every option not given left out, so the tuner's own default applies.
 * @param {DriverOptions} o
 * @returns {Record<string, unknown>} the façade's TuneOptions
 */
function tunerOptions(o) {
  /** @type {Record<string, unknown>} */
  const t = { seed: o.seed, episodes: o.episodes, budget: o.budget, params: o.params };
  /** @type {(keyof DriverOptions)[]} */
  const optional = ['symmetric', 'margin', 'z', 'tolerance', 'fields', 'start', 'finalists'];
  for (const k of optional) if (o[k] !== undefined) t[k] = o[k];
  return t;
}

/**
 * Runs the whole tune. `hooks.onEvaluation(candidate)` gets every evaluated
 * candidate `{index, objective, collision_rate, omega_tv, excess, fuzzy}` in
 * evaluation order; `hooks.onProgress(done, best)` after every finished range.
 * `control.stop` (set by the caller) asks the tuner to stop the search and
 * validate the best so far. Resolves to the report.
 * @param {Wasm} w
 * @param {Pick<import('../batch/pool.js').WorkerPool, 'map'>} pool
 * @param {Scenario} scenario
 * @param {DriverOptions & {workers: number}} options
 * @param {RunHooks} hooks
 * @param {{stop?: boolean}} [control]
 * @returns {Promise<Report>}
 */
export async function run(w, pool, scenario, options, hooks, control = {}) {
  const tuner = makeTuner(w, scenario, options);
  const n = options.workers;
  let seen = 0;
  const publish = () => {
    /** @type {TunerCandidate[]} */
    const cands = tuner.candidates(seen);
    for (const c of cands) {
      hooks.onEvaluation({
        index: c.evaluation,
        objective: c.training.objective,
        excess: c.training.excess,
        collision_rate: c.training.collision_rate,
        timeout_rate: c.training.timeouts / Math.max(1, c.training.episodes),
        omega_tv: c.training.mean_omega_total_variation,
        fuzzy: c.fuzzy,
      });
    }
    seen += cands.length;
    /** @type {Progress} */
    const p = tuner.progress();
    hooks.onProgress(p.evaluations, p.best_objective ?? null, p.phase);
  };
  try {
    for (;;) {
      if (control.stop) tuner.stop();
      /** @type {Job[]} */
      const jobs = tuner.ask();
      if (!jobs.length) break;
      /** Episode ranges of the jobs; `job` is the index in `jobs`.
       * @type {{job: number, fn: string, args: [Job, number, number]}[]} */
      const tasks = [];
      for (const [j, job] of jobs.entries()) {
        // A few parts per worker, not the batch's dozen: every task carries
        // and parses the whole job (scenario and controller), which cost
        // the page's tuner twice the CLI's time with 23 tasks per job.
        for (const [start, count] of ranges(job.config.episodes, Math.ceil(job.config.episodes / (TASKS_PER_WORKER * n)))) tasks.push({ job: j, fn: 'evaluateJob', args: [job, start, start + count] });
      }
      /** Each task's outcomes, in the order of `tasks`. @type {Outcome[][]} */
      let parts;
      try {
        parts = await pool.map(tasks, n, () => {}, { what: 'tune' });
      } catch (err) {
        // Stop: the candidates in flight are dropped (the tuner's rule, so
        // the report does not depend on which had finished); go on to the
        // validation of the best so far.
        if (control.stop && err.name === 'CancelledError') continue;
        throw err;
      }
      const outcomes = jobs.map(() => /** @type {Outcome[]} */ ([]));
      tasks.forEach((t, k) => { for (const o of parts[k]) outcomes[t.job].push(o); });
      jobs.forEach((job, j) => tuner.tell(job.id, outcomes[j]));
      publish();
    }
    return tuner.report();
  } finally {
    tuner.free();
  }
}

/** The tuned controller of a report.
 * @param {Report} report
 * @returns {Subject}
 */
export function bestFuzzy(report) {
  return report.best;
}

/** The tuned controller's training objective.
 * @param {Report} report
 * @returns {number}
 */
export function bestObjective(report) {
  return report.training.best.objective;
}

/** Whether a candidate beat the scenario's controller (else it is kept).
 * @param {Report} report
 * @returns {boolean}
 */
export function improved(report) {
  return report.improved;
}

/** The validation seed and its episode count.
 * @param {Report} report
 * @returns {{seed: number, episodes: number}}
 */
export function validation(report) {
  return { seed: report.validation.seed, episodes: report.options.episodes };
}

/** A row's terms in the panel's words; null without terms.
 * @param {Terms | undefined} t
 * @returns {RowTerms | null}
 */
function terms(t) {
  if (!t) return null;
  return { collision_rate: t.collision_rate, timeout_rate: t.timeouts / Math.max(1, t.episodes), omega_tv: t.mean_omega_total_variation, objective: t.objective };
}

/** The report's four rows: start, best, sign, saturation, training and
 *  validation, with the validation collision rate's Wilson 95 % interval.
 * @param {Report} report
 * @returns {ReportRow[]}
 */
export function rows(report) {
  /** @type {[RowKey, string][]} */
  const named = [['start', 'fuzzy (start)'], ['best', 'fuzzy (tuned)'], ['sign', 'sign'], ['saturation', 'saturation']];
  return named.map(([key, label]) => ({
    key, label,
    objective: report.training[key]?.objective,
    training: terms(report.training[key]),
    validation: terms(report.validation[key]),
    interval: report.confidence?.collision_rate?.[key] ?? null,
  }));
}

/** How sure the validation is: the tuned controller against sign and
 *  saturation, episode by episode (`{worse, better, p_value, verdict}` each),
 *  and the report's sentence about them.
 * @param {Report} report
 * @returns {{vsSign: Paired, vsSaturation: Paired, summary: string}}
 */
export function confidence(report) {
  const c = report.confidence;
  return { vsSign: c.best_vs_sign, vsSaturation: c.best_vs_saturation, summary: c.summary };
}

/** The scatter's labelled reference points (training episodes).
 * @param {Report} report
 * @returns {Reference[]}
 */
export function references(report) {
  const t = report.training;
  /** @type {[RowKey, string][]} */
  const named = [
    ['sign', 'sign'], ['saturation', 'saturation'], ['start', 'current (start)'], ['best', 'tuned'],
  ];
  return named.map(([key, label]) => ({ key, label, x: t[key].mean_omega_total_variation, y: t[key].collision_rate }));
}

// ---- a report in words and numbers -------------------------------------------

/** A number to `digits` places; '—' when absent.
 * @param {number | null | undefined} v
 * @param {number} digits */
export function num(v, digits) {
  if (v === null || v === undefined) return '—';
  return Number.isFinite(v) ? v.toFixed(digits) : String(v);
}

/** A rate in per cent; '—' when not a number.
 * @param {number | null | undefined} v */
export function pct(v) {
  return Number.isFinite(v) ? `${(100 * v).toFixed(1)} %` : '—';
}

/** The verdict of a report in one word (`worse` than either reference,
 *  else `indistinguishable` from both, else `safer` than at least one;
 *  `none` without a report's confidence) and in sentences.
 * @param {Report | null} report the tuner's report, or null
 * @returns {{verdict: 'none' | 'worse' | 'indistinguishable' | 'safer', text: string}} */
export function verdictOf(report) {
  if (!report || !report.confidence) return { verdict: 'none', text: '' };
  const c = confidence(report);
  /** The tuned controller against `other`, in a sentence.
   * @param {Paired} p
   * @param {string} other
   */
  const say = (p, other) => {
    const counts = `it collided alone in ${p.worse} validation episodes, ${other} alone in ${p.better}; exact McNemar p = ${num(p.p_value, 3)}`;
    if (p.verdict === 'less safe') return `Worse than ${other}: the tuned controller collides more often (${counts}).`;
    if (p.verdict === 'safer') return `Safer than ${other} (${counts}).`;
    return `Not distinguishable from ${other} in safety on these episodes (${counts}).`;
  };
  const both = [c.vsSign, c.vsSaturation];
  const verdict = both.some((p) => p.verdict === 'less safe') ? 'worse' : both.every((p) => p.verdict === 'not distinguishable') ? 'indistinguishable' : 'safer';
  return { verdict, text: `${say(c.vsSign, 'sign')} ${say(c.vsSaturation, 'saturation')}` };
}
