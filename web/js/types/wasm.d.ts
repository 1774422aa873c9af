// The wasm-bindgen bindings of crates/fuzzynav-web, as the page sees them:
// every export's name and arity, hand-written for the type check
// (web/tsconfig.json). wasm-bindgen generates a .d.ts too, but only at build
// time, under a hashed name in Trunk's staging directory, and with `any` for
// every value that crosses through serde; so this file names the exports and
// gives the documents their shapes (./scenario.d.ts). Keep it in step with
// the `#[wasm_bindgen]` items of crates/fuzzynav-web/src/*.rs: a function the
// page calls that is missing here is a type error.
//
// This file is the whole module (feature `lazy`, web/js/wasm-full.js): the
// lean first-frame module's exports (./wasm-lean.d.ts) and what only the
// whole module has: a Sim with `signals`, the tuner, controller files,
// figures, the batch and the user's fields.

import type { Scenario, FuzzySet, FuzzyController, Rule, Limits, Plan, Activations } from './scenario.js';
import { Sim as LeanSim } from './wasm-lean.js';

export * from './wasm-lean.js';
export { default } from './wasm-lean.js';

/** A running world in the whole module: the lean one's, and more. */
export class Sim extends LeanSim {
  /** The whole module only: robot i's [e, de, d, g] at the step shown. */
  signals(i: number): Float64Array;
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

// Controller files (files.rs), behind `lazy` too: web/js/controls/files.js loads the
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

// Figures (figures.rs, spec §15), behind `lazy`: web/js/plots/figure-export.js loads the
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
