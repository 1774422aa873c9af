// @ts-check
// The Tune panel's options, checked: the form's fields and
// `playground.tune`'s object go through one function, which answers bad
// input with one line naming the field and changes nothing. Pure, so it is
// unit-tested without a browser (web/test/tune-options.test.mjs).

/** Most workers the panel starts. */
export const MAX_WORKERS = 64;

/**
 * A tune's options once checked (`checkOptions`): numbers and booleans, the
 * defaults filled in where the tuner has none of its own to apply.
 * @typedef {object} TuneOptions
 * @property {string} params
 * @property {number} episodes
 * @property {number} budget
 * @property {number} seed
 * @property {number} workers
 * @property {boolean} [symmetric]
 * @property {number} [margin]
 * @property {number} [z]
 * @property {number} [tolerance]
 * @property {string} [fields]
 * @property {string} [start]
 * @property {number} [finalists]
 * @property {string} [controller] the name of the fuzzy controller to tune
 */

/** Why an input's text is not a whole number in [lo, hi], in one line naming `field`; null if it is.
 * @param {string} field
 * @param {unknown} text a field's text, or whatever the console passed
 * @param {number} lo
 * @param {number} hi
 * @returns {string | null}
 */
export function checkInt(field, text, lo, hi) {
  const t = String(text ?? '').trim();
  const v = Number(t);
  if (t === '' || !Number.isFinite(v) || !Number.isInteger(v)) return `${field} must be a whole number, got ${JSON.stringify(String(text ?? ''))}`;
  if (v < lo || v > hi) return `${field} must be between ${lo} and ${hi}, got ${v}`;
  return null;
}

/** The names a tune's options may have (`playground.tune`'s and the form's). */
export const OPTION_NAMES = ['params', 'episodes', 'budget', 'seed', 'workers', 'symmetric', 'margin', 'z', 'tolerance', 'fields', 'start', 'finalists', 'controller'];

/** Checks a tune's options given as text or numbers (the form's fields, or
 *  `playground.tune`'s object), against the tuner's limits and defaults
 *  (driver.limits, driver.defaults). Returns `{options}`, the checked
 *  values as numbers and booleans with the defaults filled in, or
 *  `{error}`, one line naming the first bad field.
 * @param {Record<string, any>} o
 * @param {import('./driver.js').TuneLimits} L the tuner's limits
 * @param {import('./driver.js').TuneDefaults} d the tuner's defaults
 * @param {number} workers the default worker count
 * @returns {{options?: TuneOptions, error?: string}} */
export function checkOptions(o, L, d, workers) {
  /** `o[k]`, or `def` when it is not given.
   * @param {string} k
   * @param {unknown} def
   */
  const pick = (k, def) => (o[k] === undefined || o[k] === null ? def : o[k]);
  const params = pick('params', d.params);
  if (!L.params.includes(params)) return { error: `params must be one of ${L.params.join(', ')}, got ${JSON.stringify(params)}` };
  const symmetric = pick('symmetric', d.symmetric);
  if (symmetric !== undefined && typeof symmetric !== 'boolean') return { error: `symmetric must be true or false, got ${JSON.stringify(symmetric)}` };
  /** Whole-number options: name, value as given, lowest, highest.
   * @type {[string, unknown, number, number][]} */
  const ints = [
    ['episodes', pick('episodes', d.episodes), 1, L.max_episodes],
    ['budget', pick('budget', d.budget), 1, L.max_budget],
    ['seed', pick('seed', d.seed), 0, L.max_seed],
    ['workers', pick('workers', workers), 1, MAX_WORKERS],
  ];
  /** The checked options, field by field (a TuneOptions once complete).
   * @type {Record<string, string | number | boolean>} */
  const out = { params };
  if (o.controller !== undefined && o.controller !== null) {
    if (typeof o.controller !== 'string') return { error: `controller must be a controller's name, got ${JSON.stringify(o.controller)}` };
    out.controller = o.controller;
  }
  if (symmetric !== undefined) out.symmetric = symmetric;
  const margin = o.margin;
  if (margin !== undefined && margin !== null) {
    const t = String(margin).trim();
    const m = Number(t);
    if (t === '' || !Number.isFinite(m) || m < 0 || m > 0.5) return { error: `margin must be a number between 0 and 0.5, got ${JSON.stringify(String(margin))}` };
    out.margin = m;
  }
  for (const [name, hi] of /** @type {[string, number][]} */ ([['z', 5], ['tolerance', 0.5]])) {
    const v = o[name];
    if (v === undefined || v === null) continue;
    const t = String(v).trim();
    const m = Number(t);
    if (t === '' || !Number.isFinite(m) || m < 0 || m > hi) return { error: `${name} must be a number between 0 and ${hi}, got ${JSON.stringify(String(v))}` };
    out[name] = m;
  }
  for (const [name, list] of /** @type {[string, string[]][]} */ ([['fields', L.fields], ['start', L.starts]])) {
    const v = o[name];
    if (v === undefined || v === null) continue;
    if (!list.includes(v)) return { error: `${name} must be one of ${list.join(', ')}, got ${JSON.stringify(v)}` };
    out[name] = v;
  }
  if (o.finalists !== undefined && o.finalists !== null) ints.push(['finalists', o.finalists, 0, L.max_finalists]);
  for (const [name, v, lo, hi] of ints) {
    const err = checkInt(name, v, lo, hi);
    if (err) return { error: err };
    out[name] = Number(v);
  }
  const unknown = Object.keys(o).filter((k) => !OPTION_NAMES.includes(k));
  if (unknown.length) return { error: `unknown tune option ${JSON.stringify(unknown[0])}` };
  return { options: /** @type {TuneOptions} */ (out) };
}
