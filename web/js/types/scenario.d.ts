// The scenario document as the page holds it: the validator's normalised
// form (spec §6; crates/fuzzynav/src/scenario.rs, fuzzy.rs). Field names are
// the JSON's, so a misspelt field in the page is a type error.

export type ControllerKind = 'fuzzy' | 'sign' | 'saturation';

/** A `controllers` entry (spec §12): a kind's name, meaning that kind with
 *  the document's top-level `fuzzy` / `saturation`, or (schema version 3) a
 *  named controller with its own parameters. */
export type ControllerEntry = ControllerKind | NamedController;

export interface NamedController {
  name: string;
  kind: ControllerKind;
  fuzzy?: FuzzyController;
  boundary?: number;
  /** A general fuzzy controller's fuzzylite FLL text (spec §16; the whole
   *  wasm module runs it). */
  fll?: string;
}

export interface Point { x: number; y: number }
export interface Pose extends Point { heading: number }

export interface Obstacle {
  x: number;
  y: number;
  radius: number;
  heading: number;
  speed: number;
}

/**
 * One input set: a label and its membership function's parameters, named
 * as the shape names them (`center`/`width` for a Gaussian, `a`, `b`, `c`,
 * `d` for a triangle or trapezoid, …; `shape` absent means Gaussian). The
 * page never reads a parameter by name except through the core's
 * `setShapes`/`setHandles`, hence the index signature.
 */
export interface FuzzySet {
  label: string;
  shape?: string;
  center?: number;
  width?: number;
  [param: string]: number | string | undefined;
}

/** "if e is set `if` then ω is consequent `then`" (indices), weighted. */
export interface Rule { if: number; then: number; weight: number }

export interface FuzzyController {
  sets: FuzzySet[];
  consequents: number[];
  /** Absent (or null): the paper's one rule per set. */
  rules?: Rule[] | null;
}

export interface Scenario {
  version: number;
  name: string;
  dt: number;
  t_max: number;
  robot: { speed: number; omega_max: number; wheel_base: number; radius: number };
  start: Pose;
  goal: Point;
  goal_tolerance: number;
  planner: { disc_radius: number; safety_margin: number; mode: 'paper' | 'extent' };
  obstacles: Obstacle[];
  fuzzy: FuzzyController;
  saturation: { boundary: number };
  controllers: ControllerEntry[];
}

/** The validator's bounds (wasm `limits()`, crates/fuzzynav/src/scenario.rs). */
export interface Limits {
  max_document_bytes: number;
  max_dt: number;
  max_t_max: number;
  max_steps: number;
  max_speed: number;
  max_omega: number;
  max_disc_radius: number;
  max_obstacles: number;
  max_obstacle_speed: number;
  max_sets: number;
  max_name_chars: number;
  max_coord: number;
  max_boundary: number;
  /** How far beyond ±π/2 a centre still counts as on the universe's edge (±1.571, ±1.5708). */
  universe_tolerance: number;
  /** The kinds a `controllers` entry may have, in the core's order (ControllerKind::ALL). */
  controller_kinds: ControllerKind[];
  /** At most this many controllers (robots) in one document. */
  max_controllers: number;
  /** A controller name's most characters. */
  max_controller_name: number;
}

/** The planner's explanation of one step (spec §2; crates/fuzzynav/src/planner.rs `Plan`, plus `planNow`'s blind-spot fields). */
export interface Plan {
  disc_center: [number, number];
  disc_radius: number;
  blocked: { obstacle: number; lo: number; hi: number }[];
  theta: number[];
  theta_abs: number[];
  index: number | null;
  case: number;
  phi: number | null;
  e: number;
  gamma: number;
  points: any[];
  /** planNow only: obstacles overlapping C that block nothing, and how (`inside_c`, …). */
  unseen?: number[];
  unseen_why?: string[];
}

/** The rule viewer at one heading error (crates/fuzzynav/src/fuzzy/engine.rs). */
export interface Activations {
  e: number;
  mu: number[];
  strength: number[];
  sum_mu: number;
  sum_mu_y: number;
  fallback: boolean;
  nearest: number | null;
  omega: number;
}
