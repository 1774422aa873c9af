// @ts-check
// Drawing the scene canvas. The Rust renderer draws it (crates/fuzzynav-draw
// through the façade's Sim.drawSceneBackground and Sim.drawScene, on this
// canvas's CanvasRenderingContext2D via web-sys): grid, obstacles, start,
// goal, robots and trails, the planner's explanation for the explained
// robot, the selection and its handles, labels kept apart, the scale bar.
// What stays here is the canvas's size and the background layer, which is
// redrawn only when the view or the canvas size changes.

import { fitCanvas } from '../shared/dom.js';
import { PALETTE } from '../shared/theme.js';

/** The velocity arrow shows where a moving obstacle will be this many seconds ahead (the renderer's ARROW_SECONDS). */
export const ARROW_SECONDS = 10;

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
  drawBackground(scene);
  const { cx, cy, scale } = scene.view;
  const sel = app.selection;
  app.sim.drawScene(ctx, scene.cssWidth, scene.cssHeight, cx, cy, scale,
    app.showInflated, app.showOverlay, app.explain, sel?.kind ?? '', sel?.index ?? 0, scene.dpr);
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
    scene.app.sim.drawSceneBackground(lctx, scene.cssWidth, scene.cssHeight, cx, cy, scale);
  }
  main.setTransform(1, 0, 0, 1, 0, 0);
  main.drawImage(scene.bg, 0, 0);
  main.setTransform(scene.dpr, 0, 0, scene.dpr, 0, 0);
}

/** Sizes the canvas's backing store to its CSS size; the scene's w, h and dpr follow.
 * @param {import('./scene.js').Scene} scene
 */
export function fitCanvasSize(scene) {
  const { w, h, dpr } = fitCanvas(scene.canvas);
  scene.cssWidth = w; scene.cssHeight = h; scene.dpr = dpr;
}
