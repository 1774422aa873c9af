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
//! A job is one controller on one seed's episodes; [`evaluate`] runs any
//! range of them and the tuner reduces the concatenated outcomes in index
//! order, so the result does not depend on how the episodes were split.
//!
//! The phases: `sign` and `saturation` on the training seed (the objective's
//! safety reference); then the search, whose first candidate is the start
//! controller, one evaluation per candidate until the budget is spent or
//! [`Tuner::stop`] is called; then the start, the best, `sign` and
//! `saturation` on the validation seed ([`validation_seed`]).

pub mod eval;
pub mod objective;
pub mod params;
pub mod search;

pub use eval::{evaluate, Job, Outcome, Score};
pub use objective::{Objective, Terms};
pub use params::{ParamKind, Space};

use fuzzynav::batch::BatchConfig;
use fuzzynav::{ControllerKind, FuzzyController, Scenario, ScenarioError};
use search::Search;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Most training episodes per candidate.
pub const MAX_EPISODES: u64 = 10_000;
/// Most candidate evaluations.
pub const MAX_BUDGET: u64 = 10_000;
/// Candidate evaluations when none is given: measured to finish well within
/// a minute on 2 loaded cores for 200 episodes of `paper-static`
/// (docs/tuner.md).
pub const DEFAULT_BUDGET: u64 = 300;
/// Training episodes when none is given.
pub const DEFAULT_EPISODES: u64 = 200;
/// The validation seed is the training seed plus this (wrapping).
pub const VALIDATION_OFFSET: u64 = 1_000_000;

/// The seed of the validation episodes for training seed `seed`: `seed +
/// 1 000 000` (wrapping), so a user who trains on small seeds 1, 2, 3… never
/// validates on another run's training set, and the seed stays within a JS
/// number's exact range when `seed` is.
pub fn validation_seed(seed: u64) -> u64 {
    seed.wrapping_add(VALIDATION_OFFSET)
}

/// What to tune and how long. Every field may be omitted (defaults below);
/// unknown fields are errors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TuneOptions {
    /// Training seed (default 1); validation uses [`validation_seed`].
    pub seed: u64,
    /// Training (and validation) episodes, 1 to [`MAX_EPISODES`] (default 200).
    pub episodes: u64,
    /// Candidate evaluations, 1 to [`MAX_BUDGET`] (default [`DEFAULT_BUDGET`]).
    pub budget: u64,
    /// Which parameters to search (default consequents).
    pub params: ParamKind,
    /// Keep ω odd in e (default false).
    pub symmetric: bool,
    /// Safety margin, a share of the episodes in [0, 0.5] (default
    /// [`DEFAULT_MARGIN`]): a candidate counts as safe only if it collides in
    /// at least `⌈margin · episodes⌉` fewer training episodes than `sign`
    /// ([`Objective`]). Selecting the best of hundreds of candidates on one
    /// set of fields favours those that were lucky there; the margin keeps
    /// that luck from being paid for with collisions on new fields.
    pub margin: f64,
}

/// The default safety margin: 1 % of the episodes (2 of 200).
pub const DEFAULT_MARGIN: f64 = 0.01;

impl Default for TuneOptions {
    fn default() -> Self {
        TuneOptions {
            seed: 1,
            episodes: DEFAULT_EPISODES,
            budget: DEFAULT_BUDGET,
            params: ParamKind::Consequents,
            symmetric: false,
            margin: DEFAULT_MARGIN,
        }
    }
}

impl TuneOptions {
    /// Checks the bounds; the error's path is the field (`episodes`, `budget`).
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let fail = |path: &str, max: u64, v: u64| {
            Err(ScenarioError {
                path: path.into(),
                message: format!("must be between 1 and {max}, got {v}"),
            })
        };
        if !(1..=MAX_EPISODES).contains(&self.episodes) {
            return fail("episodes", MAX_EPISODES, self.episodes);
        }
        if !(1..=MAX_BUDGET).contains(&self.budget) {
            return fail("budget", MAX_BUDGET, self.budget);
        }
        if !(self.margin.is_finite() && (0.0..=0.5).contains(&self.margin)) {
            return Err(ScenarioError {
                path: "margin".into(),
                message: format!("must be between 0 and 0.5, got {}", self.margin),
            });
        }
        Ok(())
    }
}

