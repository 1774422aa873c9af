// @ts-check
// The scene canvas's keyboard, so that the scene can be used without a
// pointer. With the canvas focused:
//
//   N / Shift+N      select the next / previous item: start, goal, obstacle 0, 1, …
//   S, G             select the start, the goal
//   0 … 9            select obstacle 0 … 9
//   arrows           move the selection 0.1 m (Shift: 1 m)
//   Delete, ⌫        remove the selected obstacle
//   Escape           deselect
//   Space            play / pause
//   + / −, F         zoom in / out, fit the view
//   ← / →, Home/End  with NOTHING selected: time stepping, through the app's
//                    `timeKey(event)` hook (replay; false = not handled)
//
// Every key listed here calls preventDefault, so none of them scrolls the
// page while the canvas has focus (an arrow or Space on a focused widget
// must act on the widget). Keys with a modifier other than Shift (browser and
// OS shortcuts) are left alone.

/** @typedef {import('../app.js').Selection} Selection */
/** @typedef {import('./scene.js').Scene} Scene */

/** The items the keyboard cycles through, in order.
 * @param {Scenario} doc
 * @returns {Selection[]} */
function items(doc) {
  /** @type {Selection[]} */
  const list = [{ kind: 'start' }, { kind: 'goal' }];
  for (let i = 0; i < doc.obstacles.length; i += 1) list.push({ kind: 'obstacle', index: i });
  return list;
}

/** @param {Selection | null} a @param {Selection | null} b */
function sameItem(a, b) {
  return !!a && !!b && a.kind === b.kind && (a.index ?? -1) === (b.index ?? -1);
}

/** World position of a selectable item now.
 * @param {App} app
 * @param {Selection} sel
 * @returns {[number, number]}
 */
function itemPosition(app, sel) {
  if (sel.kind === 'start') return [app.doc.start.x, app.doc.start.y];
  if (sel.kind === 'goal') return [app.doc.goal.x, app.doc.goal.y];
  return [app.frame.obs[2 * sel.index], app.frame.obs[2 * sel.index + 1]];
}

/** One line for screen readers about what is selected.
 * @param {App} app
 * @param {Selection | null} sel
 * @returns {string}
 */
export function describeSelection(app, sel) {
  if (!sel) return 'Nothing selected.';
  const [x, y] = itemPosition(app, sel);
  const at = `at x ${x.toFixed(2)} m, y ${y.toFixed(2)} m`;
  if (sel.kind === 'start') return `Start selected, ${at}.`;
  if (sel.kind === 'goal') return `Goal selected, ${at}.`;
  return `Obstacle ${sel.index} selected, ${at}, radius ${app.doc.obstacles[sel.index].radius} m.`;
}

/** Selects `sel` and, when it is outside the view, centres the view on it.
 * @param {Scene} scene
 * @param {Selection} sel */
function selectAndShow(scene, sel) {
  const app = scene.app;
  app.select(sel);
  const [x, y] = itemPosition(app, sel);
  const [sx, sy] = scene.toCanvas(x, y);
  if (sx < 20 || sy < 20 || sx > scene.cssWidth - 20 || sy > scene.cssHeight - 20) {
    scene.view.cx = x;
    scene.view.cy = y;
    scene.userView = true;
    app.invalidate('scene');
  }
}

/**
 * Handles a keydown on the scene canvas. Returns whether the key was used
 * (then its default action, e.g. scrolling, has been prevented).
 * @param {Scene} scene
 * @param {KeyboardEvent} e
 * @returns {boolean}
 */
export function handleSceneKey(scene, e) {
  const app = scene.app;
  if (e.ctrlKey || e.metaKey || e.altKey) return false;
  const sel = app.selection;
  const key = e.key;
  const used = () => { e.preventDefault(); return true; };
  const step = e.shiftKey ? 1 : 0.1;
  /** @type {Record<string, [number, number]>} */
  const moves = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };

  if (moves[key] || key === 'Home' || key === 'End') {
    if (sel && moves[key]) {
      app.edits.nudgeSelected(...moves[key]);
      return used();
    }
    // Nothing selected: ←/→ and Home/End belong to time stepping (replay's
    // hook). ↑/↓ do nothing, but they must not scroll the page either.
    if (key !== 'ArrowUp' && key !== 'ArrowDown') app.timeKey(e);
    return used();
  }
  if (key === ' ' || key === 'Spacebar') {
    if (!e.repeat) (app.playing ? app.pause() : app.play());
    return used();
  }
  if (key === 'Delete' || key === 'Backspace') {
    if (sel?.kind === 'obstacle') app.edits.deleteSelected();
    return used();
  }
  if (key === 'Escape') {
    if (sel) app.select(null);
    return used();
  }
  if (key === 'n' || key === 'N') {
    const list = items(app.doc);
    const at = list.findIndex((it) => sameItem(it, sel));
    const next = at < 0 ? (e.shiftKey ? list.length - 1 : 0) : (at + (e.shiftKey ? -1 : 1) + list.length) % list.length;
    selectAndShow(scene, list[next]);
    return used();
  }
  if (key === 's' || key === 'S') { selectAndShow(scene, { kind: 'start' }); return used(); }
  if (key === 'g' || key === 'G') { selectAndShow(scene, { kind: 'goal' }); return used(); }
  if (/^[0-9]$/.test(key)) {
    const i = Number(key);
    if (i < app.doc.obstacles.length) selectAndShow(scene, { kind: 'obstacle', index: i });
    return used();
  }
  if (key === '+' || key === '=') { scene.zoomAt(scene.cssWidth / 2, scene.cssHeight / 2, 1.25); scene.userView = true; return used(); }
  if (key === '-' || key === '_') { scene.zoomAt(scene.cssWidth / 2, scene.cssHeight / 2, 0.8); scene.userView = true; return used(); }
  if (key === 'f' || key === 'F') { scene.fit(); return used(); }
  return false;
}
