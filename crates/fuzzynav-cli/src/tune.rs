//! `fuzzynav tune` (spec §9): drives the pure `fuzzynav-tune` ask/tell loop,
//! evaluating each round's jobs episode by episode on a rayon pool.
//!
//! Every flag's value is parsed here rather than by clap, so a bad value is
//! one line `error: --flag …` with exit status 1, like every other bad input.
//! The thread count cannot change a byte of the output: each round's
//! (job, episode) pairs are collected in index order and each job's outcomes
//! are reduced in index order by the tuner.

use crate::{load, stdout_error, Fail, Result, MAX_THREADS};
use fuzzynav::{ControllerEntry, ControllerKind};
use fuzzynav_tune::{
    evaluate, validation_seed, Fields, Job, Outcome, ParamKind, Phase, Start, TuneOptions, Tuner,
    MAX_BUDGET, MAX_EPISODES, MAX_FINALISTS,
};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

/// The raw flags of `tune`, validated by [`tune`] so that every bad value
/// is one line naming its flag.
#[derive(clap::Args, Debug)]
pub struct TuneArgs {
    /// A scenario JSON file, or a preset name if no such file exists.
    pub scenario: String,
    /// Training seed (a whole number); validation uses seed + 1000000.
    #[arg(long, allow_hyphen_values = true)]
    pub seed: String,
    /// Training episodes per candidate, split across the training
    /// generators (and validation episodes), 1 to 10000 (default 600).
    #[arg(long, allow_hyphen_values = true)]
    pub episodes: Option<String>,
    /// Candidate evaluations of the search, 1 to 10000 (default 150).
    #[arg(long, allow_hyphen_values = true)]
    pub budget: Option<String>,
    /// Worker threads (default: one per CPU).
    #[arg(long, allow_hyphen_values = true)]
    pub threads: Option<String>,
    /// all (default), consequents, centers or widths.
    #[arg(long, allow_hyphen_values = true)]
    pub params: Option<String>,
    /// Keep ω odd in e (the left half of the sets mirrors the right); the
    /// default whenever the search's start is mirrored.
    #[arg(long, conflicts_with = "asymmetric")]
    pub symmetric: bool,
    /// Let the two halves of the controller differ.
    #[arg(long)]
    pub asymmetric: bool,
    /// Safety margin, a share of the episodes (0 to 0.5, default 0): a
    /// candidate must collide in that many fewer training episodes than
    /// sign to count as safe.
    #[arg(long, allow_hyphen_values = true)]
    pub margin: Option<String>,
    /// Quantile of the upper confidence bound on the collision excess over
    /// sign, 0 to 5 (default 1; 0: the point estimate).
    #[arg(long, allow_hyphen_values = true)]
    pub z: Option<String>,
    /// Share of sign's training collisions a candidate may exceed them by
    /// and still count as safe, 0 to 0.5 (default 0).
    #[arg(long, allow_hyphen_values = true)]
    pub tolerance: Option<String>,
    /// Training fields: mixed (default: the batch's and wider ranges) or batch.
    #[arg(long, allow_hyphen_values = true)]
    pub fields: Option<String>,
    /// Where the search starts: saturation (default: fitted to the
    /// saturation law) or current (the scenario's controller).
    #[arg(long, allow_hyphen_values = true)]
    pub start: Option<String>,
    /// Candidates re-run on fresh episodes before the best is chosen, 0 to
    /// 50 (default 6).
    #[arg(long, allow_hyphen_values = true)]
    pub finalists: Option<String>,
    /// The fuzzy controller to tune, by name (default: the first fuzzy
    /// one that is not a general `fll` one; with none in the list, the
    /// document's top-level `fuzzy`). A general controller (spec §16) is
    /// tuned in every term parameter and rule weight, from itself.
    #[arg(long, value_name = "NAME", allow_hyphen_values = true)]
    pub controller: Option<String>,
    /// Write the scenario with only the tuned controller's `fuzzy` replaced
    /// by the best found (the top-level `fuzzy` for a string entry, the
    /// object's own for an object).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// The name of the scenario written to --out (default: the scenario's
    /// name followed by -tuned).
    #[arg(long, allow_hyphen_values = true)]
    pub name: Option<String>,
}

