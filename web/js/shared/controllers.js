// @ts-check
// The entries of a scenario's `controllers` (spec §12): a kind's name
// ("fuzzy", today's meaning) or, in a version 3 document, a named controller
// {name, kind, fuzzy | boundary}. The page reads every entry through these,
// so a robot is named by its name and coloured by its kind everywhere.

/** @typedef {import('../types/scenario').ControllerEntry} ControllerEntry */
/** @typedef {import('../types/scenario').ControllerKind} ControllerKind */

/** The entry's name (what the legend, the plots and the metrics call the robot).
 * @param {ControllerEntry} c
 * @returns {string} */
export function ctlName(c) {
  return typeof c === 'string' ? c : c.name;
}

/** The entry's kind (its control law, and its colour on the page).
 * @param {ControllerEntry} c
 * @returns {ControllerKind} */
export function ctlKind(c) {
  return typeof c === 'string' ? c : c.kind;
}

/** Whether an entry is a general fuzzy controller (spec §16: an object with
 *  `fll`, run by the general engine of the page's whole wasm module).
 * @param {ControllerEntry} c */
export function isGeneral(c) {
  return typeof c !== 'string' && typeof c?.fll === 'string';
}

/** Whether a document, or a JSON text of one (or of a lesson, whose scenes
 *  are documents), has a general fuzzy controller anywhere: what the lean
 *  first-frame module cannot run. Text that is not JSON has none.
 * @param {unknown} input */
export function needsGeneralEngine(input) {
  let obj = input;
  if (typeof input === 'string') {
    if (!input.includes('"fll"')) return false;
    try { obj = JSON.parse(input); } catch { return false; }
  }
  /** @param {unknown} v @returns {boolean} */
  const has = (v) => {
    if (Array.isArray(v)) return v.some(has);
    if (v === null || typeof v !== 'object') return false;
    const o = /** @type {{fll?: unknown, name?: unknown}} */ (v);
    if (typeof o.fll === 'string' && typeof o.name === 'string') return true;
    return Object.values(v).some(has);
  };
  return has(obj);
}

/** Whether a list has named controllers (objects). The page's on/off boxes
 *  edit lists of kind names only; they leave such a list as it is rather than
 *  replace the user's named controllers with kind names.
 * @param {ControllerEntry[]} list */
export function hasNamed(list) {
  return list.some((c) => typeof c !== 'string');
}

// ---- editing the list (spec §12: add, duplicate, rename, remove) -----------
//
// Each of these changes a copy of the document that App.edit hands it; the
// wasm validator then has the last word (names, uniqueness, at most 8), so
// the page keeps no copy of the core's rules. An edit that creates an object
// entry raises the document to version 3, which objects need.

/** @typedef {import('../types/scenario').NamedController} NamedController */
/** @typedef {import('../types/scenario').FuzzyController} FuzzyController */

/** Version 3: what a list with objects needs (never lowered).
 * @param {Scenario} doc */
function needsObjects(doc) {
  doc.version = Math.max(doc.version ?? 1, 3);
}

/** A name not yet used in `list`: `base` itself if free (and `tryBase`),
 *  else `<stem>-2`, `<stem>-3`, … where the stem is `base` without a trailing
 *  `-N`, cut so the name keeps to `maxLen` characters (`fuzzy-2` duplicated
 *  gives `fuzzy-3`, not `fuzzy-2-2`).
 * @param {ControllerEntry[]} list
 * @param {string} base
 * @param {number} maxLen
 * @param {boolean} [tryBase]
 * @returns {string} */
export function freshName(list, base, maxLen, tryBase = false) {
  const used = new Set(list.map(ctlName));
  if (tryBase && !used.has(base)) return base;
  const stem = base.replace(/-\d+$/, '') || base;
  for (let n = 2; ; n++) {
    const suffix = `-${n}`;
    const name = stem.slice(0, maxLen - suffix.length) + suffix;
    if (!used.has(name)) return name;
  }
}

/** Appends a controller of `kind`: the kind's name as a string entry when
 *  that name is free (so a list of kind names stays one, and its document's
 *  version is not raised), else an object `{name: "<kind>-N", kind}` run
 *  with the top-level parameters.
 * @param {Scenario} doc
 * @param {ControllerKind} kind
 * @param {number} maxLen
 * @returns {number} the new entry's index */
export function addController(doc, kind, maxLen) {
  const list = doc.controllers;
  if (!list.some((c) => ctlName(c) === kind)) {
    list.push(kind);
  } else {
    list.push({ name: freshName(list, kind, maxLen), kind });
    needsObjects(doc);
  }
  return list.length - 1;
}

/** Inserts a copy of entry `i` after it, as an object under a fresh name,
 *  with the entry's own `fuzzy` / `boundary` if it has them (a string entry
 *  has none: the copy runs the top-level parameters too).
 * @param {Scenario} doc
 * @param {number} i
 * @param {number} maxLen
 * @returns {number} the copy's index */
export function duplicateController(doc, i, maxLen) {
  const list = doc.controllers;
  const src = list[i];
  /** @type {NamedController} */
  const copy = typeof src === 'string' ? { name: '', kind: src } : structuredClone(src);
  copy.name = freshName(list, ctlName(src), maxLen);
  list.splice(i + 1, 0, copy);
  needsObjects(doc);
  return i + 1;
}

