//! The scenario document (spec §6): everything needed to reproduce a run,
//! its one validator, and the presets.
//!
//! Every entry point — CLI files, the page's import, URL hash and
//! localStorage, the wasm step API, live edits — goes through
//! [`Scenario::from_json`] / [`Scenario::from_deserializer`] and
//! [`Scenario::validate`], so an error reads the same everywhere: it names the
//! field path and the bad value, e.g. `obstacles[2].radius must be > 0, got -1`.

use crate::controller::{Controller, ControllerEntry, ControllerKind};
use crate::fuzzy::FuzzyController;
use crate::kinematics::Pose;
use crate::planner::{Plan, PlannerConfig};
use glam::DVec2;
use serde::{Deserialize, Serialize};

mod presets;
pub use presets::{all_presets, preset, PRESETS};
#[cfg(feature = "engine")]
pub use presets::{ENGINE_PRESETS, MAMDANI_PD_FLL};

/// Robot parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct RobotParams {
    /// Constant forward speed V, m/s.
    pub speed: f64,
    /// Largest |ω|, rad/s.
    pub omega_max: f64,
    /// Distance L between the wheels, metres.
    pub wheel_base: f64,
    /// Body radius, metres (obstacles are inflated by it).
    pub radius: f64,
}

/// A point in the plane.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Point {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
}

impl From<Point> for DVec2 {
    fn from(p: Point) -> DVec2 {
        DVec2::new(p.x, p.y)
    }
}

/// A circular obstacle moving in a straight line at constant speed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Obstacle {
    /// Centre at t = 0, metres.
    pub x: f64,
    /// Centre at t = 0, metres.
    pub y: f64,
    /// Radius, metres (> 0).
    pub radius: f64,
    /// Direction of motion, radians.
    #[serde(default)]
    pub heading: f64,
    /// Speed, m/s (0: static).
    #[serde(default)]
    pub speed: f64,
}

impl Obstacle {
    /// Centre at time `t`: `c(0) + speed · t · (cos heading, sin heading)`.
    #[inline]
    pub fn center_at(&self, t: f64) -> DVec2 {
        DVec2::new(self.x, self.y) + crate::math::unit(self.heading) * (self.speed * t)
    }

    /// The centre at t = 0 of an obstacle moving with `heading` and `speed`
    /// that is at `at` at time `t`: what a document stores when an obstacle
    /// is put somewhere mid-run, so that [`Obstacle::center_at`]`(t)` is
    /// `at` again (the same arithmetic run backwards).
    #[inline]
    pub fn origin_at(at: DVec2, heading: f64, speed: f64, t: f64) -> DVec2 {
        at + crate::math::unit(heading) * (speed * -t)
    }
}

/// Parameters of the `saturation` baseline.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct SaturationParams {
    /// Boundary-layer half-width b, radians (> 0).
    pub boundary: f64,
}

impl Default for SaturationParams {
    /// π/6: narrow enough to stay a "fast" law, wide enough to stop chattering
    /// at τ = 0.1 s and ω_max = 0.3 rad/s (0.03 rad per step ≪ b).
    fn default() -> Self {
        SaturationParams {
            boundary: std::f64::consts::FRAC_PI_6,
        }
    }
}

/// The schema version this build writes and the newest it reads.
pub const SCHEMA_VERSION: u32 = 3;

fn version_1() -> u32 {
    1
}

fn is_version_1(v: &u32) -> bool {
    *v == 1
}

fn default_controllers() -> Vec<ControllerEntry> {
    vec![ControllerKind::Fuzzy.into(), ControllerKind::Sign.into()]
}

