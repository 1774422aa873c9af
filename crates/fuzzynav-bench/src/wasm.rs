//! The wasm side of the benchmarks: each run of a workload is one export call
//! that loops inside wasm, so the JS ↔ wasm boundary is crossed once per
//! run, not once per iteration.
//!
//! The workloads are prepared by [`crate::timing`], shared with the native
//! round server (`src/bin/rounds.rs`). The driver alternates native and wasm
//! runs of the same number of calls, times each by the CPU time of the thread
//! that ran it, and divides round by round, so a `ratio_*` compares the two
//! targets measured the same way at nearly the same moment.
//!
//! Everything runs on the thread that calls it — the page's main thread when
//! driven by `scripts/bench.sh` — so `batch_episodes_per_s` is single-threaded.

use crate::timing::{self, Prepared};
use crate::PlanWorkload;
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    /// `performance.now()` of whichever global scope runs the module (a window
    /// or a worker), in milliseconds.
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn now() -> f64;
}

thread_local! {
    /// The workload [`bench_prepare`] built, which [`bench_run`] runs.
    static PREPARED: RefCell<Option<Prepared>> = const { RefCell::new(None) };
}

/// Builds, calibrates and warms up the workload of figure `name`
/// ([`timing::prepare`], the same code the native round server runs);
/// returns the wall-clock estimate of one call in ns (a guide for iteration
/// counts), or NaN for an unknown name.
#[wasm_bindgen]
pub fn bench_prepare(name: &str) -> f64 {
    let p = timing::prepare(name, now);
    let est = p.as_ref().map_or(f64::NAN, |p| p.estimate_ns);
    PREPARED.with(|c| *c.borrow_mut() = p);
    est
}

/// Runs the prepared workload `iters` times; the driver reads this thread's
/// CPU time around the call. Returns the wall time, ms (for the record), or
/// NaN if nothing is prepared.
#[wasm_bindgen]
pub fn bench_run(iters: f64) -> f64 {
    PREPARED.with(|c| match c.borrow_mut().as_mut() {
        Some(p) => {
            let t0 = now();
            p.run(iters.max(1.0) as u64);
            now() - t0
        }
        None => f64::NAN,
    })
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

/// The page's large frame-time scene ([`crate::page_scenario_large`], 1,000
/// moving obstacles) as scenario JSON.
#[wasm_bindgen]
pub fn page_scenario_large_json() -> String {
    crate::page_scenario_large().to_json_pretty()
}
