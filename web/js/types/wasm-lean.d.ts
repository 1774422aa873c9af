// The lean first-frame wasm module of crates/fuzzynav-web (built without
// its `lazy` feature; scripts/post-build.mjs), as the page sees it: what
// the page may call before the whole module has loaded. App.wasm has this
// type, so calling a whole-module function on it is a type error; the whole
// module's own exports are in ./wasm.d.ts. Hand-written for the type check
// (web/tsconfig.json); keep it in step with the `#[wasm_bindgen]` items of
// crates/fuzzynav-web/src/*.rs outside the `lazy` modules.

import type { Scenario, FuzzySet, FuzzyController, Rule, Limits, Plan, Activations } from './scenario.js';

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
  runTraceCsv(): string;
  // Only in the first-frame module (feature `first-frame-only`,
  // src/first_frame.rs), which has neither the constructor nor `update`.
  /** A Sim at t = 0 of the preset `name`, built in Rust. */
  static fromPreset?(name: string): Sim;
  /** The handles of set k of the loaded scenario (the free `setHandles`). */
  setHandles?(k: number): { center: number, handles: any[] };
  /** The rules in force of the loaded scenario (the free `effectiveRules`). */
  effectiveRules?(): Rule[];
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
export function effectiveRules(doc: Scenario): Rule[];

/** Instantiates the module (wasm-bindgen's default export). */
export default function init(module_or_path?: { module_or_path: any }): Promise<any>;
