// @ts-check
// Keeping and sharing the scenario: the URL hash (#s=<base64url of the JSON>)
// and localStorage. Every source is parsed by the core's validator
// (parseScenario); anything unreadable falls back, visibly, and its raw text is
// kept for the user to copy or download.

export const STORAGE_KEY = 'fuzzynav.scenario.v1';
export const CORRUPT_KEY = 'fuzzynav.scenario.unreadable';
/** Beside the saved scenario: the name of the preset it is, unedited, when
 *  it is one (web/js/boot/first-frame.js reads it before any wasm could
 *  compare documents, and checks it against the preset itself). */
export const PRESET_KEY = 'fuzzynav.scenario.preset';
/** The scenario a first visit starts with. */
export const DEFAULT_PRESET = 'paper-static';

/** Where the scenario is kept: a URL hash and a storage.
 *  @typedef {{hash: string, storage: Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>}} Where */
/** A scenario that could not be read: where from, why, and its text.
 *  @typedef {{source: 'link' | 'storage', error: string, raw: string}} Problem */
/**
 * What to start with. `doc` is null only with `wants` (the text needs the
 * whole module); `source` says where `doc` came from.
 * @typedef {object} Initial
 * @property {Scenario | null} doc
 * @property {'link' | 'storage' | 'default'} source
 * @property {Problem[]} problems
 * @property {boolean} [wants]
 */

/**
 * Where the scenario is kept: the page's URL hash and localStorage. Getters,
 * so that a disabled storage throws where it is read (inside the try below).
 * The unit tests, which have no browser, pass their own `{hash, storage}`.
 * @type {Where}
 */
const PAGE = {
  get hash() { return location.hash; },
  get storage() { return localStorage; },
};

/** `text` as UTF-8, in base64url without padding.
 * @param {string} text
 * @returns {string}
 */
export function base64urlEncode(text) {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) {
    bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  }
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** Decodes base64url to text; throws on bad characters or invalid UTF-8.
 * @param {string} s
 * @returns {string}
 */
export function base64urlDecode(s) {
  if (!/^[A-Za-z0-9_-]*$/.test(s)) throw new Error('the link\'s scenario is not valid base64url');
  const b64 = s.replace(/-/g, '+').replace(/_/g, '/') + '==='.slice((s.length + 3) % 4);
  let bin;
  try {
    bin = atob(b64);
  } catch {
    throw new Error('the link\'s scenario is not valid base64url');
  }
  const bytes = Uint8Array.from(bin, (c) => c.charCodeAt(0));
  return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
}

/** The `s` parameter of the hash, or null when the hash holds no scenario.
 * @param {string} [hash]
 * @returns {string | null}
 */
export function hashScenarioParam(hash = location.hash) {
  const body = hash.replace(/^#/, '');
  if (!body) return null;
  for (const part of body.split('&')) {
    const eq = part.indexOf('=');
    if (eq > 0 && part.slice(0, eq) === 's') return part.slice(eq + 1);
  }
  return null;
}

/** The URL hash that holds the scenario `json`.
 * @param {string} json
 * @returns {string}
 */
export function hashFor(json) {
  return '#s=' + base64urlEncode(json);
}

/** The saved scenario's text, or null when there is none (or no storage).
 * @param {Where} [where]
 * @returns {string | null}
 */
export function readStorage(where = PAGE) {
  try {
    return where.storage.getItem(STORAGE_KEY);
  } catch {
    return null; // storage disabled: nothing to restore
  }
}

/** Saves the scenario's text; returns whether the storage took it.
 * @param {string} json
 * @param {Where} [where]
 * @returns {boolean}
 */
export function writeStorage(json, where = PAGE) {
  try {
    where.storage.setItem(STORAGE_KEY, json);
    return true;
  } catch {
    return false;
  }
}

/** Notes which preset the saved scenario is, unedited (`name`), or that
 *  it is none (null); best effort, like the save itself.
 * @param {string | null} name
 * @param {Where} [where]
 */
export function writePresetMark(name, where = PAGE) {
  try {
    if (name) where.storage.setItem(PRESET_KEY, name);
    else where.storage.removeItem(PRESET_KEY);
  } catch { /* storage disabled or full: the next visit boots on the lean module */ }
}

/** The preset the saved scenario was noted to be (`writePresetMark`), or null.
 * @param {Where} [where]
 * @returns {string | null}
 */
export function readPresetMark(where = PAGE) {
  try {
    return where.storage.getItem(PRESET_KEY);
  } catch {
    return null;
  }
}

/** Moves an unreadable entry aside so it is not lost when the next edit saves.
 * @param {string} raw
 * @param {Where} [where]
 */
export function keepUnreadable(raw, where = PAGE) {
  try {
    where.storage.setItem(CORRUPT_KEY, raw);
  } catch { /* best effort */ }
}

/**
 * Picks the scenario to start with: URL hash first, then localStorage, then
 * the default preset. Returns {doc, source, problems: [{source, error, raw}]}.
 * `wants(text)`: whether a text needs another module than `wasm` (a general
 * fuzzy controller on the lean one); the first that does is not parsed but
 * answered with `{wants: true}`, and the caller asks again on that module.
 * @param {Pick<LeanWasm, 'parseScenario' | 'preset'>} wasm
 * @param {string} defaultPreset a preset's name
 * @param {Where} [where]
 * @param {((text: string) => boolean) | null} [wants]
 * @returns {Initial}
 */
export function loadInitial(wasm, defaultPreset, where = PAGE, wants = null) {
  /** @type {Problem[]} */
  const problems = [];
  const param = hashScenarioParam(where.hash);
  if (param !== null) {
    let text = null;
    try {
      text = base64urlDecode(decodeURIComponent(param));
      if (wants?.(text)) return { wants: true, doc: null, source: 'link', problems };
      return { doc: wasm.parseScenario(text), source: 'link', problems };
    } catch (err) {
      problems.push({ source: 'link', error: err.message || String(err), raw: text ?? where.hash });
    }
  }
  const stored = readStorage(where);
  if (stored !== null) {
    if (wants?.(stored)) return { wants: true, doc: null, source: 'storage', problems };
    try {
      return { doc: wasm.parseScenario(stored), source: 'storage', problems };
    } catch (err) {
      problems.push({ source: 'storage', error: err.message || String(err), raw: stored });
      keepUnreadable(stored, where);
    }
  }
  return { doc: wasm.preset(defaultPreset), source: 'default', problems };
}
