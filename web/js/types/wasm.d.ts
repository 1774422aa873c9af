/* tslint:disable */
/* eslint-disable */

import type { BatchConfig, BatchLimits, Candidate, EpisodeResult, Field, GeneralDescription, GeneralFired, GeneralSamples, GeneralSurface, ImportedController, ImportedGeneral, Job, Outcome, Progress, Report, Summary, TuneLimits, TuneOptions } from "./generated/index.js";
export type { BatchConfig, BatchLimits, Candidate, EpisodeResult, Field, GeneralDescription, GeneralFired, GeneralSamples, GeneralSurface, ImportedController, ImportedGeneral, Job, Outcome, Progress, Report, Summary, TuneLimits, TuneOptions };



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
     * Whether every robot has arrived or timed out.
     */
    finished(): boolean;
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
     * Builds a simulation at t = 0 from a scenario object; an `Error` with the
     * validation message if it is invalid.
     */
    constructor(doc: Scenario);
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
     * The step shown, k (its time is `time()`).
     */
    shownStep(): number;
    /**
     * The signals robot `i`'s controller read at its latest step (the one
     * that led to the step shown; all 0 at t = 0), `[e, de, d, g]`:
     * heading error, its rate, obstacle and goal distance (spec §16).
     */
    signals(i: number): Float64Array;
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
     * Applies an edited scenario between two steps (see the core's
     * `World::update`): returns `true` if the change needed a reset to t = 0.
     * While a past step is shown, the run first goes back to that step (the
     * later steps were made without this edit and are dropped). An invalid
     * document throws and changes nothing.
     */
    update(doc: Scenario): boolean;
    /**
     * Warnings for the loaded scenario: the latest one, which the page
     * edits, also while a past step is shown (the free `warnings`, without
     * parsing a document again).
     */
    warnings(): string[];
}

/**
 * A tuner of a scenario's fuzzy controller (see the module documentation).
 */
export class Tuner {
    free(): void;
    [Symbol.dispose](): void;
    /**
     * The jobs to evaluate now, `[{id, role, scenario, config}]`; `[]` when
     * done. While some job has not been told, returns the untold jobs again.
     */
    ask(): Job[];
    /**
     * Candidates evaluated from number `from` on (so the page can fetch only
     * the new ones): `[{evaluation, training: {objective, excess, episodes,
     * collisions, timeouts, collision_rate, mean_omega_total_variation,
     * mean_path_length}, fuzzy}]`.
     */
    candidates(from: number): Candidate[];
    /**
     * A tuner for the general controller (spec §16) at `index` of
     * `scenario`'s controllers, as `fuzzynav tune --controller NAME` of a
     * general one: every term parameter and rule weight, from the
     * controller as it is (`start` must be `current`, which is this
     * constructor's default; `params` `all`; no `symmetric`). Throws an
     * `Error` naming the option, as the CLI does.
     */
    static forGeneral(scenario: Scenario, index: number, options: Partial<TuneOptions>): Tuner;
    /**
     * A tuner for `scenario` (validated like any scenario) with `options`
     * (`{seed, episodes, budget, params, symmetric}`, defaults as the CLI's).
     * Throws an `Error` naming the field (`budget must be between 1 and
     * 10000, got 0`, `params: …`, `symmetric needs …`).
     */
    constructor(scenario: Scenario, options: Partial<TuneOptions>);
    /**
     * The options with every default filled in, as the report will give
     * them (`symmetric` resolved for this scenario's controller).
     */
    options(): TuneOptions;
    /**
     * `{phase, evaluations, budget, best_objective}`.
     */
    progress(): Progress;
    /**
     * The report as the CLI prints it (pretty JSON, same bytes without the
     * final newline), or `null` until done.
     */
    reportJson(): string | undefined;
    /**
     * The report (the CLI's JSON as an object), or `null` until done.
     */
    report(): Report | null;
    /**
     * Stops the search (the page's cancel): the next `ask()` validates the
     * best so far, then the report is ready.
     */
    stop(): void;
    /**
     * Records job `id`'s outcomes: the concatenation, in any order, of
     * `evaluateJob` answers whose ranges cover its episodes exactly once.
     */
    tell(id: number, outcomes: Outcome[]): void;
    /**
     * The scenario with only `fuzzy` replaced by the best (what the CLI's
     * `--out` writes), or `null` until done.
     */
    tunedScenario(): Scenario | null;
}