/// A whole number flag within `lo..=hi`.
fn whole(flag: &str, v: &str, lo: u64, hi: u64) -> Result<u64> {
    match v.trim().parse::<u64>() {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => Err(Fail::Input(format!(
            "{flag} must be a whole number between {lo} and {hi}, got {v}"
        ))),
    }
}

/// Maps a tuner option error to the flag it came from.
fn option_error(e: fuzzynav::ScenarioError) -> Fail {
    match e.path.as_str() {
        "episodes" | "budget" | "params" | "symmetric" | "seed" | "margin" | "z" | "tolerance"
        | "fields" | "start" | "finalists" => Fail::Input(format!("--{} {}", e.path, e.message)),
        _ => Fail::Input(e.to_string()),
    }
}

/// Progress on stderr: a bar on a terminal, a plain line per tenth otherwise.
struct Progress {
    bar: Option<ProgressBar>,
    budget: u64,
    last_tenth: u64,
}

impl Progress {
    fn new(budget: u64) -> Progress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = ProgressBar::new(budget);
            b.set_style(
                ProgressStyle::with_template(
                    "tune {bar:30} {pos}/{len} evaluations, best {msg} [{elapsed_precise}]",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            b
        });
        Progress {
            bar,
            budget,
            last_tenth: 0,
        }
    }

    fn update(&mut self, t: &Tuner) {
        let p = t.progress();
        let best = p
            .best_objective
            .map_or_else(|| "-".to_string(), |b| format!("{b:.3}"));
        match &self.bar {
            Some(b) => {
                b.set_position(p.evaluations);
                b.set_message(best);
            }
            None => {
                let tenth = p.evaluations * 10 / self.budget.max(1);
                if tenth > self.last_tenth || (p.evaluations == 1 && self.last_tenth == 0) {
                    self.last_tenth = tenth.max(self.last_tenth);
                    eprintln!(
                        "tune: {}/{} evaluations, best objective {best}",
                        p.evaluations, self.budget
                    );
                }
            }
        }
    }

    fn say(&self, line: &str) {
        match &self.bar {
            Some(b) => b.println(line),
            None => eprintln!("{line}"),
        }
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

/// Evaluates one round's jobs: every (job, episode) pair on the current rayon
/// pool, collected in order, then grouped back per job.
fn evaluate_round(jobs: &[Job]) -> std::result::Result<Vec<Vec<Outcome>>, fuzzynav::ScenarioError> {
    let pairs: Vec<(usize, u64)> = jobs
        .iter()
        .enumerate()
        .flat_map(|(k, j)| (0..j.config.episodes).map(move |i| (k, i)))
        .collect();
    let flat: Vec<Outcome> = pairs
        .into_par_iter()
        .map(|(k, i)| evaluate(&jobs[k], i, i + 1).map(|mut v| v.remove(0)))
        .collect::<std::result::Result<_, _>>()?;
    let mut grouped: Vec<Vec<Outcome>> = jobs.iter().map(|_| Vec::new()).collect();
    let mut it = flat.into_iter();
    for (k, j) in jobs.iter().enumerate() {
        grouped[k].extend(it.by_ref().take(j.config.episodes as usize));
    }
    Ok(grouped)
}

pub fn tune(out: &mut impl Write, a: TuneArgs) -> Result<()> {
    // Flags first, in the order of the usage line, each named in its error.
    let seed = whole(
        "--seed",
        &a.seed,
        0,
        u64::MAX - fuzzynav_tune::VALIDATION_OFFSET,
    )?;
    let episodes = match &a.episodes {
        Some(e) => whole("--episodes", e, 1, MAX_EPISODES)?,
        None => fuzzynav_tune::DEFAULT_EPISODES,
    };
    let budget = match &a.budget {
        Some(b) => whole("--budget", b, 1, MAX_BUDGET)?,
        None => fuzzynav_tune::DEFAULT_BUDGET,
    };
    let threads = match &a.threads {
        Some(t) => Some(whole("--threads", t, 1, MAX_THREADS as u64)? as usize),
        None => None,
    };
    let params = match &a.params {
        Some(p) => ParamKind::parse(p.trim()).ok_or_else(|| {
            Fail::Input(format!(
                "--params must be one of consequents, centers, widths, all, got {p}"
            ))
        })?,
        None => TuneOptions::default().params,
    };
    let margin = match &a.margin {
        Some(m) => match m.trim().parse::<f64>() {
            Ok(v) if v.is_finite() && (0.0..=0.5).contains(&v) => v,
            _ => {
                return Err(Fail::Input(format!(
                    "--margin must be a number between 0 and 0.5, got {m}"
                )))
            }
        },
        None => fuzzynav_tune::DEFAULT_MARGIN,
    };
    let z = match &a.z {
        Some(m) => match m.trim().parse::<f64>() {
            Ok(v) if v.is_finite() && (0.0..=5.0).contains(&v) => v,
            _ => {
                return Err(Fail::Input(format!(
                    "--z must be a number between 0 and 5, got {m}"
                )))
            }
        },
        None => fuzzynav_tune::DEFAULT_Z,
    };
    let tolerance = match &a.tolerance {
        Some(m) => match m.trim().parse::<f64>() {
            Ok(v) if v.is_finite() && (0.0..=0.5).contains(&v) => v,
            _ => {
                return Err(Fail::Input(format!(
                    "--tolerance must be a number between 0 and 0.5, got {m}"
                )))
            }
        },
        None => fuzzynav_tune::DEFAULT_TOLERANCE,
    };
    let fields = match &a.fields {
        Some(f) => Fields::parse(f.trim())
            .ok_or_else(|| Fail::Input(format!("--fields must be one of batch, mixed, got {f}")))?,
        None => TuneOptions::default().fields,
    };
    let start = match &a.start {
        Some(f) => Start::parse(f.trim()).ok_or_else(|| {
            Fail::Input(format!(
                "--start must be one of saturation, current, got {f}"
            ))
        })?,
        None => TuneOptions::default().start,
    };
    let start_given = a.start.is_some();
    let finalists = match &a.finalists {
        Some(f) => whole("--finalists", f, 0, MAX_FINALISTS)?,
        None => fuzzynav_tune::DEFAULT_FINALISTS,
    };
    if let Some(path) = &a.out {
        check_out(path)?;
    }
    let doc = load(&a.scenario)?;
    let tuned_name = tuned_name(&doc, a.name.as_deref())?;
    let scenario_sha256 = crate::provenance::scenario_sha256(&doc);
    let target = tuned_controller(&doc, a.controller.as_deref())?;
    // A general controller (spec §16) is tuned as it is written: it starts
    // from itself unless --start says otherwise (which the tuner refuses).
    let general = target.filter(|&i| doc.controllers[i].own_fll().is_some());
    let start = if general.is_some() && !start_given {
        Start::Current
    } else {
        start
    };
    // The tuner works on a document's top-level `fuzzy`: it gets the
    // document with that replaced by the chosen controller's (the same
    // document, byte for byte, when the controller is a string entry).
    let mut base = doc.clone();
    if let Some(i) = target {
        base.fuzzy = doc.fuzzy_at(i).clone();
    }
    let options = TuneOptions {
        seed,
        episodes,
        budget,
        params,
        symmetric: match (a.symmetric, a.asymmetric) {
            (true, _) => Some(true),
            (_, true) => Some(false),
            _ => None,
        },
        margin,
        z,
        tolerance,
        fields,
        start,
        finalists,
    };
    let mut tuner = match general {
        Some(i) => Tuner::for_general(doc.clone(), i, options),
        None => Tuner::new(base, options),
    }
    .map_err(option_error)?;

    // A signal (SIGINT, SIGTERM) stops the search; the best so far is still
    // validated and written, and the exit status says which signal it was.
    crate::signals::listen();

    let pool = match threads {
        Some(t) => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .map_err(|e| format!("cannot start {t} worker threads: {e}"))?,
        ),
        None => None,
    };
    let mut progress = Progress::new(budget);
    let mut announced_stop = false;
    let mut announced_validation = false;
    loop {
        if crate::signals::stopping() && !announced_stop {
            announced_stop = true;
            tuner.stop();
            progress.say("tune: interrupted, validating the best controller so far");
        }
        if tuner.phase() == Phase::Validation && !announced_validation {
            announced_validation = true;
            progress.say(&format!(
                "tune: validating on seed {}",
                validation_seed(seed)
            ));
        }
        let jobs = tuner.ask();
        if jobs.is_empty() {
            break;
        }
        let results = match &pool {
            Some(p) => p.install(|| evaluate_round(&jobs)),
            None => evaluate_round(&jobs),
        }
        .map_err(|e| Fail::Input(e.to_string()))?;
        for (job, outcomes) in jobs.iter().zip(results) {
            tuner
                .tell(job.id, &outcomes)
                .map_err(|e| Fail::Input(e.to_string()))?;
        }
        progress.update(&tuner);
    }
    progress.finish();
    crate::signals::writing();
    let report = tuner
        .report()
        .ok_or_else(|| Fail::Input("the tuner did not finish".into()))?;
    eprintln!("tune: {}", report.message);
    if let Some(path) = &a.out {
        let tuned = tuner
            .tuned_scenario()
            .ok_or_else(|| Fail::Input("the tuner did not finish".into()))?;
        let mut s = doc.clone();
        match (general, target.map(|i| &mut s.controllers[i])) {
            (Some(i), Some(entry)) => *entry = tuned.controllers[i].clone(),
            (_, Some(ControllerEntry::Named(n))) => n.fuzzy = Some(tuned.fuzzy),
            _ => s.fuzzy = tuned.fuzzy,
        }
        s.name = tuned_name;
        let shown = path.display();
        std::fs::write(path, format!("{}\n", s.to_json_pretty()))
            .map_err(|e| format!("cannot write {shown}: {e}"))?;
    }
    // Where names are chosen (spec §12), the report says which controller
    // it tuned; otherwise it keeps its bytes.
    let body = TuneOutput {
        controller: target
            .filter(|_| doc.shows_kinds())
            .map(|i| doc.controllers[i].name()),
        report: &report,
    };
    let stamped = crate::provenance::Stamped {
        fuzzynav: crate::provenance::this_build(),
        scenario_sha256,
        body: &body,
    };
    let json = serde_json::to_string_pretty(&stamped)
        .map_err(|e| format!("cannot serialize the report: {e}"))?;
    writeln!(out, "{json}").map_err(stdout_error)
}

