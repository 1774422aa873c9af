//! `fuzzynav batch` (spec §9, §13): a seeded Monte Carlo over random fields
//! (or the user's own, `--fields`) on a base scenario, and what an experiment
//! needs around it: the per-episode CSV, the paired statistics, shards.
//!
//! The episodes run in chunks: each chunk on the rayon pool, collected in
//! index order, so the results (and every byte printed from them) do not
//! depend on the thread count. Between episodes the workers look for a stop
//! request (SIGINT, SIGTERM: `signals.rs`); what is done by then is the
//! longest run of episodes from the first, which is what gets summarised.

use crate::fields::{self, Fields};
use crate::progress::Progress;
use crate::provenance::{scenario_sha256, this_build, Provenance};
use crate::{
    load, read_document, signals, stdout_error, Fail, Result, DEFAULT_SCENARIO, MAX_THREADS,
};
use fuzzynav::batch::{run_episode, run_scene, BatchConfig, EpisodeResult, HistogramSpec, Summary};
use fuzzynav::controller::ControllerEntry;
use fuzzynav::{Scenario, ScenarioError};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Episodes handed to the pool at once. A stop request is seen between
/// episodes; what a chunk finished past the first episode it skipped is
/// dropped, so this bounds the work a stop can lose (about a second on two
/// cores in a release build), while waiting for each chunk's slowest episode
/// costs little.
const CHUNK: usize = 1024;

/// The flags of `batch`.
#[derive(clap::Args, Debug)]
pub struct BatchArgs {
    /// Master seed (default: the configuration's, 1).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Number of episodes (default: the configuration's, 100).
    #[arg(long)]
    pub episodes: Option<u64>,
    /// Worker threads (default: one per CPU).
    #[arg(long)]
    pub threads: Option<usize>,
    /// A batch configuration JSON file (fuzzynav::batch::BatchConfig);
    /// --seed and --episodes override its values, and its `controllers`, if
    /// it lists them, the scenario's.
    #[arg(long, value_name = "FILE.json")]
    pub config: Option<PathBuf>,
    /// The base scenario (file or preset name, default paper-static):
    /// its robot, planner, timing, controllers, fuzzy controller and
    /// saturation boundary run on random fields along its start → goal route.
    #[arg(long)]
    pub scenario: Option<String>,
    /// Also write one CSV row per episode and controller to this file.
    #[arg(long, value_name = "FILE.csv")]
    pub per_episode: Option<PathBuf>,
    /// Run the user's fields instead of random ones: one JSON object
    /// {"obstacles": [...]} (optionally "start", "goal") per line, laid onto
    /// the scenario; episode i is line i + 1.
    #[arg(long, value_name = "FILE.jsonl")]
    pub fields: Option<PathBuf>,
    /// Run only episodes i with i mod N = K - 1 and print a shard file for
    /// `fuzzynav merge` instead of the summary.
    #[arg(long, value_name = "K/N", allow_hyphen_values = true)]
    pub shard: Option<String>,
}

/// The name each controller has in every output (spec §12): a string
/// entry's kind, an object's own name.
pub(crate) fn controller_names(controllers: &[ControllerEntry]) -> Vec<String> {
    controllers.iter().map(|e| e.name().to_string()).collect()
}

/// Where the episodes come from.
pub(crate) enum Source {
    /// Seeded random fields along the base's route.
    Random(BatchConfig),
    /// The user's fields, one per episode.
    Fields(Fields),
}

/// A batch ready to run: the base scenario, where its episodes come from,
/// and the controllers that drive them.
pub(crate) struct Batch {
    /// The scenario whose robot, timing and controllers every episode runs.
    pub base: Scenario,
    /// Where the episodes come from.
    pub source: Source,
    /// The controllers, in document order.
    pub controllers: Vec<ControllerEntry>,
    /// What the outputs say about this batch.
    pub header: Header,
}

