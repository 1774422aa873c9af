//! Shards (spec §13): `batch --shard K/N` runs the episodes i with
//! i mod N = K − 1 and prints their outcomes as a shard file; `fuzzynav merge
//! SHARD…` puts the shards back together and prints exactly the bytes the
//! unsharded batch prints, whatever the shards' order.
//!
//! The shard holds every episode's outcome, not partial sums: floating-point
//! sums depend on their order, and only the index-order reduction over all
//! episodes gives the unsharded batch's bits. Reals are written by
//! serde_json's shortest round-trip form and read back with its
//! `float_roundtrip` parser, so they come back bit for bit.

use crate::batch::{print_output, write_per_episode, Batch, Header};
use crate::{stdout_error, Fail, Result};
use fuzzynav::batch::{EpisodeResult, HistogramSpec, MAX_EPISODES};
use fuzzynav::controller::ControllerEntry;
use fuzzynav::Metrics;
use serde::{Deserialize, Serialize};
use std::io::{BufWriter, Read, Write};
use std::path::{Path, PathBuf};

/// The shard file format's version.
const FORMAT: u32 = 1;

/// Which shard: K of N (1 ≤ K ≤ N).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ShardId {
    pub k: u64,
    pub n: u64,
}

impl ShardId {
    /// Parses `--shard K/N`.
    pub fn parse(text: &str) -> Result<ShardId> {
        let bad = || {
            Fail::Input(format!(
                "--shard must be K/N with whole numbers 1 <= K <= N <= {MAX_EPISODES}, got {text}"
            ))
        };
        let (k, n) = text.trim().split_once('/').ok_or_else(bad)?;
        let k: u64 = k.trim().parse().map_err(|_| bad())?;
        let n: u64 = n.trim().parse().map_err(|_| bad())?;
        if k < 1 || k > n || n > MAX_EPISODES {
            return Err(bad());
        }
        Ok(ShardId { k, n })
    }

    /// This shard's episodes of a batch of `episodes`.
    pub fn indices(self, episodes: u64) -> impl Iterator<Item = u64> {
        (self.k - 1..episodes).step_by(self.n as usize)
    }
}

impl std::fmt::Display for ShardId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

/// One controller's outcome in one episode, as an array (a shard of a
/// million episodes stays a file, not a book): reached, collided,
/// time_to_goal, path_length, min_clearance, omega_total_variation,
/// omega_sign_flips, steps.
#[derive(Serialize, Deserialize)]
struct Outcome(bool, bool, Option<f64>, f64, Option<f64>, f64, u64, u64);

/// One episode: index, obstacle count, one outcome per controller.
#[derive(Serialize, Deserialize)]
struct Episode(u64, usize, Vec<Outcome>);

/// A shard file.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ShardFile {
    fuzzynav_shard: u32,
    shard: ShardId,
    batch: Header,
    /// The unsharded batch's episode count.
    episodes: u64,
    controllers: Vec<ControllerEntry>,
    histogram: HistogramSpec,
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    stopped: bool,
    results: Vec<Episode>,
}

/// Prints the shard file of `results` (shard `id` of `batch`).
pub(crate) fn print_shard(
    out: &mut impl Write,
    batch: &Batch,
    id: ShardId,
    results: &[EpisodeResult],
    stopped: bool,
) -> Result<()> {
    let file = ShardFile {
        fuzzynav_shard: FORMAT,
        shard: id,
        batch: batch.header.clone(),
        episodes: batch.episodes(),
        controllers: batch.controllers.clone(),
        histogram: batch.histogram(),
        stopped,
        results: results
            .iter()
            .map(|r| {
                Episode(
                    r.index,
                    r.obstacles,
                    r.robots
                        .iter()
                        .map(|m| {
                            Outcome(
                                m.reached,
                                m.collided,
                                m.time_to_goal,
                                m.path_length,
                                m.min_clearance,
                                m.omega_total_variation,
                                m.omega_sign_flips,
                                m.steps,
                            )
                        })
                        .collect(),
                )
            })
            .collect(),
    };
    // Compact: a shard is read by `merge`, not by eye.
    let mut w = BufWriter::with_capacity(1 << 16, out);
    serde_json::to_writer(&mut w, &file).map_err(|e| match e.io_error_kind() {
        Some(_) => stdout_error(e.into()),
        None => Fail::Input(format!("cannot serialize the shard: {e}")),
    })?;
    writeln!(w).map_err(stdout_error)?;
    w.flush().map_err(stdout_error)
}

/// The flags of `merge`.
#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// The shard files that `batch --shard K/N` printed, all N of them, in
    /// any order.
    #[arg(required = true, value_name = "SHARD")]
    pub shards: Vec<PathBuf>,
    /// Also write the per-episode CSV of the whole batch to this file.
    #[arg(long, value_name = "FILE.csv")]
    pub per_episode: Option<PathBuf>,
}

/// Reads one shard file.
fn read_shard(path: &Path) -> Result<ShardFile> {
    let shown = path.display();
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|mut f| f.read_to_string(&mut text))
        .map_err(|e| format!("cannot read {shown}: {e}"))?;
    let mut de = serde_json::Deserializer::from_str(&text);
    let file: ShardFile = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let at = if path == "." || path == "?" {
            String::new()
        } else {
            format!(", in {path}")
        };
        Fail::Input(format!(
            "{shown}: is not a shard file of `fuzzynav batch --shard` ({}{at})",
            e.inner()
        ))
    })?;
    if file.fuzzynav_shard != FORMAT {
        return Err(Fail::Input(format!(
            "{shown}: shard format {} is not this build's ({FORMAT})",
            file.fuzzynav_shard
        )));
    }
    Ok(file)
}