/// Where the tuner is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Phase {
    /// Evaluating `sign` and `saturation` on the training seed.
    References,
    /// Evaluating candidates.
    Search,
    /// Evaluating the start, the best and the references on the validation seed.
    Validation,
    /// Finished: [`Tuner::report`] is ready.
    Done,
}

/// One evaluated candidate (the page's scatter and convergence plot).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Candidate {
    /// 0-based evaluation number; 0 is the start controller.
    pub evaluation: u64,
    /// Its objective and terms on the training episodes.
    pub training: Terms,
    /// The controller.
    pub fuzzy: FuzzyController,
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

/// The four controllers of the report on one seed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table {
    /// Seed of these episodes.
    pub seed: u64,
    /// The start controller.
    pub start: Terms,
    /// The tuned controller (the start when nothing better was found).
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
    pub fuzzy: FuzzyController,
}

/// The tuner's report: what `fuzzynav tune` prints and `playground.tune`
/// resolves to.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Report {
    /// The base scenario's name.
    pub scenario: String,
    /// The options, with defaults filled in.
    pub options: TuneOptions,
    /// Candidates evaluated (fewer than the budget if stopped).
    pub evaluations: u64,
    /// Whether the search was stopped before its budget was spent.
    pub stopped: bool,
    /// Whether the best beats the start on the training objective.
    pub improved: bool,
    /// One sentence saying what the tune found.
    pub message: String,
    /// The training objective: its safety reference (sign on the training
    /// episodes), margin and weight. The validation table uses the same
    /// margin and weight with sign on the validation episodes as reference.
    pub objective: Objective,
    /// The four controllers on the training episodes.
    pub training: Table,
    /// The four controllers on the validation episodes.
    pub validation: Table,
    /// The tuned controller (the start, unchanged, when nothing was better).
    pub best: FuzzyController,
    /// Best training objective after each evaluation (the convergence curve).
    pub convergence: Vec<f64>,
    /// The non-dominated candidates (training collision rate vs mean ω total
    /// variation), by ascending collision rate.
    pub front: Vec<FrontPoint>,
}

/// What a pending job is for.
#[derive(Clone, Debug)]
enum Role {
    Reference(ControllerKind),
    Candidate(Vec<f64>),
    Validation(&'static str),
}

/// The ask/tell tuner. See the crate documentation for the loop.
pub struct Tuner {
    base: Scenario,
    options: TuneOptions,
    space: Space,
    search: Search,
    phase: Phase,
    next_id: u64,
    pending: BTreeMap<u64, (Job, Role)>,
    references: BTreeMap<ControllerKind, Score>,
    objective: Option<Objective>,
    candidates: Vec<Candidate>,
    /// Controllers already evaluated, by the bits of their numbers, so a
    /// repaired point equal to an earlier one costs nothing.
    seen: BTreeMap<Vec<u64>, usize>,
    convergence: Vec<f64>,
    best: Option<usize>,
    stopped: bool,
    validation: BTreeMap<&'static str, Score>,
}

fn controller_key(f: &FuzzyController) -> Vec<u64> {
    let mut k: Vec<u64> = f.consequents.iter().map(|v| v.to_bits()).collect();
    for s in &f.sets {
        k.push(params::center_of(s).to_bits());
        k.push(params::width_of(s).unwrap_or(0.0).to_bits());
    }
    k
}

impl Tuner {
    /// A tuner for `base`'s fuzzy controller. Errors name the option
    /// (`episodes`, `budget`, `params`, `symmetric`) or the scenario's field.
    pub fn new(base: Scenario, options: TuneOptions) -> Result<Tuner, ScenarioError> {
        options.validate()?;
        base.validate()?;
        let space = Space::new(
            &base.fuzzy,
            base.robot.omega_max,
            options.params,
            options.symmetric,
        )?;
        let search = Search::new(space.dim());
        Ok(Tuner {
            base,
            options,
            space,
            search,
            phase: Phase::References,
            next_id: 0,
            pending: BTreeMap::new(),
            references: BTreeMap::new(),
            objective: None,
            candidates: Vec::new(),
            seen: BTreeMap::new(),
            convergence: Vec::new(),
            best: None,
            stopped: false,
            validation: BTreeMap::new(),
        })
    }

    /// The options, with defaults filled in.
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

