// @ts-check
// One palette for canvas and CSS. Controller colours are from the Okabe–Ito
// set (distinguishable with the common colour-vision deficiencies).

/** @type {ControllerKind[]} */
export const CONTROLLERS = ['fuzzy', 'sign', 'saturation'];

export const COLORS = {
  fuzzy: '#0072B2',
  sign: '#D55E00',
  saturation: '#7B4FA6',
};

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

/** Distinct colours for up to 32 fuzzy sets, evenly spaced in hue. */
export function setColor(i, n) {
  const hue = n <= 1 ? 210 : (i / n) * 300 + 10;
  return `hsl(${hue.toFixed(0)} 62% 42%)`;
}
