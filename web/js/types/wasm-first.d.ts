/* tslint:disable */
/* eslint-disable */

import type { ControllerInfo, Curves, Explanation, FuzzyLimits, FuzzySet, Limits, Memberships, Metrics, Plan, PlanUnseen, PresetInfo, RobotStyle, Rule, Scenario, SceneHit, SceneLabel, SetHandles, ShapeInfo, SimState } from "./generated/index.js";
export type { ControllerInfo, Curves, Explanation, FuzzyLimits, FuzzySet, Limits, Memberships, Metrics, Plan, PlanUnseen, PresetInfo, RobotStyle, Rule, Scenario, SceneHit, SceneLabel, SetHandles, ShapeInfo, SimState };



/**
 * A live simulation the page steps frame by frame.
 *
 * The run itself is a core [`Recording`](fuzzynav::Recording): the world
 * being simulated (its head), the edit log, checkpoints and the one history
 * (each robot's trace rows, which the page views in place, see
 * [`timeline`](crate::timeline)). `world` is the step *shown*: the head, or a past step
 * rebuilt by `seek`; every read-only method below describes it.
 */
export class Sim {
    private constructor();
    free(): void;
    [Symbol.dispose](): void;
    /**
     * The rule viewer at heading error `e` with the parameters in force
     * (like the free function `activations`, without re-validating a document).
     */
    activations(e: number): Explanation;
    /**
     * Whether the step shown is the head (the live end of the run).
     */
    atHead(): boolean;
    /**
     * The control curves of the loaded (latest) scenario: the free
     * `curves`, without parsing a document again.
     */
    curves(from: number, to: number, samples: number): Curves;
    /**
     * Draws a time plot's cursor at `t` (its axes as [`Sim::draw_plot`]'s),
     * over a copy of the plot drawn without one.
     */
    drawPlotCursor(ctx: CanvasRenderingContext2D, width: number, height: number, t_axis: number, t: number): void;
    /**
     * Draws again the strip of time plot `kind` between pixel columns
     * `x0` and `x1`, as [`Sim::draw_plot`] with the same size and axes
     * draws it there: a playing run redraws only the columns its new rows
     * reach, instead of the whole run.
     */
    drawPlotStrip(ctx: CanvasRenderingContext2D, kind: string, width: number, height: number, t_axis: number, y0: number, y1: number, t_end: number, x0: number, x1: number): void;
    /**
     * Draws time plot `kind` (`omega`, `x`, `y`, `e`) of the recorded run
     * up to `t_end`, on a time axis from 0 to `t_axis`, y from `y0` to `y1`,
     * with the cursor at `cursor` (NaN: none).
     */
    drawPlot(ctx: CanvasRenderingContext2D, kind: string, width: number, height: number, t_axis: number, y0: number, y1: number, t_end: number, cursor: number): void;
    /**
     * Draws the scene's background and grid (what changes only with the
     * view; the page caches it in a layer).
     */
    drawSceneBackground(ctx: CanvasRenderingContext2D, width: number, height: number, cx: number, cy: number, scale: number): void;
    /**
     * Draws the step shown over the background: goal, obstacles, start,
     * trails, the planner's explanation for robot `explain` (when
     * `overlay`), robots, the selection and its handles, the axis titles
     * and the scale bar. Keeps the boxes its labels were placed in for
     * [`Sim::scene_labels`]. `dpr` is the context's device-pixel scale
     * (its transform); with it, many obstacles are stamped from cached
     * images (0 or NaN: drawn as paths).
     */
    drawScene(ctx: CanvasRenderingContext2D, width: number, height: number, cx: number, cy: number, scale: number, inflated: boolean, overlay: boolean, explain: number, selection_kind: string, selection_index: number, dpr: number): void;
    /**
     * Number of edits logged since the run started (mid-run edits).
     */
    editCount(): number;
    /**
     * The rules in force of the loaded (latest) scenario's fuzzy
     * controller, as the free `effectiveRules` returns them for that
     * document.
     */
    effectiveRules(): Rule[];
    /**
     * Whether every robot has arrived or timed out.
     */
    finished(): boolean;
    /**
     * A simulation at t = 0 of the preset called `name`, built in Rust
     * (`scenario::preset`): no document crosses, so nothing is parsed. An
     * `Error` for an unknown name. The page's first frame on a first visit
     * (web/js/boot/first-frame.js).
     */
    static fromPreset(name: string): Sim;
    /**
     * Whether the run is over at the head (nothing more to simulate).
     */
    headFinished(): boolean;
    /**
     * The furthest step simulated (the head's k): the scrubber's end.
     */
    headStep(): number;
    /**
     * The furthest time simulated, k_head · dt.
     */
    headTime(): number;
    /**
     * The start's heading handle, canvas pixels `[x, y]`.
     */
    headingHandle(width: number, height: number, cx: number, cy: number, scale: number): Float64Array;
    /**
     * A view (no copy) of robot `i`'s planner cases (0–4), like `historyView`.
     */
    historyCases(i: number): Uint8Array;
    /**
     * Number of history rows of robot `i` (every recorded step, also
     * those after the step shown).
     */
    historyLen(i: number): number;
    /**
     * A view (no copy) of one history column of robot `i`: `"t"`, `"x"`,
     * `"y"`, `"heading"`, `"omega"` or `"e"`, every recorded row.
     *
     * The view points into wasm memory: it is valid until the next call
     * that steps, edits, resets or frees this `Sim` (the column may move),
     * or until wasm memory grows (it is then detached, length 0). The page
     * fetches fresh views after each of those.
     */
    historyView(i: number, column: string): Float64Array;
    /**
     * History rows of robot `i` from row `from` on, flattened
     * (t, x, y, heading, ω, e, case per row), copied; the page views the
     * columns in place instead (`historyView`).
     */
    history(i: number, from: number): Float64Array;
    /**
     * The membership functions of the loaded (latest) scenario, sampled:
     * the free `memberships`, without parsing a document again.
     */
    memberships(from: number, to: number, samples: number): Memberships;
    /**
     * Every robot's metrics, as the CLI's `robots`.
     */
    metrics(): Metrics[];
    /**
     * Obstacle i's handles at the step shown, world coordinates
     * `[radius x, radius y, velocity x, velocity y]` (empty for no such
     * obstacle); `scale` places a static obstacle's velocity handle a fixed
     * number of pixels off its rim.
     */
    obstacleHandles(i: number, scale: number): Float64Array;
    /**
     * Obstacle centres at time `t` with the parameters in force, flattened
     * (x, y per obstacle): the scene draws them at the current time, and
     * at t + Δ for the velocity arrows.
     */
    obstaclesAt(t: number): Float64Array;
    /**
     * ω of each controller kind at heading error `e` with the parameters in
     * force, as `[fuzzy, sign, saturation]` (the control-curve marker).
     */
    omegas(e: number): Float64Array;
    /**
     * What robot `i`'s planner sees now: the plan for its current pose with
     * the obstacles at the current time, i.e. the plan of its next step
     * (unlike [`Sim::plan`], which is the one of its last step), plus
     * `unseen`: obstacles overlapping C that gave no blocked interval, and
     * `unseen_why`, one word each saying how it overlaps: `inside_c` (the
     * inflated obstacle lies wholly inside C: the paper's blind spot),
     * `contains_c` (it covers all of C, robot included), `contains_robot`
     * (the robot is inside it) or `overlaps` (the core's `Plan::unseen`, as
     * two parallel lists). The scene's teaching overlay
     * uses it, so an edit made while paused shows at once.
     */
    planNow(i: number): Omit<Plan, "unseen"> & PlanUnseen;
    /**
     * The latest plan of robot `i` (the planner's full explanation), or null
     * before its first step.
     */
    plan(i: number): Plan | null;
    /**
     * The y range `[lo, hi]` plot `kind` needs for the recorded run up to
     * `t_end`.
     */
    plotRange(kind: string, t_end: number): Float64Array;
    /**
     * Each robot's pose now, flattened: x, y, heading, status per robot
     * (status 0 = running, 1 = arrived, 2 = timed out). Cheap enough to
     * call every frame.
     */
    poses(): Float64Array;
    /**
     * The recorded trace CSV: every step simulated so far, in the CLI's
     * format (`fuzzynav run --trace`), with the edits made mid-run in force
     * from the steps they were made at.
     */
    recordedTraceCsv(): string;
    /**
     * Back to t = 0 with the current parameters; the recording starts over.
     */
    reset(): void;
    /**
     * The renderer's colour (CSS) and dash pattern of every robot, in the
     * document's `controllers` order, so the page's legends match the
     * canvas for named controllers too (spec §12): `[{color, dash}]`.
     */
    robotStyles(): RobotStyle[];
    /**
     * Number of history rows of robot `i` before the step shown: its trail
     * up to the time shown.
     */
    rowsShown(i: number): number;
    /**
     * The whole run's trace CSV: the recorded steps, then the rest of the
     * run simulated on a copy with the parameters in force now. Without
     * mid-run edits this is byte for byte `fuzzynav run --trace` of the
     * scenario; nothing shown changes.
     */
    runTraceCsv(): string;
    /**
     * The scenario in force, as a plain object.
     */
    scenario(): Scenario;
    /**
     * What is under canvas point (sx, sy) of the step shown: `{kind}` with
     * kind `heading`, `goal` or `start`, or `{kind, index}` with kind
     * `radius`, `velocity` or `obstacle`; `null` for nothing.
     */
    sceneHit(width: number, height: number, cx: number, cy: number, scale: number, selection_kind: string, selection_index: number, sx: number, sy: number, touch: boolean): SceneHit | null;
    /**
     * The boxes the last `drawScene` placed its labels in, and those they
     * kept off (empty text), in CSS pixels: `[{text, x0, y0, x1, y1}]`. For
     * the page's tests, which check that no two labels overlap.
     */
    sceneLabels(): SceneLabel[];
    /**
     * Shows step `k` (clamped to the run); returns the step shown.
     */
    seekStep(k: number): number;
    /**
     * Shows the step k = round(t / dt) as the run had it, simulating up to
     * it first if it has not been reached (never past the end of the run).
     * Returns the time shown. `t` must be a finite number ≥ 0 (seconds).
     */
    seek(t: number): number;
    /**
     * The drag handles of set `k` of the loaded (latest) scenario's fuzzy
     * controller, as the free `setHandles` returns them for that set; an
     * `Error` naming `k` if there is no such set.
     */
    setHandles(k: number): SetHandles;
    /**
     * The step shown, k (its time is `time()`).
     */
    shownStep(): number;
    /**
     * The step shown: time, each robot's trace row at that t (pose, and the
     * command ω, e and case applied from it, exactly the CLI's `--trace`
     * row; null ω/e/case once it has stopped), status and metrics so far,
     * and the obstacles then.
     */
    state(): SimState;
    /**
     * Advances the step shown by up to `n` steps: through the recorded run
     * while a past step is shown (the same run, bit for bit), then by
     * simulating. Returns whether any robot is still running.
     */
    step(n: number): boolean;
    /**
     * Current time t.
     */
    time(): number;
    /**
     * Warnings for the loaded scenario: the latest one, which the page
     * edits, also while a past step is shown (the free `warnings`, without
     * parsing a document again).
     */
    warnings(): string[];
}

