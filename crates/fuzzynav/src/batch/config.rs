//! What a batch runs: [`BatchConfig`], its ranges and its validator.

use super::{route_length, FIELD_END_MARGIN};
use crate::check::{num, Checker, ScenarioError};
use crate::controller::{ControllerEntry, ControllerKind};
use crate::scenario::Scenario;
use limits::{MAX_BATCH_OBSTACLES, MAX_EPISODES};
use serde::{Deserialize, Serialize};

/// Bounds on a batch, enforced by [`BatchConfig::validate`] (and, for the
/// episode count, by the fields reader and the CLI's shards).
pub mod limits {
    /// Most episodes in one batch: keeps a typo from running for days.
    pub const MAX_EPISODES: u64 = 1_000_000;
    /// Most obstacles per batch episode.
    pub const MAX_BATCH_OBSTACLES: u32 = 100;
    /// Largest radius of a batch episode's obstacles, metres.
    pub const MAX_BATCH_RADIUS: f64 = 10.0;
    /// Largest |coordinate| of a batch field's bounds (`field_x`,
    /// `field_y`), metres.
    pub const MAX_BATCH_FIELD: f64 = 1000.0;
    /// Largest clearance kept free around a batch route's start and goal,
    /// metres.
    pub const MAX_BATCH_CLEARANCE: f64 = 100.0;
    /// Largest whole number a JS number (an f64) holds exactly, 2⁵³ − 1: the
    /// largest seed, episode index or count the page can pass without
    /// rounding (the core itself accepts any u64 seed).
    pub const MAX_EXACT_INTEGER: f64 = 9_007_199_254_740_991.0;
}

/// A range of reals; values are drawn uniformly from [min, max).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Range {
    /// Lower end (included).
    pub min: f64,
    /// Upper end (excluded, unless equal to `min`).
    pub max: f64,
}

/// A range of counts; values are drawn uniformly from min..=max.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct CountRange {
    /// Fewest (included).
    pub min: u32,
    /// Most (included).
    pub max: u32,
}

/// What a batch runs. Every field may be omitted (defaults below); unknown
/// fields are errors, as in a scenario document.
///
/// Everything not listed here — robot, start, goal, goal tolerance, dt,
/// t_max, planner, the fuzzy controller and the saturation boundary — is the
/// base scenario's (see [`episode`](super::episode)); the CLI's default base is
/// `paper-static`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields, default)]
pub struct BatchConfig {
    /// Master seed (default 1). From JavaScript, seeds above 2⁵³ cannot be
    /// given exactly.
    pub seed: u64,
    /// Number of episodes, 1 to [`MAX_EPISODES`] (default 100).
    pub episodes: u64,
    /// Controllers compared, one robot each (default: fuzzy, sign,
    /// saturation), written as in a scenario's `controllers` (objects need a
    /// version-3 base scenario).
    pub controllers: Vec<ControllerEntry>,
    /// Obstacles per episode (default 3..=12, at most [`MAX_BATCH_OBSTACLES`]).
    pub obstacle_count: CountRange,
    /// Obstacle radius, metres (default 0.2..0.8; min > 0, max ≤ 10).
    pub radius: Range,
    /// Obstacle speed, m/s (default 0..0.15, below the robot's 0.2 so it can
    /// get away; 0 ≤ min, max ≤ 100). Headings are uniform in [−π, π).
    pub speed: Range,
    /// Across-route offset of obstacle centres at t = 0, metres, positive to
    /// the right of the start → goal direction (default −2.5..2.5: a corridor
    /// about the straight route; within ±1000). On `paper-static` this is x.
    pub field_x: Range,
    /// Along-route distance of obstacle centres from the start at t = 0,
    /// metres (within ±1000). Default (absent): from 1.5 m after the start to
    /// 1.5 m before the goal, `1.5..L − 1.5` for a route of length L (on
    /// `paper-static`, 1.5..10.5, which is y); see [`BatchConfig::field_y_for`].
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub field_y: Option<Range>,
    /// Free space kept around the start and the goal at t = 0, metres, on top
    /// of the robot's radius (default 0.5; 0 to 100): an obstacle closer than
    /// `radius + robot.radius + clearance` to either is redrawn, so no episode
    /// starts in a collision or hides the goal under a static obstacle.
    pub clearance: f64,
}

