//! # fuzzynav-web — the page's step API
//!
//! A thin wasm-bindgen façade over the [`fuzzynav`] core. It owns no physics:
//! every number the page shows comes from the core through here. Its rules:
//!
//! - JS values cross the boundary with serde-wasm-bindgen, as plain objects in
//!   the shapes of the scenario document (spec §6) and the CLI's JSON.
//! - Every document, whatever its source (import, URL hash, localStorage,
//!   `playground.setScenario`, a live edit), goes through the core's one
//!   validator; a failure becomes a JS `Error` whose message names the field
//!   path and the bad value, through [`js_error`].
//! - Nothing panics across the boundary; should a bug panic anyway, the hook
//!   installed at start logs it to the console so the page can show a banner.

use fuzzynav::controller::Controller;
use fuzzynav::scenario::{self, Scenario, ScenarioError};
use fuzzynav::world::{Status, World};
use fuzzynav::{ControllerKind, DVec2};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Batch mode: `runEpisodes` / `summarize` for the page's worker pool.
/// Not needed by the first frame, so only in the whole module (feature `lazy`).
#[cfg(feature = "lazy")]
pub mod batch;
/// The timeline (spec §11): seek, the step shown, the one history.
pub mod timeline;

/// The fuzzy editor's set geometry: handles, drags, shape changes.
pub mod fuzzy;

/// The scene canvas and the time plots through the renderer (spec §15),
/// and the scene's handles and hit test.
pub mod draw;

/// The tuner: `Tuner` (ask/tell) and `evaluateJob` for the pool.
/// Behind the default feature `tune` (see Cargo.toml for its size).
#[cfg(feature = "tune")]
pub mod tune;

/// Controller files: `importController` / `exportController`.
/// Only in the whole module (feature `lazy`): the page loads it on the
/// first import or export (web/js/files.js).
#[cfg(feature = "lazy")]
pub mod files;

/// The user's own obstacle fields (spec §13, `batch --fields FILE.jsonl`):
/// `parseFields`, `runFieldEpisodes`, `fieldEpisode`. Only in the whole
/// module (feature `lazy`), beside the batch it feeds.
#[cfg(feature = "lazy")]
pub mod fields;

/// Figures (spec §15): `figureSvg`, the renderer's SVG. Only in the whole
/// module (feature `lazy`).
#[cfg(feature = "lazy")]
pub mod figures;
// The control surface of a general two-input controller (spec §16), for
// the fuzzy editor's heat map: only the whole module runs such controllers.
#[cfg(feature = "lazy")]
pub mod surface;
// The fuzzy editor's view of a general controller (spec §16): its
// variables and terms, their plots, the rules' firing, a parameter's edit.
#[cfg(feature = "lazy")]
pub mod general;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(s: &str);
}

/// Installs a panic hook that logs the panic message to the console.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        console_error(&format!("fuzzynav panicked: {info}"));
    }));
}

/// The one way errors leave this crate: a JS `Error` carrying the message.
fn js_error(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// Serializes to a plain JS value: maps become objects, `None` becomes null.
fn to_js<T: Serialize + ?Sized>(v: &T) -> Result<JsValue, JsError> {
    let ser = serde_wasm_bindgen::Serializer::json_compatible();
    v.serialize(&ser).map_err(js_error)
}

/// Parses and validates a document given as a JS object, in two passes,
/// because neither alone sees everything. serde-wasm-bindgen reads the
/// object's values as they are, so NaN or Infinity reach the validator and get
/// its precise message; but it only looks up the fields a struct declares, so a
/// misspelt key would pass unnoticed. The JSON text then goes through the
/// CLI's own entry (`from_json`), which rejects unknown fields and oversized
/// documents with the same messages as the CLI.
pub(crate) fn document_from_js<T>(
    doc: JsValue,
    what: &str,
    from_deserializer: impl FnOnce(serde_wasm_bindgen::Deserializer) -> Result<T, ScenarioError>,
    from_json: impl FnOnce(&str) -> Result<T, ScenarioError>,
) -> Result<T, JsError> {
    from_deserializer(serde_wasm_bindgen::Deserializer::from(doc.clone())).map_err(js_error)?;
    let text: String = js_sys::JSON::stringify(&doc)
        .map_err(|_| js_error(format!("the {what} cannot be written as JSON")))?
        .into();
    from_json(&text).map_err(js_error)
}

/// Parses and validates a scenario given as a JS object ([`document_from_js`]).
fn scenario_from_js(doc: JsValue) -> Result<Scenario, JsError> {
    document_from_js(
        doc,
        "scenario",
        Scenario::from_deserializer,
        Scenario::from_json,
    )
}

/// The preset names and descriptions, as `[{name, description}]`: those
/// this module can run (`fuzzynav presets`' list in the whole module, whose
/// core has the general engine; without `mamdani` and the other presets
/// with a general controller in the lean one).
#[wasm_bindgen]
pub fn presets() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct P {
        name: &'static str,
        description: &'static str,
    }
    let list: Vec<P> = scenario::all_presets()
        .map(|(name, description)| P { name, description })
        .collect();
    to_js(&list)
}

