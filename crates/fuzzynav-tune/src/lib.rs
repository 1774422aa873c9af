//! # fuzzynav-tune — search the fuzzy controller's parameters (spec §9)
//!
//! A pure, seeded ask/tell loop over the core's batch: no I/O, no threads, no
//! clocks, and it builds for wasm32, so the CLI (with rayon) and the page
//! (with a pool of Web Workers) run the same search and get the same report.
//!
//! ```text
//! let mut t = Tuner::new(scenario, options)?;
//! loop {
//!     let jobs = t.ask();               // what to evaluate now
//!     if jobs.is_empty() { break; }     // done
//!     for job in jobs {                 // any order, any split of episodes:
//!         let outcomes = evaluate(&job, 0, job.config.episodes);
//!         t.tell(job.id, &outcomes?)?;  // outcomes of all ranges, concatenated
//!     }
//! }
//! let report = t.report();
//! ```
//!
//! A job is one controller on one seed's episodes of one field generator;
//! [`evaluate`] runs any range of them and the tuner reduces the concatenated
//! outcomes in index order, so the result does not depend on how the
//! episodes were split. One evaluation of a controller is one job per
//! training generator ([`Fields`]); their outcomes are pooled in generator
//! order.
//!
//! The phases: `sign`, `saturation` and the scenario's own controller on the
//! training episodes (the objective's paired safety reference); then the
//! search, whose first candidate is its start ([`Start`]), one evaluation per
//! candidate until the budget is spent or [`Tuner::stop`] is called; then the
//! selection, which runs the best few candidates and `sign` on fresh
//! episodes and picks the best on all their episodes; then the scenario's
//! controller, the best, `sign` and `saturation` on the validation seed
//! ([`validation_seed`]), with intervals ([`Confidence`]).

pub mod eval;
pub mod fit;
pub mod general;
pub mod objective;
pub mod params;
pub mod search;

pub use eval::{evaluate, Job, Outcome, Score};
pub use general::GeneralSpace;
pub use objective::{Objective, Pairs, Terms};
pub use params::{ParamKind, Space};

use fuzzynav::batch::{BatchConfig, CountRange, Range};
use fuzzynav::stats;
use fuzzynav::{ControllerKind, FuzzyController, Scenario, ScenarioError};
use search::Search;
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;
use std::collections::BTreeMap;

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
#[serde(rename_all = "lowercase")]
pub enum Start {
    /// The scenario's sets with widths and consequents fitted to its
    /// saturation law ([`fit::fit_saturation`]).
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
    /// [`DEFAULT_MARGIN`]): added to the collision excess ([`Objective`]).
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

/// Where the tuner is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Phase {
    /// Evaluating `sign`, `saturation` and the scenario's controller on the
    /// training episodes.
    References,
    /// Evaluating candidates.
    Search,
    /// Re-running the finalists and `sign` on fresh episodes.
    Selection,
    /// Evaluating the scenario's controller, the best and the references on
    /// the validation seed.
    Validation,
    /// Finished: [`Tuner::report`] is ready.
    Done,
}

/// The controller a tuner moves: the paper's (its sets and consequents,
/// the document's `fuzzy`) or a general one (spec §16: FLL text, a named
/// controller's `fll`). It serializes as the controller itself, so a
/// report of the paper's controller keeps its bytes.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Subject {
    /// The paper's zero-order Sugeno controller.
    Paper(FuzzyController),
    /// A general controller, as FLL.
    General(String),
}

impl Subject {
    /// The paper's controller, if this is one.
    pub fn paper(&self) -> Option<&FuzzyController> {
        match self {
            Subject::Paper(f) => Some(f),
            Subject::General(_) => None,
        }
    }

    /// The FLL text, if this is a general controller.
    pub fn fll(&self) -> Option<&str> {
        match self {
            Subject::General(t) => Some(t),
            Subject::Paper(_) => None,
        }
    }
}

impl PartialEq<FuzzyController> for Subject {
    fn eq(&self, other: &FuzzyController) -> bool {
        self.paper() == Some(other)
    }
}

impl PartialEq<Subject> for FuzzyController {
    fn eq(&self, other: &Subject) -> bool {
        other == self
    }
}

/// The search space of either kind of [`Subject`].
enum SearchSpace {
    Paper(Space),
    General(GeneralSpace),
}

impl SearchSpace {
    fn dim(&self) -> usize {
        match self {
            SearchSpace::Paper(s) => s.dim(),
            SearchSpace::General(s) => s.dim(),
        }
    }

    fn start(&self) -> Subject {
        match self {
            SearchSpace::Paper(s) => Subject::Paper(s.start().clone()),
            SearchSpace::General(s) => Subject::General(s.start().to_string()),
        }
    }

    fn decode(&self, x: &[f64]) -> Subject {
        match self {
            SearchSpace::Paper(s) => Subject::Paper(s.decode(x)),
            SearchSpace::General(s) => Subject::General(s.decode(x)),
        }
    }
}

