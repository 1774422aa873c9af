//! One way to prepare and run every timed workload on both targets, so a
//! `ratio_*` figure divides like by like: the wasm exports (`wasm` module)
//! and the native round server (`src/bin/rounds.rs`) build the same
//! workload, calibrate and warm it up the same way ([`prepare`]), and then run
//! the same number of calls when the driver asks ([`Prepared::run`]).
//!
//! What times a run is the CPU time of the thread that runs it, not the wall
//! clock: natively `CLOCK_THREAD_CPUTIME_ID`, in Chromium the renderer main
//! thread's `ThreadTime` (DevTools protocol, read by the driver around the
//! call). On a machine shared with other work the wall clock counts the time
//! the scheduler gave to others, which moved the figures by 2× under load;
//! CPU time counts only the work itself.
//!
//! Each batch of calls is one call of a function of its own ([`repeat`]), so
//! that V8 runs its optimised code: it swaps in optimised wasm only between
//! calls.

use std::hint::black_box;

/// Shortest timed batch, milliseconds.
pub const SAMPLE_MS: f64 = 50.0;

/// Untimed batches between calibration and timing.
pub const WARMUP_BATCHES: usize = 3;

/// Median of `v` (sorted in place); 0 for an empty slice.
pub fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        0.0
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// Calls `f` `iters` times.
///
/// Never inlined, so each workload's loop is a function of its own that is
/// called once per batch. V8 compiles wasm first with its baseline compiler
/// (Liftoff) and swaps in optimised code (TurboFan) only on a later call,
/// never in the middle of one; a loop that ran inside a single call would be
/// timed in baseline code throughout. Natively it changes nothing.
#[inline(never)]
pub fn repeat<F: FnMut()>(f: &mut F, iters: u64) {
    for _ in 0..iters {
        f();
    }
}

/// A workload ready to be timed: built, calibrated and warmed up, so that a
/// later [`Prepared::run`] executes optimised code only.
pub struct Prepared {
    f: Box<dyn FnMut()>,
    /// Wall time of one call measured while warming up, nanoseconds: a guide
    /// for choosing iteration counts, not a figure.
    pub estimate_ns: f64,
}

impl Prepared {
    /// Calls the workload `iters` times (one [`repeat`] call).
    pub fn run(&mut self, iters: u64) {
        repeat(&mut self.f, iters);
    }
}

/// Builds the workload behind a figure, by its report name without the
/// `wasm_` prefix (`fuzzy_eval_ns`, `plan_ns_5`, `plan_ns_50`, `plan_ns_500`,
/// `world_step_ns`, `paper_static_run_ms`, or `batch_episodes_per_s`, whose
/// one call is a whole serial `run_batch` of [`crate::batch_config`]), then
/// grows a batch of calls to at least [`SAMPLE_MS`] on `now` (milliseconds)
/// and runs [`WARMUP_BATCHES`] more; `None` for an unknown name.
///
/// Both targets go through this one function, so they time exactly the same
/// code path; only the clock that times [`Prepared::run`] differs (see
/// `src/bin/rounds.rs` and the driver).
pub fn prepare(name: &str, now: impl Fn() -> f64) -> Option<Prepared> {
    use crate::{full_run, paper_static, FuzzyWorkload, PlanWorkload, StepWorkload};
    let mut f: Box<dyn FnMut()> = match name {
        "fuzzy_eval_ns" => {
            let mut w = FuzzyWorkload::new();
            Box::new(move || {
                black_box(w.run());
            })
        }
        "plan_ns_5" | "plan_ns_50" | "plan_ns_500" => {
            let n: usize = name["plan_ns_".len()..].parse().ok()?;
            let mut w = PlanWorkload::new(n);
            Box::new(move || {
                black_box(w.run());
            })
        }
        "world_step_ns" => {
            let mut w = StepWorkload::new();
            Box::new(move || {
                black_box(w.step());
            })
        }
        "paper_static_run_ms" => {
            let s = paper_static();
            Box::new(move || {
                black_box(full_run(&s));
            })
        }
        "batch_episodes_per_s" => {
            let cfg = crate::batch_config();
            let base = fuzzynav::batch::default_base();
            Box::new(move || {
                black_box(
                    fuzzynav::batch::run_batch(&base, &cfg)
                        .expect("the batch configuration is valid"),
                );
            })
        }
        _ => return None,
    };
    let mut iters: u64 = 1;
    let mut estimate_ns;
    loop {
        let t0 = now();
        repeat(&mut f, iters);
        let ms = now() - t0;
        estimate_ns = ms * 1e6 / iters as f64;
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
    // A few more batches, while V8 finishes optimising in the background.
    for _ in 0..WARMUP_BATCHES {
        repeat(&mut f, iters);
    }
    Some(Prepared { f, estimate_ns })
}

/// Names [`prepare`] knows, in the report's order.
pub const FIGURES: [&str; 7] = [
    "fuzzy_eval_ns",
    "plan_ns_5",
    "plan_ns_50",
    "plan_ns_500",
    "world_step_ns",
    "paper_static_run_ms",
    "batch_episodes_per_s",
];
