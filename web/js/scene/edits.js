// @ts-check
// Edits made in the scene: moving, adding, deleting and re-aiming obstacles
// and nudging the start and goal, by pointer (scene/pointer.js), keyboard
// (scene/keys.js), the inspector (controls/scenario-panels.js) or a lesson
// step (lesson/actions.js). Each is one App.edit, so undo, saving, the link
// and the running robot follow; their semantics are in web/README.md
// ("Editing the scene").
//
// An obstacle is placed where it is *now*: the document holds its centre at
// t = 0, so moving it while a run is shown at time t sets c(0) = p − v·t
// (the wasm `obstacleOrigin`), and a new velocity keeps it where it is.

import { describeSelection } from './keys.js';

export class SceneEdits {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
  }

  /** Radius of a new obstacle: 1 m, or smaller when zoomed out so it does not cover the view. */
  newObstacleRadius() {
    const app = this.app;
    return Number(Math.max(0.1, Math.min(1, 30 / app.scene.view.scale)).toFixed(2));
  }

  /** Sets obstacle i's c(0) so that it is at (x, y) now: c(0) = (x, y) − v·t (computed by wasm).
   * @param {Scenario} doc
   * @param {number} i
   * @param {number} x
   * @param {number} y
   */
  placeObstacle(doc, i, x, y) {
    const app = this.app;
    const o = doc.obstacles[i];
    const [x0, y0] = app.wasm.obstacleOrigin(x, y, o.heading, o.speed, app.sim.time());
    const L = app.limits.max_coord;
    o.x = Math.min(L, Math.max(-L, x0));
    o.y = Math.min(L, Math.max(-L, y0));
  }

  /** New velocity for obstacle i, keeping it where it is now.
   * @param {Scenario} doc
   * @param {number} i
   * @param {number} heading
   * @param {number} speed
   */
  reVelocity(doc, i, heading, speed) {
    const app = this.app;
    const x = app.frame.obs[2 * i], y = app.frame.obs[2 * i + 1];
    doc.obstacles[i].heading = heading;
    doc.obstacles[i].speed = speed;
    this.placeObstacle(doc, i, x, y);
  }

  /**
   * @param {number} i
   * @param {number} x
   * @param {number} y
   * @param {{transient?: boolean}} [opts]
   */
  moveObstacleTo(i, x, y, opts) {
    const app = this.app;
    app.edit((d) => this.placeObstacle(d, i, x, y), opts);
  }

  /**
   * @param {number} i
   * @param {[number, number] | Float64Array | number[]} at
   * @param {number} heading
   * @param {number} speed
   * @param {{transient?: boolean}} [opts]
   */
  setObstacleVelocity(i, at, heading, speed, opts) {
    const app = this.app;
    app.edit((d) => {
      d.obstacles[i].heading = heading;
      d.obstacles[i].speed = speed;
      this.placeObstacle(d, i, at[0], at[1]);
    }, opts);
  }

  /**
   * @param {number} x
   * @param {number} y
   */
  addObstacle(x, y) {
    const app = this.app;
    if (app.doc.obstacles.length >= app.limits.max_obstacles) {
      app.notice('warn', 'Too many obstacles', `At most ${app.limits.max_obstacles} are allowed.`, { timeout: 4000 });
      return;
    }
    const r = this.newObstacleRadius();
    const ok = app.edit((d) => {
      d.obstacles.push({ x: 0, y: 0, radius: r, heading: 0, speed: 0 });
      this.placeObstacle(d, d.obstacles.length - 1, x, y);
    });
    if (ok) app.select({ kind: 'obstacle', index: app.doc.obstacles.length - 1 });
  }

  deleteSelected() {
    const app = this.app;
    const sel = app.selection;
    if (!sel || sel.kind !== 'obstacle') return;
    if (!app.edit((d) => { d.obstacles.splice(sel.index, 1); })) return;
    app.select(null);
    const n = app.doc.obstacles.length;
    app.sayStatus(`Obstacle ${sel.index} deleted; ${n} ${n === 1 ? 'obstacle' : 'obstacles'} left, nothing selected.`);
  }

  /**
   * @param {number} dx
   * @param {number} dy
   */
  nudgeSelected(dx, dy) {
    const app = this.app;
    const sel = app.selection;
    if (!sel) return;
    if (sel.kind === 'obstacle') {
      const i = sel.index;
      this.moveObstacleTo(i, app.frame.obs[2 * i] + dx, app.frame.obs[2 * i + 1] + dy);
    } else if (sel.kind === 'start') {
      app.edit((d) => { d.start.x += dx; d.start.y += dy; });
    } else {
      app.edit((d) => { d.goal.x += dx; d.goal.y += dy; });
    }
    // Say where it is now (the edit recomputed the frame), not where it was selected.
    app.sayStatus(describeSelection(app, sel).replace(' selected,', ' moved, now'));
  }
}