/// Which part of two shards' batches differs, for the refusal.
fn difference(a: &ShardFile, b: &ShardFile) -> Option<&'static str> {
    let (x, y) = (&a.batch, &b.batch);
    if x.scenario_sha256 != y.scenario_sha256 || x.scenario != y.scenario {
        return Some("another scenario");
    }
    if x.fields != y.fields {
        return Some("other fields");
    }
    match (&x.config, &y.config) {
        (Some(p), Some(q)) if p.seed != q.seed => return Some("another seed"),
        (Some(p), Some(q)) if p.episodes != q.episodes => return Some("another episode count"),
        _ => {}
    }
    if a.episodes != b.episodes {
        return Some("another episode count");
    }
    if x.config != y.config {
        return Some("another batch configuration");
    }
    if a.controllers != b.controllers {
        return Some("other controllers");
    }
    if x.fuzzynav != y.fuzzynav {
        return Some("another build of fuzzynav");
    }
    if a.shard.n != b.shard.n {
        return Some("another shard count");
    }
    if a.histogram != b.histogram {
        return Some("other histogram bins");
    }
    None
}

/// Checks that shard `file` holds exactly its episodes, with one outcome
/// per controller.
fn check_contents(path: &Path, file: &ShardFile) -> Result<()> {
    let shown = path.display();
    let id = file.shard;
    if id.k < 1 || id.k > id.n || file.episodes > MAX_EPISODES {
        return Err(Fail::Input(format!("{shown}: shard {id} is not a shard")));
    }
    if file.stopped {
        return Err(Fail::Input(format!(
            "{shown}: shard {id} was stopped before it finished; run it again"
        )));
    }
    let mut expected = id.indices(file.episodes);
    for e in &file.results {
        match expected.next() {
            Some(i) if i == e.0 => {}
            _ => {
                return Err(Fail::Input(format!(
                    "{shown}: shard {id} holds episode {}, out of its order or not its own",
                    e.0
                )))
            }
        }
        if e.2.len() != file.controllers.len() {
            return Err(Fail::Input(format!(
                "{shown}: episode {} has {} outcomes for {} controllers",
                e.0,
                e.2.len(),
                file.controllers.len()
            )));
        }
    }
    if let Some(i) = expected.next() {
        return Err(Fail::Input(format!(
            "{shown}: shard {id} lacks episode {i} and any after it"
        )));
    }
    Ok(())
}

pub fn merge(out: &mut impl Write, a: MergeArgs) -> Result<()> {
    if let Some(path) = &a.per_episode {
        crate::batch::check_output_file("--per-episode", path)?;
    }
    let mut shards: Vec<(PathBuf, ShardFile)> = Vec::with_capacity(a.shards.len());
    for path in &a.shards {
        let file = read_shard(path)?;
        check_contents(path, &file)?;
        if let Some((first, f)) = shards.first() {
            if let Some(what) = difference(f, &file) {
                return Err(Fail::Input(format!(
                    "{}: {what} than {} (shards of one batch only)",
                    path.display(),
                    first.display()
                )));
            }
        }
        if let Some((other, _)) = shards.iter().find(|(_, f)| f.shard.k == file.shard.k) {
            return Err(Fail::Input(format!(
                "{}: shard {} again (also {})",
                path.display(),
                file.shard,
                other.display()
            )));
        }
        shards.push((path.clone(), file));
    }
    let first = &shards[0].1;
    let n = first.shard.n;
    let missing: Vec<String> = (1..=n)
        .filter(|k| !shards.iter().any(|(_, f)| f.shard.k == *k))
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        let shown = if missing.len() > 5 {
            format!("{} and {} more", missing[..5].join(", "), missing.len() - 5)
        } else {
            missing.join(", ")
        };
        return Err(Fail::Input(format!(
            "missing shard {shown} of the batch of {}",
            shards[0].0.display()
        )));
    }
    let header = first.batch.clone();
    let histogram = first.histogram;
    let controllers = first.controllers.clone();
    let episodes = first.episodes;
    let shows_kinds = fuzzynav::controller::shows_kinds(&controllers);
    // Shard k holds episodes k − 1, k − 1 + n, …: dealing them back in turn
    // restores the index order.
    shards.sort_by_key(|(_, f)| f.shard.k);
    let mut streams: Vec<std::vec::IntoIter<Episode>> = shards
        .into_iter()
        .map(|(_, f)| f.results.into_iter())
        .collect();
    let mut results = Vec::with_capacity(episodes as usize);
    for i in 0..episodes {
        let e = streams[(i % n) as usize]
            .next()
            .ok_or_else(|| Fail::Input(format!("episode {i} is in no shard")))?;
        results.push(EpisodeResult {
            index: e.0,
            obstacles: e.1,
            robots: e
                .2
                .into_iter()
                .zip(&controllers)
                .map(|(o, c)| Metrics {
                    reached: o.0,
                    collided: o.1,
                    time_to_goal: o.2,
                    path_length: o.3,
                    min_clearance: o.4,
                    omega_total_variation: o.5,
                    omega_sign_flips: o.6,
                    steps: o.7,
                    ..Metrics::new(c.name(), c.kind(), shows_kinds)
                })
                .collect(),
        });
    }
    if let Some(path) = &a.per_episode {
        write_per_episode(path, &controllers, &results)?;
    }
    print_output(out, &header, histogram, &results, false)
}
