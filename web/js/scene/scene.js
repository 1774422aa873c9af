// @ts-check
// The scene canvas: its view (centre and scale), the world ↔ pixel
// transform, fitting the view to the scenario and following the robots; the
// geometry of the glyphs that can be dragged and the hit test come from the
// renderer (through Sim). Drawing is scene/draw.js,
// pointer input (drag, pan, pinch, wheel) scene/pointer.js, keys
// scene/keys.js.

import { clamp } from '../shared/number-fields.js';
import { handleSceneKey } from './keys.js';
import { ScenePointer } from './pointer.js';
import { ARROW_SECONDS, drawScene, fitCanvasSize } from './draw.js';

export { ARROW_SECONDS };

export class Scene {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {App} app
   */
  constructor(canvas, app) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.app = app;
    this.view = { cx: 0, cy: 5, scale: 40 };
    // The canvas's size in CSS pixels and its device pixel ratio (fitCanvasSize).
    this.cssWidth = 1;
    this.cssHeight = 1;
    this.dpr = 1;
    // False until the user pans or zooms: while false, the view refits when
    // the canvas is resized or rotated, and follows the robots, so that a
    // phone turned sideways or a robot driving off still shows the scene.
    this.userView = false;
    this.refit = false;
    /** The background layer (grid) and the view it was drawn for (scene/draw.js). @type {HTMLCanvasElement | null} */
    this.bg = null;
    this.bgKey = '';
    this.pointer = new ScenePointer(this);
    canvas.addEventListener('keydown', (e) => this.onKey(e));
    new ResizeObserver(() => {
      // Refit on the next draw, when the canvas's new size is known.
      if (!this.userView) this.refit = true;
      this.app.invalidate('scene');
    }).observe(canvas);
  }

  // ---- transforms -------------------------------------------------------

  /**
   * @param {number} x
   * @param {number} y
   * @returns {[number, number]} canvas pixels
   */
  toCanvas(x, y) {
    const v = this.view;
    return [this.cssWidth / 2 + (x - v.cx) * v.scale, this.cssHeight / 2 - (y - v.cy) * v.scale];
  }

  /**
   * @param {number} sx
   * @param {number} sy
   * @returns {[number, number]} metres
   */
  toWorld(sx, sy) {
    const v = this.view;
    return [v.cx + (sx - this.cssWidth / 2) / v.scale, v.cy - (sy - this.cssHeight / 2) / v.scale];
  }

  /** Client (viewport) pixel coordinates of a world point.
   * @param {number} x
   * @param {number} y
   * @returns {{x: number, y: number}}
   */
  worldToClient(x, y) {
    const c = this.canvas;
    const r = c.getBoundingClientRect();
    const [sx, sy] = this.toCanvas(x, y);
    return { x: r.left + c.clientLeft + sx, y: r.top + c.clientTop + sy };
  }

  /**
   * @param {MouseEvent | Touch} e a pointer event, or a touch (scene/pointer.js)
   * @returns {[number, number]} canvas pixels
   */
  eventPos(e) {
    const c = this.canvas;
    const r = c.getBoundingClientRect();
    return [e.clientX - r.left - c.clientLeft, e.clientY - r.top - c.clientTop];
  }

  /** The label boxes of the last frame, asked of the renderer only when
   *  read (the e2e tests check that no two overlap); nothing per frame. */
  get labels() {
    return { boxes: this.app.sim.sceneLabels() };
  }

  /** Fits start, goal, the obstacles at t = 0 and the robots now into the
   *  canvas, below the legend; the view then follows the robots again. */
  fit() {
    fitCanvasSize(this);
    this.userView = false;
    this.refit = false;
    const d = this.app.doc;
    let x0 = Math.min(d.start.x, d.goal.x), x1 = Math.max(d.start.x, d.goal.x);
    let y0 = Math.min(d.start.y, d.goal.y), y1 = Math.max(d.start.y, d.goal.y);
    for (const o of d.obstacles) {
      x0 = Math.min(x0, o.x - o.radius); x1 = Math.max(x1, o.x + o.radius);
      y0 = Math.min(y0, o.y - o.radius); y1 = Math.max(y1, o.y + o.radius);
    }
    const poses = this.app.frame?.poses;
    if (poses) {
      for (let i = 0; i + 3 < poses.length; i += 4) {
        x0 = Math.min(x0, poses[i]); x1 = Math.max(x1, poses[i]);
        y0 = Math.min(y0, poses[i + 1]); y1 = Math.max(y1, poses[i + 1]);
      }
    }
    const pad = 1 + 0.06 * Math.max(x1 - x0, y1 - y0);
    x0 -= pad; x1 += pad; y0 -= pad; y1 += pad;
    // Leave room for the axis labels (left 36 px, bottom 30 px), the labels
    // right of things (right 16 px) and the legend on top (its real height:
    // it wraps to two rows on a phone).
    const legend = document.getElementById('legend');
    const top = legend && legend.offsetHeight ? legend.offsetTop + legend.offsetHeight + 6 : 40;
    const left = 36, right = 16, bottom = 30;
    const availW = Math.max(50, this.cssWidth - left - right), availH = Math.max(50, this.cssHeight - top - bottom);
    const scale = Math.min(availW / (x1 - x0), availH / (y1 - y0));
    this.view.scale = clamp(scale, 0.5, 2000);
    // Centre the box in the free area: shift by half the margins' difference.
    this.view.cx = (x0 + x1) / 2 - (left - right) / 2 / this.view.scale;
    this.view.cy = (y0 + y1) / 2 + (top - bottom) / 2 / this.view.scale;
    this.app.invalidate('scene');
  }

  /** While the view is automatic and the run plays, refit when a robot is
   *  about to leave the view (long runs, far goals). */
  follow() {
    if (this.userView || !this.app.playing) return;
    const poses = this.app.frame.poses;
    for (let i = 0; i + 3 < poses.length; i += 4) {
      const [sx, sy] = this.toCanvas(poses[i], poses[i + 1]);
      if (sx < 40 || sy < 40 || sx > this.cssWidth - 20 || sy > this.cssHeight - 34) { this.fit(); return; }
    }
  }

  /** Zooms by `factor` about canvas point (sx, sy), CSS px.
   * @param {number} sx
   * @param {number} sy
   * @param {number} factor */
  zoomAt(sx, sy, factor) {
    this.userView = true;
    const [wx, wy] = this.toWorld(sx, sy);
    this.view.scale = clamp(this.view.scale * factor, 0.5, 2000);
    const [nx, ny] = this.toWorld(sx, sy);
    this.view.cx += wx - nx;
    this.view.cy += wy - ny;
    this.app.invalidate('scene');
  }

  // ---- glyph geometry (drawn by scene/draw.js, hit by scene/pointer.js) ----

  /** Pixel position of the start's heading handle (the renderer's geometry). */
  headingHandle() {
    const v = this.view;
    const [x, y] = this.app.sim.headingHandle(this.cssWidth, this.cssHeight, v.cx, v.cy, v.scale);
    return [x, y];
  }

  /** World position of obstacle i's velocity-arrow tip (where it will be ARROW_SECONDS ahead).
   * @param {number} i
   * @returns {[number, number]} */
  arrowTip(i) {
    const a = this.app.frame.obsAhead;
    return [a[2 * i], a[2 * i + 1]];
  }

  /** World positions of obstacle i's radius and velocity handles (the renderer's geometry).
   * @param {number} i */
  obstacleHandles(i) {
    const h = this.app.sim.obstacleHandles(i, this.view.scale);
    return { radius: [h[0], h[1]], velocity: [h[2], h[3]] };
  }

  /** What is under canvas point (sx, sy): the renderer's hit test, as
   *  {kind, index?} (heading, radius, velocity, goal, start, obstacle) or null.
   * @param {number} sx
   * @param {number} sy
   * @param {boolean} touch a finger (wider tolerance)
   */
  hit(sx, sy, touch) {
    const v = this.view;
    const sel = this.app.selection;
    return this.app.sim.sceneHit(this.cssWidth, this.cssHeight, v.cx, v.cy, v.scale,
      sel?.kind ?? '', sel?.index ?? 0, sx, sy, !!touch);
  }

  /** @param {KeyboardEvent} e */
  onKey(e) {
    handleSceneKey(this, e);
  }

  // ---- drawing (scene/draw.js) -------------------------------------------------

  draw() {
    drawScene(this);
  }

  /** The component contract (App.register): the scene draws when dirty. */
  render() {
    this.draw();
  }

}