impl Default for BatchConfig {
    fn default() -> Self {
        BatchConfig {
            seed: 1,
            episodes: 100,
            controllers: ControllerKind::ALL.map(ControllerEntry::Kind).to_vec(),
            obstacle_count: CountRange { min: 3, max: 12 },
            radius: Range { min: 0.2, max: 0.8 },
            speed: Range {
                min: 0.0,
                max: 0.15,
            },
            field_x: Range {
                min: -2.5,
                max: 2.5,
            },
            field_y: None,
            clearance: 0.5,
        }
    }
}

/// Checks a [`Range`]: finite, `lo ≤ min ≤ max ≤ hi`, and `min > lo` unless
/// `lo_incl`, with the scenario validator's wording.
fn check_range(c: &mut Checker, path: &str, r: Range, lo: f64, lo_incl: bool, hi: f64) {
    c.range(&format!("{path}.min"), r.min, lo, lo_incl, hi);
    c.range(&format!("{path}.max"), r.max, lo, lo_incl, hi);
    if !c.failed() && r.max < r.min {
        c.fail(
            &format!("{path}.max"),
            format!("must be >= min ({}), got {}", num(r.min), num(r.max)),
        );
    }
}

impl BatchConfig {
    /// The along-route range actually drawn on `base`: `field_y` if given,
    /// else from [`FIELD_END_MARGIN`] after the start to as much before the
    /// goal (a route shorter than twice the margin gets its midpoint).
    pub fn field_y_for(&self, base: &Scenario) -> Range {
        if let Some(r) = self.field_y {
            return r;
        }
        let length = route_length(base);
        let min = FIELD_END_MARGIN.min(length / 2.0);
        Range {
            min,
            max: (length - FIELD_END_MARGIN).max(min),
        }
    }

    /// This configuration with every default that depends on the base filled
    /// in (`field_y`), as the CLI prints it, so its output alone reproduces
    /// the batch.
    pub fn resolved(&self, base: &Scenario) -> BatchConfig {
        BatchConfig {
            field_y: Some(self.field_y_for(base)),
            ..self.clone()
        }
    }

    /// Parses and validates a JSON configuration. Errors name the field path,
    /// as [`Scenario::from_json`]'s do (`radius.min must be > 0, got 0`).
    pub fn from_json(text: &str) -> Result<BatchConfig, ScenarioError> {
        let c: BatchConfig = crate::scenario::parse_json(text)?;
        c.validate()?;
        Ok(c)
    }

    /// Parses with any serde deserializer (the page can use
    /// serde-wasm-bindgen) and validates.
    pub fn from_deserializer<'de, D>(de: D) -> Result<BatchConfig, ScenarioError>
    where
        D: serde::Deserializer<'de>,
    {
        let c: BatchConfig = crate::scenario::deserialize_with_path(de)?;
        c.validate()?;
        Ok(c)
    }

    /// Checks every field; the first failure is returned, with its path
    /// (e.g. `radius.min must be > 0, got 0`).
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let mut c = Checker::default();
        if !(1..=MAX_EPISODES).contains(&self.episodes) {
            c.fail(
                "episodes",
                format!(
                    "must be between 1 and {MAX_EPISODES}, got {}",
                    self.episodes
                ),
            );
        }
        crate::controller::check_controllers(&mut c, "controllers", &self.controllers);
        let count = self.obstacle_count;
        if count.max > MAX_BATCH_OBSTACLES {
            c.fail(
                "obstacle_count.max",
                format!("must be <= {MAX_BATCH_OBSTACLES}, got {}", count.max),
            );
        }
        if count.max < count.min {
            c.fail(
                "obstacle_count.max",
                format!("must be >= min ({}), got {}", count.min, count.max),
            );
        }
        check_range(
            &mut c,
            "radius",
            self.radius,
            0.0,
            false,
            limits::MAX_BATCH_RADIUS,
        );
        check_range(
            &mut c,
            "speed",
            self.speed,
            0.0,
            true,
            crate::scenario::limits::MAX_OBSTACLE_SPEED,
        );
        check_range(
            &mut c,
            "field_x",
            self.field_x,
            -limits::MAX_BATCH_FIELD,
            true,
            limits::MAX_BATCH_FIELD,
        );
        if let Some(field_y) = self.field_y {
            check_range(
                &mut c,
                "field_y",
                field_y,
                -limits::MAX_BATCH_FIELD,
                true,
                limits::MAX_BATCH_FIELD,
            );
        }
        if !(self.clearance.is_finite()
            && (0.0..=limits::MAX_BATCH_CLEARANCE).contains(&self.clearance))
        {
            c.fail(
                "clearance",
                format!(
                    "must be between 0 and {}, got {}",
                    num(limits::MAX_BATCH_CLEARANCE),
                    num(self.clearance)
                ),
            );
        }
        c.finish()
    }
}
