// @ts-check
// The scene canvas's pointer input: mouse, pen and touch alike drag the
// start, its heading, the goal, obstacles and their radius and velocity
// handles, pan and pinch-zoom the view; the wheel zooms, a double click adds
// an obstacle. Edits go through the app (App.edit and friends), the view
// through the Scene; what is hit is found from the Scene's glyph geometry
// (Scene.hit, Scene.headingHandle, arrowTip, obstacleHandles: the renderer's
// geometry). Keys: scene/keys.js.

import { ARROW_SECONDS } from './draw.js';
import { clamp } from '../shared/number-fields.js';
import { claimTouches } from '../shared/touch.js';

export class ScenePointer {
  /** @param {import('./scene.js').Scene} scene */
  constructor(scene) {
    this.scene = scene;
    this.app = scene.app;
    this.canvas = scene.canvas;
    const canvas = scene.canvas;
    this.pointers = new Map();
    this.drag = null;
    this.pinch = null;
    this.hoverCursor = '';
    /** The canvas's client rectangle when the gesture began, or null: a
     *  drag follows the pointer from where it started, even if something
     *  moves the layout meanwhile. @type {{left: number, top: number} | null} */
    this.origin = null;
    canvas.addEventListener('pointerdown', (e) => this.onDown(e));
    canvas.addEventListener('pointermove', (e) => this.onMove(e));
    canvas.addEventListener('pointerup', (e) => this.onUp(e));
    canvas.addEventListener('pointercancel', (e) => this.onUp(e));
    canvas.addEventListener('lostpointercapture', (e) => this.onUp(e));
    canvas.addEventListener('dblclick', (e) => this.onDouble(e));
    canvas.addEventListener('wheel', (e) => this.onWheel(e), { passive: false });
    // A touch on an item (or a pinch) is the scene's; any other touch may
    // scroll the page vertically (touch-action: pan-y).
    claimTouches(canvas, (/** @type {TouchEvent} */ e) => {
      if (e.touches.length >= 2) return true;
      const t = e.changedTouches[0];
      if (!t || this.app.failed) return false;
      const [sx, sy] = this.scene.eventPos(t);
      return this.hit(sx, sy, true) !== null;
    });
  }

  /** What is under canvas point (sx, sy): a handle, the start, the goal, an obstacle, or null.
   * @param {number} sx CSS px
   * @param {number} sy CSS px
   * @param {boolean} touch a finger (wider tolerance) */
  hit(sx, sy, touch) {
    return this.scene.hit(sx, sy, touch);
  }

  /** Canvas pixels of a pointer event: against the canvas as it was when
   *  the gesture began (`origin`), so that a layout shift under the pointer
   *  (a notice, a panel growing above) does not make the dragged item jump.
   * @param {PointerEvent} e
   * @returns {[number, number]}
   */
  pos(e) {
    const o = this.origin;
    return o ? [e.clientX - o.left, e.clientY - o.top] : this.scene.eventPos(e);
  }

  /** @param {PointerEvent} e */
  onDown(e) {
    if (this.app.failed) return;
    this.canvas.focus({ preventScroll: true });
    if (this.pointers.size === 0) {
      const c = this.canvas;
      const r = c.getBoundingClientRect();
      this.origin = { left: r.left + c.clientLeft, top: r.top + c.clientTop };
    }
    const [sx, sy] = this.pos(e);
    this.pointers.set(e.pointerId, { sx, sy });
    try { this.canvas.setPointerCapture(e.pointerId); } catch { /* synthetic events */ }
    if (this.pointers.size === 2) {
      // Second finger: pinch-zoom instead of whatever the first one was doing.
      this.endDrag();
      const [a, b] = [...this.pointers.values()];
      this.pinch = { dist: Math.hypot(a.sx - b.sx, a.sy - b.sy), mid: [(a.sx + b.sx) / 2, (a.sy + b.sy) / 2] };
      return;
    }
    if (this.pointers.size > 2) return;
    e.preventDefault();
    const target = this.hit(sx, sy, e.pointerType === 'touch');
    const [wx, wy] = this.scene.toWorld(sx, sy);
    const app = this.app;
    const d = app.doc;
    if (!target) {
      this.drag = { kind: 'pan', last: [sx, sy] };
      if (app.selection) app.select(null);
      this.canvas.style.cursor = 'grabbing';
      return;
    }
    const fd = app.frame;
    switch (target.kind) {
      case 'obstacle': {
        const i = target.index;
        app.select({ kind: 'obstacle', index: i });
        this.drag = { kind: 'obstacle', index: i, off: [wx - fd.obs[2 * i], wy - fd.obs[2 * i + 1]] };
        break;
      }
      case 'radius':
        this.drag = { kind: 'radius', index: target.index, center: [fd.obs[2 * target.index], fd.obs[2 * target.index + 1]] };
        break;
      case 'velocity': {
        const i = target.index;
        app.select({ kind: 'obstacle', index: i });
        this.drag = { kind: 'velocity', index: i, center: [fd.obs[2 * i], fd.obs[2 * i + 1]], t: fd.t };
        break;
      }
      case 'start':
        app.select({ kind: 'start' });
        this.drag = { kind: 'start', off: [wx - d.start.x, wy - d.start.y] };
        break;
      case 'heading':
        app.select({ kind: 'start' });
        this.drag = { kind: 'heading' };
        break;
      case 'goal':
        app.select({ kind: 'goal' });
        this.drag = { kind: 'goal', off: [wx - d.goal.x, wy - d.goal.y] };
        break;
      default:
        break;
    }
    this.canvas.style.cursor = 'grabbing';
  }

