//! Native batch throughput, timed by hand: `batch_episodes_per_s` on every
//! core and `batch_speedup` against one thread.
//!
//! Both run [`fuzzynav_bench::batch_config`] (1,000 seeded episodes) the way
//! `fuzzynav batch` does: an indexed rayon `into_par_iter` over
//! `run_episode`, collected in index order, then `Summary::from_results`. The
//! all-cores figure uses rayon's global pool (one worker per core); the
//! baseline is the same code inside a one-thread `ThreadPoolBuilder` pool.
//! Each is the median of [`RUNS`] timed batches after a warm-up batch.
//!
//! Prints `name: value unit` lines and, with some context about the
//! workloads, writes them as JSON to `$FUZZYNAV_BENCH_OUT` (default
//! `target/bench/native_batch.json`). Reports figures only: no assertions.

use fuzzynav::batch::{
    default_base, run_episode, BatchConfig, EpisodeResult, HistogramSpec, Summary,
};
use fuzzynav_bench::{batch_config, PlanWorkload, StepWorkload, PLAN_SIZES};
use rayon::prelude::*;
use serde_json::{json, Map, Value};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

/// Timed batches per figure.
const RUNS: usize = 3;

/// One batch as the CLI runs it, on whatever pool is current; seconds.
fn batch_seconds(cfg: &BatchConfig) -> f64 {
    let base = default_base();
    let t0 = Instant::now();
    let results: Vec<EpisodeResult> = (0..cfg.episodes)
        .into_par_iter()
        .map(|i| run_episode(&base, cfg, i))
        .collect::<Result<_, _>>()
        .expect("the batch configuration is valid");
    black_box(Summary::from_results(
        &results,
        HistogramSpec::for_route(&base),
    ));
    t0.elapsed().as_secs_f64()
}

/// Median of `RUNS` batches after one warm-up batch; seconds.
fn median_seconds(cfg: &BatchConfig) -> f64 {
    batch_seconds(cfg);
    let mut v: Vec<f64> = (0..RUNS).map(|_| batch_seconds(cfg)).collect();
    v.sort_by(f64::total_cmp);
    v[RUNS / 2]
}

fn main() {
    // `cargo bench` passes `--bench` (and any filter); this harness takes none.
    let cfg = batch_config();
    let threads = rayon::current_num_threads();
    let all = median_seconds(&cfg);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool starts");
    let one = pool.install(|| median_seconds(&cfg));

    let mut figures = Map::new();
    let mut figure = |name: &str, value: f64, unit: &str| {
        println!("{name}: {value} {unit}");
        figures.insert(name.into(), json!({ "value": value, "unit": unit }));
    };
    figure(
        "batch_episodes_per_s",
        cfg.episodes as f64 / all,
        "episodes/s",
    );
    figure("batch_speedup", one / all, "x");

    let mut plan_share = Map::new();
    for n in PLAN_SIZES {
        let (share, edges) = PlanWorkload::new(n).sensed_share();
        plan_share.insert(
            n.to_string(),
            json!({ "sensed_share": share, "theta_edges": edges }),
        );
    }
    let context = json!({
        "threads": threads,
        "batch_episodes": cfg.episodes,
        "batch_seconds_all_cores": all,
        "batch_seconds_one_thread": one,
        "plan_fields": Value::Object(plan_share),
        "world_steps_per_run": StepWorkload::steps_per_run(),
    });
    let out = std::env::var_os("FUZZYNAV_BENCH_OUT")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/bench/native_batch.json")
        });
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).expect("the output directory can be created");
    }
    let doc = json!({ "figures": Value::Object(figures), "context": context });
    std::fs::write(&out, serde_json::to_string_pretty(&doc).expect("JSON"))
        .expect("the output file can be written");
}