    fn job(&mut self, role: Role, kind: ControllerKind, fuzzy: FuzzyController, seed: u64) -> Job {
        let id = self.next_id;
        self.next_id += 1;
        let mut scenario = self.base.clone();
        scenario.fuzzy = fuzzy;
        scenario.controllers = vec![kind];
        let job = Job {
            id,
            role: match &role {
                Role::Reference(k) => k.name().to_string(),
                Role::Candidate(_) => "candidate".to_string(),
                Role::Validation(w) => (*w).to_string(),
            },
            scenario,
            config: BatchConfig {
                seed,
                episodes: self.options.episodes,
                controllers: vec![kind],
                ..BatchConfig::default()
            },
        };
        self.pending.insert(id, (job.clone(), role));
        job
    }

    /// The jobs to evaluate now; empty when the tuner is done. Until every
    /// job returned has been told, it returns the jobs still untold.
    pub fn ask(&mut self) -> Vec<Job> {
        if !self.pending.is_empty() {
            return self.pending.values().map(|(j, _)| j.clone()).collect();
        }
        match self.phase {
            Phase::References => {
                let start = self.base.fuzzy.clone();
                let seed = self.options.seed;
                vec![
                    self.job(
                        Role::Reference(ControllerKind::Sign),
                        ControllerKind::Sign,
                        start.clone(),
                        seed,
                    ),
                    self.job(
                        Role::Reference(ControllerKind::Saturation),
                        ControllerKind::Saturation,
                        start,
                        seed,
                    ),
                ]
            }
            Phase::Search => {
                let jobs = self.search_jobs();
                if jobs.is_empty() {
                    self.phase = Phase::Validation;
                    self.ask()
                } else {
                    jobs
                }
            }
            Phase::Validation => {
                let seed = validation_seed(self.options.seed);
                let start = self.base.fuzzy.clone();
                let best = self.best_controller();
                vec![
                    self.job(
                        Role::Validation("start"),
                        ControllerKind::Fuzzy,
                        start.clone(),
                        seed,
                    ),
                    self.job(Role::Validation("best"), ControllerKind::Fuzzy, best, seed),
                    self.job(
                        Role::Validation("sign"),
                        ControllerKind::Sign,
                        start.clone(),
                        seed,
                    ),
                    self.job(
                        Role::Validation("saturation"),
                        ControllerKind::Saturation,
                        start,
                        seed,
                    ),
                ]
            }
            Phase::Done => Vec::new(),
        }
    }

    /// The next candidates of the search, within the budget. Points that
    /// repair to a controller already evaluated are told its score at once.
    fn search_jobs(&mut self) -> Vec<Job> {
        let objective = self.objective.expect("set after the references");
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
            for x in self.search.ask() {
                let fuzzy =
                    if self.candidates.is_empty() && jobs.is_empty() && x.iter().all(|v| *v == 0.0)
                    {
                        self.space.start().clone()
                    } else {
                        self.space.decode(&x)
                    };
                if let Some(&k) = self.seen.get(&controller_key(&fuzzy)) {
                    let t = objective.terms(&self.candidates[k].training.score);
                    self.search.tell(&x, t.objective);
                    continue;
                }
                if (jobs.len() as u64) < left {
                    jobs.push(self.job(
                        Role::Candidate(x),
                        ControllerKind::Fuzzy,
                        fuzzy,
                        self.options.seed,
                    ));
                }
            }
            if !jobs.is_empty() {
                return jobs;
            }
        }
        Vec::new()
    }

    fn best_controller(&self) -> FuzzyController {
        match self.best {
            Some(k) => self.candidates[k].fuzzy.clone(),
            None => self.base.fuzzy.clone(),
        }
    }

    /// Whether the best candidate beats the start (candidate 0).
    fn improved(&self) -> bool {
        match (self.best, self.objective) {
            (Some(k), Some(o)) if k > 0 => {
                o.compare(
                    &self.candidates[k].training.score,
                    &self.candidates[0].training.score,
                ) == std::cmp::Ordering::Less
            }
            _ => false,
        }
    }

    /// Stops the search (Ctrl-C, the page's cancel): jobs already asked may
    /// still be told; the next [`Self::ask`] goes on to validation with the
    /// best so far.
    pub fn stop(&mut self) {
        if self.phase == Phase::References || self.phase == Phase::Search {
            self.stopped = true;
            if self.phase == Phase::Search {
                // Candidates asked but not told are dropped: the report is
                // the same whichever of them had finished.
                self.pending
                    .retain(|_, (_, r)| !matches!(r, Role::Candidate(_)));
            }
        }
    }