/// What a batch's output says about the batch itself, before its summary;
/// a shard carries it too, so `merge` refuses shards of different batches.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Header {
    /// The build that ran it.
    pub fuzzynav: Provenance,
    /// The base scenario as `fuzzynav show` prints it, hashed.
    pub scenario_sha256: String,
    /// The base scenario's name.
    pub scenario: String,
    /// The random fields' configuration, with its route-dependent defaults
    /// filled in (so the output and the scenario reproduce the batch).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub config: Option<BatchConfig>,
    /// The user's fields.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fields: Option<FieldsInfo>,
}

/// What the output says about a `--fields` file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FieldsInfo {
    /// The file as given.
    pub file: String,
    /// The file's SHA-256.
    pub sha256: String,
    /// Its fields, one episode each.
    pub episodes: u64,
    /// The controllers run (the scenario's).
    pub controllers: Vec<ControllerEntry>,
}

impl Batch {
    /// Random fields of `config` on `base`; its controllers run.
    pub fn random(base: Scenario, config: BatchConfig) -> Batch {
        let config = config.resolved(&base);
        let header = Header {
            fuzzynav: this_build(),
            scenario_sha256: scenario_sha256(&base),
            scenario: base.name.clone(),
            config: Some(config.clone()),
            fields: None,
        };
        Batch {
            controllers: config.controllers.clone(),
            source: Source::Random(config),
            header,
            base,
        }
    }

    /// The fields of `file` on `base`, run by `base`'s controllers.
    pub fn fields(base: Scenario, file: &Path, fields: Fields) -> Batch {
        let header = Header {
            fuzzynav: this_build(),
            scenario_sha256: scenario_sha256(&base),
            scenario: base.name.clone(),
            config: None,
            fields: Some(FieldsInfo {
                file: file.display().to_string(),
                sha256: fields.sha256.clone(),
                episodes: fields.fields.len() as u64,
                controllers: base.controllers.clone(),
            }),
        };
        Batch {
            controllers: base.controllers.clone(),
            source: Source::Fields(fields),
            header,
            base,
        }
    }

    /// Episodes in the whole batch.
    pub fn episodes(&self) -> u64 {
        match &self.source {
            Source::Random(c) => c.episodes,
            Source::Fields(f) => f.fields.len() as u64,
        }
    }

    /// Builds and runs episode `i`.
    pub fn run_one(&self, i: u64) -> std::result::Result<EpisodeResult, ScenarioError> {
        match &self.source {
            Source::Random(c) => run_episode(&self.base, c, i),
            Source::Fields(f) => {
                let mut s = f.fields[i as usize].onto(&self.base);
                s.controllers.clone_from(&self.controllers);
                run_scene(i, s)
            }
        }
    }

    /// The path-length bins of the summary.
    pub fn histogram(&self) -> HistogramSpec {
        HistogramSpec::for_route(&self.base)
    }
}

/// Runs the episodes `indices` on the current rayon pool, chunk by chunk,
/// and returns the results of the longest run of them from the first that
/// finished before a stop request, and whether that is all of them.
pub(crate) fn run_indices(
    batch: &Batch,
    indices: &[u64],
    progress: &Progress,
) -> Result<(Vec<EpisodeResult>, bool)> {
    let mut results = Vec::with_capacity(indices.len());
    for chunk in indices.chunks(CHUNK) {
        // An indexed parallel iterator collects in index order, and the
        // reduction is sequential, so nothing depends on the scheduling.
        let done: Vec<Option<std::result::Result<EpisodeResult, ScenarioError>>> = chunk
            .par_iter()
            .map(|&i| (!signals::stopping()).then(|| batch.run_one(i)))
            .collect();
        let before = results.len();
        let mut complete = true;
        for d in done {
            match d {
                Some(r) => results.push(r.map_err(|e| Fail::Input(e.to_string()))?),
                None => {
                    complete = false;
                    break;
                }
            }
        }
        progress.advance((results.len() - before) as u64);
        if !complete {
            return Ok((results, false));
        }
    }
    Ok((results, true))
}

