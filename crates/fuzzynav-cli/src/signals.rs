//! SIGINT and SIGTERM for the long commands (`batch`, `sweep`, `tune`),
//! spec §13.
//!
//! The first signal asks the command to stop: it finishes the episode each
//! worker is on, writes what it has (marked `"stopped": true`) and exits with
//! 130 (SIGINT) or 143 (SIGTERM), the shells' 128 + signal number. Signals
//! less than a second after the first count as that one: `timeout` and job
//! launchers (Slurm, a terminal's Ctrl-C) signal the whole process group, so
//! one intent can arrive twice. A signal later than that means "now": the
//! command leaves at once without writing, unless it is already writing,
//! which takes a moment and is better finished than cut.

use std::sync::atomic::{AtomicBool, AtomicI32, Ordering};
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

/// Signals closer than this to the first count as the first.
const SAME_SIGNAL: Duration = Duration::from_secs(1);

/// The signal that asked the command to stop, if any (0: none).
static STOP: AtomicI32 = AtomicI32::new(0);
/// Set once the command writes its results: later signals wait for it.
static WRITING: AtomicBool = AtomicBool::new(false);
/// When the first signal came.
static FIRST: OnceLock<Mutex<Option<Instant>>> = OnceLock::new();

const SIGINT: i32 = 2;
const SIGTERM: i32 = 15;

/// Starts listening for SIGINT and SIGTERM. Called once, by the commands
/// that can stop early; the others keep the default (die at once), which
/// loses nothing because they finish in moments.
pub(crate) fn listen() {
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGINT as INT, SIGTERM as TERM};
        use signal_hook::iterator::Signals;
        match Signals::new([INT, TERM]) {
            Ok(mut signals) => {
                std::thread::spawn(move || {
                    for s in signals.forever() {
                        received(s);
                    }
                });
            }
            Err(e) => eprintln!("warning: cannot listen for signals ({e}): Ctrl-C stops at once"),
        }
    }
    #[cfg(not(unix))]
    {
        if let Err(e) = ctrlc::set_handler(|| received(SIGINT)) {
            eprintln!("warning: cannot listen for Ctrl-C ({e}): it stops at once");
        }
    }
}

/// Handles one delivered signal (on the listening thread).
fn received(signal: i32) {
    let now = Instant::now();
    let first = FIRST.get_or_init(|| Mutex::new(None));
    let mut first = first.lock().unwrap_or_else(|p| p.into_inner());
    match *first {
        None => {
            *first = Some(now);
            STOP.store(signal, Ordering::SeqCst);
        }
        Some(t) if now.duration_since(t) < SAME_SIGNAL => {}
        Some(_) => {
            if !WRITING.load(Ordering::SeqCst) {
                eprintln!("error: interrupted twice, nothing written");
                std::process::exit(exit_status(signal).into());
            }
        }
    }
}

/// The signal that asked to stop, if one did.
pub(crate) fn stop_requested() -> Option<i32> {
    match STOP.load(Ordering::SeqCst) {
        0 => None,
        s => Some(s),
    }
}

/// Whether a stop was asked for.
pub(crate) fn stopping() -> bool {
    stop_requested().is_some()
}

/// Marks the start of writing results: a second signal no longer cuts it.
pub(crate) fn writing() {
    WRITING.store(true, Ordering::SeqCst);
}

/// 128 + the signal number, as a shell reports a process killed by it.
fn exit_status(signal: i32) -> u8 {
    match signal {
        SIGTERM => 143,
        SIGINT => 130,
        s => (128 + s.clamp(1, 127)) as u8,
    }
}

/// The exit status of a command that finished its work: 0, or 130 / 143 if
/// a signal stopped it early.
pub(crate) fn status_after_success() -> u8 {
    stop_requested().map_or(0, exit_status)
}

/// A short name for messages.
pub(crate) fn name(signal: i32) -> &'static str {
    match signal {
        SIGINT => "SIGINT",
        SIGTERM => "SIGTERM",
        _ => "a signal",
    }
}
