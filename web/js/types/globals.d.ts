// Names every module of the page may use in JSDoc without importing them,
// and what the page adds to `window`. Type-check only (web/tsconfig.json).

type Scenario = import('./scenario.js').Scenario;
type Obstacle = import('./scenario.js').Obstacle;
type FuzzySet = import('./scenario.js').FuzzySet;
type Rule = import('./scenario.js').Rule;
type Limits = import('./scenario.js').Limits;
type ControllerKind = import('./scenario.js').ControllerKind;
type Plan = import('./scenario.js').Plan;
type Activations = import('./scenario.js').Activations;
/** The lean first-frame wasm module's bindings (./wasm-lean.d.ts): App.wasm. */
type LeanWasm = typeof import('./wasm-lean.js');
/** The whole wasm module's bindings (./wasm.d.ts): loadFullWasm(). */
type Wasm = typeof import('./wasm.js');
/** A running world of the lean module (App.sim). */
type Sim = import('./wasm-lean.js').Sim;
/** A running world of the whole module (with `signals`). */
type WholeSim = import('./wasm.js').Sim;
/** A general controller as the fuzzy editor sees it (wasm generalDescribe, generalSample, generalFire). */
type GeneralDescription = import('./wasm.js').GeneralDescription;
type GeneralSamples = import('./wasm.js').GeneralSamples;
type GeneralFired = import('./wasm.js').GeneralFired;
/** The playground (web/js/app.js), handed to every component. */
type App = import('../app.js').App;
/** The page's store: the document and the view (web/js/shared/store.js). */
type PageStore = import('../shared/store.js').PageStore;
/** The page's store under its old name. */
type DocStore = PageStore;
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
