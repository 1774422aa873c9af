//! What a tune is asked to do: its options ([`TuneOptions`]) with their
//! defaults and bounds, the training field generators ([`Fields`]) and the
//! search's start ([`Start`]).

use crate::params::ParamKind;
use fuzzynav::batch::{BatchConfig, CountRange, Range};
use fuzzynav::ScenarioError;
use serde::{Deserialize, Serialize};

/// Most training episodes per candidate.
pub const MAX_EPISODES: u64 = 10_000;
/// Most candidate evaluations.
pub const MAX_BUDGET: u64 = 10_000;
/// Most finalists of the selection round.
pub const MAX_FINALISTS: u64 = 50;
/// Candidate evaluations when none is given (docs/tuner.md: chosen so the
/// default tune of `paper-static` stays well within a minute on 2 cores).
pub const DEFAULT_BUDGET: u64 = 150;
/// Training episodes per candidate when none is given, split across the
/// training generators.
pub const DEFAULT_EPISODES: u64 = 600;
/// The default safety margin: none, the confidence bound does its work.
pub const DEFAULT_MARGIN: f64 = 0.0;
/// The default quantile of the collision excess's upper confidence bound.
pub const DEFAULT_Z: f64 = 1.0;
/// The default allowance: none (see [`TuneOptions::tolerance`]).
pub const DEFAULT_TOLERANCE: f64 = 0.0;
/// The default number of finalists re-run on fresh episodes.
pub const DEFAULT_FINALISTS: u64 = 6;
/// The validation seed is the training seed plus this (wrapping).
pub const VALIDATION_OFFSET: u64 = 1_000_000;
/// The selection round's seeds start at the training seed plus this.
pub const SELECTION_OFFSET: u64 = 500_000;
/// Training generator g draws from the training seed plus g times this (and
/// its selection episodes from the selection seed plus as much).
pub const GENERATOR_SEED_STEP: u64 = 100_000;

/// The seed of the validation episodes for training seed `seed`: `seed +
/// 1 000 000` (wrapping), so a user who trains on small seeds 1, 2, 3… never
/// validates on another run's training set, and the seed stays within a JS
/// number's exact range when `seed` is.
pub fn validation_seed(seed: u64) -> u64 {
    seed.wrapping_add(VALIDATION_OFFSET)
}

/// Which field generators the training (and selection) episodes come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum Fields {
    /// The batch's own ranges only (the validation seed's generator).
    Batch,
    /// Half the episodes from the batch's ranges, half from wider ones
    /// ([`wide_ranges`]): larger, faster obstacles, spread wider, so a
    /// controller cannot fit one generator's fields only.
    #[default]
    Mixed,
}

impl Fields {
    /// Every choice, in the order the CLI lists them.
    pub const ALL: [Fields; 2] = [Fields::Batch, Fields::Mixed];

    /// The name used on the CLI, in JSON and on the page.
    pub fn name(self) -> &'static str {
        match self {
            Fields::Batch => "batch",
            Fields::Mixed => "mixed",
        }
    }

    /// The choice called `name`, if any.
    pub fn parse(name: &str) -> Option<Fields> {
        Fields::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The batch configurations (ranges only; seed, episodes and
    /// controllers are set per job) of the training generators.
    pub fn generators(self) -> Vec<BatchConfig> {
        match self {
            Fields::Batch => vec![BatchConfig::default()],
            Fields::Mixed => vec![BatchConfig::default(), wide_ranges()],
        }
    }
}

/// The second training generator of [`Fields::Mixed`]: 3–12 obstacles of
/// radius 0.3–1.0 m, speeds up to 0.2 m/s (the robot's own), centres up to
/// 3.5 m either side of the route. Deliberately not the independent check's
/// distributions (scripts/independent-fields.py), which the tuner must not
/// see.
pub fn wide_ranges() -> BatchConfig {
    BatchConfig {
        obstacle_count: CountRange { min: 3, max: 12 },
        radius: Range { min: 0.3, max: 1.0 },
        speed: Range { min: 0.0, max: 0.2 },
        field_x: Range {
            min: -3.5,
            max: 3.5,
        },
        ..BatchConfig::default()
    }
}

/// Where the search starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum Start {
    /// The scenario's sets with widths and consequents fitted to its
    /// saturation law ([`crate::fit::fit_saturation`]).
    #[default]
    Saturation,
    /// The scenario's fuzzy controller as it is.
    Current,
}

impl Start {
    /// Every choice, in the order the CLI lists them.
    pub const ALL: [Start; 2] = [Start::Saturation, Start::Current];

    /// The name used on the CLI, in JSON and on the page.
    pub fn name(self) -> &'static str {
        match self {
            Start::Saturation => "saturation",
            Start::Current => "current",
        }
    }

    /// The choice called `name`, if any.
    pub fn parse(name: &str) -> Option<Start> {
        Start::ALL.into_iter().find(|k| k.name() == name)
    }
}

