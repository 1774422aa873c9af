// @ts-check
// Drawing the scene canvas: metric grid, obstacles, start, goal, robots and
// trails, and the planner's explanation for the selected robot, with the
// labels kept apart (labels.js). Every position drawn comes from wasm
// (Sim.poses, Sim.obstaclesAt, Sim.planNow, in the app's frame); the only
// arithmetic here is the Scene's world ↔ pixel transform. The functions take
// the Scene (its view, canvas size and context); figures.js calls them with
// another context to export the figure.

import { fitCanvas } from './dom.js';
import { fmtDeg, niceStep } from './format.js';
import { COLORS, PALETTE } from './theme.js';

/** The velocity arrow shows where a moving obstacle will be this many seconds ahead. */
export const ARROW_SECONDS = 10;

const HANDLE_PX = 7;

/** The placer of this frame's labels (set by drawScene). */
let placer = null;

/** Draws the whole scene for the frame shown (App.frame).
 * @param {import('./scene.js').Scene} scene
 */
export function drawScene(scene) {
  fitCanvasSize(scene);
  const ctx = scene.ctx;
  const app = scene.app;
  const d = app.doc;
  const fd = app.frame;
  if (!d || !fd) {
    ctx.setTransform(scene.dpr, 0, 0, scene.dpr, 0, 0);
    ctx.fillStyle = PALETTE.sceneBg;
    ctx.fillRect(0, 0, scene.cssWidth, scene.cssHeight);
    return;
  }
  if (scene.refit) scene.fit();
  scene.follow();
  placer = scene.labels;
  placer.clear(scene.cssWidth, scene.cssHeight);
  // Labels keep off the robots (drawn later, on top of them).
  const rr = Math.max(d.robot.radius * scene.view.scale, 5) + 3;
  for (let i = 0; i < d.controllers.length; i += 1) {
    const [sx, sy] = scene.toCanvas(fd.poses[4 * i], fd.poses[4 * i + 1]);
    placer.reserve(sx - rr, sy - rr, sx + rr, sy + rr);
  }
  drawBackground(scene);
  drawItems(scene, d, fd, app.showOverlay ? fd.plan : null);
  drawSelection(scene, d, fd);
  drawAxesTitles(scene);
  placer = null;
}

/** What the scene shows over its grid, in drawing order: goal, obstacles,
 *  start, trails, the planner overlay (`plan`, when shown) and the robots.
 *  The screen (drawScene) and the exported figure (figures.js) both draw it.
 * @param {import('./scene.js').Scene} scene
 * @param {Scenario} d
 * @param {import('./app.js').Frame} fd
 * @param {Plan | null} plan
 */
export function drawItems(scene, d, fd, plan) {
  drawGoal(scene, d);
  drawObstacles(scene, d, fd, plan);
  drawStart(scene, d);
  drawTrails(scene, d, fd);
  if (plan) drawPlan(scene, d, fd, plan);
  drawRobots(scene, d, fd);
}

/** Background and grid: drawn into an offscreen layer only when the view
 *  or the canvas size changes, and copied from there every other frame.
 * @param {import('./scene.js').Scene} scene
 */
function drawBackground(scene) {
  const { cx, cy, scale } = scene.view;
  const key = `${scene.cssWidth}|${scene.cssHeight}|${scene.dpr}|${cx}|${cy}|${scale}`;
  const main = scene.ctx;
  if (!scene.bg) scene.bg = document.createElement('canvas');
  if (key !== scene.bgKey) {
    scene.bgKey = key;
    scene.bg.width = scene.canvas.width;
    scene.bg.height = scene.canvas.height;
    const lctx = scene.bg.getContext('2d');
    lctx.setTransform(scene.dpr, 0, 0, scene.dpr, 0, 0);
    lctx.fillStyle = PALETTE.sceneBg;
    lctx.fillRect(0, 0, scene.cssWidth, scene.cssHeight);
    scene.ctx = lctx;
    try {
      drawGrid(scene);
    } finally {
      scene.ctx = main;
    }
  }
  main.setTransform(1, 0, 0, 1, 0, 0);
  main.drawImage(scene.bg, 0, 0);
  main.setTransform(scene.dpr, 0, 0, scene.dpr, 0, 0);
}

