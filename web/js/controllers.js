// @ts-check
// The entries of a scenario's `controllers` (spec §12): a kind's name
// ("fuzzy", today's meaning) or, in a version 3 document, a named controller
// {name, kind, fuzzy | boundary}. The page reads every entry through these,
// so a robot is named by its name and coloured by its kind everywhere.

/** @typedef {import('./types/scenario').ControllerEntry} ControllerEntry */
/** @typedef {import('./types/scenario').ControllerKind} ControllerKind */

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

/** Whether a list has named controllers (objects). The page's on/off boxes
 *  edit lists of kind names only; they leave such a list as it is rather than
 *  replace the user's named controllers with kind names.
 * @param {ControllerEntry[]} list */
export function hasNamed(list) {
  return list.some((c) => typeof c !== 'string');
}