/// The full scenario document of a preset; an `Error` for an unknown name.
#[wasm_bindgen]
pub fn preset(name: &str) -> Result<JsValue, JsError> {
    match scenario::preset(name) {
        Some(s) => to_js(&s),
        None => Err(js_error(format!("unknown preset \"{name}\""))),
    }
}

/// Validates a JS scenario object and returns it normalised (defaults filled in).
#[wasm_bindgen]
pub fn validate(doc: JsValue) -> Result<JsValue, JsError> {
    to_js(&scenario_from_js(doc)?)
}

/// Parses and validates scenario JSON text (import, URL hash, localStorage).
#[wasm_bindgen(js_name = parseScenario)]
pub fn parse_scenario(text: &str) -> Result<JsValue, JsError> {
    to_js(&Scenario::from_json(text).map_err(js_error)?)
}

/// Pretty JSON of a scenario in the CLI's schema, after validation.
#[wasm_bindgen(js_name = scenarioToJson)]
pub fn scenario_to_json(doc: JsValue) -> Result<String, JsError> {
    Ok(scenario_from_js(doc)?.to_json_pretty())
}

/// Warnings for a valid but suspicious scenario (e.g. a goal inside an
/// obstacle). For the loaded scenario, `Sim.warnings` does not parse again.
#[wasm_bindgen]
pub fn warnings(doc: JsValue) -> Result<JsValue, JsError> {
    to_js(&scenario_from_js(doc)?.warnings())
}

/// The control curves e → ω of every controller for a scenario's parameters:
/// `{e: [...], fuzzy: [...], sign: [...], saturation: [...]}`, `samples`
/// points evenly spaced from `from` to `to` inclusive (the core's one grid,
/// `scenario::grid`, which the CLI's `surface` samples too).
#[wasm_bindgen]
pub fn curves(doc: JsValue, from: f64, to: f64, samples: u32) -> Result<JsValue, JsError> {
    curves_of(&scenario_from_js(doc)?, from, to, samples)
}

fn curves_of(s: &Scenario, from: f64, to: f64, samples: u32) -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Curves {
        e: Vec<f64>,
        fuzzy: Vec<f64>,
        sign: Vec<f64>,
        saturation: Vec<f64>,
    }
    let e = plot_grid(from, to, samples);
    let w = s.robot.omega_max;
    let eval = |c: Controller| e.iter().map(|&x| c.omega(x, w)).collect::<Vec<_>>();
    to_js(&Curves {
        fuzzy: eval(s.controller(ControllerKind::Fuzzy)),
        sign: eval(s.controller(ControllerKind::Sign)),
        saturation: eval(s.controller(ControllerKind::Saturation)),
        e,
    })
}

/// The abscissae of a plotted curve: the core's one grid, with at most
/// `limits::MAX_PLOT_SAMPLES` points.
fn plot_grid(from: f64, to: f64, samples: u32) -> Vec<f64> {
    let n = (samples as usize).clamp(2, scenario::limits::MAX_PLOT_SAMPLES);
    scenario::grid(from, to, n).collect()
}

/// The rule viewer at heading error `e`: each rule's activation μ_i, their
/// sum, the weighted sum, whether the fallback was used, and the resulting ω.
#[wasm_bindgen]
pub fn activations(doc: JsValue, e: f64) -> Result<JsValue, JsError> {
    let s = scenario_from_js(doc)?;
    to_js(&s.fuzzy.explain(e, s.robot.omega_max))
}