/// One evaluated candidate (the page's scatter and convergence plot).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Candidate {
    /// 0-based evaluation number; 0 is the search's start.
    pub evaluation: u64,
    /// Its objective and terms on the training episodes.
    pub training: Terms,
    /// The controller.
    pub fuzzy: Subject,
}

/// How far the tuner is (the progress bar and the page's progress line).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Progress {
    /// The current phase.
    pub phase: Phase,
    /// Candidates evaluated.
    pub evaluations: u64,
    /// The budget.
    pub budget: u64,
    /// Best objective so far (`None` before the first candidate).
    pub best_objective: Option<f64>,
}

/// The four controllers of the report on one set of episodes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table {
    /// Seed of these episodes (of the first generator's, for training).
    pub seed: u64,
    /// The scenario's own fuzzy controller (what Tune was pressed on).
    pub start: Terms,
    /// The tuned controller (the scenario's when nothing better was found).
    pub best: Terms,
    /// The sign law.
    pub sign: Terms,
    /// The saturation boundary layer.
    pub saturation: Terms,
}

/// A point of the safety–smoothness front.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrontPoint {
    /// Its evaluation number.
    pub evaluation: u64,
    /// Training collision rate.
    pub collision_rate: f64,
    /// Training mean ω total variation, rad/s.
    pub mean_omega_total_variation: f64,
    /// Training objective.
    pub objective: f64,
    /// The controller.
    pub fuzzy: Subject,
}

/// A contender of the selection round.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Finalist {
    /// Its evaluation number; `None` for the scenario's own controller,
    /// which takes part so that the tuned one must beat it on fresh fields
    /// too.
    pub evaluation: Option<u64>,
    /// Its terms on the training episodes.
    pub training: Terms,
    /// Its terms on the training and the selection episodes together, against
    /// `sign` on the same (what the final choice compares).
    pub pooled: Terms,
}

/// The tuned controller against another on the validation episodes,
/// episode by episode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Paired {
    /// Episodes in which the tuned controller collided and the other did not.
    pub worse: u64,
    /// Episodes in which the other collided and the tuned one did not.
    pub better: u64,
    /// Exact two-sided McNemar p-value of the difference (1 when there is
    /// none).
    pub p_value: f64,
    /// `"safer"`, `"less safe"` or `"not distinguishable"` (at p < 0.05).
    pub verdict: &'static str,
}

/// How sure the validation is.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Confidence {
    /// Wilson 95 % interval `[low, high]` of each validation collision rate.
    pub collision_rate: Rows<[f64; 2]>,
    /// Normal 95 % interval of each validation mean ω total variation,
    /// rad/s (`None` below two episodes).
    pub mean_omega_total_variation: Rows<Option<[f64; 2]>>,
    /// The tuned controller against `sign`.
    pub best_vs_sign: Paired,
    /// The tuned controller against `saturation`.
    pub best_vs_saturation: Paired,
    /// What the two say, in words.
    pub summary: String,
}

/// One value per row of a [`Table`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Rows<T> {
    /// The scenario's controller.
    pub start: T,
    /// The tuned controller.
    pub best: T,
    /// `sign`.
    pub sign: T,
    /// `saturation`.
    pub saturation: T,
}

/// The tuner's report: what `fuzzynav tune` prints and `playground.tune`
/// resolves to.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Report {
    /// The base scenario's name.
    pub scenario: String,
    /// The options, with defaults filled in.
    pub options: TuneOptions,
    /// Candidates evaluated by the search (fewer than the budget if stopped).
    pub evaluations: u64,
    /// Whether the search was stopped before its budget was spent.
    pub stopped: bool,
    /// Whether the best beats the scenario's controller on the training
    /// objective.
    pub improved: bool,
    /// One sentence saying what the tune found.
    pub message: String,
    /// The training objective: its safety reference (sign on the training
    /// episodes), margin, bound and weight. The validation table uses the
    /// same settings with sign on the validation episodes as reference.
    pub objective: Objective,
    /// The four controllers on the training episodes.
    pub training: Table,
    /// The selection round, best first (empty without one).
    pub finalists: Vec<Finalist>,
    /// The four controllers on the validation episodes.
    pub validation: Table,
    /// Intervals and paired comparisons on the validation episodes.
    pub confidence: Confidence,
    /// The tuned controller (the scenario's, unchanged, when nothing was
    /// better).
    pub best: Subject,
    /// Best training objective after each evaluation (the convergence curve).
    pub convergence: Vec<f64>,
    /// The non-dominated candidates (training collision rate vs mean ω total
    /// variation), by ascending collision rate.
    pub front: Vec<FrontPoint>,
}