/**
 * The controller kinds of the core, in its order (`ControllerKind::ALL`),
 * each with the renderer's colour and dash: `[{kind, color, dash}]`. The
 * page's kind lists, colours and control-curve legend read these, so a
 * kind added to the core needs no page edit.
 */
export function controllers(): ControllerInfo[];

/**
 * The fuzzy controller's limits: `{max_sets, max_consequents, max_rules,
 * max_abscissa, max_slope, min_drag}`.
 */
export function fuzzyLimits(): FuzzyLimits;

/**
 * The validator's limits (the core's `scenario::limits`), so the page can
 * clamp its inputs to them instead of copying the numbers:
 * `{max_document_bytes, max_dt, max_t_max, max_steps, max_speed, max_omega,
 * max_disc_radius, max_obstacles, max_obstacle_speed, max_sets,
 * max_name_chars, max_coord, max_boundary, universe_tolerance,
 * controller_kinds, max_controllers, max_controller_name}` (the last three
 * are the core's controller kinds and `controller::limits`, spec §12).
 */
export function limits(): Limits;

/**
 * The centre at t = 0 of an obstacle moving with `heading` and `speed` that
 * is at (`x`, `y`) at time `t`: what the page stores when an obstacle is
 * dragged or its velocity changed mid-run, so it stays where it was put.
 * Returns `[x0, y0]`.
 */
