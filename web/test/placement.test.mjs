// Unit tests of web/js/scene/placement.js (where "Add obstacle" puts a new
// obstacle). freeSpot reads only the app's scene view, document and frame,
// so a plain object stands in for the app.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { freeSpot } from '../js/scene/placement.js';

/**
 * An app showing a `width` × `height` px view of `scale` px/m centred on
 * (cx, cy), with y up as in scene.js. `frame` defaults to the document's own
 * positions (obstacles where the document puts them, robots at the start).
 */
function app({ obstacles = [], controllers = ['fuzzy'], start = { x: -20, y: -20 }, goal = { x: 20, y: 20 },
  frame = null, width = 800, height = 600, scale = 50, cx = 0, cy = 0 } = {}) {
  const view = { cx, cy, scale };
  const doc = {
    obstacles, controllers, start, goal,
    goal_tolerance: 0.4,
    robot: { radius: 0.3 },
    planner: { safety_margin: 0.1 },
  };
  const fd = frame ?? {
    obs: obstacles.flatMap((o) => [o.x, o.y]),
    poses: controllers.flatMap(() => [start.x, start.y, 0, 0]),
  };
  return {
    doc,
    frame: fd,
    scene: {
      view, cssWidth: width, cssHeight: height,
      toWorld: (sx, sy) => [view.cx + (sx - width / 2) / view.scale, view.cy - (sy - height / 2) / view.scale],
    },
  };
}

const GAP = 0.2 + 0.3 + 0.1; // freeSpot's clearance: 0.2 m + robot radius + safety margin

/** Asserts that [x, y] keeps every clearance freeSpot promises. */
function assertClear(a, [x, y], r) {
  const d = a.doc;
  d.obstacles.forEach((o, i) => {
    const dist = Math.hypot(x - a.frame.obs[2 * i], y - a.frame.obs[2 * i + 1]);
    assert.ok(dist >= o.radius + r + GAP - 1e-9, `obstacle ${i} at ${dist}`);
  });
  assert.ok(Math.hypot(x - d.start.x, y - d.start.y) >= r + d.robot.radius + GAP - 1e-9, 'start');
  assert.ok(Math.hypot(x - d.goal.x, y - d.goal.y) >= r + d.goal_tolerance + GAP - 1e-9, 'goal');
  d.controllers.forEach((_, i) => {
    assert.ok(Math.hypot(x - a.frame.poses[4 * i], y - a.frame.poses[4 * i + 1]) >= r + d.robot.radius + GAP - 1e-9, `robot ${i}`);
  });
  const s = a.scene, margin = 24 / s.view.scale + r;
  const halfW = s.cssWidth / 2 / s.view.scale, halfH = s.cssHeight / 2 / s.view.scale;
  assert.ok(Math.abs(x - s.view.cx) < halfW - margin && Math.abs(y - s.view.cy) < halfH - margin, `in view: ${x}, ${y}`);
}

/** A small deterministic PRNG (mulberry32), so failures reproduce. */
function rng(seed) {
  return () => {
    seed |= 0; seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

describe('freeSpot', () => {
  it('an empty view: the centre of the view', () => {
    assert.deepEqual(freeSpot(app(), 0.5), [0, 0]);
    assert.deepEqual(freeSpot(app({ cx: 3, cy: -2 }), 0.5), [3, -2]);
  });

  it('an obstacle on the centre: the nearest free point, just clear of it', () => {
    const a = app({ obstacles: [{ x: 0, y: 0, radius: 1 }] });
    const p = freeSpot(a, 0.5);
    assertClear(a, p, 0.5);
    const dist = Math.hypot(p[0], p[1]);
    assert.ok(dist < 1 + 0.5 + GAP + 0.5, `close to the obstacle, not far off: ${dist}`);
  });

  it('keeps clear of the start, the goal and every robot as well', () => {
    const a = app({
      start: { x: 0, y: 0 }, goal: { x: 1, y: 0 }, controllers: ['fuzzy', 'sign'],
      frame: { obs: [], poses: [0, 1, 0, 0, -1, 0, 0, 0] },
    });
    const p = freeSpot(a, 0.4);
    assert.notDeepEqual(p, [0, 0]);
    assertClear(a, p, 0.4);
  });

  it('avoids obstacles where they are now (the frame), not where the document started them', () => {
    const a = app({ obstacles: [{ x: 5, y: 5, radius: 1 }], frame: { obs: [0, 0], poses: [-20, -20, 0, 0] } });
    const p = freeSpot(a, 0.5);
    assert.ok(Math.hypot(p[0], p[1]) >= 1 + 0.5 + GAP);
    assert.deepEqual(freeSpot(app({ obstacles: [{ x: 0, y: 0, radius: 1 }], frame: { obs: [5, 5], poses: [-20, -20, 0, 0] } }), 0.5), [0, 0]);
  });

  it('a view with no free point: the centre itself', () => {
    const a = app({ obstacles: [{ x: 0, y: 0, radius: 50 }] });
    assert.deepEqual(freeSpot(a, 0.5), [0, 0]);
  });

  it('a view too small for the obstacle: the centre itself', () => {
    // 100 × 100 px at 50 px/m is 2 m across; a 1 m radius with the 24 px margin does not fit.
    assert.deepEqual(freeSpot(app({ width: 100, height: 100, obstacles: [{ x: 0, y: 0, radius: 0.1 }] }), 1), [0, 0]);
  });

  it('stays inside the view, off its edge by 24 px and the radius', () => {
    // The centre is blocked and the view is narrow: the spot must not be off-screen.
    const a = app({ width: 400, height: 200, scale: 40, obstacles: [{ x: 0, y: 0, radius: 0.8 }] });
    const p = freeSpot(a, 0.3);
    assert.notDeepEqual(p, [0, 0]);
    assertClear(a, p, 0.3);
  });

  it('random crowded scenes: every spot off the centre keeps all its clearances', () => {
    const rand = rng(19);
    let moved = 0;
    for (let k = 0; k < 200; k += 1) {
      const obstacles = Array.from({ length: Math.floor(rand() * 12) }, () => ({ x: rand() * 14 - 7, y: rand() * 10 - 5, radius: 0.2 + rand() * 1.5 }));
      const a = app({ obstacles, start: { x: rand() * 10 - 5, y: rand() * 8 - 4 }, goal: { x: rand() * 10 - 5, y: rand() * 8 - 4 } });
      const r = 0.2 + rand();
      const p = freeSpot(a, r);
      if (p[0] === 0 && p[1] === 0) {
        // Only when the centre is itself free, or nothing is.
        continue;
      }
      moved += 1;
      assertClear(a, p, r);
    }
    assert.ok(moved > 50, `most scenes have something on the centre (${moved})`);
  });
});