/// The report, with the name of the controller tuned where the document
/// names its controllers.
#[derive(serde::Serialize)]
struct TuneOutput<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    controller: Option<&'a str>,
    #[serde(flatten)]
    report: &'a fuzzynav_tune::Report,
}

/// The index of the controller `--controller` names (it must be a fuzzy
/// one), or of the first fuzzy controller; `None` when the flag is absent
/// and no controller is fuzzy (the top-level `fuzzy` is tuned, as before
/// controllers had names).
fn tuned_controller(doc: &fuzzynav::Scenario, name: Option<&str>) -> Result<Option<usize>> {
    let Some(name) = name else {
        return Ok(doc
            .controllers
            .iter()
            .position(|e| e.kind() == ControllerKind::Fuzzy && e.own_fll().is_none()));
    };
    crate::fuzzy_controller_named(doc, name).map(Some)
}

/// The name of the scenario `--out` writes: `--name`, checked as the
/// scenario validator checks a name, or `<name>-tuned`, shortened to the
/// longest name a document may have.
fn tuned_name(base: &fuzzynav::Scenario, name: Option<&str>) -> Result<String> {
    let name = match name {
        Some(n) => n.to_string(),
        None => {
            let keep = fuzzynav::scenario::limits::MAX_NAME_CHARS - "-tuned".len();
            let stem: String = base.name.chars().take(keep).collect();
            format!("{stem}-tuned")
        }
    };
    let mut s = base.clone();
    s.name.clone_from(&name);
    match s.validate() {
        Err(e) if e.path == "name" => Err(Fail::Input(format!("--name {}", e.message))),
        _ => Ok(name),
    }
}

/// `--out` must name a file in an existing directory, checked before the
/// tune so a typo does not cost a minute of work.
fn check_out(path: &Path) -> Result<()> {
    let shown = path.display();
    if path.is_dir() {
        return Err(Fail::Input(format!("--out {shown} is a directory")));
    }
    let parent = path.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(dir) = parent {
        if !dir.is_dir() {
            return Err(Fail::Input(format!(
                "--out {shown}: directory {} does not exist",
                dir.display()
            )));
        }
    }
    Ok(())
}