/// A whole scenario document (spec §6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Schema version: absent means 1 (before set shapes and rules), 2 adds
    /// set shapes and rules, 3 controllers written as objects (spec §12);
    /// the current one is [`SCHEMA_VERSION`]; newer documents are refused. A
    /// document read with set shapes or rules is raised to 2, so what it is
    /// written back as says what a reader needs; version 1 is not written, so
    /// documents without those features keep their bytes.
    #[serde(default = "version_1", skip_serializing_if = "is_version_1")]
    pub version: u32,
    /// Display name, at most 200 characters. Always text, never markup.
    pub name: String,
    /// Sampling period τ, seconds.
    pub dt: f64,
    /// Time limit, seconds; the run has `round(t_max / dt)` steps.
    pub t_max: f64,
    /// Robot parameters, shared by every robot.
    pub robot: RobotParams,
    /// Start pose, shared by every robot.
    pub start: Pose,
    /// Goal position.
    pub goal: Point,
    /// Distance from the goal that counts as arrival, metres.
    pub goal_tolerance: f64,
    /// Planner parameters.
    pub planner: PlannerConfig,
    /// Obstacles at t = 0.
    pub obstacles: Vec<Obstacle>,
    /// The fuzzy controller (defaults to spec §3's seven sets).
    #[serde(default)]
    pub fuzzy: FuzzyController,
    /// The `saturation` baseline's boundary layer (an extension of spec §6).
    #[serde(default)]
    pub saturation: SaturationParams,
    /// Which controllers run, one robot each, in this order: kinds' names
    /// (`"fuzzy"`, with the top-level parameters) or, in a version-3
    /// document, objects with their own name and parameters (spec §12).
    #[serde(default = "default_controllers")]
    pub controllers: Vec<ControllerEntry>,
}

pub use crate::check::ScenarioError;

/// Deserializes with serde_path_to_error, so an error names the field path.
pub(crate) fn deserialize_with_path<'de, T, D>(de: D) -> Result<T, ScenarioError>
where
    T: Deserialize<'de>,
    D: serde::Deserializer<'de>,
{
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = field_path(e.path());
        data_error(path, &e.into_inner().to_string())
    })
}

/// The field path serde_path_to_error found, empty for the whole document:
/// it says "." for the document itself and "?" when a syntax error leaves
/// the position unknown.
fn field_path(path: &serde_path_to_error::Path) -> String {
    let path = path.to_string();
    if path == "." || path == "?" {
        String::new()
    } else {
        path
    }
}

/// A deserializer's complaint about a well-formed document, worded as the
/// validator words its own: a missing field is named by its own path
/// (`t_max is missing`, `obstacles[1].radius is missing`) rather than
/// reported at its parent as "is invalid: missing field `t_max` at line 12
/// column 1"; anything else is `PATH is invalid: …`.
fn data_error(path: String, inner: &str) -> ScenarioError {
    // serde words it "missing field `NAME`" for every format (serde_json adds
    // the position, which here only points at the end of the parent).
    if let Some(field) = inner
        .strip_prefix("missing field `")
        .and_then(|rest| rest.split('`').next())
    {
        let path = if path.is_empty() {
            field.to_string()
        } else {
            format!("{path}.{field}")
        };
        return ScenarioError::new(path, "is missing".to_string());
    }
    ScenarioError::new(path, format!("is invalid: {inner}"))
}

/// The text is not JSON at all (or is cut short): the fault is the text's,
/// whatever field the parser was reading, so the error has no field path.
fn syntax_error(e: &serde_json::Error) -> ScenarioError {
    ScenarioError::new("", format!("is not valid JSON ({e})"))
}

/// Parses a JSON document of at most [`limits::MAX_DOCUMENT_BYTES`] into `T`,
/// with field paths in errors and nothing allowed after the document.
pub(crate) fn parse_json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, ScenarioError> {
    if text.len() > limits::MAX_DOCUMENT_BYTES {
        return Err(ScenarioError::new(
            "",
            format!(
                "document must be at most {} bytes, got {}",
                limits::MAX_DOCUMENT_BYTES,
                text.len()
            ),
        ));
    }
    let mut de = serde_json::Deserializer::from_str(text);
    let v = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        // A number too big for an f64 is well-formed JSON that serde_json
        // counts as a syntax error: it belongs to its field.
        let out_of_range = e.inner().to_string().starts_with("number out of range");
        if (e.inner().is_syntax() || e.inner().is_eof()) && !out_of_range {
            return syntax_error(e.inner());
        }
        let path = field_path(e.path());
        data_error(path, &e.into_inner().to_string())
    })?;
    de.end().map_err(|e| syntax_error(&e))?;
    Ok(v)
}