/** @param {import('./scene.js').Scene} scene */
export function drawGrid(scene) {
  const ctx = scene.ctx;
  const s = scene.view.scale;
  const step = niceStep(80 / s);
  const minor = step / 5;
  const [x0, y1] = scene.toWorld(0, 0);
  const [x1, y0] = scene.toWorld(scene.cssWidth, scene.cssHeight);
  const lines = (st, color, width) => {
    ctx.beginPath();
    for (let x = Math.ceil(x0 / st) * st; x <= x1; x += st) {
      const [sx] = scene.toCanvas(x, 0);
      ctx.moveTo(Math.round(sx) + 0.5, 0); ctx.lineTo(Math.round(sx) + 0.5, scene.cssHeight);
    }
    for (let y = Math.ceil(y0 / st) * st; y <= y1; y += st) {
      const [, sy] = scene.toCanvas(0, y);
      ctx.moveTo(0, Math.round(sy) + 0.5); ctx.lineTo(scene.cssWidth, Math.round(sy) + 0.5);
    }
    ctx.strokeStyle = color; ctx.lineWidth = width; ctx.stroke();
  };
  if (minor * s >= 10) lines(minor, PALETTE.gridMinor, 1);
  lines(step, PALETTE.gridMajor, 1);
  // Axes through the origin.
  ctx.beginPath();
  const [ox, oy] = scene.toCanvas(0, 0);
  ctx.moveTo(Math.round(ox) + 0.5, 0); ctx.lineTo(Math.round(ox) + 0.5, scene.cssHeight);
  ctx.moveTo(0, Math.round(oy) + 0.5); ctx.lineTo(scene.cssWidth, Math.round(oy) + 0.5);
  ctx.strokeStyle = PALETTE.gridAxis; ctx.lineWidth = 1; ctx.stroke();
  // Tick labels on the bottom and left edges.
  ctx.font = '11px system-ui, sans-serif';
  ctx.fillStyle = 'rgba(255,255,255,0.85)';
  ctx.fillRect(0, scene.cssHeight - 18, scene.cssWidth, 18);
  ctx.fillRect(0, 0, 34, scene.cssHeight - 18);
  ctx.fillStyle = PALETTE.inkMuted;
  ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
  const digits = step < 1 ? Math.min(3, Math.ceil(-Math.log10(step))) : 0;
  for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
    const [sx] = scene.toCanvas(x, 0);
    if (sx < 44 || sx > scene.cssWidth - 62) continue;
    ctx.fillText(fixZero(x, digits), sx, scene.cssHeight - 3);
  }
  ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
  for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
    const [, sy] = scene.toCanvas(0, y);
    if (sy < 10 || sy > scene.cssHeight - 26) continue;
    ctx.fillText(fixZero(y, digits), 31, sy);
  }
}

/** @param {import('./scene.js').Scene} scene */
export function drawAxesTitles(scene) {
  const ctx = scene.ctx;
  ctx.font = '600 11px system-ui, sans-serif';
  ctx.fillStyle = PALETTE.ink;
  ctx.textAlign = 'right'; ctx.textBaseline = 'bottom';
  ctx.fillText('x [m]', scene.cssWidth - 6, scene.cssHeight - 3);
  ctx.save();
  ctx.translate(11, scene.cssHeight - 24);
  ctx.rotate(-Math.PI / 2);
  ctx.textAlign = 'left'; ctx.textBaseline = 'middle';
  ctx.fillText('y [m]', 0, 0);
  ctx.restore();
  // Scale bar, bottom right.
  const step = niceStep(80 / scene.view.scale);
  const px = step * scene.view.scale;
  const x1 = scene.cssWidth - 52, y = scene.cssHeight - 26;
  ctx.beginPath();
  ctx.moveTo(x1 - px, y); ctx.lineTo(x1, y);
  ctx.moveTo(x1 - px, y - 4); ctx.lineTo(x1 - px, y + 2);
  ctx.moveTo(x1, y - 4); ctx.lineTo(x1, y + 2);
  ctx.strokeStyle = PALETTE.ink; ctx.lineWidth = 1.5; ctx.stroke();
  ctx.font = '11px system-ui, sans-serif';
  ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
  ctx.fillText(`${step} m`, x1 - px / 2, y - 4);
}