/// The membership functions sampled for plotting: `{e: [...], mu: [[...], ...]}`,
/// one row of μ_i(e) per set, `samples` points from `from` to `to` inclusive
/// (`scenario::grid`)
/// (the MF editor draws these instead of evaluating Eq. 8 itself).
#[wasm_bindgen]
pub fn memberships(doc: JsValue, from: f64, to: f64, samples: u32) -> Result<JsValue, JsError> {
    memberships_of(&scenario_from_js(doc)?, from, to, samples)
}

fn memberships_of(s: &Scenario, from: f64, to: f64, samples: u32) -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Mf {
        e: Vec<f64>,
        mu: Vec<Vec<f64>>,
    }
    let e = plot_grid(from, to, samples);
    let mu = (0..s.fuzzy.sets.len())
        .map(|k| e.iter().map(|&x| s.fuzzy.membership(k, x)).collect())
        .collect();
    to_js(&Mf { e, mu })
}

/// The validator's limits (the core's `scenario::limits`), so the page can
/// clamp its inputs to them instead of copying the numbers:
/// `{max_document_bytes, max_dt, max_t_max, max_steps, max_speed, max_omega,
/// max_disc_radius, max_obstacles, max_obstacle_speed, max_sets,
/// max_name_chars, max_coord, max_boundary, universe_tolerance,
/// controller_kinds, max_controllers, max_controller_name}` (the last three
/// are the core's controller kinds and `controller::limits`, spec §12).
#[wasm_bindgen]
pub fn limits() -> Result<JsValue, JsError> {
    use scenario::limits as l;
    #[derive(Serialize)]
    struct Limits {
        max_document_bytes: usize,
        max_dt: f64,
        max_t_max: f64,
        max_steps: f64,
        max_speed: f64,
        max_omega: f64,
        max_disc_radius: f64,
        max_obstacles: usize,
        max_obstacle_speed: f64,
        max_sets: usize,
        max_name_chars: usize,
        max_coord: f64,
        max_boundary: f64,
        universe_tolerance: f64,
        /// The controller kinds a document's `controllers` may name, in the
        /// core's order (`ControllerKind::ALL`): the page's Add menu lists
        /// these, so a new kind in the core needs no page edit to be added.
        controller_kinds: Vec<&'static str>,
        max_controllers: usize,
        max_controller_name: usize,
    }
    to_js(&Limits {
        max_document_bytes: l::MAX_DOCUMENT_BYTES,
        max_dt: l::MAX_DT,
        max_t_max: l::MAX_T_MAX,
        max_steps: l::MAX_STEPS,
        max_speed: l::MAX_SPEED,
        max_omega: l::MAX_OMEGA,
        max_disc_radius: l::MAX_DISC_RADIUS,
        max_obstacles: l::MAX_OBSTACLES,
        max_obstacle_speed: l::MAX_OBSTACLE_SPEED,
        max_sets: l::MAX_SETS,
        max_name_chars: l::MAX_NAME_CHARS,
        max_coord: l::MAX_COORD,
        max_boundary: l::MAX_BOUNDARY,
        universe_tolerance: fuzzynav::fuzzy::limits::UNIVERSE_TOLERANCE,
        controller_kinds: ControllerKind::ALL.iter().map(|k| k.name()).collect(),
        max_controllers: fuzzynav::controller::limits::MAX_CONTROLLERS,
        max_controller_name: fuzzynav::controller::limits::MAX_CONTROLLER_NAME,
    })
}

/// The centre at t = 0 of an obstacle moving with `heading` and `speed` that
/// is at (`x`, `y`) at time `t`: what the page stores when an obstacle is
/// dragged or its velocity changed mid-run, so it stays where it was put.
/// Returns `[x0, y0]`.
#[wasm_bindgen(js_name = obstacleOrigin)]
pub fn obstacle_origin(x: f64, y: f64, heading: f64, speed: f64, t: f64) -> Vec<f64> {
    let c = fuzzynav::Obstacle::origin_at(DVec2::new(x, y), heading, speed, t);
    vec![c.x, c.y]
}

/// The planner's explanation for a pose at time `t` (what `fuzzynav plan` prints,
/// plus the blocked intervals and points).
#[wasm_bindgen(js_name = planAt)]
pub fn plan_at(doc: JsValue, x: f64, y: f64, heading: f64, t: f64) -> Result<JsValue, JsError> {
    let s = scenario_from_js(doc)?;
    let plan = s.plan_at(DVec2::new(x, y), heading, t);
    to_js(&plan)
}

