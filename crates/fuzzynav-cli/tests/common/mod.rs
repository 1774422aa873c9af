//! Helpers shared by the CLI's integration tests: run the built binary.

#![allow(dead_code)] // each test file uses its own subset

use std::process::{Command, Output};

/// The `fuzzynav` binary cargo built for these tests.
pub const BIN: &str = env!("CARGO_BIN_EXE_fuzzynav");

/// Runs `fuzzynav ARGS` and returns its output, whatever its exit status.
pub fn fuzzynav(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .output()
        .expect("the binary starts")
}

/// Runs a command that must succeed and returns its stdout (stderr may hold
/// progress or warnings).
pub fn ok(args: &[&str]) -> String {
    let out = fuzzynav(args);
    assert!(
        out.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("stdout is UTF-8")
}