/** @param {import('./scene.js').Scene} scene */
function drawGoal(scene, d) {
  const ctx = scene.ctx;
  const [gx, gy] = scene.toCanvas(d.goal.x, d.goal.y);
  const r = Math.max(d.goal_tolerance * scene.view.scale, 4);
  ctx.beginPath();
  ctx.arc(gx, gy, r, 0, 2 * Math.PI);
  ctx.fillStyle = PALETTE.goalFill; ctx.fill();
  ctx.strokeStyle = PALETTE.goal; ctx.lineWidth = 2; ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(gx - 7, gy); ctx.lineTo(gx + 7, gy);
  ctx.moveTo(gx, gy - 7); ctx.lineTo(gx, gy + 7);
  ctx.lineWidth = 2; ctx.stroke();
  label(ctx, 'goal', gx + r + 5, gy - r - 2, PALETTE.goal, 'left');
}

/** @param {import('./scene.js').Scene} scene */
function drawObstacles(scene, d, fd, plan) {
  // Batched into a few paths: with 100 obstacles, one path per circle and
  // style would dominate the frame.
  const ctx = scene.ctx;
  const s = scene.view.scale;
  const inflate = d.robot.radius + d.planner.safety_margin;
  const unseen = plan ? plan.unseen : [];
  const showInflated = scene.app.showInflated;
  const vis = [];
  for (let i = 0; i < d.obstacles.length; i += 1) {
    const o = d.obstacles[i];
    const [x, y] = scene.toCanvas(fd.obs[2 * i], fd.obs[2 * i + 1]);
    const reach = (o.radius + inflate) * s + 50;
    if (x + reach < 0 || x - reach > scene.cssWidth || y + reach < 0 || y - reach > scene.cssHeight) continue;
    vis.push([i, x, y, Math.max(o.radius * s, 2), o]);
  }
  if (showInflated) {
    ctx.beginPath();
    for (const [, x, y, , o] of vis) {
      const r = (o.radius + inflate) * s;
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.setLineDash([4, 4]);
    ctx.strokeStyle = PALETTE.inflated; ctx.lineWidth = 1; ctx.stroke();
    ctx.setLineDash([]);
  }
  const bodies = new Path2D();
  for (const moving of [false, true]) {
    const p = new Path2D();
    for (const [, x, y, r, o] of vis) {
      if ((o.speed > 0) !== moving) continue;
      p.moveTo(x + r, y);
      p.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.fillStyle = moving ? PALETTE.obstacleMovingFill : PALETTE.obstacleFill;
    ctx.fill(p);
    bodies.addPath(p);
  }
  ctx.strokeStyle = PALETTE.obstacleStroke; ctx.lineWidth = 1.5; ctx.stroke(bodies);
  // Velocity arrows: where each moving obstacle will be ARROW_SECONDS ahead.
  const shafts = new Path2D();
  const heads = new Path2D();
  for (const [i, x, y, , o] of vis) {
    if (!(o.speed > 0)) continue;
    const [tx, ty] = scene.toCanvas(fd.obsAhead[2 * i], fd.obsAhead[2 * i + 1]);
    arrowInto(shafts, heads, x, y, tx, ty, 8);
  }
  ctx.strokeStyle = PALETTE.velocity; ctx.lineWidth = 2; ctx.stroke(shafts);
  ctx.fillStyle = PALETTE.velocity; ctx.fill(heads);
  // Small obstacles get their number beside them when the explanation
  // names them (blocked or unseen) or they are selected (issue 14).
  const named = new Set([...(plan ? plan.blocked.map((b) => b.obstacle) : []), ...unseen]);
  if (scene.app.selection?.kind === 'obstacle') named.add(scene.app.selection.index);
  for (const [i, x, y, r] of vis) {
    if (r >= 13 || !named.has(i)) continue;
    label(ctx, `#${i}`, x + r * Math.SQRT1_2 + 3, y - r * Math.SQRT1_2 - 6, PALETTE.obstacleLabel, 'left', '600 10px system-ui, sans-serif');
  }
  ctx.font = '10px system-ui, sans-serif';
  ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
  for (const [i, x, y, r, o] of vis) {
    if (r < 13) continue;
    // Keep the index clear of the arrow shaft.
    const up = o.speed > 0 && Math.sin(o.heading) < 0 ? -1 : 1;
    ctx.fillStyle = PALETTE.obstacleLabel;
    const nx = x - (o.speed > 0 ? 6 : 0), ny = y + (o.speed > 0 ? 6 * up : 0);
    ctx.fillText(String(i), nx, ny);
    placer?.reserve(nx - 7, ny - 7, nx + 7, ny + 7); // labels keep off the number
  }
  for (const i of unseen) {
    const o = d.obstacles[i];
    const [x, y] = scene.toCanvas(fd.obs[2 * i], fd.obs[2 * i + 1]);
    const r = Math.max(o.radius * s, 2);
    ctx.beginPath();
    ctx.arc(x, y, r + 4, 0, 2 * Math.PI);
    ctx.setLineDash([3, 3]);
    ctx.strokeStyle = PALETTE.unseen; ctx.lineWidth = 2; ctx.stroke();
    ctx.setLineDash([]);
    label(ctx, 'not seen by the planner', x + r + 6, y + r + 12, PALETTE.unseen, 'left');
  }
}

/** @param {import('./scene.js').Scene} scene */
function drawStart(scene, d) {
  const ctx = scene.ctx;
  const [x, y] = scene.toCanvas(d.start.x, d.start.y);
  const r = Math.max(d.robot.radius * scene.view.scale, 5);
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  ctx.setLineDash([3, 2]);
  ctx.strokeStyle = PALETTE.start; ctx.lineWidth = 1.5; ctx.stroke();
  ctx.setLineDash([]);
  const [hx, hy] = scene.headingHandle();
  arrow(ctx, x, y, hx, hy, PALETTE.start, 1.5, 7);
  ctx.beginPath();
  ctx.arc(hx, hy, HANDLE_PX - 1, 0, 2 * Math.PI);
  ctx.fillStyle = '#fff'; ctx.fill();
  ctx.strokeStyle = PALETTE.start; ctx.lineWidth = 2; ctx.stroke();
  label(ctx, 'start', x + r + 4, y + r + 12, PALETTE.start, 'left');
}

/** @param {import('./scene.js').Scene} scene */
function drawTrails(scene, d, fd) {
  const ctx = scene.ctx;
  const hist = scene.app.histories;
  const { cx, cy, scale } = scene.view;
  const ox = scene.cssWidth / 2 - cx * scale, oy = scene.cssHeight / 2 + cy * scale;
  ctx.lineJoin = 'round';
  for (let i = 0; i < hist.length; i += 1) {
    const hs = hist[i];
    // The trail up to the step shown (the timeline may show a past one).
    const len = hs.shown;
    if (len === 0) continue;
    const xs = hs.x, ys = hs.y;
    ctx.beginPath();
    let px = ox + xs[0] * scale, py = oy - ys[0] * scale;
    ctx.moveTo(px, py);
    for (let k = 1; k < len; k += 1) {
      const sx = ox + xs[k] * scale, sy = oy - ys[k] * scale;
      // Skip points less than a pixel apart (long runs at small zoom).
      if (Math.abs(sx - px) + Math.abs(sy - py) < 0.7) continue;
      ctx.lineTo(sx, sy);
      px = sx; py = sy;
    }
    ctx.lineTo(ox + fd.poses[4 * i] * scale, oy - fd.poses[4 * i + 1] * scale);
    ctx.strokeStyle = COLORS[d.controllers[i]]; ctx.globalAlpha = 0.85; ctx.lineWidth = 2; ctx.stroke();
    ctx.globalAlpha = 1;
  }
}

/** @param {import('./scene.js').Scene} scene */
function drawRobots(scene, d, fd) {
  const ctx = scene.ctx;
  const n = d.controllers.length;
  // The explained robot last, so it is on top when robots overlap.
  const order = [...Array(n).keys()].filter((i) => i !== scene.app.explain);
  if (scene.app.explain < n) order.push(scene.app.explain);
  for (const i of order) {
    const x = fd.poses[4 * i], y = fd.poses[4 * i + 1], a = fd.poses[4 * i + 2], status = fd.poses[4 * i + 3];
    const [sx, sy] = scene.toCanvas(x, y);
    const r = Math.max(d.robot.radius * scene.view.scale, 5);
    const color = COLORS[d.controllers[i]];
    ctx.beginPath();
    ctx.arc(sx, sy, r, 0, 2 * Math.PI);
    ctx.fillStyle = color; ctx.fill();
    ctx.strokeStyle = i === scene.app.explain ? PALETTE.ink : '#fff';
    ctx.lineWidth = i === scene.app.explain ? 2 : 1.5; ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(sx, sy);
    ctx.lineTo(sx + Math.cos(a) * r * 1.7, sy - Math.sin(a) * r * 1.7);
    ctx.strokeStyle = color; ctx.lineWidth = 2.5; ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(sx, sy);
    ctx.lineTo(sx + Math.cos(a) * r * 0.9, sy - Math.sin(a) * r * 0.9);
    ctx.strokeStyle = '#fff'; ctx.lineWidth = 1.5; ctx.stroke();
    if (status === 1) {
      ctx.beginPath();
      ctx.arc(sx, sy, r + 3.5, 0, 2 * Math.PI);
      ctx.strokeStyle = color; ctx.lineWidth = 1.5; ctx.stroke();
    }
  }
}

/** @param {import('./scene.js').Scene} scene */
function drawPlan(scene, d, fd, plan) {
  const ctx = scene.ctx;
  const i = scene.app.explain;
  if (i >= d.controllers.length) return;
  const px = fd.poses[4 * i], py = fd.poses[4 * i + 1], alpha = fd.poses[4 * i + 2];
  const s = scene.view.scale;
  const [sx, sy] = scene.toCanvas(px, py);
  const R = plan.disc_radius;
  const reach = Math.max(2 * R * s * 1.08, 70);
  const [dcx, dcy] = scene.toCanvas(plan.disc_center[0], plan.disc_center[1]);

  // Sensing disc C.
  ctx.beginPath();
  ctx.arc(dcx, dcy, R * s, 0, 2 * Math.PI);
  ctx.fillStyle = PALETTE.discFill; ctx.fill();
  ctx.setLineDash([6, 4]);
  ctx.strokeStyle = PALETTE.disc; ctx.lineWidth = 1.5; ctx.stroke();
  ctx.setLineDash([]);
  label(ctx, 'C', dcx + R * s * 0.72 + 4, dcy - R * s * 0.72 - 4, PALETTE.discInk, 'left');

  // Heading α (reference for all bearings).
  ray(ctx, sx, sy, alpha, reach, PALETTE.heading, 1, [2, 3]);

  // Blocked intervals (one wedge per obstacle, before merging).
  for (const b of plan.blocked) wedge(ctx, sx, sy, alpha + b.lo, alpha + b.hi, reach, PALETTE.blockedFill);

  // The chosen free gap between θ_T[I] and φ.
  if (plan.index !== null && plan.phi !== null) {
    const a0 = plan.theta[plan.index - 1], a1 = plan.phi;
    wedge(ctx, sx, sy, alpha + Math.min(a0, a1), alpha + Math.max(a0, a1), reach, PALETTE.gapFill);
    ray(ctx, sx, sy, alpha + plan.phi, reach, PALETTE.gap, 2, [5, 3]);
    const [lx, ly] = polar(sx, sy, alpha + plan.phi, reach + 34);
    label(ctx, 'φ', lx, ly, PALETTE.gapInk, 'center');
  }

  // Edges θ_T.
  plan.theta.forEach((th, k) => {
    const chosen = plan.index === k + 1;
    ray(ctx, sx, sy, alpha + th, reach, PALETTE.edge, chosen ? 2.5 : 1.2, []);
    const [lx, ly] = polar(sx, sy, alpha + th, reach + (chosen ? 22 : 12));
    label(ctx, `θ${k + 1}`, lx, ly, PALETTE.edgeInk, 'center');
  });

  // Intersection and tangent points.
  for (const p of plan.points) {
    const [qx, qy] = scene.toCanvas(p.x, p.y);
    ctx.beginPath();
    if (p.kind === 'tangent') ctx.rect(qx - 3.5, qy - 3.5, 7, 7);
    else ctx.arc(qx, qy, 3.5, 0, 2 * Math.PI);
    ctx.fillStyle = p.kind === 'tangent' ? PALETTE.tangent : PALETTE.edge;
    ctx.fill();
    ctx.strokeStyle = '#fff'; ctx.lineWidth = 1.2; ctx.stroke();
  }

  // The new direction γ = α + e.
  const [gx, gy] = polar(sx, sy, plan.gamma, reach * 1.15);
  arrow(ctx, sx, sy, gx, gy, PALETTE.gamma, 2.5, 10);
  const [lx, ly] = polar(sx, sy, plan.gamma, reach * 1.15 + 12);
  label(ctx, 'γ', lx, ly, PALETTE.gamma, 'center');

  // Case badge.
  const text = plan.case === 0 ? 'case 0 · aim at goal' : `case ${plan.case}`;
  badge(ctx, text, sx - 14, sy + Math.max(d.robot.radius * s, 5) + 16, COLORS[d.controllers[i]]);
}

/** @param {import('./scene.js').Scene} scene */
function drawSelection(scene, d, fd) {
  const sel = scene.app.selection;
  if (!sel) return;
  const ctx = scene.ctx;
  const s = scene.view.scale;
  if (sel.kind === 'obstacle' && sel.index < d.obstacles.length) {
    const i = sel.index;
    const o = d.obstacles[i];
    const [x, y] = scene.toCanvas(fd.obs[2 * i], fd.obs[2 * i + 1]);
    ctx.beginPath();
    ctx.arc(x, y, Math.max(o.radius * s, 2) + 2, 0, 2 * Math.PI);
    ctx.strokeStyle = PALETTE.select; ctx.lineWidth = 2; ctx.stroke();
    const hd = scene.obstacleHandles(i);
    const [rx, ry] = scene.toCanvas(hd.radius[0], hd.radius[1]);
    ctx.beginPath();
    ctx.rect(rx - HANDLE_PX + 1, ry - HANDLE_PX + 1, 2 * HANDLE_PX - 2, 2 * HANDLE_PX - 2);
    ctx.fillStyle = '#fff'; ctx.fill();
    ctx.strokeStyle = PALETTE.select; ctx.lineWidth = 2; ctx.stroke();
    const [vx, vy] = scene.toCanvas(hd.velocity[0], hd.velocity[1]);
    if (o.speed === 0) arrow(ctx, x + o.radius * s * Math.SQRT1_2, y + o.radius * s * Math.SQRT1_2, vx, vy, PALETTE.velocity, 1, 5);
    ctx.beginPath();
    ctx.arc(vx, vy, HANDLE_PX - 1, 0, 2 * Math.PI);
    ctx.fillStyle = '#fff'; ctx.fill();
    ctx.strokeStyle = PALETTE.velocity; ctx.lineWidth = 2; ctx.stroke();
    if (o.speed > 0) label(ctx, `${ARROW_SECONDS} s ahead`, vx + 9, vy - 9, PALETTE.velocity, 'left');
    else label(ctx, 'drag to set velocity', vx + 9, vy + 4, PALETTE.velocity, 'left');
  } else if (sel.kind === 'start') {
    const [x, y] = scene.toCanvas(d.start.x, d.start.y);
    ctx.beginPath();
    ctx.arc(x, y, Math.max(d.robot.radius * s, 5) + 4, 0, 2 * Math.PI);
    ctx.strokeStyle = PALETTE.select; ctx.lineWidth = 2; ctx.stroke();
    label(ctx, fmtDeg(d.start.heading), x - 10, y - Math.max(d.robot.radius * s, 5) - 8, PALETTE.select, 'right');
  } else if (sel.kind === 'goal') {
    const [x, y] = scene.toCanvas(d.goal.x, d.goal.y);
    ctx.beginPath();
    ctx.arc(x, y, Math.max(d.goal_tolerance * s, 4) + 4, 0, 2 * Math.PI);
    ctx.strokeStyle = PALETTE.select; ctx.lineWidth = 2; ctx.stroke();
  }
}

// ---- drawing helpers ----------------------------------------------------------

/** Sizes the canvas's backing store to its CSS size; the scene's w, h and dpr follow.
 * @param {import('./scene.js').Scene} scene
 */
export function fitCanvasSize(scene) {
  const { w, h, dpr } = fitCanvas(scene.canvas);
  scene.cssWidth = w; scene.cssHeight = h; scene.dpr = dpr;
}

function fixZero(v, digits) {
  const s = v.toFixed(digits);
  return /^-0(\.0+)?$/.test(s) ? s.slice(1) : s.replace('-', '−');
}

/** Screen point at world angle `a` (counter-clockwise, y up) and pixel distance `r`. */
function polar(sx, sy, a, r) {
  return [sx + Math.cos(a) * r, sy - Math.sin(a) * r];
}

function ray(ctx, sx, sy, a, len, color, width, dash) {
  const [ex, ey] = polar(sx, sy, a, len);
  ctx.beginPath();
  ctx.moveTo(sx, sy); ctx.lineTo(ex, ey);
  ctx.setLineDash(dash);
  ctx.strokeStyle = color; ctx.lineWidth = width; ctx.stroke();
  ctx.setLineDash([]);
}

/** A filled wedge from world angle a0 to a1 (a0 ≤ a1), counter-clockwise. */
function wedge(ctx, sx, sy, a0, a1, r, fill) {
  ctx.beginPath();
  ctx.moveTo(sx, sy);
  ctx.arc(sx, sy, r, -a0, -a1, true);
  ctx.closePath();
  ctx.fillStyle = fill; ctx.fill();
}

function arrow(ctx, x0, y0, x1, y1, color, width, head) {
  const a = Math.atan2(y1 - y0, x1 - x0);
  const len = Math.hypot(x1 - x0, y1 - y0);
  if (len < 1) return;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1 - Math.cos(a) * head * 0.6, y1 - Math.sin(a) * head * 0.6);
  ctx.strokeStyle = color; ctx.lineWidth = width; ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - Math.cos(a - 0.42) * head, y1 - Math.sin(a - 0.42) * head);
  ctx.lineTo(x1 - Math.cos(a + 0.42) * head, y1 - Math.sin(a + 0.42) * head);
  ctx.closePath();
  ctx.fillStyle = color; ctx.fill();
}