/**
 * The rule viewer at heading error `e`: each rule's activation μ_i, their
 * sum, the weighted sum, whether the fallback was used, and the resulting ω.
 */
export function activations(doc: Scenario, e: number): Explanation;

/**
 * The scenario of episode `index` of `config` on the base `scenario`
 * (`paper-static` when omitted): the core's `batch::episode`, the very
 * document `runEpisodes` runs for that index (named `batch seed S episode
 * I`, with the configuration's controllers), so the page can open it and
 * show why a robot collided there. Throws an `Error` naming the field for a
 * bad configuration or index.
 */
export function batchEpisode(scenario: Scenario | null | undefined, config: BatchConfig, index: number): Scenario;

/**
 * The core's batch limits, so the page can clamp its inputs:
 * `{max_episodes, max_obstacles, max_seed}` (`max_seed` is the largest seed
 * a JS number holds exactly, 2⁵³ − 1; the core accepts any u64).
 */
export function batchLimits(): BatchLimits;

/**
 * The controller kinds of the core, in its order (`ControllerKind::ALL`),
 * each with the renderer's colour and dash: `[{kind, color, dash}]`. The
 * page's kind lists, colours and control-curve legend read these, so a
 * kind added to the core needs no page edit.
 */
export function controllers(): ControllerInfo[];

/**
 * The control curves e → ω of every controller kind for a scenario's
 * parameters: `{e: [...], fuzzy: [...], sign: [...], saturation: [...]}`
 * (one column per kind of `controllers()`), `samples` points evenly spaced
 * from `from` to `to` inclusive (the core's one grid, `scenario::grid`,
 * which the CLI's `surface` samples too).
 */
export function curves(doc: Scenario, from: number, to: number, samples: number): Curves;

/**
 * The CLI's default batch configuration, as a plain object:
 * `{seed, episodes, controllers, obstacle_count, radius, speed, field_x,
 * field_y, clearance}`.
 */
export function defaultBatchConfig(): BatchConfig;

/**
 * The rules in force of a document's fuzzy controller (its `fuzzy`): its
 * explicit rules, or set i → consequent i with weight 1 (the core's
 * `FuzzyController::effective_rules`), as `[{if, then, weight}]`. The rule
 * table, the consequent stems and the Eq. 9 readout read these, so the
 * page keeps no copy of the implicit-rule convention. It takes the whole
 * document, read by the one document reader the first-frame module has
 * anyway: a reader of the `fuzzy` object alone would add about 8 kB to it
 * (measured), and the page asks once per edit.
 */
export function effectiveRules(doc: Scenario): Rule[];

/**
 * Runs episodes `start .. end` (clipped to the job's count) of a job from
 * `Tuner.ask()` on this thread: `[{index, reached, collided,
 * omega_total_variation, path_length}]` in index order.
 */
export function evaluateJob(job: Job, start: number, end: number): Outcome[];

/**
 * `doc`'s fuzzy controller as a `"fis"` or `"fll"` file: the bytes of
 * `fuzzynav export SCENARIO --format fis|fll`.
 */
export function exportController(doc: Scenario, format: string): string;

/**
 * The fuzzy controller `name` of `doc` as a `"fis"` or `"fll"` file: the
 * bytes of `fuzzynav export DOC --format F --controller NAME` (a general
 * controller as the FLL it runs; FIS of one is refused with the CLI's
 * line, as is a name that is not a fuzzy controller's).
 */
export function exportNamedController(doc: Scenario, name: string, format: string): string;

/**
 * The scenario of one field (from `parseFields`) laid onto the base
 * `scenario`: the episode the batch ran for that line, validated, so the
 * page can open it.
 */
export function fieldEpisode(field: Field, scenario: Scenario): Scenario;

/**
 * The figure `kind` (`scene`, `omega`, `x`, `y`, `e`) of scenario `doc` as
 * SVG text, `width` × `height` CSS pixels, at time `t` (seconds; `null` or
 * `undefined`: the end of the run). An `Error` naming the field on bad
 * input.
 */
export function figureSvg(doc: Scenario, kind: string, width: number, height: number, t?: number | null): string;

/**
 * The fuzzy controller's limits: `{max_sets, max_consequents, max_rules,
 * max_abscissa, max_slope, min_drag}`.
 */
export function fuzzyLimits(): FuzzyLimits;

/**
 * [`describe`] for the page.
 */
export function generalDescribe(fll: string): GeneralDescription;