    /// Records the outcomes of job `id`: the concatenation, in any order, of
    /// [`evaluate`]'s answers for ranges that together cover its episodes.
    pub fn tell(&mut self, id: u64, outcomes: &[Outcome]) -> Result<(), ScenarioError> {
        let Some((job, role)) = self.pending.remove(&id) else {
            return Err(ScenarioError {
                path: "id".into(),
                message: format!("{id} is not a job waiting for its outcomes"),
            });
        };
        let score = match Score::from_outcomes(outcomes, job.config.episodes) {
            Ok(s) => s,
            Err(message) => {
                self.pending.insert(id, (job, role));
                return Err(ScenarioError {
                    path: "outcomes".into(),
                    message,
                });
            }
        };
        match role {
            Role::Reference(kind) => {
                self.references.insert(kind, score);
                if self.pending.is_empty() {
                    let sign = self.references[&ControllerKind::Sign];
                    self.objective = Some(Objective::new(
                        &sign,
                        self.base.robot.omega_max,
                        self.base.steps(),
                        (self.options.margin * self.options.episodes as f64).ceil() as u64,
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
                let training = objective.terms(&score);
                self.search.tell(&x, training.objective);
                let k = self.candidates.len();
                self.seen.insert(controller_key(&job.scenario.fuzzy), k);
                self.candidates.push(Candidate {
                    evaluation: k as u64,
                    training,
                    fuzzy: job.scenario.fuzzy,
                });
                // Strictly better only, so ties keep the earlier candidate
                // (and the start wins every tie with it).
                let better = match self.best {
                    None => true,
                    Some(b) => {
                        objective.compare(&score, &self.candidates[b].training.score)
                            == std::cmp::Ordering::Less
                    }
                };
                if better {
                    self.best = Some(k);
                }
                let best = self.best.expect("set above");
                self.convergence
                    .push(self.candidates[best].training.objective);
            }
            Role::Validation(which) => {
                self.validation.insert(which, score);
                if self.pending.is_empty() {
                    self.phase = Phase::Done;
                }
            }
        }
        Ok(())
    }

    /// The report, once the tuner is [`Phase::Done`].
    pub fn report(&self) -> Option<Report> {
        if self.phase != Phase::Done {
            return None;
        }
        let objective = self.objective?;
        let improved = self.improved();
        let best_index = if improved { self.best } else { Some(0) };
        let start = &self.candidates.first()?.training;
        let best = &self.candidates[best_index?].training;
        let t = |s: &Score| objective.terms(s);
        let training = Table {
            seed: self.options.seed,
            start: *start,
            best: *best,
            sign: t(&self.references[&ControllerKind::Sign]),
            saturation: t(&self.references[&ControllerKind::Saturation]),
        };
        // The validation table is scored against sign on the validation
        // episodes (same margin and weight), so its excess says whether the
        // tuned controller stayed as safe as sign on fields it never saw.
        let vsign = &self.validation["sign"];
        let vobjective = Objective::new(
            vsign,
            self.base.robot.omega_max,
            self.base.steps(),
            objective.margin,
        );
        let v = |w: &str| vobjective.terms(&self.validation[w]);
        let validation = Table {
            seed: validation_seed(self.options.seed),
            start: v("start"),
            best: if improved { v("best") } else { v("start") },
            sign: v("sign"),
            saturation: v("saturation"),
        };
        let message = if improved {
            format!(
                "tuned: training objective {} -> {} ({} evaluations)",
                start.objective,
                best.objective,
                self.candidates.len()
            )
        } else {
            format!(
                "no candidate beat the start controller on the training episodes ({} evaluations); the start controller is kept unchanged",
                self.candidates.len()
            )
        };
        Some(Report {
            scenario: self.base.name.clone(),
            options: self.options.clone(),
            evaluations: self.candidates.len() as u64,
            stopped: self.stopped,
            improved,
            message,
            objective,
            training,
            validation,
            best: if improved {
                self.best_controller()
            } else {
                self.base.fuzzy.clone()
            },
            convergence: self.convergence.clone(),
            front: self.front(),
        })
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

    /// The base scenario with only `fuzzy` replaced by the report's best
    /// (what `--out` writes), once done.
    pub fn tuned_scenario(&self) -> Option<Scenario> {
        let r = self.report()?;
        let mut s = self.base.clone();
        s.fuzzy = r.best;
        Some(s)
    }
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
