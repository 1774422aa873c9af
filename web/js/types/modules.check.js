// @ts-check
// Never run: a proof for the type check (web/tsconfig.json) that the lean
// first-frame module and the whole module are typed apart, and that the
// generated document types reached wasm-bindgen's declarations. Each
// `@ts-expect-error` fails the type check if the error below it disappears
// (web/README.md, "Types").

/**
 * @param {LeanWasm} lean
 * @param {Wasm} whole
 * @param {Sim} leanSim
 * @param {WholeSim} wholeSim
 */
export function typedApart(lean, whole, leanSim, wholeSim) {
  // The whole module has the batch; the lean one does not.
  whole.batchLimits();
  // @ts-expect-error batchLimits is a whole-module-only function
  lean.batchLimits();
  // @ts-expect-error the tuner is the whole module's only
  new lean.Tuner(lean.preset('paper-static'), {});
  // The whole module's Sim reads the signals; the lean one's does not.
  wholeSim.signals(0);
  // @ts-expect-error signals is a whole-module-only method
  leanSim.signals(0);
  // The documents are the generated types, not `any`: a misspelt field is
  // an error, in either module.
  // @ts-expect-error a Scenario has no field `nmae`
  lean.preset('paper-static').nmae;
  // @ts-expect-error a Plan has no field `gama`
  leanSim.planNow(0).gama;
  // @ts-expect-error curves are keyed by the core's kinds only
  lean.curves(lean.preset('paper-static'), -1, 1, 3).fuzz;
}

/**
 * The first-frame module reads no document from JavaScript: a document
 * reader called through it is a type error, and its Sim is built from a
 * preset by name.
 * @param {FirstWasm} first
 * @param {FirstSim} firstSim
 */
export function firstFrameReadsNoDocument(first, firstSim) {
  first.Sim.fromPreset('paper-static');
  firstSim.setHandles(0);
  // @ts-expect-error the first-frame module has no validator
  first.validate({});
  // @ts-expect-error nor a Sim built from a document
  new first.Sim(first.preset('paper-static'));
  // @ts-expect-error nor an edit of the running document
  firstSim.update(first.preset('paper-static'));
}