/**
 * [`fire`] for the page.
 */
export function generalFire(fll: string, inputs: Float64Array | number[]): GeneralFired;

/**
 * [`sample`] for the page.
 */
export function generalSample(fll: string, _var: number, n: number): GeneralSamples;

/**
 * [`set_parameter`] for the page: the new FLL text.
 */
export function generalSetParameter(fll: string, _var: number, term: number, param: number, text: string): string;

/**
 * ω of the general controller at `index` of `doc` over an `n` × `n` grid
 * of its two inputs' ranges (2 ≤ n ≤ 200), the points evaluated row by row
 * (rows: the second input, from its minimum up; in each row the first
 * input from its minimum up) by one controller, so that `fuzzynav eval
 * DOC --controller NAME` of the same points, in the same order, gives the
 * same numbers. Throws for a controller that is not general or does not
 * have exactly two inputs.
 */
export function generalSurface(doc: Scenario, index: number, n: number): GeneralSurface;

/**
 * Reads a `.fis`/`.fll` file's bytes (`fileName` picks the format by its
 * extension, else the first line does) into a copy of `doc`. Throws an
 * `Error` whose message is the CLI's (`LINE: what is wrong`) and changes
 * nothing.
 */
export function importController(doc: Scenario, bytes: Uint8Array | number[], file_name: string): ImportedController;

/**
 * Reads any `.fis`/`.fll` engine into a copy of `doc` as the general fuzzy
 * controller `asName` (spec §16): `fuzzynav import FILE --as NAME --into
 * DOC`, the same function (`fuzzynav_formats::import_general`), so the
 * scenario is the CLI's byte for byte. Without `asName` the name is the
 * file's engine name (else its stem) made a valid controller name and not
 * yet used in `doc` (`general_name`). Throws the CLI's one line (`LINE: …`,
 * or the validator's `controllers[3].fll has input speed, …`) and changes
 * nothing.
 */
export function importGeneral(doc: Scenario, bytes: Uint8Array | number[], file_name: string, as_name?: string | null): ImportedGeneral;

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
 * The membership functions sampled for plotting: `{e: [...], mu: [[...], ...]}`,
 * one row of μ_i(e) per set, `samples` points from `from` to `to` inclusive
 * (`scenario::grid`)
 * (the MF editor draws these instead of evaluating Eq. 8 itself).
 */
export function memberships(doc: Scenario, from: number, to: number, samples: number): Memberships;

/**
 * The set after its handle `i` is dragged to abscissa `e`, kept valid
 * (vertices in order, widths and slopes positive).
 */
export function moveHandle(set: FuzzySet, i: number, e: number): FuzzySet;

/**
 * The centre at t = 0 of an obstacle moving with `heading` and `speed` that
 * is at (`x`, `y`) at time `t`: what the page stores when an obstacle is
 * dragged or its velocity changed mid-run, so it stays where it was put.
 * Returns `[x0, y0]`.
 */
export function obstacleOrigin(x: number, y: number, heading: number, speed: number, t: number): Float64Array;

/**
 * The fields of a `.jsonl` file's bytes, each checked on the base
 * `scenario`: `[{obstacles, start?, goal?}]`, one per line (episode i is
 * line i + 1). Throws `FILE:LINE: reason` naming the file as `file`, with
 * the CLI's words, for the first bad line.
 */
export function parseFields(bytes: Uint8Array | number[], file: string, scenario: Scenario): Field[];

/**
 * Parses and validates scenario JSON text (import, URL hash, localStorage).
 */
export function parseScenario(text: string): Scenario;

/**
 * The planner's explanation for a pose at time `t` (what `fuzzynav plan` prints,
 * plus the blocked intervals and points).
 */
export function planAt(doc: Scenario, x: number, y: number, heading: number, t: number): Plan;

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
 * Runs episodes `start .. start + count` of `config` (clipped to
 * `config.episodes`) on the base `scenario` (spec §9; `paper-static` when
 * omitted) on this thread and returns their results, in index order, as
 * plain objects `{index, obstacles, robots: [metrics…]}`.
 */
export function runEpisodes(config: BatchConfig, start: number, count: number, scenario: Scenario | null | undefined): EpisodeResult[];

/**
 * Runs the user's `fields` (a contiguous slice of `parseFields`' answer,
 * whose first is episode `start`) on the base `scenario`, which keeps its
 * own controllers, and returns their results in index order, in
 * `runEpisodes`' shape `{index, obstacles, robots}`: what `fuzzynav batch
 * --scenario FILE --fields FILE.jsonl` runs for those lines.
 */