/// Runs a scenario to the end and returns the whole trace as CSV, exactly as
/// `fuzzynav run --trace` writes it (used to check native and wasm agree).
#[wasm_bindgen(js_name = traceCsv)]
pub fn trace_csv(doc: JsValue) -> Result<String, JsError> {
    fuzzynav::world::trace_csv(&scenario_from_js(doc)?).map_err(js_error)
}

/// Runs a scenario to the end and returns the metrics, as the CLI's `robots`.
#[wasm_bindgen(js_name = runMetrics)]
pub fn run_metrics(doc: JsValue) -> Result<JsValue, JsError> {
    let mut w = World::new(scenario_from_js(doc)?).map_err(js_error)?;
    to_js(&w.run())
}

/// Number of columns of a history row: t, x, y, heading, omega, e, case.
pub const HISTORY_COLUMNS: usize = 7;

/// A live simulation the page steps frame by frame.
///
/// The run itself is a core [`Recording`](fuzzynav::Recording): the world
/// being simulated (its head), the edit log, checkpoints and the one history
/// (each robot's trace rows, which the page views in place, see
/// [`timeline`]). `world` is the step *shown*: the head, or a past step
/// rebuilt by `seek`; every read-only method below describes it.
#[wasm_bindgen]
pub struct Sim {
    world: World,
    rec: fuzzynav::Recording,
    /// The boxes the last `drawScene` placed its labels in (and kept them
    /// off), read only by `sceneLabels`, so a frame serialises nothing.
    labels: Vec<(String, [f64; 4])>,
    /// The scene's cached circle images, kept between frames (many
    /// obstacles are stamped, not stroked: fuzzynav_draw::canvas).
    stamps: fuzzynav_draw::canvas::Stamps,
}

#[derive(Serialize)]
struct RobotState<'a> {
    /// The controller's name (spec §12; a version-1 or -2 document's names
    /// are its kinds, so pages that read this as the kind still work).
    controller: &'a str,
    /// The same name, under the name the spec gives it.
    name: &'a str,
    /// The controller's kind.
    kind: ControllerKind,
    x: f64,
    y: f64,
    heading: f64,
    status: Status,
    omega: Option<f64>,
    e: Option<f64>,
    case: Option<u8>,
    v_left: Option<f64>,
    v_right: Option<f64>,
    metrics: &'a fuzzynav::Metrics,
}

#[derive(Serialize)]
struct ObstacleState {
    x: f64,
    y: f64,
    radius: f64,
    heading: f64,
    speed: f64,
}

#[derive(Serialize)]
struct State<'a> {
    t: f64,
    k: usize,
    n: usize,
    finished: bool,
    robots: Vec<RobotState<'a>>,
    obstacles: Vec<ObstacleState>,
}

#[wasm_bindgen]
impl Sim {
    /// Builds a simulation at t = 0 from a scenario object; an `Error` with the
    /// validation message if it is invalid.
    #[wasm_bindgen(constructor)]
    pub fn new(doc: JsValue) -> Result<Sim, JsError> {
        let rec = fuzzynav::Recording::new(scenario_from_js(doc)?).map_err(js_error)?;
        Ok(Sim {
            world: rec.head().clone(),
            rec,
            labels: Vec::new(),
            stamps: Default::default(),
        })
    }

    /// Advances the step shown by up to `n` steps: through the recorded run
    /// while a past step is shown (the same run, bit for bit), then by
    /// simulating. Returns whether any robot is still running.
    pub fn step(&mut self, n: u32) -> bool {
        self.advance(n as usize);
        !self.world.finished()
    }

    /// Back to t = 0 with the current parameters; the recording starts over.
    pub fn reset(&mut self) {
        self.rec.reset();
        self.world = self.rec.head().clone();
    }

    /// Applies an edited scenario between two steps (see the core's
    /// `World::update`): returns `true` if the change needed a reset to t = 0.
    /// While a past step is shown, the run first goes back to that step (the
    /// later steps were made without this edit and are dropped). An invalid
    /// document throws and changes nothing.
    pub fn update(&mut self, doc: JsValue) -> Result<bool, JsError> {
        // Parsed and validated once (scenario_from_js); the caller's warnings
        // come from `Sim.warnings`, so a drag parses each document once.
        let s = scenario_from_js(doc)?;
        self.rec.truncate(self.world.k());
        let reset = self.rec.update(s).map_err(js_error)?;
        self.world = self.rec.head().clone();
        Ok(reset)
    }