/// What a pending evaluation is for.
#[derive(Clone, Debug)]
enum Role {
    Reference(&'static str),
    Candidate(Vec<f64>),
    Finalist(Option<usize>),
    SelectionSign,
    Validation(&'static str),
}

/// One controller on one suite of episodes: one job per generator, pooled
/// when all have been told.
struct Unit {
    role: Role,
    fuzzy: Subject,
    parts: Vec<Option<Vec<Outcome>>>,
}

/// One controller's pooled episodes.
#[derive(Clone, Debug)]
struct Pooled {
    score: Score,
    outcomes: Vec<Outcome>,
}

impl Pooled {
    fn collided(&self) -> Vec<bool> {
        self.outcomes.iter().map(|o| o.collided).collect()
    }

    /// This followed by `other`, re-indexed.
    fn then(&self, other: &Pooled) -> Pooled {
        let n = self.outcomes.len() as u64;
        let mut outcomes = self.outcomes.clone();
        outcomes.extend(other.outcomes.iter().map(|o| Outcome {
            index: o.index + n,
            ..*o
        }));
        let score =
            Score::from_outcomes(&outcomes, outcomes.len() as u64).expect("indices are contiguous");
        Pooled { score, outcomes }
    }
}

/// The ask/tell tuner. See the crate documentation for the loop.
pub struct Tuner {
    base: Scenario,
    /// The controller Tune was pressed on.
    current: Subject,
    /// For a general controller, its index in the base's `controllers`
    /// (its name and its place in the tuned scenario).
    target: Option<usize>,
    options: TuneOptions,
    space: SearchSpace,
    search: Search,
    phase: Phase,
    next_id: u64,
    next_unit: u64,
    pending: BTreeMap<u64, (Job, u64, usize)>,
    units: BTreeMap<u64, Unit>,
    references: BTreeMap<&'static str, Pooled>,
    objective: Option<Objective>,
    candidates: Vec<Candidate>,
    outcomes: Vec<Pooled>,
    /// Controllers already evaluated, by the bits of their numbers, so a
    /// repaired point equal to an earlier one costs nothing.
    seen: BTreeMap<Vec<u64>, usize>,
    convergence: Vec<f64>,
    best: Option<usize>,
    stopped: bool,
    selection: BTreeMap<Option<usize>, Pooled>,
    selection_sign: Option<Pooled>,
    finalists: Vec<Finalist>,
    chosen: Option<usize>,
    /// Whether the selection round ran to its end (then its order decides
    /// whether the tuned controller beats the scenario's).
    selected: bool,
    validation: BTreeMap<&'static str, Pooled>,
}

fn controller_key(subject: &Subject) -> Vec<u64> {
    let f = match subject {
        Subject::Paper(f) => f,
        // The text is the controller: equal texts run alike.
        Subject::General(t) => {
            return t
                .as_bytes()
                .chunks(8)
                .map(|c| c.iter().fold(0u64, |a, &b| a << 8 | u64::from(b)))
                .chain([t.len() as u64])
                .collect()
        }
    };
    let mut k: Vec<u64> = f.consequents.iter().map(|v| v.to_bits()).collect();
    for s in &f.sets {
        k.push(params::center_of(s).to_bits());
        k.push(params::width_of(s).unwrap_or(0.0).to_bits());
    }
    k
}

/// The episodes of each of `generators` parts of `total`: even, the first
/// ones taking the remainder.
fn split(total: u64, generators: usize) -> Vec<u64> {
    let g = generators as u64;
    (0..g)
        .map(|k| total / g + u64::from(k < total % g))
        .collect()
}

/// The exact two-sided McNemar test of `worse` against `better`, in words.
fn paired(p: Pairs) -> Paired {
    let p_value = stats::mcnemar_exact_p(p.worse, p.better);
    let verdict = if p_value >= 0.05 {
        "not distinguishable"
    } else if p.worse > p.better {
        "less safe"
    } else {
        "safer"
    };
    Paired {
        worse: p.worse,
        better: p.better,
        p_value,
        verdict,
    }
}

impl Tuner {
    /// A tuner for `base`'s fuzzy controller. Errors name the option
    /// (`episodes`, `budget`, `params`, `symmetric`, …) or the scenario's
    /// field.
    pub fn new(base: Scenario, mut options: TuneOptions) -> Result<Tuner, ScenarioError> {
        options.validate()?;
        base.validate()?;
        let origin = match options.start {
            Start::Current => base.fuzzy.clone(),
            Start::Saturation => {
                fit::fit_saturation(&base.fuzzy, base.robot.omega_max, base.saturation.boundary)
            }
        };
        let symmetric = options
            .symmetric
            .unwrap_or_else(|| params::is_mirrored(&origin));
        options.symmetric = Some(symmetric);
        let space = Space::new(&origin, base.robot.omega_max, options.params, symmetric)?;
        Ok(Tuner::with_space(
            base.clone(),
            Subject::Paper(base.fuzzy.clone()),
            None,
            options,
            SearchSpace::Paper(space),
        ))
    }

    /// A tuner for the general controller (spec §16) at `index` of `base`'s
    /// controllers: every numeric parameter of its terms and every rule
    /// weight ([`GeneralSpace`]), from the controller as it is. Errors name
    /// the option: `start` must be `current` (the saturation fit is the
    /// paper's), `params` `all`, `symmetric` not asked for.
    pub fn for_general(
        base: Scenario,
        index: usize,
        mut options: TuneOptions,
    ) -> Result<Tuner, ScenarioError> {
        options.validate()?;
        base.validate()?;
        let fail = |path: &str, message: String| ScenarioError {
            path: path.into(),
            message,
        };
        let Some(fll) = base.controllers.get(index).and_then(|e| e.own_fll()) else {
            return Err(fail(
                "controller",
                format!("controllers[{index}] is not a general (fll) controller"),
            ));
        };
        if options.start != Start::Current {
            return Err(fail(
                "start",
                "must be current for a general controller (the saturation fit is the paper's controller's)".into(),
            ));
        }
        if options.params != ParamKind::All {
            return Err(fail(
                "params",
                format!(
                    "must be all for a general controller (every term parameter and rule weight), got {}",
                    options.params.name()
                ),
            ));
        }
        if options.symmetric == Some(true) {
            return Err(fail(
                "symmetric",
                "is for the paper's controller; a general controller is tuned as it is written"
                    .into(),
            ));
        }
        options.symmetric = Some(false);
        let space = GeneralSpace::new(fll)?;
        let current = Subject::General(fll.to_string());
        Ok(Tuner::with_space(
            base,
            current,
            Some(index),
            options,
            SearchSpace::General(space),
        ))
    }

    fn with_space(
        base: Scenario,
        current: Subject,
        target: Option<usize>,
        options: TuneOptions,
        space: SearchSpace,
    ) -> Tuner {
        let search = Search::new(space.dim());
        Tuner {
            base,
            current,
            target,
            options,
            space,
            search,
            phase: Phase::References,
            next_id: 0,
            next_unit: 0,
            pending: BTreeMap::new(),
            units: BTreeMap::new(),
            references: BTreeMap::new(),
            objective: None,
            candidates: Vec::new(),
            outcomes: Vec::new(),
            seen: BTreeMap::new(),
            convergence: Vec::new(),
            best: None,
            stopped: false,
            selection: BTreeMap::new(),
            selection_sign: None,
            finalists: Vec::new(),
            chosen: None,
            selected: false,
            validation: BTreeMap::new(),
        }
    }

    /// The options, with defaults filled in (`symmetric` resolved).
    pub fn options(&self) -> &TuneOptions {
        &self.options
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// Every candidate evaluated so far, in evaluation order.
    pub fn candidates(&self) -> &[Candidate] {
        &self.candidates
    }

    /// How far the tuner is.
    pub fn progress(&self) -> Progress {
        Progress {
            phase: self.phase,
            evaluations: self.candidates.len() as u64,
            budget: self.options.budget,
            best_objective: self.convergence.last().copied(),
        }
    }

    /// The (seed, episodes, ranges) of each part of a suite.
    fn suite(&self, which: Suite) -> Vec<BatchConfig> {
        let seed = self.options.seed;
        match which {
            Suite::Validation => vec![BatchConfig {
                seed: validation_seed(seed),
                episodes: self.options.episodes,
                ..BatchConfig::default()
            }],
            Suite::Training | Suite::Selection => {
                let gens = self.options.fields.generators();
                let base = match which {
                    Suite::Training => seed,
                    _ => seed.wrapping_add(SELECTION_OFFSET),
                };
                let counts = split(self.options.episodes, gens.len());
                gens.into_iter()
                    .zip(counts)
                    .enumerate()
                    .map(|(g, (c, episodes))| BatchConfig {
                        seed: base.wrapping_add(g as u64 * GENERATOR_SEED_STEP),
                        episodes,
                        ..c
                    })
                    .collect()
            }
        }
    }

    /// Queues one controller on one suite and returns its jobs.
    fn unit(&mut self, role: Role, kind: ControllerKind, fuzzy: Subject, which: Suite) -> Vec<Job> {
        let unit = self.next_unit;
        self.next_unit += 1;
        let label = match &role {
            Role::Reference(k) => (*k).to_string(),
            Role::Candidate(_) => "candidate".to_string(),
            Role::Finalist(_) => "finalist".to_string(),
            Role::SelectionSign => "sign".to_string(),
            Role::Validation(w) => (*w).to_string(),
        };
        let configs = self.suite(which);
        let mut jobs = Vec::new();
        for (part, c) in configs.into_iter().enumerate() {
            let id = self.next_id;
            self.next_id += 1;
            let mut scenario = self.base.clone();
            // The one controller the job runs: a kind on the document's
            // parameters, or for a general candidate its entry with the
            // candidate's text (named as the controller tuned).
            let entry: fuzzynav::ControllerEntry = match (&fuzzy, kind, self.target) {
                (Subject::General(text), ControllerKind::Fuzzy, Some(i)) => {
                    fuzzynav::ControllerEntry::Named(fuzzynav::NamedController {
                        name: self.base.controllers[i].name().to_string(),
                        kind,
                        fuzzy: None,
                        boundary: None,
                        fll: Some(text.clone()),
                    })
                }
                (Subject::Paper(f), _, _) => {
                    scenario.fuzzy = f.clone();
                    kind.into()
                }
                _ => kind.into(),
            };
            scenario.controllers = vec![entry.clone()];
            let job = Job {
                id,
                role: label.clone(),
                scenario,
                config: BatchConfig {
                    controllers: vec![entry],
                    ..c
                },
            };
            self.pending.insert(id, (job.clone(), unit, part));
            jobs.push(job);
        }
        self.units.insert(
            unit,
            Unit {
                role,
                fuzzy,
                parts: vec![None; jobs.len()],
            },
        );
        jobs
    }

    /// The jobs to evaluate now; empty when the tuner is done. Until every
    /// job returned has been told, it returns the jobs still untold.
    pub fn ask(&mut self) -> Vec<Job> {
        if !self.pending.is_empty() {
            return self.pending.values().map(|(j, _, _)| j.clone()).collect();
        }
        let current = self.current.clone();
        match self.phase {
            Phase::References => {
                let mut jobs = self.unit(
                    Role::Reference("sign"),
                    ControllerKind::Sign,
                    current.clone(),
                    Suite::Training,
                );
                jobs.extend(self.unit(
                    Role::Reference("saturation"),
                    ControllerKind::Saturation,
                    current.clone(),
                    Suite::Training,
                ));
                jobs.extend(self.unit(
                    Role::Reference("start"),
                    ControllerKind::Fuzzy,
                    current,
                    Suite::Training,
                ));
                jobs
            }
            Phase::Search => {
                let jobs = self.search_jobs();
                if jobs.is_empty() {
                    self.phase = Phase::Selection;
                    self.ask()
                } else {
                    jobs
                }
            }
            Phase::Selection => {
                let finalists = self.finalist_indices();
                if self.stopped || finalists.is_empty() {
                    // Nothing to choose between (or no time to): the best
                    // on the training episodes stands.
                    self.chosen = self.best;
                    self.phase = Phase::Validation;
                    return self.ask();
                }
                let mut jobs = self.unit(
                    Role::SelectionSign,
                    ControllerKind::Sign,
                    current,
                    Suite::Selection,
                );
                jobs.extend(self.unit(
                    Role::Finalist(None),
                    ControllerKind::Fuzzy,
                    self.current.clone(),
                    Suite::Selection,
                ));
                for k in finalists {
                    let f = self.candidates[k].fuzzy.clone();
                    jobs.extend(self.unit(
                        Role::Finalist(Some(k)),
                        ControllerKind::Fuzzy,
                        f,
                        Suite::Selection,
                    ));
                }
                jobs
            }
            Phase::Validation => {
                let best = self.best_controller();
                let mut jobs = self.unit(
                    Role::Validation("start"),
                    ControllerKind::Fuzzy,
                    current.clone(),
                    Suite::Validation,
                );
                jobs.extend(self.unit(
                    Role::Validation("best"),
                    ControllerKind::Fuzzy,
                    best,
                    Suite::Validation,
                ));
                jobs.extend(self.unit(
                    Role::Validation("sign"),
                    ControllerKind::Sign,
                    current.clone(),
                    Suite::Validation,
                ));
                jobs.extend(self.unit(
                    Role::Validation("saturation"),
                    ControllerKind::Saturation,
                    current,
                    Suite::Validation,
                ));
                jobs
            }
            Phase::Done => Vec::new(),
        }
    }

    /// The candidates of the selection round: the `finalists` best on the
    /// training objective, and the search's start, in evaluation order (the
    /// scenario's own controller joins them).
    fn finalist_indices(&self) -> Vec<usize> {
        let Some(objective) = self.objective else {
            return Vec::new();
        };
        if self.options.finalists == 0 || self.candidates.is_empty() {
            return Vec::new();
        }
        let mut order: Vec<usize> = (0..self.candidates.len()).collect();
        order.sort_by(|&a, &b| {
            objective
                .compare(&self.candidates[a].training, &self.candidates[b].training)
                .then(a.cmp(&b))
        });
        let mut pick: Vec<usize> = order
            .into_iter()
            .take(self.options.finalists as usize)
            .collect();
        if !pick.contains(&0) {
            pick.push(0);
        }
        pick.sort_unstable();
        pick
    }

    /// The next candidates of the search, within the budget. Points that
    /// repair to a controller already evaluated are told its score at once.
    fn search_jobs(&mut self) -> Vec<Job> {
        // Bounded so that a search that only ever proposes known controllers
        // cannot spin: after this many free answers the search ends.
        for _ in 0..10_000 {
            let left = self
                .options
                .budget
                .saturating_sub(self.candidates.len() as u64);
            if left == 0 || self.stopped {
                return Vec::new();
            }
            let mut jobs = Vec::new();
            let mut asked = 0u64;
            for x in self.search.ask() {
                let fuzzy =
                    if self.candidates.is_empty() && asked == 0 && x.iter().all(|v| *v == 0.0) {
                        self.space.start()
                    } else {
                        self.space.decode(&x)
                    };
                if let Some(&k) = self.seen.get(&controller_key(&fuzzy)) {
                    self.search.tell(&x, self.candidates[k].training.objective);
                    continue;
                }
                if asked < left {
                    asked += 1;
                    jobs.extend(self.unit(
                        Role::Candidate(x),
                        ControllerKind::Fuzzy,
                        fuzzy,
                        Suite::Training,
                    ));
                }
            }
            if !jobs.is_empty() {
                return jobs;
            }
        }
        Vec::new()
    }

    fn best_index(&self) -> Option<usize> {
        if self.selected {
            self.chosen
        } else {
            self.best
        }
    }

    fn best_controller(&self) -> Subject {
        match (self.improved(), self.best_index()) {
            (true, Some(k)) => self.candidates[k].fuzzy.clone(),
            _ => self.current.clone(),
        }
    }

    /// The scenario's own controller's training terms (its reference run).
    fn current_training(&self) -> Option<Terms> {
        let objective = self.objective?;
        let p = self.references.get("start")?;
        Some(objective.terms(&p.score, self.training_pairs(p)))
    }

    fn training_pairs(&self, p: &Pooled) -> Pairs {
        Pairs::of(&p.collided(), &self.references["sign"].collided())
    }

    /// Whether the chosen candidate beats the scenario's controller: on the
    /// training and selection episodes together after a selection round,
    /// else on the training objective.
    fn improved(&self) -> bool {
        if self.selected {
            return self.chosen.is_some();
        }
        let (Some(k), Some(o), Some(current)) =
            (self.best_index(), self.objective, self.current_training())
        else {
            return false;
        };
        o.compare(&self.candidates[k].training, &current) == Ordering::Less
    }

    /// Stops the search (Ctrl-C, the page's cancel): jobs already asked may
    /// still be told; the next [`Self::ask`] goes on to validation with the
    /// best so far on the training episodes (no selection round).
    pub fn stop(&mut self) {
        if matches!(
            self.phase,
            Phase::References | Phase::Search | Phase::Selection
        ) {
            self.stopped = true;
            if matches!(self.phase, Phase::Search | Phase::Selection) {
                // Candidates and finalists asked but not told are dropped,
                // and so is any selection result: the report is the same
                // whichever of them had finished.
                let drop: Vec<u64> = self
                    .units
                    .iter()
                    .filter(|(_, u)| {
                        matches!(
                            u.role,
                            Role::Candidate(_) | Role::Finalist(_) | Role::SelectionSign
                        )
                    })
                    .map(|(k, _)| *k)
                    .collect();
                for k in &drop {
                    self.units.remove(k);
                }
                self.pending.retain(|_, (_, u, _)| !drop.contains(u));
                self.selection.clear();
                self.selection_sign = None;
                if self.phase == Phase::Selection {
                    self.chosen = self.best;
                    self.phase = Phase::Validation;
                }
            }
        }
    }

    /// Records the outcomes of job `id`: the concatenation, in any order, of
    /// [`evaluate`]'s answers for ranges that together cover its episodes.
    pub fn tell(&mut self, id: u64, outcomes: &[Outcome]) -> Result<(), ScenarioError> {
        let Some((job, unit, part)) = self.pending.remove(&id) else {
            return Err(ScenarioError {
                path: "id".into(),
                message: format!("{id} is not a job waiting for its outcomes"),
            });
        };
        if let Err(message) = Score::from_outcomes(outcomes, job.config.episodes) {
            self.pending.insert(id, (job, unit, part));
            return Err(ScenarioError {
                path: "outcomes".into(),
                message,
            });
        }
        let mut sorted = outcomes.to_vec();
        sorted.sort_by_key(|o| o.index);
        let u = self.units.get_mut(&unit).expect("a pending job's unit");
        u.parts[part] = Some(sorted);
        if u.parts.iter().any(Option::is_none) {
            return Ok(());
        }
        let u = self.units.remove(&unit).expect("present");
        let mut all: Vec<Outcome> = Vec::new();
        for p in u.parts.into_iter().flatten() {
            let n = all.len() as u64;
            all.extend(p.into_iter().map(|o| Outcome {
                index: o.index + n,
                ..o
            }));
        }
        let score = Score::from_outcomes(&all, all.len() as u64).expect("contiguous");
        let pooled = Pooled {
            score,
            outcomes: all,
        };
        self.finish(u.role, u.fuzzy, pooled);
        Ok(())
    }

    fn finish(&mut self, role: Role, fuzzy: Subject, pooled: Pooled) {
        match role {
            Role::Reference(which) => {
                self.references.insert(which, pooled);
                if self.pending.is_empty() {
                    let sign = &self.references["sign"].score;
                    let margin = (self.options.margin * self.options.episodes as f64).ceil();
                    self.objective = Some(Objective::new(
                        sign,
                        self.base.robot.omega_max,
                        self.base.steps(),
                        margin as u64,
                        self.options.z,
                        self.options.tolerance,
                    ));
                    self.phase = if self.stopped {
                        Phase::Validation
                    } else {
                        Phase::Search
                    };
                }
            }
            Role::Candidate(x) => {
                let objective = self.objective.expect("set after the references");
                let training = objective.terms(&pooled.score, self.training_pairs(&pooled));
                self.search.tell(&x, training.objective);
                let k = self.candidates.len();
                self.seen.insert(controller_key(&fuzzy), k);
                self.candidates.push(Candidate {
                    evaluation: k as u64,
                    training,
                    fuzzy,
                });
                self.outcomes.push(pooled);
                // Strictly better only, so ties keep the earlier candidate
                // (and the start wins every tie with it).
                let better = match self.best {
                    None => true,
                    Some(b) => {
                        objective.compare(&training, &self.candidates[b].training) == Ordering::Less
                    }
                };
                if better {
                    self.best = Some(k);
                }
                let best = self.best.expect("set above");
                self.convergence
                    .push(self.candidates[best].training.objective);
            }
            Role::Finalist(k) => {
                self.selection.insert(k, pooled);
                self.choose();
            }
            Role::SelectionSign => {
                self.selection_sign = Some(pooled);
                self.choose();
            }
            Role::Validation(which) => {
                self.validation.insert(which, pooled);
                if self.pending.is_empty() {
                    self.phase = Phase::Done;
                }
            }
        }
    }

    /// Once the selection round is complete: scores every finalist on its
    /// training and selection episodes together, against `sign` on the same,
    /// and chooses the best.
    fn choose(&mut self) {
        if !self.pending.is_empty() {
            return;
        }
        let Some(sign_sel) = &self.selection_sign else {
            return;
        };
        let sign = self.references["sign"].then(sign_sel);
        let objective = Objective::new(
            &sign.score,
            self.base.robot.omega_max,
            self.base.steps(),
            (self.options.margin * 2.0 * self.options.episodes as f64).ceil() as u64,
            self.options.z,
            self.options.tolerance,
        );
        let reference = sign.collided();
        let current = self.current_training().expect("references are in");
        let mut finalists: Vec<Finalist> = self
            .selection
            .iter()
            .map(|(&k, sel)| {
                let (train, training) = match k {
                    Some(k) => (&self.outcomes[k], self.candidates[k].training),
                    None => (&self.references["start"], current),
                };
                let both = train.then(sel);
                Finalist {
                    evaluation: k.map(|k| k as u64),
                    training,
                    pooled: objective.terms(&both.score, Pairs::of(&both.collided(), &reference)),
                }
            })
            .collect();
        // Ties go to the scenario's controller, then to the earlier candidate.
        finalists.sort_by(|a, b| {
            objective
                .compare(&a.pooled, &b.pooled)
                .then(a.evaluation.cmp(&b.evaluation))
        });
        self.chosen = finalists
            .first()
            .and_then(|f| f.evaluation)
            .map(|k| k as usize);
        self.selected = true;
        self.finalists = finalists;
        self.phase = Phase::Validation;
    }

    /// The report, once the tuner is [`Phase::Done`].
    pub fn report(&self) -> Option<Report> {
        if self.phase != Phase::Done {
            return None;
        }
        let objective = self.objective?;
        let improved = self.improved();
        let current = self.current_training()?;
        let best = match (improved, self.best_index()) {
            (true, Some(k)) => self.candidates[k].training,
            _ => current,
        };
        let t = |w: &str| {
            let p = &self.references[w];
            objective.terms(&p.score, self.training_pairs(p))
        };
        let training = Table {
            seed: self.options.seed,
            start: current,
            best,
            sign: t("sign"),
            saturation: t("saturation"),
        };
        // The validation table is scored against sign on the validation
        // episodes (same margin and bound), so its excess says whether the
        // tuned controller stayed as safe as sign on fields it never saw.
        let vsign = &self.validation["sign"];
        let vobjective = Objective::new(
            &vsign.score,
            self.base.robot.omega_max,
            self.base.steps(),
            objective.margin,
            objective.z,
            self.options.tolerance,
        );
        let vpairs = |w: &str| Pairs::of(&self.validation[w].collided(), &vsign.collided());
        let v = |w: &str| vobjective.terms(&self.validation[w].score, vpairs(w));
        let validation = Table {
            seed: validation_seed(self.options.seed),
            start: v("start"),
            best: v("best"),
            sign: v("sign"),
            saturation: v("saturation"),
        };
        let confidence = self.confidence();
        let evaluations = self.candidates.len();
        let message = if improved {
            format!(
                "tuned: training objective {} -> {} ({evaluations} evaluations); on the validation seed {}",
                current.objective, best.objective, confidence.summary
            )
        } else {
            format!(
                "no candidate beat the scenario's controller on the training episodes ({evaluations} evaluations); it is kept unchanged"
            )
        };
        Some(Report {
            scenario: self.base.name.clone(),
            options: self.options.clone(),
            evaluations: evaluations as u64,
            stopped: self.stopped,
            improved,
            message,
            objective,
            training,
            finalists: self.finalists.clone(),
            validation,
            confidence,
            best: self.best_controller(),
            convergence: self.convergence.clone(),
            front: self.front(),
        })
    }

    /// Intervals and paired comparisons on the validation episodes.
    fn confidence(&self) -> Confidence {
        let v = |w: &str| &self.validation[w];
        let rate = |w: &str| {
            let s = &v(w).score;
            stats::wilson95(s.collisions, s.episodes)
        };
        let tv = |w: &str| {
            let mut m = stats::MeanAcc::new();
            for o in &v(w).outcomes {
                m.push(o.omega_total_variation);
            }
            m.ci95()
        };
        let best = v("best").collided();
        let vs = |w: &str| paired(Pairs::of(&best, &v(w).collided()));
        let best_vs_sign = vs("sign");
        let best_vs_saturation = vs("saturation");
        let words = |p: &Paired, other: &str| {
            match p.verdict {
            "not distinguishable" => format!(
                "the tuned controller is not distinguishable from {other} in safety (collides alone in {}, {other} alone in {} episodes, p = {:.3})",
                p.worse, p.better, p.p_value
            ),
            "less safe" => format!(
                "the tuned controller collides more often than {other} (alone in {} episodes, {other} alone in {}, p = {:.3})",
                p.worse, p.better, p.p_value
            ),
            _ => format!(
                "the tuned controller collides less often than {other} (alone in {} episodes, {other} alone in {}, p = {:.3})",
                p.worse, p.better, p.p_value
            ),
        }
        };
        let summary = format!(
            "{}; {}",
            words(&best_vs_sign, "sign"),
            words(&best_vs_saturation, "saturation")
        );
        Confidence {
            collision_rate: Rows {
                start: rate("start"),
                best: rate("best"),
                sign: rate("sign"),
                saturation: rate("saturation"),
            },
            mean_omega_total_variation: Rows {
                start: tv("start"),
                best: tv("best"),
                sign: tv("sign"),
                saturation: tv("saturation"),
            },
            best_vs_sign,
            best_vs_saturation,
            summary,
        }
    }

    /// The non-dominated candidates: no other has a collision rate and a mean
    /// ω total variation both at most its own, one of them smaller. Equal
    /// points keep the earliest.
    fn front(&self) -> Vec<FrontPoint> {
        let pts: Vec<(f64, f64)> = self
            .candidates
            .iter()
            .map(|c| {
                (
                    c.training.score.collision_rate,
                    c.training.score.mean_omega_total_variation,
                )
            })
            .collect();
        let mut front: Vec<FrontPoint> = self
            .candidates
            .iter()
            .enumerate()
            .filter(|(k, _)| {
                let (a, b) = pts[*k];
                !pts.iter().enumerate().any(|(j, &(c, d))| {
                    (c <= a && d <= b && (c < a || d < b)) || (c == a && d == b && j < *k)
                })
            })
            .map(|(_, c)| FrontPoint {
                evaluation: c.evaluation,
                collision_rate: c.training.score.collision_rate,
                mean_omega_total_variation: c.training.score.mean_omega_total_variation,
                objective: c.training.objective,
                fuzzy: c.fuzzy.clone(),
            })
            .collect();
        front.sort_by(|a, b| {
            a.collision_rate
                .total_cmp(&b.collision_rate)
                .then(a.evaluation.cmp(&b.evaluation))
        });
        front
    }

    /// The base scenario with only the tuned controller replaced by the
    /// report's best (what `--out` writes), once done: the document's
    /// `fuzzy`, or a general controller's `fll`.
    pub fn tuned_scenario(&self) -> Option<Scenario> {
        let r = self.report()?;
        let mut s = self.base.clone();
        match (r.best, self.target) {
            (Subject::Paper(f), _) => s.fuzzy = f,
            (Subject::General(text), Some(i)) => {
                if let fuzzynav::ControllerEntry::Named(n) = &mut s.controllers[i] {
                    n.fll = Some(text);
                }
            }
            (Subject::General(_), None) => unreachable!("a general tuner has a target"),
        }
        Some(s)
    }
}

/// Which episodes a unit runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Suite {
    Training,
    Selection,
    Validation,
}

/// Runs a whole tune on this thread (tests, and a page without workers).
pub fn run(base: Scenario, options: TuneOptions) -> Result<(Report, Scenario), ScenarioError> {
    let mut t = Tuner::new(base, options)?;
    loop {
        let jobs = t.ask();
        if jobs.is_empty() {
            break;
        }
        for job in jobs {
            let outcomes = evaluate(&job, 0, job.config.episodes)?;
            t.tell(job.id, &outcomes)?;
        }
    }
    let report = t.report().expect("done");
    let scenario = t.tuned_scenario().expect("done");
    Ok((report, scenario))
}