/// Runs `work` on a pool of `threads` workers, or on rayon's global pool.
pub(crate) fn with_threads<T: Send>(
    threads: Option<usize>,
    work: impl FnOnce() -> Result<T> + Send,
) -> Result<T> {
    match threads {
        None => work(),
        Some(t) => {
            check_threads(t)?;
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .map_err(|e| format!("cannot start {t} worker threads: {e}"))?;
            pool.install(work)
        }
    }
}

fn check_threads(t: usize) -> Result<()> {
    if (1..=MAX_THREADS).contains(&t) {
        Ok(())
    } else {
        Err(Fail::Input(format!(
            "--threads must be between 1 and {MAX_THREADS}, got {t}"
        )))
    }
}

/// What `batch` (and `merge`) print. The thread count and the shards are
/// deliberately absent: they cannot change the result.
#[derive(Serialize)]
struct BatchOutput<'a> {
    #[serde(flatten)]
    header: &'a Header,
    /// Present, and true, only when a signal stopped the batch early.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    stopped: bool,
    summary: Summary,
}

/// Prints the output of a batch whose results (in index order) are `results`.
pub(crate) fn print_output(
    out: &mut impl Write,
    header: &Header,
    histogram: HistogramSpec,
    results: &[EpisodeResult],
    stopped: bool,
) -> Result<()> {
    let output = BatchOutput {
        header,
        stopped,
        summary: Summary::from_results(results, histogram),
    };
    let json = serde_json::to_string_pretty(&output)
        .map_err(|e| format!("cannot serialize the summary: {e}"))?;
    writeln!(out, "{json}").map_err(stdout_error)
}

/// Builds the batch the flags describe: the scenario, the fields or the
/// configuration file and the flags over it, validated.
fn batch_from_args(a: &BatchArgs) -> Result<Batch> {
    let base = load(a.scenario.as_deref().unwrap_or(DEFAULT_SCENARIO))?;
    if let Some(path) = &a.fields {
        // The file's lines are the episodes: nothing else may say which.
        for (flag, given) in [
            ("--seed", a.seed.is_some()),
            ("--episodes", a.episodes.is_some()),
            ("--config", a.config.is_some()),
        ] {
            if given {
                return Err(Fail::Input(format!(
                    "--fields cannot be combined with {flag}: the file's lines are the episodes"
                )));
            }
        }
        let fields = fields::read(path, &base)?;
        return Ok(Batch::fields(base, path, fields));
    }
    let (mut cfg, lists_controllers) = match &a.config {
        Some(path) => {
            let text = read_document(path)?;
            let cfg = BatchConfig::from_json(&text).map_err(|e| crate::document_error(path, e))?;
            let lists = config_lists_controllers(&text);
            if lists {
                // Its controllers run on the scenario: objects need a
                // version-3 one (spec §12), and the file is to blame.
                let mut probe = base.clone();
                probe.controllers.clone_from(&cfg.controllers);
                probe
                    .validate()
                    .map_err(|e| crate::document_error(path, e))?;
            }
            (cfg, lists)
        }
        None => (BatchConfig::default(), false),
    };
    // The scenario says which controllers run, as it does for `run`; a
    // configuration file that lists its own overrides it.
    if !lists_controllers {
        cfg.controllers = base.controllers.clone();
    }
    if let Some(s) = a.seed {
        cfg.seed = s;
    }
    if let Some(n) = a.episodes {
        cfg.episodes = n;
    }
    cfg.validate().map_err(|e| {
        // Name the flag when the bad value came from one.
        match e.path.as_str() {
            "episodes" if a.episodes.is_some() => Fail::Input(format!("--episodes {}", e.message)),
            _ => Fail::Input(e.to_string()),
        }
    })?;
    Ok(Batch::random(base, cfg))
}