/// What to tune and how long. Every field may be omitted (defaults below);
/// unknown fields are errors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields, default)]
pub struct TuneOptions {
    /// Training seed (default 1); validation uses [`validation_seed`].
    pub seed: u64,
    /// Training episodes per candidate, split evenly across the training
    /// generators (the first get the remainder), and validation episodes;
    /// at least one per generator, at most [`MAX_EPISODES`] (default
    /// [`DEFAULT_EPISODES`]).
    pub episodes: u64,
    /// Candidate evaluations of the search, 1 to [`MAX_BUDGET`] (default
    /// [`DEFAULT_BUDGET`]); the selection round comes on top.
    pub budget: u64,
    /// Which parameters to search (default all).
    pub params: ParamKind,
    /// Keep ω odd in e. Default (absent): whenever the search's start is
    /// mirrored about e = 0; the report gives the value used.
    pub symmetric: Option<bool>,
    /// Safety margin, a share of the episodes in [0, 0.5] (default
    /// [`DEFAULT_MARGIN`]): added to the collision excess ([`crate::Objective`]).
    pub margin: f64,
    /// The quantile z of the upper confidence bound on the collision excess,
    /// 0 to 5 (default [`DEFAULT_Z`]; 0 = the point estimate).
    pub z: f64,
    /// The share of `sign`'s training collisions a candidate may exceed them
    /// by and still count as safe, 0 to 0.5 (default [`DEFAULT_TOLERANCE`]):
    /// above 0, smoothness buys some safety.
    pub tolerance: f64,
    /// Which field generators train (default mixed).
    pub fields: Fields,
    /// Where the search starts (default saturation).
    pub start: Start,
    /// Candidates re-run on fresh episodes before the best is chosen, 0 to
    /// [`MAX_FINALISTS`] (default [`DEFAULT_FINALISTS`]; 0 = choose on the
    /// training episodes alone).
    pub finalists: u64,
}

impl Default for TuneOptions {
    fn default() -> Self {
        TuneOptions {
            seed: 1,
            episodes: DEFAULT_EPISODES,
            budget: DEFAULT_BUDGET,
            params: ParamKind::All,
            symmetric: None,
            margin: DEFAULT_MARGIN,
            z: DEFAULT_Z,
            tolerance: DEFAULT_TOLERANCE,
            fields: Fields::Mixed,
            start: Start::Saturation,
            finalists: DEFAULT_FINALISTS,
        }
    }
}

impl TuneOptions {
    /// The options of the tuner before the robust objective (and what a
    /// study of one change at a time starts from): the consequents from the
    /// scenario's controller, 200 episodes of the batch generator, a fixed
    /// margin of 1 %, the point estimate, no selection round.
    pub fn classic() -> TuneOptions {
        TuneOptions {
            episodes: 200,
            budget: 300,
            params: ParamKind::Consequents,
            symmetric: Some(false),
            margin: 0.01,
            z: 0.0,
            fields: Fields::Batch,
            start: Start::Current,
            finalists: 0,
            ..TuneOptions::default()
        }
    }

    /// Checks the bounds; the error's path is the field (`episodes`, `budget`).
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let fail = |path: &str, message: String| {
            Err(ScenarioError {
                path: path.into(),
                message,
            })
        };
        let generators = self.fields.generators().len() as u64;
        if !(1..=MAX_EPISODES).contains(&self.episodes) {
            return fail(
                "episodes",
                format!(
                    "must be between 1 and {MAX_EPISODES}, got {}",
                    self.episodes
                ),
            );
        }
        if self.episodes < generators {
            return fail(
                "episodes",
                format!(
                    "must be at least {generators} with fields {} (one per generator), got {}",
                    self.fields.name(),
                    self.episodes
                ),
            );
        }
        if !(1..=MAX_BUDGET).contains(&self.budget) {
            return fail(
                "budget",
                format!("must be between 1 and {MAX_BUDGET}, got {}", self.budget),
            );
        }
        if !(self.margin.is_finite() && (0.0..=0.5).contains(&self.margin)) {
            return fail(
                "margin",
                format!("must be between 0 and 0.5, got {}", self.margin),
            );
        }
        if !(self.z.is_finite() && (0.0..=5.0).contains(&self.z)) {
            return fail("z", format!("must be between 0 and 5, got {}", self.z));
        }
        if !(self.tolerance.is_finite() && (0.0..=0.5).contains(&self.tolerance)) {
            return fail(
                "tolerance",
                format!("must be between 0 and 0.5, got {}", self.tolerance),
            );
        }
        if self.finalists > MAX_FINALISTS {
            return fail(
                "finalists",
                format!(
                    "must be between 0 and {MAX_FINALISTS}, got {}",
                    self.finalists
                ),
            );
        }
        Ok(())
    }
}