  /** @param {PointerEvent} e */
  onMove(e) {
    const [sx, sy] = this.pos(e);
    const p = this.pointers.get(e.pointerId);
    if (p) { p.sx = sx; p.sy = sy; }
    if (this.pinch && this.pointers.size >= 2) {
      const [a, b] = [...this.pointers.values()];
      const dist = Math.hypot(a.sx - b.sx, a.sy - b.sy);
      const mid = [(a.sx + b.sx) / 2, (a.sy + b.sy) / 2];
      if (this.pinch.dist > 0) this.scene.zoomAt(mid[0], mid[1], dist / this.pinch.dist);
      this.scene.view.cx -= (mid[0] - this.pinch.mid[0]) / this.scene.view.scale;
      this.scene.view.cy += (mid[1] - this.pinch.mid[1]) / this.scene.view.scale;
      this.pinch = { dist, mid };
      this.scene.userView = true;
      this.app.invalidate('scene');
      return;
    }
    const dr = this.drag;
    if (!dr) {
      if (e.pointerType === 'mouse') this.updateHoverCursor(sx, sy);
      return;
    }
    e.preventDefault();
    // Whatever is dragged stays inside the canvas: an obstacle dropped
    // outside it would be lost off-screen, where nothing can grab it again.
    const inset = 6;
    const [wx, wy] = dr.kind === 'pan' ? this.scene.toWorld(sx, sy)
      : this.scene.toWorld(clamp(sx, inset, this.scene.cssWidth - inset), clamp(sy, inset, this.scene.cssHeight - inset));
    const app = this.app;
    const L = app.limits;
    /** @param {number} v */
    const c = (v) => clamp(v, -L.max_coord, L.max_coord);
    switch (dr.kind) {
      case 'pan':
        this.scene.userView = true;
        this.scene.view.cx -= (sx - dr.last[0]) / this.scene.view.scale;
        this.scene.view.cy += (sy - dr.last[1]) / this.scene.view.scale;
        dr.last = [sx, sy];
        app.invalidate('scene');
        break;
      case 'obstacle':
        app.edits.moveObstacleTo(dr.index, c(wx - dr.off[0]), c(wy - dr.off[1]), { transient: true });
        break;
      case 'radius': {
        const r = clamp(Math.hypot(wx - dr.center[0], wy - dr.center[1]), 0.05, L.max_coord);
        app.edit((d) => { d.obstacles[dr.index].radius = r; }, { transient: true });
        break;
      }
      case 'velocity': {
        const dx = wx - dr.center[0], dy = wy - dr.center[1];
        const dist = Math.hypot(dx, dy);
        // Dropping the tip back onto the centre makes the obstacle static.
        const speed = dist * this.scene.view.scale < 8 ? 0 : clamp(dist / ARROW_SECONDS, 0, L.max_obstacle_speed);
        const heading = speed > 0 ? Math.atan2(dy, dx) : app.doc.obstacles[dr.index].heading;
        app.edits.setObstacleVelocity(dr.index, dr.center, heading, speed, { transient: true });
        break;
      }
      case 'start':
        app.edit((d) => { d.start.x = c(wx - dr.off[0]); d.start.y = c(wy - dr.off[1]); }, { transient: true });
        break;
      case 'heading': {
        const s = app.doc.start;
        const heading = Math.atan2(wy - s.y, wx - s.x);
        app.edit((d) => { d.start.heading = heading; }, { transient: true });
        break;
      }
      case 'goal':
        app.edit((d) => { d.goal.x = c(wx - dr.off[0]); d.goal.y = c(wy - dr.off[1]); }, { transient: true });
        break;
      default:
        break;
    }
  }

  /** @param {PointerEvent} e */
  onUp(e) {
    this.pointers.delete(e.pointerId);
    if (this.pointers.size < 2) this.pinch = null;
    if (this.pointers.size === 0) { this.endDrag(); this.origin = null; }
  }

  endDrag() {
    if (this.drag && this.drag.kind !== 'pan') this.app.persistSoon();
    this.drag = null;
    this.canvas.style.cursor = this.hoverCursor || '';
  }

  /** @param {number} sx CSS px @param {number} sy CSS px */
  updateHoverCursor(sx, sy) {
    const t = this.hit(sx, sy, false);
    const cursor = !t ? 'grab'
      : t.kind === 'radius' ? 'nwse-resize'
        : t.kind === 'heading' || t.kind === 'velocity' ? 'crosshair' : 'move';
    if (cursor !== this.hoverCursor) {
      this.hoverCursor = cursor;
      this.canvas.style.cursor = cursor;
    }
  }

  /** @param {MouseEvent} e */
  onDouble(e) {
    const [sx, sy] = this.scene.eventPos(e);
    if (this.hit(sx, sy, false)) return;
    const [wx, wy] = this.scene.toWorld(sx, sy);
    this.app.edits.addObstacle(wx, wy);
  }

  /** @param {WheelEvent} e */
  onWheel(e) {
    e.preventDefault();
    const [sx, sy] = this.scene.eventPos(e);
    const dy = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaY;
    this.scene.zoomAt(sx, sy, Math.exp(-dy * 0.0015));
  }
}
