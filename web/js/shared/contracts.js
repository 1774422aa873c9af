// @ts-check
// The page's contracts, as types only: what the frame loop's components are
// handed (`Frame`), what a panel loaded later is mounted with
// (`PageContext`), and a run as the lesson puts it aside (`Run`). They live
// here rather than in app.js so that a panel can name them without reading
// App (ARCHITECTURE.md, "How to add a page panel").

/**
 * The context a panel loaded later is mounted with (`App.registerPanel`).
 * @typedef {object} PageContext
 * @property {import('./store.js').PageStore} store the document and the view; `update` and `subscribe`
 * @property {() => Sim} sim the running Sim
 * @property {LeanWasm} wasm the module the page runs on now
 * @property {(mutate: (doc: Scenario) => void, options?: {transient?: boolean, field?: HTMLElement | null}) => boolean} edit an edit of the document (App.edit)
 * @property {(doc: Scenario) => boolean} replace replaces the document keeping the old one in the browser history; whether it changed
 * @property {(kind: 'info' | 'warn' | 'error', title: string, message: string, options?: import('./notices.js').NoticeOptions) => HTMLElement} notice
 * @property {(...parts: import('./frame-loop.js').Part[]) => void} invalidate
 * @property {() => void} render redraws now (what is dirty)
 * @property {() => {color: string, dash: number[]}[]} robotStyles each robot's colour and dash
 * @property {<T>(mount: (ctx: PageContext) => T) => T} registerPanel
 */

/**
 * A run: the Sim, its document and the trace rows the plots draw (`App.swapRun`).
 * @typedef {{sim: Sim, doc: Scenario, histories: import('./robot-history.js').History[]}} Run
 */

/**
 * Everything the canvases need for the step shown, fetched from wasm once
 * per change (`App.computeFrame`).
 * @typedef {object} Frame
 * @property {number} t the time shown
 * @property {number} tHead the furthest time simulated
 * @property {Float64Array | null} obsHead obstacle centres (x, y flat) at tHead, null when t is tHead
 * @property {Float64Array} poses per robot x, y, heading, status (`Sim.poses`)
 * @property {Float64Array} obs obstacle centres at t
 * @property {Float64Array} obs0 obstacle centres at 0
 * @property {Float64Array} obsAhead obstacle centres ARROW_SECONDS after t (the velocity arrows)
 * @property {Plan | null} plan the explained robot's plan
 * @property {Activations | null} act the rule viewer at the plan's e
 * @property {number[] | null} omegas ω of each controller kind at the plan's e
 */

export {};