export function runFieldEpisodes(fields: Field[], start: number, scenario: Scenario): EpisodeResult[];

/**
 * Runs a scenario to the end and returns the metrics, as the CLI's `robots`.
 */
export function runMetrics(doc: Scenario): Metrics[];

/**
 * The set widened (`factor` > 1) or narrowed about its centre.
 */
export function scaleSet(set: FuzzySet, factor: number): FuzzySet;

/**
 * Pretty JSON of a scenario in the CLI's schema, after validation.
 */
export function scenarioToJson(doc: Scenario): string;

/**
 * A set's drag handles: `[{kind, param, e, mu}]`, `kind` one of `center`,
 * `width`, `slope`, `vertex`; [`move_handle`] numbers them in this order.
 * Also `center`: the set's centre (where its label goes).
 */
export function setHandles(set: FuzzySet): SetHandles;

/**
 * The shapes a set can take: `[{name, params}]`, in the selector's order.
 */
export function setShapes(): ShapeInfo[];

/**
 * The set as another shape with the same centre and μ = ½ crossings.
 */
export function setWithShape(set: FuzzySet, shape: string): FuzzySet;

/**
 * The set moved by `delta` (every abscissa), e.g. by the arrow keys.
 */
export function shiftSet(set: FuzzySet, delta: number): FuzzySet;

/**
 * Installs a panic hook that logs the panic message to the console.
 */
export function start(): void;

/**
 * Reduces episode results (the concatenation of [`run_episodes`]' answers,
 * in any order) with the core's `Summary::from_results`, which sorts by
 * index first: `{episodes, mean_obstacles, controllers: [...]}`, exactly the
 * CLI's `summary`. The histogram's bins follow the base `scenario`'s route
 * (`paper-static` when omitted), as the CLI's do.
 */
export function summarize(results: EpisodeResult[], scenario: Scenario | null | undefined): Summary;

/**
 * Runs a scenario to the end and returns the whole trace as CSV, exactly as
 * `fuzzynav run --trace` writes it (used to check native and wasm agree).
 */
export function traceCsv(doc: Scenario): string;

/**
 * The tuner's limits and defaults, for the page's inputs: `{max_episodes,
 * max_budget, max_finalists, default_episodes, default_budget,
 * default_params, validation_offset, params, fields, starts}`.
 */
export function tuneLimits(): TuneLimits;

/**
 * Validates a JS scenario object and returns it normalised (defaults filled in).
 */
export function validate(doc: unknown): Scenario;

/**
 * Validates a batch configuration and returns it with every default filled
 * in (`field_y` from the base `scenario`'s route, `paper-static` when
 * omitted); an `Error` naming the field otherwise.
 */
export function validateBatchConfig(config: BatchConfig, scenario: Scenario | null | undefined): BatchConfig;

/**
 * Warnings for a valid but suspicious scenario (e.g. a goal inside an
 * obstacle). For the loaded scenario, `Sim.warnings` does not parse again.
 */
export function warnings(doc: Scenario): string[];

export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