    /// The scenario in force, as a plain object.
    pub fn scenario(&self) -> Result<JsValue, JsError> {
        to_js(self.world.scenario())
    }

    /// Warnings for the loaded scenario: the latest one, which the page
    /// edits, also while a past step is shown (the free `warnings`, without
    /// parsing a document again).
    pub fn warnings(&self) -> Result<JsValue, JsError> {
        to_js(&self.rec.head().scenario().warnings())
    }

    /// The control curves of the loaded (latest) scenario: the free
    /// `curves`, without parsing a document again.
    pub fn curves(&self, from: f64, to: f64, samples: u32) -> Result<JsValue, JsError> {
        curves_of(self.rec.head().scenario(), from, to, samples)
    }

    /// The membership functions of the loaded (latest) scenario, sampled:
    /// the free `memberships`, without parsing a document again.
    pub fn memberships(&self, from: f64, to: f64, samples: u32) -> Result<JsValue, JsError> {
        memberships_of(self.rec.head().scenario(), from, to, samples)
    }

    /// Current time t.
    pub fn time(&self) -> f64 {
        self.world.time()
    }

    /// Whether every robot has arrived or timed out.
    pub fn finished(&self) -> bool {
        self.world.finished()
    }

    /// Every robot's metrics, as the CLI's `robots`.
    pub fn metrics(&self) -> Result<JsValue, JsError> {
        to_js(&self.world.metrics())
    }

    /// The step shown: time, each robot's trace row at that t (pose, and the
    /// command ω, e and case applied from it, exactly the CLI's `--trace`
    /// row; null ω/e/case once it has stopped), status and metrics so far,
    /// and the obstacles then.
    pub fn state(&self) -> Result<JsValue, JsError> {
        let t = self.world.time();
        let s = self.world.scenario();
        let rows: Vec<_> = (0..self.world.robots().len())
            .map(|i| self.rec.row_at(&self.world, i))
            .collect();
        let wheels = |i: usize| {
            rows[i].map(|r| {
                fuzzynav::kinematics::wheel_speeds(s.robot.speed, r.omega, s.robot.wheel_base)
            })
        };
        let state = State {
            t,
            k: self.world.k(),
            n: self.world.n(),
            finished: self.world.finished(),
            robots: self
                .world
                .robots()
                .iter()
                .enumerate()
                .map(|(i, r)| RobotState {
                    controller: &r.metrics.controller,
                    name: &r.metrics.controller,
                    kind: r.metrics.kind(),
                    x: r.pose.x,
                    y: r.pose.y,
                    heading: r.pose.heading,
                    status: r.status,
                    omega: rows[i].map(|l| l.omega),
                    e: rows[i].map(|l| l.e),
                    case: rows[i].map(|l| l.case),
                    v_left: wheels(i).map(|w| w.0),
                    v_right: wheels(i).map(|w| w.1),
                    metrics: &r.metrics,
                })
                .collect(),
            obstacles: self
                .world
                .scenario()
                .obstacles
                .iter()
                .map(|o| {
                    let c = o.center_at(t);
                    ObstacleState {
                        x: c.x,
                        y: c.y,
                        radius: o.radius,
                        heading: o.heading,
                        speed: o.speed,
                    }
                })
                .collect(),
        };
        to_js(&state)
    }

    /// Each robot's pose now, flattened: x, y, heading, status per robot
    /// (status 0 = running, 1 = arrived, 2 = timed out). Cheap enough to
    /// call every frame.
    pub fn poses(&self) -> js_sys::Float64Array {
        let mut v = Vec::with_capacity(self.world.robots().len() * 4);
        for r in self.world.robots() {
            v.extend_from_slice(&[
                r.pose.x,
                r.pose.y,
                r.pose.heading,
                match r.status {
                    Status::Running => 0.0,
                    Status::Arrived => 1.0,
                    Status::TimedOut => 2.0,
                },
            ]);
        }
        js_sys::Float64Array::from(&v[..])
    }

