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
mod options;
pub mod params;
mod report;
pub mod search;
mod subject;

pub use eval::{evaluate, Job, Outcome, Score};
pub use general::GeneralSpace;
pub use objective::{Objective, Pairs, Terms};
pub use options::*;
pub use params::{ParamKind, Space};
pub use report::*;
use subject::SearchSpace;
pub use subject::Subject;

use fuzzynav::batch::BatchConfig;
use fuzzynav::{ControllerKind, Scenario, ScenarioError};
use search::Search;
use serde::Serialize;
use std::cmp::Ordering;
use std::collections::BTreeMap;

/// Where the tuner is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
