// The wasm-bindgen bindings of crates/fuzzynav-web, as the page sees them:
// every export's name and arity, hand-written for the type check
// (web/tsconfig.json). wasm-bindgen generates a .d.ts too, but only at build
// time, under a hashed name in Trunk's staging directory, and with `any` for
// every value that crosses through serde; so this file names the exports and
// gives the documents their shapes (./scenario.d.ts). Keep it in step with
// the `#[wasm_bindgen]` items of crates/fuzzynav-web/src/*.rs: a function the
// page calls that is missing here is a type error.

import type { Scenario, FuzzySet, Limits, Plan, Activations } from './scenario.js';

/** A running world (crates/fuzzynav-web/src/lib.rs and timeline.rs). */
export class Sim {
  constructor(doc: Scenario);
  free(): void;
  step(n: number): boolean;
  reset(): void;
  /** Applies an edited document between two steps; true when it had to reset to t = 0. */
  update(doc: Scenario): boolean;
  scenario(): Scenario;
  /** Queries about the loaded (latest) scenario, without parsing it again. */
  warnings(): string[];
  curves(from: number, to: number, samples: number): any;
  memberships(from: number, to: number, samples: number): any;
  time(): number;
  finished(): boolean;
  metrics(): any[];
  state(): any;
  /** Per robot x, y, heading (flat). */
  poses(): Float64Array;
  /** Per obstacle x, y at time t (flat). */
  obstaclesAt(t: number): Float64Array;
  // The renderer (draw.rs): the scene and the time plots on a canvas, the
  // scene's handles and hit test. A view is (width, height, cx, cy, scale).
  robotStyles(): { color: string, dash: number[] }[];
  drawSceneBackground(ctx: CanvasRenderingContext2D, width: number, height: number, cx: number, cy: number, scale: number): void;
  drawScene(ctx: CanvasRenderingContext2D, width: number, height: number, cx: number, cy: number, scale: number, inflated: boolean, overlay: boolean, explain: number, selectionKind: string, selectionIndex: number, dpr: number): void;
  sceneLabels(): { text: string, x0: number, y0: number, x1: number, y1: number }[];
  sceneHit(width: number, height: number, cx: number, cy: number, scale: number, selectionKind: string, selectionIndex: number, sx: number, sy: number, touch: boolean): { kind: string, index?: number } | null;
  headingHandle(width: number, height: number, cx: number, cy: number, scale: number): Float64Array;
  obstacleHandles(i: number, scale: number): Float64Array;
  plotRange(kind: string, tEnd: number): Float64Array;
  drawPlotCursor(ctx: CanvasRenderingContext2D, width: number, height: number, tAxis: number, t: number): void;
  drawPlot(ctx: CanvasRenderingContext2D, kind: string, width: number, height: number, tAxis: number, y0: number, y1: number, tEnd: number, cursor: number): void;
  drawPlotStrip(ctx: CanvasRenderingContext2D, kind: string, width: number, height: number, tAxis: number, y0: number, y1: number, tEnd: number, x0: number, x1: number): void;
  planNow(i: number): Plan;
  omegas(e: number): number[];
  activations(e: number): Activations;
  plan(i: number): Plan | null;
  historyLen(i: number): number;
  history(i: number, from: number): Float64Array;
  seek(t: number): number;
  seekStep(k: number): number;
  shownStep(): number;
  headStep(): number;
  headTime(): number;
  headFinished(): boolean;
  atHead(): boolean;
  editCount(): number;
  rowsShown(i: number): number;
  historyView(i: number, column: string): Float64Array;
  historyCases(i: number): Uint8Array;
  recordedTraceCsv(): string;
  /** The whole module only: robot i's [e, de, d, g] at the step shown. */
  signals(i: number): Float64Array;
  runTraceCsv(): string;
}

/** The tuner's ask/tell loop (crates/fuzzynav-web/src/tune.rs; the whole module only). */
export class Tuner {
  constructor(scenario: Scenario, options: any);
  /** A general controller's tuner (spec §16), as `fuzzynav tune --controller NAME`. */
  static forGeneral(scenario: Scenario, index: number, options: any): Tuner;
  free(): void;
  ask(): any;
  tell(id: number, outcomes: any): void;
  stop(): void;
  options(): any;
  progress(): any;
  candidates(from: number): any[];
  report(): any;
  reportJson(): string | undefined;
  tunedScenario(): Scenario;
}

