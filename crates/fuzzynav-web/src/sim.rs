//! The live simulation the page steps frame by frame ([`Sim`]).

use crate::document::{curves_of, memberships_of};
#[cfg(not(feature = "first-frame-only"))]
use crate::scenario_from_js;
use crate::{js_error, to_js};
use fuzzynav::world::{Status, World};
use fuzzynav::ControllerKind;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Number of columns of a history row: t, x, y, heading, omega, e, case.
pub const HISTORY_COLUMNS: usize = 7;

/// A live simulation the page steps frame by frame.
///
/// The run itself is a core [`Recording`](fuzzynav::Recording): the world
/// being simulated (its head), the edit log, checkpoints and the one history
/// (each robot's trace rows, which the page views in place, see
/// [`timeline`](crate::timeline)). `world` is the step *shown*: the head, or a past step
/// rebuilt by `seek`; every read-only method below describes it.
#[wasm_bindgen]
pub struct Sim {
    pub(crate) world: World,
    pub(crate) rec: fuzzynav::Recording,
    /// The boxes the last `drawScene` placed its labels in (and kept them
    /// off), read only by `sceneLabels`, so a frame serialises nothing.
    pub(crate) labels: Vec<(String, [f64; 4])>,
    /// The scene's cached circle images, kept between frames (many
    /// obstacles are stamped, not stroked: fuzzynav_draw::canvas).
    pub(crate) stamps: fuzzynav_draw::canvas::Stamps,
}

#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub(crate) struct RobotState<'a> {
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
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub(crate) struct ObstacleState {
    x: f64,
    y: f64,
    radius: f64,
    heading: f64,
    speed: f64,
}

#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "SimState"))]
pub(crate) struct State<'a> {
    t: f64,
    k: usize,
    n: usize,
    finished: bool,
    robots: Vec<RobotState<'a>>,
    obstacles: Vec<ObstacleState>,
}

/// `planNow`'s answer: the core's plan with its unseen obstacles as two
/// parallel lists. The plan is flattened into it and its own `unseen`
/// (a list of objects) left out, a shape ts-rs cannot write (the flattened
/// field and this one share a name), so its TypeScript type is only the two
/// lists (`PlanUnseen`) and `planNow` is declared as
/// `Omit<Plan, "unseen"> & PlanUnseen`.
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "PlanUnseen"))]
pub(crate) struct PlanNow<'a> {
    #[serde(flatten)]
    #[cfg_attr(feature = "ts", ts(skip))]
    plan: &'a fuzzynav::Plan,
    /// The obstacles that overlap C and block nothing.
    unseen: Vec<usize>,
    /// How each overlaps (in `unseen`'s order).
    unseen_why: Vec<fuzzynav::Overlap>,
}

impl Sim {
    /// A simulation at t = 0 of a scenario already read (`new Sim(doc)`,
    /// and the first-frame module's `Sim.fromPreset`, which reads none).
    pub(crate) fn of_scenario(s: fuzzynav::Scenario) -> Result<Sim, JsError> {
        let rec = fuzzynav::Recording::new(s).map_err(js_error)?;
        Ok(Sim {
            world: rec.head().clone(),
            rec,
            labels: Vec::new(),
            stamps: Default::default(),
        })
    }
}

#[wasm_bindgen]
impl Sim {
    /// Builds a simulation at t = 0 from a scenario object; an `Error` with the
    /// validation message if it is invalid.
    #[cfg(not(feature = "first-frame-only"))]
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    ) -> Result<Sim, JsError> {
        Sim::of_scenario(scenario_from_js(doc)?)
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
    #[cfg(not(feature = "first-frame-only"))]
    pub fn update(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    ) -> Result<bool, JsError> {
        // Parsed and validated once (scenario_from_js); the caller's warnings
        // come from `Sim.warnings`, so a drag parses each document once.
        let s = scenario_from_js(doc)?;
        self.rec.truncate(self.world.k());
        let reset = self.rec.update(s).map_err(js_error)?;
        self.world = self.rec.head().clone();
        Ok(reset)
    }

    /// The scenario in force, as a plain object.
    #[wasm_bindgen(unchecked_return_type = "Scenario")]
    pub fn scenario(&self) -> Result<JsValue, JsError> {
        to_js(self.world.scenario())
    }

    /// Warnings for the loaded scenario: the latest one, which the page
    /// edits, also while a past step is shown (the free `warnings`, without
    /// parsing a document again).
    #[wasm_bindgen(unchecked_return_type = "string[]")]
    pub fn warnings(&self) -> Result<JsValue, JsError> {
        to_js(&self.rec.head().scenario().warnings())
    }

    /// The control curves of the loaded (latest) scenario: the free
    /// `curves`, without parsing a document again.
    #[wasm_bindgen(unchecked_return_type = "Curves")]
    pub fn curves(&self, from: f64, to: f64, samples: u32) -> Result<JsValue, JsError> {
        curves_of(self.rec.head().scenario(), from, to, samples)
    }

    /// The membership functions of the loaded (latest) scenario, sampled:
    /// the free `memberships`, without parsing a document again.
    #[wasm_bindgen(unchecked_return_type = "Memberships")]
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
    #[wasm_bindgen(unchecked_return_type = "Metrics[]")]
    pub fn metrics(&self) -> Result<JsValue, JsError> {
        to_js(&self.world.metrics())
    }

    /// The step shown: time, each robot's trace row at that t (pose, and the
    /// command ω, e and case applied from it, exactly the CLI's `--trace`
    /// row; null ω/e/case once it has stopped), status and metrics so far,
    /// and the obstacles then.
    #[wasm_bindgen(unchecked_return_type = "SimState")]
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
    #[wasm_bindgen(js_name = planNow, unchecked_return_type = "Omit<Plan, \"unseen\"> & PlanUnseen")]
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
    #[wasm_bindgen(unchecked_return_type = "Explanation")]
    pub fn activations(&self, e: f64) -> Result<JsValue, JsError> {
        let s = self.world.scenario();
        to_js(&s.fuzzy.explain(e, s.robot.omega_max))
    }

    /// The latest plan of robot `i` (the planner's full explanation), or null
    /// before its first step.
    #[wasm_bindgen(unchecked_return_type = "Plan | null")]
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