pub fn batch(out: &mut impl Write, a: BatchArgs) -> Result<()> {
    let shard = match &a.shard {
        Some(text) => Some(crate::merge::ShardId::parse(text)?),
        None => None,
    };
    if let Some(path) = &a.per_episode {
        check_output_file("--per-episode", path)?;
    }
    if let Some(t) = a.threads {
        check_threads(t)?;
    }
    let batch = batch_from_args(&a)?;
    signals::listen();
    let indices: Vec<u64> = match shard {
        Some(id) => id.indices(batch.episodes()).collect(),
        None => (0..batch.episodes()).collect(),
    };
    let progress = Progress::new("batch", indices.len() as u64);
    let (results, complete) = with_threads(a.threads, || run_indices(&batch, &indices, &progress))?;
    progress.finish();
    signals::writing();
    if let Some(signal) = signals::stop_requested() {
        eprintln!(
            "batch: stopped by {} after {} of {} episodes; the output holds those",
            signals::name(signal),
            results.len(),
            indices.len()
        );
    }
    if let Some(path) = &a.per_episode {
        write_per_episode(path, &batch.controllers, &results)?;
    }
    match shard {
        Some(id) => crate::merge::print_shard(out, &batch, id, &results, !complete),
        None => print_output(out, &batch.header, batch.histogram(), &results, !complete),
    }
}

/// Whether a (valid) batch configuration document names its `controllers`:
/// the configuration's default list must not override the scenario's.
fn config_lists_controllers(text: &str) -> bool {
    serde_json::from_str::<serde_json::Value>(text)
        .map(|v| v.get("controllers").is_some())
        .unwrap_or(false)
}

/// The per-episode CSV's header (spec §13).
pub(crate) const PER_EPISODE_HEADER: &str = "episode,controller,kind,obstacles,reached,collided,timed_out,time_to_goal,path_length,min_clearance,omega_total_variation,omega_sign_flips";

/// A real in the shortest text that reads back as the same f64, with an
/// exponent where a plain decimal would be long (Rust's `{:?}`), so that
/// summing the column in a spreadsheet or in Python gives the summary's means.
pub(crate) fn real(v: f64) -> String {
    format!("{v:?}")
}

fn optional(v: Option<f64>) -> String {
    v.map(real).unwrap_or_default()
}

fn flag(b: bool) -> &'static str {
    if b {
        "1"
    } else {
        "0"
    }
}

/// Writes one row per episode and controller, episode-major, controllers in
/// document order (spec §13). Booleans are 1/0, so a column sums to the
/// summary's count; a null (no time to goal, no obstacle) is an empty cell.
pub(crate) fn write_per_episode(
    path: &Path,
    controllers: &[ControllerEntry],
    results: &[EpisodeResult],
) -> Result<()> {
    let shown = path.display();
    let fail = |e: std::io::Error| Fail::Input(format!("cannot write {shown}: {e}"));
    let file = File::create(path).map_err(fail)?;
    let mut w = BufWriter::with_capacity(1 << 16, file);
    let names = controller_names(controllers);
    writeln!(w, "{PER_EPISODE_HEADER}").map_err(fail)?;
    for r in results {
        for (m, name) in r.robots.iter().zip(&names) {
            writeln!(
                w,
                "{},{},{},{},{},{},{},{},{},{},{},{}",
                r.index,
                name,
                m.kind().name(),
                r.obstacles,
                flag(m.reached),
                flag(m.collided),
                flag(!m.reached),
                optional(m.time_to_goal),
                real(m.path_length),
                optional(m.min_clearance),
                real(m.omega_total_variation),
                m.omega_sign_flips,
            )
            .map_err(fail)?;
        }
    }
    w.flush().map_err(fail)
}

/// An output file named by `flag` must be a file in an existing directory,
/// checked before the work so a typo does not cost the run.
pub(crate) fn check_output_file(flag: &str, path: &Path) -> Result<()> {
    let shown = path.display();
    if path.as_os_str().is_empty() {
        return Err(Fail::Input(format!("{flag} must name a file")));
    }
    if path.is_dir() {
        return Err(Fail::Input(format!("{flag} {shown} is a directory")));
    }
    let parent = path.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(dir) = parent {
        if !dir.is_dir() {
            return Err(Fail::Input(format!(
                "{flag} {shown}: directory {} does not exist",
                dir.display()
            )));
        }
    }
    Ok(())
}