export function obstacleOrigin(x: number, y: number, heading: number, speed: number, t: number): Float64Array;

/**
 * The full scenario document of a preset; an `Error` for an unknown name.
 */
export function preset(name: string): Scenario;

/**
 * The preset names and descriptions, as `[{name, description}]`: those
 * this module can run (`fuzzynav presets`' list in the whole module, whose
 * core has the general engine; without `mamdani` and the other presets
 * with a general controller in the lean one).
 */
export function presets(): PresetInfo[];

/**
 * The shapes a set can take: `[{name, params}]`, in the selector's order.
 */
export function setShapes(): ShapeInfo[];

/**
 * Installs a panic hook that logs the panic message to the console.
 */
export function start(): void;

export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

export interface InitOutput {
    readonly memory: WebAssembly.Memory;
    readonly __wbg_sim_free: (a: number, b: number) => void;
    readonly controllers: () => [number, number, number];
    readonly fuzzyLimits: () => [number, number, number];
    readonly limits: () => [number, number, number];
    readonly obstacleOrigin: (a: number, b: number, c: number, d: number, e: number) => [number, number];
    readonly preset: (a: number, b: number) => [number, number, number];
    readonly presets: () => [number, number, number];
    readonly setShapes: () => [number, number, number];
    readonly sim_activations: (a: number, b: number) => [number, number, number];
    readonly sim_atHead: (a: number) => number;
    readonly sim_curves: (a: number, b: number, c: number, d: number) => [number, number, number];
    readonly sim_drawPlot: (a: number, b: any, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number, k: number) => [number, number];
    readonly sim_drawPlotCursor: (a: number, b: any, c: number, d: number, e: number, f: number) => void;
    readonly sim_drawPlotStrip: (a: number, b: any, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number, k: number, l: number) => [number, number];
    readonly sim_drawScene: (a: number, b: any, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number, k: number, l: number, m: number, n: number) => void;
    readonly sim_drawSceneBackground: (a: number, b: any, c: number, d: number, e: number, f: number, g: number) => void;
    readonly sim_editCount: (a: number) => number;
    readonly sim_effectiveRules: (a: number) => [number, number, number];
    readonly sim_finished: (a: number) => number;
    readonly sim_fromPreset: (a: number, b: number) => [number, number, number];
    readonly sim_headFinished: (a: number) => number;
    readonly sim_headStep: (a: number) => number;
    readonly sim_headTime: (a: number) => number;
    readonly sim_headingHandle: (a: number, b: number, c: number, d: number, e: number, f: number) => [number, number];
    readonly sim_history: (a: number, b: number, c: number) => any;
    readonly sim_historyCases: (a: number, b: number) => [number, number, number];
    readonly sim_historyLen: (a: number, b: number) => number;
    readonly sim_historyView: (a: number, b: number, c: number, d: number) => [number, number, number];
    readonly sim_memberships: (a: number, b: number, c: number, d: number) => [number, number, number];
    readonly sim_metrics: (a: number) => [number, number, number];
    readonly sim_obstacleHandles: (a: number, b: number, c: number) => [number, number];
    readonly sim_obstaclesAt: (a: number, b: number) => any;
    readonly sim_omegas: (a: number, b: number) => [number, number];
    readonly sim_plan: (a: number, b: number) => [number, number, number];
    readonly sim_planNow: (a: number, b: number) => [number, number, number];
    readonly sim_plotRange: (a: number, b: number, c: number, d: number) => [number, number, number, number];
    readonly sim_poses: (a: number) => any;
    readonly sim_recordedTraceCsv: (a: number) => [number, number];
    readonly sim_reset: (a: number) => void;
    readonly sim_robotStyles: (a: number) => [number, number, number];
    readonly sim_rowsShown: (a: number, b: number) => number;
    readonly sim_runTraceCsv: (a: number) => [number, number];
    readonly sim_scenario: (a: number) => [number, number, number];
    readonly sim_sceneHit: (a: number, b: number, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number, k: number, l: number) => [number, number, number];
    readonly sim_sceneLabels: (a: number) => [number, number, number];
    readonly sim_seek: (a: number, b: number) => [number, number, number];
    readonly sim_seekStep: (a: number, b: number) => number;
    readonly sim_setHandles: (a: number, b: number) => [number, number, number];
    readonly sim_shownStep: (a: number) => number;
    readonly sim_state: (a: number) => [number, number, number];
    readonly sim_step: (a: number, b: number) => number;
    readonly sim_time: (a: number) => number;
    readonly sim_warnings: (a: number) => [number, number, number];
    readonly start: () => void;
    readonly __wbindgen_malloc: (a: number, b: number) => number;
    readonly __wbindgen_realloc: (a: number, b: number, c: number, d: number) => number;
    readonly __wbindgen_free: (a: number, b: number, c: number) => void;
    readonly __wbindgen_exn_store: (a: number) => void;
    readonly __externref_table_alloc: () => number;
    readonly __wbindgen_externrefs: WebAssembly.Table;
    readonly __externref_table_dealloc: (a: number) => void;
    readonly __wbindgen_start: () => void;
}

export type SyncInitInput = BufferSource | WebAssembly.Module;

/**
 * Instantiates the given `module`, which can either be bytes or
 * a precompiled `WebAssembly.Module`.
 *
 * @param {{ module: SyncInitInput }} module - Passing `SyncInitInput` directly is deprecated.
 *
 * @returns {InitOutput}
 */
export function initSync(module: { module: SyncInitInput } | SyncInitInput): InitOutput;

/**
 * If `module_or_path` is {RequestInfo} or {URL}, makes a request and
 * for everything else, calls `WebAssembly.instantiate` directly.
 *
 * @param {{ module_or_path: InitInput | Promise<InitInput> }} module_or_path - Passing `InitInput` directly is deprecated.
 *
 * @returns {Promise<InitOutput>}
 */
export default function __wbg_init (module_or_path?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>): Promise<InitOutput>;
