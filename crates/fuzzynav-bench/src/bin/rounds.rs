//! The native half of the paired ratio rounds (`scripts/bench.sh`): a small
//! server the driver starts once and asks for one run at a time, between its
//! wasm runs, so that native and wasm alternate and each `ratio_*` is the
//! median of per-round quotients of figures taken seconds apart.
//!
//! Protocol, one request per stdin line, one answer per stdout line:
//! - `prepare NAME` → builds, calibrates and warms up the workload of figure
//!   NAME ([`fuzzynav_bench::timing::prepare`], the code the wasm exports
//!   run); answers the wall-clock estimate of one call in ns, or `NaN` for an
//!   unknown name;
//! - `run ITERS` → runs the prepared workload ITERS times and answers the
//!   CPU time this thread spent on it, ms (`CLOCK_THREAD_CPUTIME_ID`), which,
//!   unlike the wall clock, does not count the time the scheduler gave to
//!   other processes on a shared machine.
//!
//! Built with `cargo build --release -p fuzzynav-bench --bin rounds`
//! (release: the profile criterion uses too).

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    use fuzzynav_bench::timing::prepare;
    use std::io::{BufRead, Write};
    use std::time::Instant;

    let origin = Instant::now();
    let wall = move || origin.elapsed().as_secs_f64() * 1e3;
    let mut prepared = None;
    let stdin = std::io::stdin();
    let mut out = std::io::stdout().lock();
    for line in stdin.lock().lines() {
        let Ok(line) = line else { break };
        let words: Vec<&str> = line.split_whitespace().collect();
        let answer = match words.as_slice() {
            ["prepare", name] => {
                prepared = prepare(name, wall);
                prepared.as_ref().map_or(f64::NAN, |p| p.estimate_ns)
            }
            ["run", iters] => match (iters.parse::<u64>(), prepared.as_mut()) {
                (Ok(n), Some(p)) => {
                    let t0 = cpu::thread_ms();
                    p.run(n.max(1));
                    cpu::thread_ms() - t0
                }
                _ => f64::NAN,
            },
            _ => f64::NAN,
        };
        if writeln!(out, "{answer}")
            .and_then(|()| out.flush())
            .is_err()
        {
            break;
        }
    }
}

/// This thread's CPU time.
#[cfg(not(target_arch = "wasm32"))]
mod cpu {
    /// CPU time of the calling thread, milliseconds (Linux:
    /// `clock_gettime(CLOCK_THREAD_CPUTIME_ID)`, through the C library std
    /// already links; declared here to need no crate for one call).
    #[cfg(target_os = "linux")]
    pub fn thread_ms() -> f64 {
        #[repr(C)]
        struct Timespec {
            tv_sec: i64,
            tv_nsec: i64,
        }
        extern "C" {
            fn clock_gettime(clock: i32, tp: *mut Timespec) -> i32;
        }
        const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
        let mut ts = Timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: `ts` is a valid, writable timespec for the call's duration.
        let rc = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) };
        assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
        ts.tv_sec as f64 * 1e3 + ts.tv_nsec as f64 / 1e6
    }

    /// Elsewhere the wall clock: the figures are then as noisy as the load.
    #[cfg(not(target_os = "linux"))]
    pub fn thread_ms() -> f64 {
        use std::sync::OnceLock;
        use std::time::Instant;
        static ORIGIN: OnceLock<Instant> = OnceLock::new();
        ORIGIN.get_or_init(Instant::now).elapsed().as_secs_f64() * 1e3
    }
}

/// Nothing to serve in wasm: the wasm half is the `wasm` module's exports.
#[cfg(target_arch = "wasm32")]
fn main() {}