    /// Obstacle centres at time `t` with the parameters in force, flattened
    /// (x, y per obstacle): the scene draws them at the current time, and
    /// at t + Δ for the velocity arrows.
    #[wasm_bindgen(js_name = obstaclesAt)]
    pub fn obstacles_at(&self, t: f64) -> js_sys::Float64Array {
        let v: Vec<f64> = self
            .world
            .obstacle_centers(t)
            .iter()
            .flat_map(|c| [c.x, c.y])
            .collect();
        js_sys::Float64Array::from(&v[..])
    }

    /// What robot `i`'s planner sees now: the plan for its current pose with
    /// the obstacles at the current time, i.e. the plan of its next step
    /// (unlike [`Sim::plan`], which is the one of its last step), plus
    /// `unseen`: obstacles overlapping C that gave no blocked interval, and
    /// `unseen_why`, one word each saying how it overlaps: `inside_c` (the
    /// inflated obstacle lies wholly inside C: the paper's blind spot),
    /// `contains_c` (it covers all of C, robot included), `contains_robot`
    /// (the robot is inside it) or `overlaps` (the core's `Plan::unseen`, as
    /// two parallel lists). The scene's teaching overlay
    /// uses it, so an edit made while paused shows at once.
    #[wasm_bindgen(js_name = planNow)]
    pub fn plan_now(&self, i: usize) -> Result<JsValue, JsError> {
        let r = self
            .world
            .robots()
            .get(i)
            .ok_or_else(|| js_error(format!("no robot {i}")))?;
        let s = self.world.scenario();
        let t = self.world.time();
        let mut plan = s.plan_at(r.pose.position(), r.pose.heading, t);
        // The page's shape: the core's unseen obstacles as two parallel lists
        // (taken out of the plan, which then writes no `unseen` of its own).
        let list = std::mem::take(&mut plan.unseen);
        let unseen = list.iter().map(|u| u.obstacle).collect();
        let unseen_why = list.iter().map(|u| u.why).collect();
        #[derive(Serialize)]
        struct PlanNow<'a> {
            #[serde(flatten)]
            plan: &'a fuzzynav::Plan,
            unseen: Vec<usize>,
            unseen_why: Vec<fuzzynav::Overlap>,
        }
        to_js(&PlanNow {
            plan: &plan,
            unseen,
            unseen_why,
        })
    }

    /// ω of each controller kind at heading error `e` with the parameters in
    /// force, as `[fuzzy, sign, saturation]` (the control-curve marker).
    pub fn omegas(&self, e: f64) -> Vec<f64> {
        let s = self.world.scenario();
        ControllerKind::ALL
            .iter()
            .map(|&k| s.controller(k).omega(e, s.robot.omega_max))
            .collect()
    }

    /// The rule viewer at heading error `e` with the parameters in force
    /// (like the free function `activations`, without re-validating a document).
    pub fn activations(&self, e: f64) -> Result<JsValue, JsError> {
        let s = self.world.scenario();
        to_js(&s.fuzzy.explain(e, s.robot.omega_max))
    }

    /// The latest plan of robot `i` (the planner's full explanation), or null
    /// before its first step.
    pub fn plan(&self, i: usize) -> Result<JsValue, JsError> {
        match self.world.robots().get(i) {
            Some(r) if r.last.is_some() => to_js(&r.plan),
            Some(_) => Ok(JsValue::NULL),
            None => Err(js_error(format!("no robot {i}"))),
        }
    }

    /// Number of history rows of robot `i` (every recorded step, also
    /// those after the step shown).
    #[wasm_bindgen(js_name = historyLen)]
    pub fn history_len(&self, i: usize) -> usize {
        self.rec.tracks().get(i).map_or(0, |h| h.len())
    }

    /// History rows of robot `i` from row `from` on, flattened
    /// (t, x, y, heading, ω, e, case per row), copied; the page views the
    /// columns in place instead (`historyView`).
    pub fn history(&self, i: usize, from: usize) -> js_sys::Float64Array {
        let mut v = Vec::new();
        if let Some(tr) = self.rec.tracks().get(i) {
            for r in from..tr.len() {
                v.extend_from_slice(&[
                    tr.t[r],
                    tr.x[r],
                    tr.y[r],
                    tr.heading[r],
                    tr.omega[r],
                    tr.e[r],
                    tr.case[r] as f64,
                ]);
            }
        }
        js_sys::Float64Array::from(&v[..])
    }
}