/// Limits enforced by [`Scenario::validate`]. They keep every run bounded in
/// time and memory, so nothing a user pastes can freeze the page.
pub mod limits {
    /// Largest document, in bytes of JSON.
    pub const MAX_DOCUMENT_BYTES: usize = 1 << 20;
    /// Largest sampling period, seconds.
    pub const MAX_DT: f64 = 1.0;
    /// Largest time limit, seconds.
    pub const MAX_T_MAX: f64 = 36_000.0;
    /// Most steps in a run.
    pub const MAX_STEPS: f64 = 1e6;
    /// Largest robot speed, m/s.
    pub const MAX_SPEED: f64 = 10.0;
    /// Largest ω_max, rad/s.
    pub const MAX_OMEGA: f64 = 10.0;
    /// Largest sensing-disc radius, metres.
    pub const MAX_DISC_RADIUS: f64 = 100.0;
    /// Most obstacles.
    pub const MAX_OBSTACLES: usize = 1000;
    /// Largest obstacle speed, m/s.
    pub const MAX_OBSTACLE_SPEED: f64 = 100.0;
    /// Most fuzzy sets (the bound lives with the fuzzy controller).
    pub use crate::fuzzy::limits::MAX_SETS;
    /// Longest name or label, in characters.
    pub const MAX_NAME_CHARS: usize = 200;
    /// Largest |coordinate| and |length|, metres: beyond this f64 positions
    /// lose the millimetre precision the geometry relies on.
    pub const MAX_COORD: f64 = 1e6;
    /// The batch's bounds, which live with the batch configuration
    /// ([`crate::batch::limits`]); re-exported here, where the page reads
    /// every bound it clamps its inputs to.
    pub use crate::batch::limits::{
        MAX_BATCH_CLEARANCE, MAX_BATCH_FIELD, MAX_BATCH_OBSTACLES, MAX_BATCH_RADIUS, MAX_EPISODES,
        MAX_EXACT_INTEGER,
    };
    /// Largest saturation boundary b, radians (the bound lives with the
    /// controllers, which check an entry's own `boundary` against it too).
    pub use crate::controller::limits::MAX_BOUNDARY;
    /// The sampled curves' bounds, which live with the sampling grid
    /// ([`crate::sampling`]); re-exported here for the same readers.
    pub use crate::sampling::{MAX_PLOT_SAMPLES, MAX_SAMPLES};
}

/// The one sampling grid, which lives in its own module
/// ([`crate::sampling`]); re-exported here, where the page has always found
/// it.
pub use crate::sampling::{grid, grid_point};

use crate::check::num;
pub(crate) use crate::check::Checker;

/// The scenario's own check on top of the shared [`Checker`].
trait Coord {
    fn coord(&mut self, path: &str, v: f64);
}

impl Coord for Checker {
    /// Finite and within [`limits::MAX_COORD`].
    fn coord(&mut self, path: &str, v: f64) {
        self.within(path, v, limits::MAX_COORD);
    }
}

impl Scenario {
    /// Parses and validates a JSON document.
    pub fn from_json(text: &str) -> Result<Scenario, ScenarioError> {
        let mut s: Scenario = parse_json(text)?;
        s.validate()?;
        s.raise_version();
        Ok(s)
    }

