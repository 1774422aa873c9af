// @ts-check
// One palette for canvas and CSS. Controller colours are from the Okabe–Ito
// set (distinguishable with the common colour-vision deficiencies).

/** @typedef {import('../types/generated/index.js').ControllerInfo} ControllerInfo */

/**
 * The kinds the core's type has (the generated `ControllerKind`): a kind
 * added in Rust and not here fails the type check (`bash scripts/gen-types.sh`
 * regenerates the type), so this cannot drift from the core. Only code
 * that runs without wasm (the node unit tests of the lesson modules) sees
 * this list: the page replaces it at boot with the core's own.
 * @type {Record<ControllerKind, true>} */
const KINDS_OF_THE_TYPE = { fuzzy: true, sign: true, saturation: true };

/** The controller kinds in the core's order (wasm `controllers()`, put in
 *  by `useControllers` at boot, before any panel is made).
 * @type {ControllerKind[]} */
export const CONTROLLERS = /** @type {ControllerKind[]} */ (Object.keys(KINDS_OF_THE_TYPE));

/** Each kind's colour, the renderer's (wasm `controllers()`), so the page's
 *  legends and plots match the canvas; empty until `useControllers`.
 * @type {Partial<Record<ControllerKind, string>>} */
export const COLORS = {};

/** Takes the core's controller kinds and the renderer's colours for them
 *  (wasm `controllers()`) into `CONTROLLERS` and `COLORS`, in place, so
 *  every module that imported them sees the core's list: a kind added to
 *  the core reaches every list, legend and colour of the page unedited.
 * @param {ControllerInfo[]} list */
export function useControllers(list) {
  CONTROLLERS.splice(0, CONTROLLERS.length, ...list.map((c) => c.kind));
  for (const c of list) COLORS[c.kind] = c.color;
}

export const PALETTE = {
  ink: '#1b2330',
  inkMuted: '#566173',
  sceneBg: '#fbfcfd',
  plotBg: '#ffffff',
  gridMinor: '#eef1f5',
  gridMajor: '#dce2ea',
  gridAxis: '#aeb8c6',
  goal: '#138a4a',
  goalFill: 'rgba(19,138,74,0.12)',
  start: '#3d4a5c',
  obstacleFill: '#b7c0cc',
  obstacleMovingFill: '#c9bfdc',
  obstacleStroke: '#4d5869',
  obstacleLabel: '#2d3644',
  inflated: '#8793a3',
  velocity: '#a0520a',
  unseen: '#c2185b',
  disc: '#c98a00',
  discInk: '#8a5f00',
  discFill: 'rgba(230,159,0,0.08)',
  heading: '#5b6677',
  edge: '#c62828',
  edgeInk: '#a31f1f',
  blockedFill: 'rgba(198,40,40,0.16)',
  gap: '#2e8b3a',
  gapInk: '#1f6b2a',
  gapFill: 'rgba(46,139,58,0.20)',
  gamma: '#111827',
  tangent: '#8e24aa',
  select: '#2456d6',
};

/** Distinct colours for up to 32 fuzzy sets, evenly spaced in hue.
 * @param {number} i the set's index
 * @param {number} n how many sets there are
 * @returns {string} a CSS colour */
export function setColor(i, n) {
  const hue = n <= 1 ? 210 : (i / n) * 300 + 10;
  return `hsl(${hue.toFixed(0)} 62% 42%)`;
}