export interface InitOutput {
    readonly memory: WebAssembly.Memory;
    readonly __wbg_sim_free: (a: number, b: number) => void;
    readonly __wbg_tuner_free: (a: number, b: number) => void;
    readonly activations: (a: any, b: number) => [number, number, number];
    readonly batchEpisode: (a: any, b: any, c: number) => [number, number, number];
    readonly batchLimits: () => [number, number, number];
    readonly controllers: () => [number, number, number];
    readonly curves: (a: any, b: number, c: number, d: number) => [number, number, number];
    readonly defaultBatchConfig: () => [number, number, number];
    readonly effectiveRules: (a: any) => [number, number, number];
    readonly evaluateJob: (a: any, b: number, c: number) => [number, number, number];
    readonly exportController: (a: any, b: number, c: number) => [number, number, number, number];
    readonly exportNamedController: (a: any, b: number, c: number, d: number, e: number) => [number, number, number, number];
    readonly fieldEpisode: (a: any, b: any) => [number, number, number];
    readonly figureSvg: (a: any, b: number, c: number, d: number, e: number, f: number, g: number) => [number, number, number, number];
    readonly fuzzyLimits: () => [number, number, number];
    readonly generalDescribe: (a: number, b: number) => [number, number, number];
    readonly generalFire: (a: number, b: number, c: number, d: number) => [number, number, number];
    readonly generalSample: (a: number, b: number, c: number, d: number) => [number, number, number];
    readonly generalSetParameter: (a: number, b: number, c: number, d: number, e: number, f: number, g: number) => [number, number, number, number];
    readonly generalSurface: (a: any, b: number, c: number) => [number, number, number];
    readonly importController: (a: any, b: number, c: number, d: number, e: number) => [number, number, number];
    readonly importGeneral: (a: any, b: number, c: number, d: number, e: number, f: number, g: number) => [number, number, number];
    readonly limits: () => [number, number, number];
    readonly memberships: (a: any, b: number, c: number, d: number) => [number, number, number];
    readonly moveHandle: (a: any, b: number, c: number) => [number, number, number];
    readonly obstacleOrigin: (a: number, b: number, c: number, d: number, e: number) => [number, number];
    readonly parseFields: (a: number, b: number, c: number, d: number, e: any) => [number, number, number];
    readonly parseScenario: (a: number, b: number) => [number, number, number];
    readonly planAt: (a: any, b: number, c: number, d: number, e: number) => [number, number, number];
    readonly preset: (a: number, b: number) => [number, number, number];
    readonly presets: () => [number, number, number];
    readonly runEpisodes: (a: any, b: number, c: number, d: any) => [number, number, number];
    readonly runFieldEpisodes: (a: any, b: number, c: any) => [number, number, number];
    readonly runMetrics: (a: any) => [number, number, number];
    readonly scaleSet: (a: any, b: number) => [number, number, number];
    readonly scenarioToJson: (a: any) => [number, number, number, number];
    readonly setHandles: (a: any) => [number, number, number];
    readonly setShapes: () => [number, number, number];
    readonly setWithShape: (a: any, b: number, c: number) => [number, number, number];
    readonly shiftSet: (a: any, b: number) => [number, number, number];
    readonly sim_activations: (a: number, b: number) => [number, number, number];
    readonly sim_atHead: (a: number) => number;
    readonly sim_curves: (a: number, b: number, c: number, d: number) => [number, number, number];
    readonly sim_drawPlot: (a: number, b: any, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number, k: number) => [number, number];
    readonly sim_drawPlotCursor: (a: number, b: any, c: number, d: number, e: number, f: number) => void;
    readonly sim_drawPlotStrip: (a: number, b: any, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number, k: number, l: number) => [number, number];
    readonly sim_drawScene: (a: number, b: any, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number, k: number, l: number, m: number, n: number) => void;
    readonly sim_drawSceneBackground: (a: number, b: any, c: number, d: number, e: number, f: number, g: number) => void;
    readonly sim_editCount: (a: number) => number;
    readonly sim_finished: (a: number) => number;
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
    readonly sim_new: (a: any) => [number, number, number];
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
    readonly sim_shownStep: (a: number) => number;
    readonly sim_signals: (a: number, b: number) => [number, number, number, number];
    readonly sim_state: (a: number) => [number, number, number];
    readonly sim_step: (a: number, b: number) => number;
    readonly sim_time: (a: number) => number;
    readonly sim_update: (a: number, b: any) => [number, number, number];
    readonly sim_warnings: (a: number) => [number, number, number];
    readonly start: () => void;
    readonly summarize: (a: any, b: any) => [number, number, number];
    readonly traceCsv: (a: any) => [number, number, number, number];
    readonly tuneLimits: () => [number, number, number];
    readonly tuner_ask: (a: number) => [number, number, number];
    readonly tuner_candidates: (a: number, b: number) => [number, number, number];
    readonly tuner_forGeneral: (a: any, b: number, c: any) => [number, number, number];
    readonly tuner_new: (a: any, b: any) => [number, number, number];
    readonly tuner_options: (a: number) => [number, number, number];
    readonly tuner_progress: (a: number) => [number, number, number];
    readonly tuner_report: (a: number) => [number, number, number];
    readonly tuner_reportJson: (a: number) => [number, number];
    readonly tuner_stop: (a: number) => void;
    readonly tuner_tell: (a: number, b: number, c: any) => [number, number];
    readonly tuner_tunedScenario: (a: number) => [number, number, number];
    readonly validate: (a: any) => [number, number, number];
    readonly validateBatchConfig: (a: any, b: any) => [number, number, number];
    readonly warnings: (a: any) => [number, number, number];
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