    /// Parses with any serde deserializer and validates. Errors carry the path
    /// of the field that failed.
    pub fn from_deserializer<'de, D>(de: D) -> Result<Scenario, ScenarioError>
    where
        D: serde::Deserializer<'de>,
    {
        let mut s: Scenario = deserialize_with_path(de)?;
        s.validate()?;
        s.raise_version();
        Ok(s)
    }

    /// The planner's explanation for a robot at `p` with `heading`, with the
    /// obstacles where they are at time `t` (what `fuzzynav plan` prints).
    pub fn plan_at(&self, p: DVec2, heading: f64, t: f64) -> Plan {
        self.planner.plan(
            p,
            heading,
            self.goal.into(),
            self.robot.radius,
            self.obstacles.iter().map(|o| (o.center_at(t), o.radius)),
        )
    }

    /// Serializes the document as pretty JSON (all fields, defaults included).
    pub fn to_json_pretty(&self) -> String {
        serde_json::to_string_pretty(self).expect("a Scenario always serializes")
    }

    /// Raises `version` to the lowest one that can express the document
    /// (2 with set shapes or explicit rules); never lowers it.
    pub fn raise_version(&mut self) {
        if self.fuzzy.needs_v2() {
            self.version = self.version.max(2);
        }
    }

    /// Number of steps n = round(t_max / dt).
    pub fn steps(&self) -> usize {
        (self.t_max / self.dt).round() as usize
    }

