// Names every module of the page may use in JSDoc without importing them,
// and what the page adds to `window`. Type-check only (web/tsconfig.json).
// The document types are ts-rs's declarations of the Rust types
// (./generated); the modules' are wasm-bindgen's own .d.ts of the lean and
// the whole module (./wasm-lean.d.ts, ./wasm.d.ts, copies of what the build
// emits). None is written by hand (web/README.md, "Types").

type Scenario = import('./generated/index.js').Scenario;
type Obstacle = import('./generated/index.js').Obstacle;
type FuzzySet = import('./generated/index.js').FuzzySet;
type Rule = import('./generated/index.js').Rule;
type Limits = import('./generated/index.js').Limits;
type ControllerKind = import('./generated/index.js').ControllerKind;
/** The plan the page shows: `Sim.planNow`'s, the core's plan with its
 *  unseen obstacles as two parallel lists. */
type Plan = ReturnType<import('./wasm-lean.js').Sim['planNow']>;
/** The rule viewer at one heading error (the core's `Explanation`). */
type Activations = import('./generated/index.js').Explanation;
/** The lean first-frame wasm module's bindings (./wasm-lean.d.ts): App.wasm. */
type LeanWasm = typeof import('./wasm-lean.js');
/** The whole wasm module's bindings (./wasm.d.ts): loadFullWasm(). */
type Wasm = typeof import('./wasm.js');
/** The first-frame module's bindings (./wasm-first.d.ts; web/js/boot/first-frame.js). */
type FirstWasm = typeof import('./wasm-first.js');
/** A running world of the first-frame module (App.sim until the swap to the lean one). */
type FirstSim = import('./wasm-first.js').Sim;
/** A running world of the lean module (App.sim). */
type Sim = import('./wasm-lean.js').Sim;
/** A running world of the whole module (with `signals`). */
type WholeSim = import('./wasm.js').Sim;
/** A general controller as the fuzzy editor sees it (wasm generalDescribe, generalSample, generalFire). */
type GeneralDescription = import('./generated/index.js').GeneralDescription;
type GeneralSamples = import('./generated/index.js').GeneralSamples;
type GeneralFired = import('./generated/index.js').GeneralFired;
/** The playground (web/js/app.js), handed to every component. */
type App = import('../app.js').App;
/** The page's store: the document and the view (web/js/shared/store.js). */
type PageStore = import('../shared/store.js').PageStore;
/** What a panel loaded later is mounted with (App.registerPanel). */
type PageContext = import('../app.js').PageContext;

interface Window {
  /** The console API (web/README.md, "Console API"). */
  playground: any;
  /** The boot module's bindings, for modules loaded later (wasm-full.js). */
  wasmBindings: Wasm;
  /** The batch panel, for debugging (batch/panel.js). */
  fuzzynavBatch?: any;
}
