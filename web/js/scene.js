// @ts-check
// The scene canvas: metric grid, obstacles, start, goal, robots and trails,
// and the planner's explanation for the selected robot. Pointer events (mouse,
// pen and touch alike) drag things, pan and zoom. Every position drawn comes
// from wasm (Sim.poses, Sim.obstaclesAt, Sim.planNow); the only arithmetic
// here is the world ↔ pixel transform and the inverse of the UI's own glyphs.

import { fitCanvas } from './dom.js';
import { fmtDeg, niceStep } from './format.js';
import { COLORS, PALETTE } from './theme.js';
import { handleSceneKey } from './scene-keys.js';
import { LabelPlacer } from './labels.js';
import { claimTouches } from './touch.js';

/** The velocity arrow shows where a moving obstacle will be this many seconds ahead. */
export const ARROW_SECONDS = 10;

const HANDLE_PX = 7;

/** The placer of this frame's labels (set by Scene.draw). */
let placer = null;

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
    this.w = 1;
    this.h = 1;
    this.dpr = 1;
    this.pointers = new Map();
    this.drag = null;
    this.pinch = null;
    this.hoverCursor = '';
    // False until the user pans or zooms: while false, the view refits when
    // the canvas is resized or rotated, and follows the robots (issue 14).
    this.userView = false;
    this.refit = false;
    this.labels = new LabelPlacer();

    canvas.addEventListener('pointerdown', (e) => this.onDown(e));
    canvas.addEventListener('pointermove', (e) => this.onMove(e));
    canvas.addEventListener('pointerup', (e) => this.onUp(e));
    canvas.addEventListener('pointercancel', (e) => this.onUp(e));
    canvas.addEventListener('lostpointercapture', (e) => this.onUp(e));
    canvas.addEventListener('dblclick', (e) => this.onDouble(e));
    canvas.addEventListener('wheel', (e) => this.onWheel(e), { passive: false });
    canvas.addEventListener('keydown', (e) => this.onKey(e));
    // A touch on an item (or a pinch) is the scene's; any other touch may
    // scroll the page vertically (touch-action: pan-y).
    claimTouches(canvas, (e) => {
      if (e.touches.length >= 2) return true;
      const t = e.changedTouches[0];
      if (!t || this.app.failed) return false;
      const [sx, sy] = this.eventPos(t);
      return this.hit(sx, sy, true) !== null;
    });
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
    return [this.w / 2 + (x - v.cx) * v.scale, this.h / 2 - (y - v.cy) * v.scale];
  }

  /**
   * @param {number} sx
   * @param {number} sy
   * @returns {[number, number]} metres
   */
  toWorld(sx, sy) {
    const v = this.view;
    return [v.cx + (sx - this.w / 2) / v.scale, v.cy - (sy - this.h / 2) / v.scale];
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
   * @param {MouseEvent} e
   * @returns {[number, number]} canvas pixels
   */
  eventPos(e) {
    const c = this.canvas;
    const r = c.getBoundingClientRect();
    return [e.clientX - r.left - c.clientLeft, e.clientY - r.top - c.clientTop];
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
    const availW = Math.max(50, this.w - left - right), availH = Math.max(50, this.h - top - bottom);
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
      if (sx < 40 || sy < 40 || sx > this.w - 20 || sy > this.h - 34) { this.fit(); return; }
    }
  }

  zoomAt(sx, sy, factor) {
    this.userView = true;
    const [wx, wy] = this.toWorld(sx, sy);
    this.view.scale = clamp(this.view.scale * factor, 0.5, 2000);
    const [nx, ny] = this.toWorld(sx, sy);
    this.view.cx += wx - nx;
    this.view.cy += wy - ny;
    this.app.invalidate('scene');
  }

  // ---- hit testing --------------------------------------------------------

  hit(sx, sy, touch) {
    const app = this.app;
    const d = app.doc;
    const fd = app.frame;
    const tol = touch ? 16 : 9;
    const near = (x, y, r) => {
      const [px, py] = this.toCanvas(x, y);
      return Math.hypot(px - sx, py - sy) <= r;
    };
    const sel = app.selection;
    if (sel && sel.kind === 'obstacle' && sel.index < d.obstacles.length) {
      const i = sel.index;
      const h = this.obstacleHandles(i);
      if (near(h.radius[0], h.radius[1], tol + 2)) return { kind: 'radius', index: i };
      if (near(h.velocity[0], h.velocity[1], tol + 2)) return { kind: 'velocity', index: i };
    }
    const hh = this.headingHandle();
    if (Math.hypot(hh[0] - sx, hh[1] - sy) <= tol + 2) return { kind: 'heading' };
    for (let i = d.obstacles.length - 1; i >= 0; i -= 1) {
      const o = d.obstacles[i];
      if (o.speed > 0) {
        const tip = this.arrowTip(i);
        if (near(tip[0], tip[1], tol)) return { kind: 'velocity', index: i };
      }
    }
    if (near(d.goal.x, d.goal.y, Math.max(tol, d.goal_tolerance * this.view.scale))) return { kind: 'goal' };
    if (near(d.start.x, d.start.y, Math.max(tol, d.robot.radius * this.view.scale))) return { kind: 'start' };
    for (let i = d.obstacles.length - 1; i >= 0; i -= 1) {
      const x = fd.obs[2 * i], y = fd.obs[2 * i + 1];
      if (near(x, y, Math.max(d.obstacles[i].radius * this.view.scale, 6) + (touch ? 6 : 2))) {
        return { kind: 'obstacle', index: i };
      }
    }
    return null;
  }

  /** Pixel position of the start's heading handle. */
  headingHandle() {
    const s = this.app.doc.start;
    const [x, y] = this.toCanvas(s.x, s.y);
    const len = Math.max(34, this.app.doc.robot.radius * this.view.scale + 24);
    return [x + Math.cos(s.heading) * len, y - Math.sin(s.heading) * len];
  }

  /** World position of obstacle i's velocity-arrow tip (where it will be ARROW_SECONDS ahead). */
  arrowTip(i) {
    const a = this.app.frame.obsAhead;
    return [a[2 * i], a[2 * i + 1]];
  }

  obstacleHandles(i) {
    const fd = this.app.frame;
    const o = this.app.doc.obstacles[i];
    const x = fd.obs[2 * i], y = fd.obs[2 * i + 1];
    const k = Math.SQRT1_2;
    const radius = [x + o.radius * k, y + o.radius * k];
    let velocity;
    if (o.speed > 0) velocity = this.arrowTip(i);
    else {
      const off = o.radius + 22 / this.view.scale;
      velocity = [x + off * k, y - off * k];
    }
    return { radius, velocity };
  }

  // ---- pointer handling ---------------------------------------------------

  onDown(e) {
    if (this.app.failed) return;
    this.canvas.focus({ preventScroll: true });
    const [sx, sy] = this.eventPos(e);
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
    const [wx, wy] = this.toWorld(sx, sy);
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

  onMove(e) {
    const [sx, sy] = this.eventPos(e);
    const p = this.pointers.get(e.pointerId);
    if (p) { p.sx = sx; p.sy = sy; }
    if (this.pinch && this.pointers.size >= 2) {
      const [a, b] = [...this.pointers.values()];
      const dist = Math.hypot(a.sx - b.sx, a.sy - b.sy);
      const mid = [(a.sx + b.sx) / 2, (a.sy + b.sy) / 2];
      if (this.pinch.dist > 0) this.zoomAt(mid[0], mid[1], dist / this.pinch.dist);
      this.view.cx -= (mid[0] - this.pinch.mid[0]) / this.view.scale;
      this.view.cy += (mid[1] - this.pinch.mid[1]) / this.view.scale;
      this.pinch = { dist, mid };
      this.userView = true;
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
    // outside it would be lost off-screen (issue 14).
    const inset = 6;
    const [wx, wy] = dr.kind === 'pan' ? this.toWorld(sx, sy)
      : this.toWorld(clamp(sx, inset, this.w - inset), clamp(sy, inset, this.h - inset));
    const app = this.app;
    const L = app.limits;
    const c = (v) => clamp(v, -L.max_coord, L.max_coord);
    switch (dr.kind) {
      case 'pan':
        this.userView = true;
        this.view.cx -= (sx - dr.last[0]) / this.view.scale;
        this.view.cy += (sy - dr.last[1]) / this.view.scale;
        dr.last = [sx, sy];
        app.invalidate('scene');
        break;
      case 'obstacle':
        app.moveObstacleTo(dr.index, c(wx - dr.off[0]), c(wy - dr.off[1]), { transient: true });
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
        const speed = dist * this.view.scale < 8 ? 0 : clamp(dist / ARROW_SECONDS, 0, L.max_obstacle_speed);
        const heading = speed > 0 ? Math.atan2(dy, dx) : app.doc.obstacles[dr.index].heading;
        app.setObstacleVelocity(dr.index, dr.center, heading, speed, { transient: true });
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

  onUp(e) {
    this.pointers.delete(e.pointerId);
    if (this.pointers.size < 2) this.pinch = null;
    if (this.pointers.size === 0) this.endDrag();
  }

  endDrag() {
    if (this.drag && this.drag.kind !== 'pan') this.app.persistSoon();
    this.drag = null;
    this.canvas.style.cursor = this.hoverCursor || '';
  }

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

  onDouble(e) {
    const [sx, sy] = this.eventPos(e);
    if (this.hit(sx, sy, false)) return;
    const [wx, wy] = this.toWorld(sx, sy);
    this.app.addObstacle(wx, wy);
  }

  onWheel(e) {
    e.preventDefault();
    const [sx, sy] = this.eventPos(e);
    const dy = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaY;
    this.zoomAt(sx, sy, Math.exp(-dy * 0.0015));
  }

  onKey(e) {
    handleSceneKey(this, e);
  }

  // ---- drawing --------------------------------------------------------------

  draw() {
    fitCanvasSize(this);
    const ctx = this.ctx;
    const app = this.app;
    const d = app.doc;
    const fd = app.frame;
    if (!d || !fd) {
      ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
      ctx.fillStyle = PALETTE.sceneBg;
      ctx.fillRect(0, 0, this.w, this.h);
      return;
    }
    if (this.refit) this.fit();
    this.follow();
    placer = this.labels;
    placer.clear(this.w, this.h);
    // Labels keep off the robots (drawn later, on top of them).
    const rr = Math.max(d.robot.radius * this.view.scale, 5) + 3;
    for (let i = 0; i < d.controllers.length; i += 1) {
      const [sx, sy] = this.toCanvas(fd.poses[4 * i], fd.poses[4 * i + 1]);
      placer.reserve(sx - rr, sy - rr, sx + rr, sy + rr);
    }
    this.drawBackground();
    const showOverlay = app.showOverlay;
    const plan = showOverlay ? fd.plan : null;
    this.drawGoal(d);
    this.drawObstacles(d, fd, plan);
    this.drawStart(d);
    this.drawTrails(d, fd);
    if (plan) this.drawPlan(d, fd, plan);
    this.drawRobots(d, fd);
    this.drawSelection(d, fd);
    this.drawAxesTitles();
    placer = null;
  }

  /** Background and grid: drawn into an offscreen layer only when the view
   *  or the canvas size changes, and copied from there every other frame. */
  drawBackground() {
    const { cx, cy, scale } = this.view;
    const key = `${this.w}|${this.h}|${this.dpr}|${cx}|${cy}|${scale}`;
    const main = this.ctx;
    if (!this.bg) this.bg = document.createElement('canvas');
    if (key !== this.bgKey) {
      this.bgKey = key;
      this.bg.width = this.canvas.width;
      this.bg.height = this.canvas.height;
      const lctx = this.bg.getContext('2d');
      lctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
      lctx.fillStyle = PALETTE.sceneBg;
      lctx.fillRect(0, 0, this.w, this.h);
      this.ctx = lctx;
      try {
        this.drawGrid();
      } finally {
        this.ctx = main;
      }
    }
    main.setTransform(1, 0, 0, 1, 0, 0);
    main.drawImage(this.bg, 0, 0);
    main.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
  }

  drawGrid() {
    const ctx = this.ctx;
    const s = this.view.scale;
    const step = niceStep(80 / s);
    const minor = step / 5;
    const [x0, y1] = this.toWorld(0, 0);
    const [x1, y0] = this.toWorld(this.w, this.h);
    const lines = (st, color, width) => {
      ctx.beginPath();
      for (let x = Math.ceil(x0 / st) * st; x <= x1; x += st) {
        const [sx] = this.toCanvas(x, 0);
        ctx.moveTo(Math.round(sx) + 0.5, 0); ctx.lineTo(Math.round(sx) + 0.5, this.h);
      }
      for (let y = Math.ceil(y0 / st) * st; y <= y1; y += st) {
        const [, sy] = this.toCanvas(0, y);
        ctx.moveTo(0, Math.round(sy) + 0.5); ctx.lineTo(this.w, Math.round(sy) + 0.5);
      }
      ctx.strokeStyle = color; ctx.lineWidth = width; ctx.stroke();
    };
    if (minor * s >= 10) lines(minor, PALETTE.gridMinor, 1);
    lines(step, PALETTE.gridMajor, 1);
    // Axes through the origin.
    ctx.beginPath();
    const [ox, oy] = this.toCanvas(0, 0);
    ctx.moveTo(Math.round(ox) + 0.5, 0); ctx.lineTo(Math.round(ox) + 0.5, this.h);
    ctx.moveTo(0, Math.round(oy) + 0.5); ctx.lineTo(this.w, Math.round(oy) + 0.5);
    ctx.strokeStyle = PALETTE.gridAxis; ctx.lineWidth = 1; ctx.stroke();
    // Tick labels on the bottom and left edges.
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillStyle = 'rgba(255,255,255,0.85)';
    ctx.fillRect(0, this.h - 18, this.w, 18);
    ctx.fillRect(0, 0, 34, this.h - 18);
    ctx.fillStyle = PALETTE.inkMuted;
    ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
    const digits = step < 1 ? Math.min(3, Math.ceil(-Math.log10(step))) : 0;
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
      const [sx] = this.toCanvas(x, 0);
      if (sx < 44 || sx > this.w - 62) continue;
      ctx.fillText(fixZero(x, digits), sx, this.h - 3);
    }
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
      const [, sy] = this.toCanvas(0, y);
      if (sy < 10 || sy > this.h - 26) continue;
      ctx.fillText(fixZero(y, digits), 31, sy);
    }
  }

  drawAxesTitles() {
    const ctx = this.ctx;
    ctx.font = '600 11px system-ui, sans-serif';
    ctx.fillStyle = PALETTE.ink;
    ctx.textAlign = 'right'; ctx.textBaseline = 'bottom';
    ctx.fillText('x [m]', this.w - 6, this.h - 3);
    ctx.save();
    ctx.translate(11, this.h - 24);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'left'; ctx.textBaseline = 'middle';
    ctx.fillText('y [m]', 0, 0);
    ctx.restore();
    // Scale bar, bottom right.
    const step = niceStep(80 / this.view.scale);
    const px = step * this.view.scale;
    const x1 = this.w - 52, y = this.h - 26;
    ctx.beginPath();
    ctx.moveTo(x1 - px, y); ctx.lineTo(x1, y);
    ctx.moveTo(x1 - px, y - 4); ctx.lineTo(x1 - px, y + 2);
    ctx.moveTo(x1, y - 4); ctx.lineTo(x1, y + 2);
    ctx.strokeStyle = PALETTE.ink; ctx.lineWidth = 1.5; ctx.stroke();
    ctx.font = '11px system-ui, sans-serif';
    ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
    ctx.fillText(`${step} m`, x1 - px / 2, y - 4);
  }

  drawGoal(d) {
    const ctx = this.ctx;
    const [gx, gy] = this.toCanvas(d.goal.x, d.goal.y);
    const r = Math.max(d.goal_tolerance * this.view.scale, 4);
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

  drawObstacles(d, fd, plan) {
    // Batched into a few paths: with 100 obstacles, one path per circle and
    // style would dominate the frame.
    const ctx = this.ctx;
    const s = this.view.scale;
    const inflate = d.robot.radius + d.planner.safety_margin;
    const unseen = plan ? plan.unseen : [];
    const showInflated = this.app.showInflated;
    const vis = [];
    for (let i = 0; i < d.obstacles.length; i += 1) {
      const o = d.obstacles[i];
      const [x, y] = this.toCanvas(fd.obs[2 * i], fd.obs[2 * i + 1]);
      const reach = (o.radius + inflate) * s + 50;
      if (x + reach < 0 || x - reach > this.w || y + reach < 0 || y - reach > this.h) continue;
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
      const [tx, ty] = this.toCanvas(fd.obsAhead[2 * i], fd.obsAhead[2 * i + 1]);
      arrowInto(shafts, heads, x, y, tx, ty, 8);
    }
    ctx.strokeStyle = PALETTE.velocity; ctx.lineWidth = 2; ctx.stroke(shafts);
    ctx.fillStyle = PALETTE.velocity; ctx.fill(heads);
    // Small obstacles get their number beside them when the explanation
    // names them (blocked or unseen) or they are selected (issue 14).
    const named = new Set([...(plan ? plan.blocked.map((b) => b.obstacle) : []), ...unseen]);
    if (this.app.selection?.kind === 'obstacle') named.add(this.app.selection.index);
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
      const [x, y] = this.toCanvas(fd.obs[2 * i], fd.obs[2 * i + 1]);
      const r = Math.max(o.radius * s, 2);
      ctx.beginPath();
      ctx.arc(x, y, r + 4, 0, 2 * Math.PI);
      ctx.setLineDash([3, 3]);
      ctx.strokeStyle = PALETTE.unseen; ctx.lineWidth = 2; ctx.stroke();
      ctx.setLineDash([]);
      label(ctx, 'not seen by the planner', x + r + 6, y + r + 12, PALETTE.unseen, 'left');
    }
  }

  drawStart(d) {
    const ctx = this.ctx;
    const [x, y] = this.toCanvas(d.start.x, d.start.y);
    const r = Math.max(d.robot.radius * this.view.scale, 5);
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.setLineDash([3, 2]);
    ctx.strokeStyle = PALETTE.start; ctx.lineWidth = 1.5; ctx.stroke();
    ctx.setLineDash([]);
    const [hx, hy] = this.headingHandle();
    arrow(ctx, x, y, hx, hy, PALETTE.start, 1.5, 7);
    ctx.beginPath();
    ctx.arc(hx, hy, HANDLE_PX - 1, 0, 2 * Math.PI);
    ctx.fillStyle = '#fff'; ctx.fill();
    ctx.strokeStyle = PALETTE.start; ctx.lineWidth = 2; ctx.stroke();
    label(ctx, 'start', x + r + 4, y + r + 12, PALETTE.start, 'left');
  }

  drawTrails(d, fd) {
    const ctx = this.ctx;
    const hist = this.app.histories;
    const { cx, cy, scale } = this.view;
    const ox = this.w / 2 - cx * scale, oy = this.h / 2 + cy * scale;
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

  drawRobots(d, fd) {
    const ctx = this.ctx;
    const n = d.controllers.length;
    // The explained robot last, so it is on top when robots overlap.
    const order = [...Array(n).keys()].filter((i) => i !== this.app.explain);
    if (this.app.explain < n) order.push(this.app.explain);
    for (const i of order) {
      const x = fd.poses[4 * i], y = fd.poses[4 * i + 1], a = fd.poses[4 * i + 2], status = fd.poses[4 * i + 3];
      const [sx, sy] = this.toCanvas(x, y);
      const r = Math.max(d.robot.radius * this.view.scale, 5);
      const color = COLORS[d.controllers[i]];
      ctx.beginPath();
      ctx.arc(sx, sy, r, 0, 2 * Math.PI);
      ctx.fillStyle = color; ctx.fill();
      ctx.strokeStyle = i === this.app.explain ? PALETTE.ink : '#fff';
      ctx.lineWidth = i === this.app.explain ? 2 : 1.5; ctx.stroke();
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

  drawPlan(d, fd, plan) {
    const ctx = this.ctx;
    const i = this.app.explain;
    if (i >= d.controllers.length) return;
    const px = fd.poses[4 * i], py = fd.poses[4 * i + 1], alpha = fd.poses[4 * i + 2];
    const s = this.view.scale;
    const [sx, sy] = this.toCanvas(px, py);
    const R = plan.disc_radius;
    const reach = Math.max(2 * R * s * 1.08, 70);
    const [dcx, dcy] = this.toCanvas(plan.disc_center[0], plan.disc_center[1]);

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
      const [qx, qy] = this.toCanvas(p.x, p.y);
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

  drawSelection(d, fd) {
    const sel = this.app.selection;
    if (!sel) return;
    const ctx = this.ctx;
    const s = this.view.scale;
    if (sel.kind === 'obstacle' && sel.index < d.obstacles.length) {
      const i = sel.index;
      const o = d.obstacles[i];
      const [x, y] = this.toCanvas(fd.obs[2 * i], fd.obs[2 * i + 1]);
      ctx.beginPath();
      ctx.arc(x, y, Math.max(o.radius * s, 2) + 2, 0, 2 * Math.PI);
      ctx.strokeStyle = PALETTE.select; ctx.lineWidth = 2; ctx.stroke();
      const hd = this.obstacleHandles(i);
      const [rx, ry] = this.toCanvas(hd.radius[0], hd.radius[1]);
      ctx.beginPath();
      ctx.rect(rx - HANDLE_PX + 1, ry - HANDLE_PX + 1, 2 * HANDLE_PX - 2, 2 * HANDLE_PX - 2);
      ctx.fillStyle = '#fff'; ctx.fill();
      ctx.strokeStyle = PALETTE.select; ctx.lineWidth = 2; ctx.stroke();
      const [vx, vy] = this.toCanvas(hd.velocity[0], hd.velocity[1]);
      if (o.speed === 0) arrow(ctx, x + o.radius * s * Math.SQRT1_2, y + o.radius * s * Math.SQRT1_2, vx, vy, PALETTE.velocity, 1, 5);
      ctx.beginPath();
      ctx.arc(vx, vy, HANDLE_PX - 1, 0, 2 * Math.PI);
      ctx.fillStyle = '#fff'; ctx.fill();
      ctx.strokeStyle = PALETTE.velocity; ctx.lineWidth = 2; ctx.stroke();
      if (o.speed > 0) label(ctx, `${ARROW_SECONDS} s ahead`, vx + 9, vy - 9, PALETTE.velocity, 'left');
      else label(ctx, 'drag to set velocity', vx + 9, vy + 4, PALETTE.velocity, 'left');
    } else if (sel.kind === 'start') {
      const [x, y] = this.toCanvas(d.start.x, d.start.y);
      ctx.beginPath();
      ctx.arc(x, y, Math.max(d.robot.radius * s, 5) + 4, 0, 2 * Math.PI);
      ctx.strokeStyle = PALETTE.select; ctx.lineWidth = 2; ctx.stroke();
      label(ctx, fmtDeg(d.start.heading), x - 10, y - Math.max(d.robot.radius * s, 5) - 8, PALETTE.select, 'right');
    } else if (sel.kind === 'goal') {
      const [x, y] = this.toCanvas(d.goal.x, d.goal.y);
      ctx.beginPath();
      ctx.arc(x, y, Math.max(d.goal_tolerance * s, 4) + 4, 0, 2 * Math.PI);
      ctx.strokeStyle = PALETTE.select; ctx.lineWidth = 2; ctx.stroke();
    }
  }
}

// ---- drawing helpers ----------------------------------------------------------

function fitCanvasSize(scene) {
  const { w, h, dpr } = fitCanvas(scene.canvas);
  scene.w = w; scene.h = h; scene.dpr = dpr;
}

function clamp(v, lo, hi) {
  return Math.min(hi, Math.max(lo, v));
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
