// @ts-check
// Where "Add obstacle" puts a new obstacle: near the centre of the view, but
// clear of the obstacles (where they are now), the start, the goal and the
// robots, and inside the view, so it neither lands on top of something nor
// off-screen, where the user would not see that it was added. This is layout
// for a UI button, not physics: the positions come from the frame wasm
// computed.

/**
 * The first free point on a spiral around the view's centre for a new
 * obstacle of radius `r`, or the centre itself when the view is full.
 * Returns world [x, y].
 * @param {App} app
 * @param {number} r the new obstacle's radius, m
 * @returns {[number, number]}
 */
export function freeSpot(app, r) {
  const scene = app.scene;
  const d = app.doc;
  const fd = app.frame;
  const [cx, cy] = scene.toWorld(scene.cssWidth / 2, scene.cssHeight / 2);
  const gap = 0.2 + d.robot.radius + d.planner.safety_margin;
  /** Discs to keep clear of: [x, y, distance], m. @type {[number, number, number][]} */
  const keep = [];
  for (let i = 0; i < d.obstacles.length; i += 1) keep.push([fd.obs[2 * i], fd.obs[2 * i + 1], d.obstacles[i].radius + r + gap]);
  keep.push([d.start.x, d.start.y, r + d.robot.radius + gap]);
  keep.push([d.goal.x, d.goal.y, r + d.goal_tolerance + gap]);
  for (let i = 0; i < d.controllers.length; i += 1) keep.push([fd.poses[4 * i], fd.poses[4 * i + 1], r + d.robot.radius + gap]);
  const margin = 24 / scene.view.scale + r;
  const [x0, y1] = scene.toWorld(0, 0);
  const [x1, y0] = scene.toWorld(scene.cssWidth, scene.cssHeight);
  /** @param {number} x @param {number} y */
  const inView = (x, y) => x > x0 + margin && x < x1 - margin && y > y0 + margin && y < y1 - margin;
  /** @param {number} x @param {number} y */
  const free = (x, y) => keep.every(([kx, ky, kr]) => Math.hypot(x - kx, y - ky) >= kr);
  const stepLen = Math.max(r, 0.25);
  // Archimedean spiral, one point every `stepLen` along it.
  for (let k = 0, a = 0, rad = 0; k < 4000; k += 1) {
    const x = cx + rad * Math.cos(a), y = cy + rad * Math.sin(a);
    if (rad > Math.hypot(x1 - x0, y1 - y0)) break;
    if (inView(x, y) && free(x, y)) return [x, y];
    const dr = stepLen / (2 * Math.PI);
    a += rad > 0 ? stepLen / rad : 1;
    rad = dr * a;
  }
  return [cx, cy];
}
