// @ts-check
// The page's frame loop: one requestAnimationFrame callback that advances a
// playing run and then draws what changed, by asking each registered
// component to render.
//
// Why a registry: App's render used to name every component and the order
// they draw in, so a new panel meant editing App. Now a component is
// registered once with the parts it draws (`scene`, `plots`, `fuzzy`,
// `metrics`), a change marks parts dirty (`invalidate`), and the loop
// renders, in registration order, the components one of whose parts is
// dirty, plus those registered with no parts (every frame).

import { showFailure } from './errors.js';

/**
 * What the frame loop redraws: a part is marked dirty by a change
 * (`App.invalidate`) and drawn on the next frame.
 * @typedef {'scene' | 'plots' | 'fuzzy' | 'metrics'} Part
 */

/**
 * The one contract of the page's components (ARCHITECTURE.md, "Adding a
 * panel"): the frame loop calls `render` on a frame where one of the parts
 * it was registered with is dirty; it returns false to keep them dirty for
 * a later frame (held back, as the metrics are while a run plays).
 * @typedef {object} Component
 * @property {(frame: import('../app.js').Frame, dirty: ReadonlySet<Part>, ts: number) => (boolean | void)} render
 */

/** The longest wall-clock step one frame advances a run by (seconds): a
 *  tab that was hidden for a minute must not simulate a minute at once. */
const MAX_FRAME_S = 0.1;

export class FrameLoop {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    /** What to redraw on the next frame. @type {Set<Part>} */
    this.dirty = new Set(['scene', 'plots', 'fuzzy', 'metrics']);
    /** @type {{component: Component, parts: Part[], first: boolean}[]} */
    this.components = [];
    this.lastTs = 0;
    this.firstFrame = true;
  }

  /** Adds a component to the loop.
   * @param {Component} component
   * @param {Part[]} parts what it draws: it is rendered on a frame where one of them is dirty, or on every frame when there are none
   * @param {{first?: boolean}} [options] `first`: it draws on the first frame too (which shows the scene only)
   */
  register(component, parts, { first = false } = {}) {
    this.components.push({ component, parts, first });
  }

  /** Marks parts to redraw on the next frame.
   * @param {...Part} parts */
  invalidate(...parts) {
    for (const p of parts) this.dirty.add(p);
  }

  /** Asks for the first animation frame. */
  start() {
    requestAnimationFrame((ts) => this.frame(ts));
  }

  /** One animation frame: advances a playing run by the wall-clock time
   *  that passed, then renders what is dirty. A failure stops the loop and
   *  says so (errors.js), rather than failing again sixty times a second.
   * @param {number} ts the frame's timestamp (requestAnimationFrame's) */
  frame(ts) {
    const app = this.app;
    if (app.failed) return;
    try {
      const wall = this.lastTs ? Math.min(MAX_FRAME_S, (ts - this.lastTs) / 1000) : 0;
      this.lastTs = ts;
      app.advance(wall);
      // The first frame draws the scene only; the plots, the fuzzy editor
      // and the tables (still dirty) follow on the next frame.
      this.render(ts, { sceneOnly: this.firstFrame });
      this.firstFrame = false;
    } catch (err) {
      showFailure(err, 'The simulation stopped');
      return;
    }
    requestAnimationFrame((t) => this.frame(t));
  }

  /** Renders the components whose parts are dirty, in registration order.
   * @param {number} [ts]
   * @param {{sceneOnly?: boolean}} [options] `sceneOnly`: only those registered as `first`
   */
  render(ts = performance.now(), { sceneOnly = false } = {}) {
    const d = this.dirty;
    /** @type {Set<Part>} */
    const kept = new Set();
    for (const { component, parts, first } of this.components) {
      if (sceneOnly && !first) continue;
      if (parts.length && !parts.some((p) => d.has(p))) continue;
      if (component.render(this.app.frame, d, ts) === false) for (const p of parts) kept.add(p);
    }
    // The first frame leaves the other parts dirty for the next one.
    if (sceneOnly) d.delete('scene');
    else d.clear();
    for (const p of kept) d.add(p);
  }
}
