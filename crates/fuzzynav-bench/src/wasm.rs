//! The wasm side of the benchmarks: each export runs its loop inside wasm and
//! times it there with `performance.now()`, so the JS ↔ wasm boundary is
//! crossed once per figure, not once per iteration.
//!
//! `performance.now()` is coarse in a browser (Chromium rounds it to 100 µs
//! without cross-origin isolation), so every per-call figure times batches of
//! calls long enough to make that rounding negligible: the batch size is
//! calibrated to last at least [`SAMPLE_MS`], and each call returns the
//! median over the number of batches it is asked for (the median, as
//! natively, so a stray pause of the shared machine does not move it; the
//! driver also spreads each figure over several calls in rounds, so a longer
//! disturbance cannot take all of one figure's batches). Calibration and [`WARMUP_BATCHES`]
//! untimed batches warm up, and each batch is one call of a function of its
//! own ([`repeat`]), so that the timed batches run V8's optimised code.
//!
//! Everything runs on the thread that calls it — the page's main thread when
//! driven by `scripts/bench.sh` — so `batch_episodes_per_s` is single-threaded.

use crate::{
    batch_config, full_run, paper_static, FuzzyWorkload, PlanWorkload, StepWorkload, BATCH_EPISODES,
};
use fuzzynav::batch::{self, BatchConfig};
use std::hint::black_box;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    /// `performance.now()` of whichever global scope runs the module (a window
    /// or a worker), in milliseconds.
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn now() -> f64;
}

/// Shortest timed batch, milliseconds.
pub const SAMPLE_MS: f64 = 50.0;

/// Untimed batches between calibration and timing.
pub const WARMUP_BATCHES: usize = 3;

/// Median of `v` (sorted in place).
fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// Calls `f` `iters` times.
///
/// Never inlined, so each workload's loop is a wasm function of its own that
/// is called once per batch. V8 compiles wasm first with its baseline
/// compiler (Liftoff) and swaps in optimised code (TurboFan) only on a later
/// call, never in the middle of one; a loop that ran inside a single call
/// would be timed in baseline code throughout.
#[inline(never)]
fn repeat<F: FnMut()>(f: &mut F, iters: u64) {
    for _ in 0..iters {
        f();
    }
}

/// Median time of one call of `f` over `samples` timed batches, nanoseconds.
fn per_call_ns(samples: usize, mut f: impl FnMut()) -> f64 {
    let mut iters: u64 = 1;
    loop {
        let t0 = now();
        repeat(&mut f, iters);
        let ms = now() - t0;
        if ms >= SAMPLE_MS {
            break;
        }
        // Grow toward the target, at most ×10 at a time (rounding to 0 ms
        // must not make the batch explode).
        let grow = if ms > 0.0 {
            (SAMPLE_MS * 1.2 / ms).min(10.0)
        } else {
            10.0
        };
        iters = ((iters as f64 * grow).ceil() as u64).max(iters + 1);
    }
    // A few more batches untimed, while V8 finishes optimising in the background.
    for _ in 0..WARMUP_BATCHES {
        repeat(&mut f, iters);
    }
    let mut times: Vec<f64> = (0..samples.max(1))
        .map(|_| {
            let t0 = now();
            repeat(&mut f, iters);
            (now() - t0) * 1e6 / iters as f64
        })
        .collect();
    median(&mut times)
}

/// `wasm_fuzzy_eval_ns`: one `Controller::omega` of the default fuzzy
/// controller, nanoseconds.
#[wasm_bindgen]
pub fn fuzzy_eval_ns(samples: usize) -> f64 {
    let mut w = FuzzyWorkload::new();
    per_call_ns(samples, || {
        black_box(w.run());
    })
}

/// `wasm_plan_ns_<n>`: one `plan_into` with `n` obstacles, nanoseconds.
#[wasm_bindgen]
pub fn plan_ns(n: usize, samples: usize) -> f64 {
    let mut w = PlanWorkload::new(n);
    per_call_ns(samples, || {
        black_box(w.run());
    })
}

/// `wasm_world_step_ns`: one `World::step` with 3 robots and 10 obstacles,
/// nanoseconds (resets amortised, as natively).
#[wasm_bindgen]
pub fn world_step_ns(samples: usize) -> f64 {
    let mut w = StepWorkload::new();
    per_call_ns(samples, || {
        black_box(w.step());
    })
}

/// `wasm_paper_static_run_ms`: a full run of `paper-static`, milliseconds.
#[wasm_bindgen]
pub fn paper_static_run_ms(samples: usize) -> f64 {
    let s = paper_static();
    per_call_ns(samples, || {
        black_box(full_run(&s));
    }) / 1e6
}

/// `wasm_batch_episodes_per_s`: [`BATCH_EPISODES`] episodes with the core's
/// serial `run_batch` (what the page can call), on this one thread; the median
/// of `runs` timed batches after a 100-episode warm-up.
#[wasm_bindgen]
pub fn batch_episodes_per_s(runs: usize) -> f64 {
    let cfg = batch_config();
    let base = batch::default_base();
    let warm = BatchConfig {
        episodes: 100,
        ..cfg.clone()
    };
    black_box(batch::run_batch(&base, &warm).expect("the batch configuration is valid"));
    let mut rates: Vec<f64> = (0..runs.max(1))
        .map(|_| {
            let t0 = now();
            black_box(batch::run_batch(&base, &cfg).expect("the batch configuration is valid"));
            BATCH_EPISODES as f64 / ((now() - t0) / 1e3)
        })
        .collect();
    median(&mut rates)
}

/// Share of planner obstacles that cut the sensing disc, for the report's
/// context (same scene as natively).
#[wasm_bindgen]
pub fn plan_sensed_share(n: usize) -> f64 {
    PlanWorkload::new(n).sensed_share().0
}

/// The page's frame-time scene ([`crate::page_scenario`]) as scenario JSON,
/// for the driver to put in the page's URL hash.
#[wasm_bindgen]
pub fn page_scenario_json() -> String {
    crate::page_scenario().to_json_pretty()
}