export function presets(): { name: string; description: string }[];
export function preset(name: string): Scenario;
export function validate(doc: unknown): Scenario;
export function parseScenario(text: string): Scenario;
export function scenarioToJson(doc: Scenario): string;
export function warnings(doc: Scenario): string[];
export function curves(doc: Scenario, from: number, to: number, samples: number): any;
export function activations(doc: Scenario, e: number): Activations;
export function memberships(doc: Scenario, from: number, to: number, samples: number): any;
export function limits(): Limits;
export function obstacleOrigin(x: number, y: number, heading: number, speed: number, t: number): Float64Array;
export function planAt(doc: Scenario, x: number, y: number, heading: number, t: number): Plan;
export function traceCsv(doc: Scenario): string;
export function runMetrics(doc: Scenario): any;

// The membership editor's geometry (fuzzy.rs).
export function setShapes(): any[];
export function setHandles(set: FuzzySet): any[];
export function moveHandle(set: FuzzySet, i: number, e: number): FuzzySet;
export function shiftSet(set: FuzzySet, delta: number): FuzzySet;
export function scaleSet(set: FuzzySet, factor: number): FuzzySet;
export function setWithShape(set: FuzzySet, shape: string): FuzzySet;
export function fuzzyLimits(): any;

// Controller files (files.rs), behind `lazy` too: web/js/files.js loads the
// whole module for them.
export function importController(doc: Scenario, bytes: Uint8Array, fileName: string): any;
export function exportController(doc: Scenario, format: string): string;
export function importGeneral(doc: Scenario, bytes: Uint8Array, fileName: string, asName?: string): { scenario: Scenario; name: string };
export function generalSurface(doc: Scenario, index: number, n: number): any;
export function exportNamedController(doc: Scenario, name: string, format: string): string;
// The fuzzy editor's view of a general controller (general.rs, spec §16), behind `lazy`.
export interface GeneralTerm { name: string; class: string; params: number[]; names: string[]; positions: boolean[]; height: number; plot: boolean }
export interface GeneralVariable { name: string; min: number; max: number; signal: number | null; integral: boolean; terms: GeneralTerm[] }
export interface GeneralBlock { name: string; enabled: boolean; conjunction: string | null; disjunction: string | null; activation: string; rules: { text: string; weight: number }[] }
export interface GeneralDescription { name: string; inputs: GeneralVariable[]; outputs: GeneralVariable[]; omega: number; blocks: GeneralBlock[] }
export interface GeneralSamples { x: number[]; mu: number[][] }
export interface GeneralFired { inputs: number[]; rules: { degree: number; triggered: boolean }[][]; outputs: number[] }
export function generalDescribe(fll: string): GeneralDescription;
export function generalSample(fll: string, variable: number, n: number): GeneralSamples;
export function generalFire(fll: string, inputs: number[] | Float64Array): GeneralFired;
export function generalSetParameter(fll: string, variable: number, term: number, param: number, text: string): string;

// Figures (figures.rs, spec §15), behind `lazy`: web/js/figure-export.js loads the
// whole module for them.
export function figureSvg(doc: Scenario, kind: string, width: number, height: number, t?: number): string;

// Behind the `lazy` feature: only in the whole module (web/js/wasm-full.js).
export function defaultBatchConfig(): any;
export function batchLimits(): any;
export function validateBatchConfig(config: any, scenario: Scenario): any;
export function runEpisodes(config: any, start: number, count: number, scenario: Scenario): any;
export function summarize(results: any, scenario: Scenario): any;
/** Episode `index` of a batch as a scenario (the core's batch::episode). */
export function batchEpisode(scenario: Scenario, config: any, index: number): Scenario;
// The user's fields (fields.rs, `batch --fields FILE.jsonl`).
export interface Field { obstacles: Scenario['obstacles']; start?: Scenario['start']; goal?: Scenario['goal'] }
export function parseFields(bytes: Uint8Array, file: string, scenario: Scenario): Field[];
export function runFieldEpisodes(fields: Field[], start: number, scenario: Scenario): any;
export function fieldEpisode(field: Field, scenario: Scenario): Scenario;
export function evaluateJob(job: any, start: number, end: number): any;
export function tuneLimits(): any;

/** Instantiates the module (wasm-bindgen's default export). */
export default function init(module_or_path?: { module_or_path: any }): Promise<any>;