    /// Checks every limit; the first failure is returned.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        use limits::*;
        let mut c = Checker::default();
        if self.version == 0 || self.version > SCHEMA_VERSION {
            c.fail(
                "version",
                format!(
                    "must be 1 to {SCHEMA_VERSION} (this fuzzynav reads schema versions up to {SCHEMA_VERSION}), got {}",
                    self.version
                ),
            );
        }
        c.text("name", &self.name, MAX_NAME_CHARS);
        c.range("dt", self.dt, 0.0, false, MAX_DT);
        c.range("t_max", self.t_max, 0.0, false, MAX_T_MAX);
        if self.dt.is_finite() && self.t_max.is_finite() && self.dt > 0.0 {
            let n = (self.t_max / self.dt).round();
            if n > MAX_STEPS {
                c.fail(
                    "t_max",
                    format!(
                        "gives {} steps at dt = {}, at most {} allowed",
                        num(n),
                        num(self.dt),
                        num(MAX_STEPS)
                    ),
                );
            }
        }
        let r = &self.robot;
        c.range("robot.speed", r.speed, 0.0, true, MAX_SPEED);
        c.range("robot.omega_max", r.omega_max, 0.0, false, MAX_OMEGA);
        c.range("robot.wheel_base", r.wheel_base, 0.0, false, MAX_COORD);
        c.range("robot.radius", r.radius, 0.0, true, MAX_COORD);
        c.coord("start.x", self.start.x);
        c.coord("start.y", self.start.y);
        c.finite("start.heading", self.start.heading);
        c.coord("goal.x", self.goal.x);
        c.coord("goal.y", self.goal.y);
        c.range("goal_tolerance", self.goal_tolerance, 0.0, false, MAX_COORD);
        c.range(
            "planner.disc_radius",
            self.planner.disc_radius,
            0.0,
            false,
            MAX_DISC_RADIUS,
        );
        c.range(
            "planner.safety_margin",
            self.planner.safety_margin,
            0.0,
            true,
            MAX_COORD,
        );
        if self.obstacles.len() > MAX_OBSTACLES {
            c.fail(
                "obstacles",
                format!(
                    "must have at most {MAX_OBSTACLES} entries, got {}",
                    self.obstacles.len()
                ),
            );
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            c.coord(&format!("obstacles[{i}].x"), o.x);
            c.coord(&format!("obstacles[{i}].y"), o.y);
            c.range(
                &format!("obstacles[{i}].radius"),
                o.radius,
                0.0,
                false,
                MAX_COORD,
            );
            c.finite(&format!("obstacles[{i}].heading"), o.heading);
            c.range(
                &format!("obstacles[{i}].speed"),
                o.speed,
                0.0,
                true,
                MAX_OBSTACLE_SPEED,
            );
        }
        self.fuzzy.check(&mut c, "fuzzy");
        c.range(
            "saturation.boundary",
            self.saturation.boundary,
            0.0,
            false,
            limits::MAX_BOUNDARY,
        );
        if let Some(i) = self
            .controllers
            .iter()
            .position(|e| matches!(e, ControllerEntry::Named(_)))
        {
            if self.version < 3 {
                c.fail(
                    &format!("controllers[{i}]"),
                    format!(
                        "is an object: objects need \"version\": 3, got version {}",
                        self.version
                    ),
                );
            }
        }
        crate::controller::check_controllers(&mut c, "controllers", &self.controllers);
        c.finish()
    }

    /// Things that are valid but probably not what the user meant, in words
    /// the page shows beside the scene.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        let goal: DVec2 = self.goal.into();
        let start = self.start.position();
        for (i, o) in self.obstacles.iter().enumerate() {
            let c = DVec2::new(o.x, o.y);
            if o.speed == 0.0 && goal.distance(c) < o.radius + self.robot.radius {
                w.push(format!(
                    "the goal lies inside obstacles[{i}]: the robot cannot reach it without collision"
                ));
            }
            if start.distance(c) < o.radius + self.robot.radius {
                w.push(format!(
                    "the start lies inside obstacles[{i}]: a collision is recorded at t = 0"
                ));
            }
        }
        if self.robot.speed == 0.0 {
            w.push("robot.speed is 0: the robots cannot move and will time out".into());
        }
        w
    }

    /// The controller of entry `i` of `controllers`, with its own
    /// parameters where it has them and the document's otherwise.
    ///
    /// Panics if `i` is out of range.
    pub fn controller_at(&self, i: usize) -> Controller {
        self.entry_controller(&self.controllers[i])
    }

    /// The controller an entry (of this document's list or another's, such
    /// as a batch configuration's) runs on this document's parameters.
    pub fn entry_controller(&self, e: &ControllerEntry) -> Controller {
        #[cfg(feature = "engine")]
        if let Some(text) = e.own_fll() {
            // The validator compiled this text already; a document that was
            // not validated and does not compile runs the document's fuzzy
            // controller rather than stopping the world.
            if let Ok(g) = crate::general::GeneralLaw::compile(text) {
                return Controller::General(Box::new(g));
            }
        }
        match (e.kind(), e.own_fuzzy(), e.own_boundary()) {
            (ControllerKind::Fuzzy, Some(f), _) => Controller::fuzzy(f),
            (ControllerKind::Saturation, _, Some(boundary)) => Controller::Saturation { boundary },
            (kind, _, _) => self.controller(kind),
        }
    }

    /// The fuzzy controller entry `i` runs: its own, or the document's.
    /// Panics if `i` is out of range.
    pub fn fuzzy_at(&self, i: usize) -> &FuzzyController {
        self.controllers[i].own_fuzzy().unwrap_or(&self.fuzzy)
    }

    /// The index of the controller named `name`, if any.
    pub fn controller_index(&self, name: &str) -> Option<usize> {
        self.controllers.iter().position(|e| e.name() == name)
    }

    /// Whether outputs give each robot's `kind` beside its name
    /// ([`crate::controller::shows_kinds`]).
    pub fn shows_kinds(&self) -> bool {
        crate::controller::shows_kinds(&self.controllers)
    }

    /// The controller of one kind, with this scenario's top-level parameters.
    pub fn controller(&self, kind: ControllerKind) -> Controller {
        match kind {
            ControllerKind::Fuzzy => Controller::fuzzy(&self.fuzzy),
            ControllerKind::Sign => Controller::Sign,
            ControllerKind::Saturation => Controller::Saturation {
                boundary: self.saturation.boundary,
            },
        }
    }
}