/** Renames entry `i` to `name`, as typed (the validator judges it). A string
 *  entry becomes the object `{name, kind}`, which runs exactly as before.
 * @param {Scenario} doc
 * @param {number} i
 * @param {string} name */
export function renameController(doc, i, name) {
  const c = doc.controllers[i];
  if (ctlName(c) === name) return;
  if (typeof c === 'string') doc.controllers[i] = { name, kind: c };
  else c.name = name;
  needsObjects(doc);
}

/** Removes entry `i`, unless it is the last one (a document runs at least one).
 * @param {Scenario} doc
 * @param {number} i */
export function removeController(doc, i) {
  if (doc.controllers.length > 1) doc.controllers.splice(i, 1);
}

// ---- an entry's parameters ---------------------------------------------------

/** The fuzzy controller entry `i` runs: its own, or the document's top-level
 *  one (a string entry, an object without `fuzzy`, or no entry: `i` null).
 * @param {Scenario} doc
 * @param {number | null} i
 * @returns {FuzzyController} */
export function fuzzyOf(doc, i) {
  const c = i === null ? undefined : doc.controllers[i];
  return (c && typeof c !== 'string' && c.fuzzy) || doc.fuzzy;
}

/** Where an edit of entry `i`'s fuzzy controller goes, in a copy of the
 *  document being edited: a named fuzzy entry's own `fuzzy`, made from the
 *  top-level one on its first edit; otherwise the top-level `fuzzy` (what a
 *  string entry `"fuzzy"` runs).
 * @param {Scenario} doc
 * @param {number | null} i
 * @returns {FuzzyController} */
export function writableFuzzy(doc, i) {
  const c = i === null ? undefined : doc.controllers[i];
  // A general controller has no sets of the paper's shape (its `fll` is
  // its whole law): edits of sets go to the top-level `fuzzy`.
  if (c && typeof c !== 'string' && c.kind === 'fuzzy' && !isGeneral(c)) {
    if (!c.fuzzy) c.fuzzy = structuredClone(doc.fuzzy);
    return c.fuzzy;
  }
  return doc.fuzzy;
}

/** The saturation boundary entry `i` runs (its own or the top-level one), rad.
 * @param {Scenario} doc
 * @param {number} i */
export function boundaryOf(doc, i) {
  const c = doc.controllers[i];
  return (c && typeof c !== 'string' && c.boundary) || doc.saturation.boundary;
}

/** Indices of the fuzzy entries, in list order.
 * @param {ControllerEntry[]} list
 * @returns {number[]} */
export function fuzzyEntries(list) {
  return list.flatMap((c, i) => (ctlKind(c) === 'fuzzy' ? [i] : []));
}

/** The fuzzy entry a picker that last showed `name` at `index` means now:
 *  the entry of that name, else the fuzzy entry at that index (a rename or
 *  an undo of one), else the first fuzzy entry, else null (no fuzzy
 *  controller runs: the editor edits the top-level `fuzzy`).
 * @param {ControllerEntry[]} list
 * @param {string | null} name
 * @param {number | null} index
 * @returns {number | null} */
export function resolveFuzzy(list, name, index) {
  const fuzzy = fuzzyEntries(list);
  const byName = fuzzy.find((i) => ctlName(list[i]) === name);
  if (byName !== undefined) return byName;
  if (index !== null && fuzzy.includes(index)) return index;
  return fuzzy.length ? fuzzy[0] : null;
}

/** The document as the one fuzzy controller `i` sees it: its fuzzy
 *  parameters in the top-level `fuzzy`, so the wasm functions that read the
 *  top-level controller (curves, memberships, activations, the tuner) work
 *  on entry `i` (what `fuzzynav tune --controller NAME` does).
 * @param {Scenario} doc
 * @param {number | null} i
 * @returns {Scenario} */
export function withFuzzyOf(doc, i) {
  const f = fuzzyOf(doc, i);
  return f === doc.fuzzy ? doc : { ...doc, fuzzy: f };
}

/** Puts `fuzzy` where entry `i`'s fuzzy controller comes from: its own
 *  `fuzzy` for an object, the top-level one for a string entry or none
 *  (`fuzzynav tune --out`'s rule, spec §12).
 * @param {Scenario} doc a copy being edited
 * @param {number | null} i
 * @param {FuzzyController | string} fuzzy a general controller's: its FLL text */
export function setFuzzyOf(doc, i, fuzzy) {
  const c = i === null ? undefined : doc.controllers[i];
  // A general controller's tuned form is its FLL text (`tune --out`).
  if (typeof fuzzy === 'string') {
    if (c && typeof c !== 'string') c.fll = fuzzy;
    return;
  }
  if (c && typeof c !== 'string') c.fuzzy = structuredClone(fuzzy);
  else doc.fuzzy = structuredClone(fuzzy);
}

/** The document without entry `i`'s own fuzzy parameters and the top-level
 *  ones, so two documents can be compared for what a tune of `i` reads
 *  besides the controller it tunes (which Apply writes, in either place).
 * @param {Scenario} doc
 * @param {number | null} i */
export function withoutFuzzyOf(doc, i) {
  const d = structuredClone(doc);
  const c = i === null ? undefined : d.controllers[i];
  if (c && typeof c !== 'string') { delete c.fuzzy; delete c.fll; }
  d.fuzzy = null;
  return d;
}