/** Adds an arrow's shaft and head to two paths (for batched drawing). */
function arrowInto(shafts, heads, x0, y0, x1, y1, head) {
  const a = Math.atan2(y1 - y0, x1 - x0);
  if (Math.hypot(x1 - x0, y1 - y0) < 1) return;
  shafts.moveTo(x0, y0);
  shafts.lineTo(x1 - Math.cos(a) * head * 0.6, y1 - Math.sin(a) * head * 0.6);
  heads.moveTo(x1, y1);
  heads.lineTo(x1 - Math.cos(a - 0.42) * head, y1 - Math.sin(a - 0.42) * head);
  heads.lineTo(x1 - Math.cos(a + 0.42) * head, y1 - Math.sin(a + 0.42) * head);
  heads.closePath();
}

function label(ctx, text, x, y, color, align, font = '600 12px system-ui, sans-serif') {
  ctx.font = font;
  ctx.textAlign = align; ctx.textBaseline = 'middle';
  if (placer) ({ x, y } = placer.place(text, x, y, ctx.measureText(text).width, 14, align));
  ctx.lineWidth = 3; ctx.strokeStyle = 'rgba(255,255,255,0.9)';
  ctx.strokeText(text, x, y);
  ctx.fillStyle = color;
  ctx.fillText(text, x, y);
}

function badge(ctx, text, x, y, color) {
  ctx.font = '600 11px system-ui, sans-serif';
  const w = ctx.measureText(text).width + 10;
  if (placer) ({ x, y } = placer.place(text, x, y, w, 18, 'left'));
  ctx.beginPath();
  ctx.roundRect(x, y - 9, w, 18, 4);
  ctx.fillStyle = '#fff'; ctx.fill();
  ctx.strokeStyle = color; ctx.lineWidth = 1.5; ctx.stroke();
  ctx.fillStyle = PALETTE.ink;
  ctx.textAlign = 'left'; ctx.textBaseline = 'middle';
  ctx.fillText(text, x + 5, y);
}
