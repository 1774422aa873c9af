//! Helpers shared by the CLI's integration tests: run the built binary.

#![allow(dead_code)] // each test file uses its own subset

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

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
    stdout_of_success(args, false)
}

/// Like [`ok`], and the command must also write nothing to stderr.
pub fn ok_quiet(args: &[&str]) -> String {
    stdout_of_success(args, true)
}

fn stdout_of_success(args: &[&str], quiet: bool) -> String {
    let out = fuzzynav(args);
    assert!(
        out.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!quiet || out.stderr.is_empty(), "{args:?} wrote to stderr");
    String::from_utf8(out.stdout).expect("stdout is UTF-8")
}

/// Runs a command that must fail on bad input: exit status 1 and exactly one
/// stderr line `error: …`, which is returned.
pub fn input_error(args: &[&str]) -> String {
    let out = fuzzynav(args);
    let stderr = String::from_utf8(out.stderr).expect("stderr is UTF-8");
    assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    assert!(stderr.starts_with("error: "), "{args:?}: {stderr}");
    assert!(stderr.ends_with('\n'), "{args:?}: {stderr:?}");
    assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr:?}");
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    stderr.trim_end().to_string()
}

/// A fresh, empty directory for one test's files, under Cargo's target
/// tmpdir and this test binary's name (`cli`, `tune`, …).
pub fn temp_dir(test: &str) -> PathBuf {
    let binary = module_path!().split("::").next().expect("a crate name");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(binary)
        .join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Runs `fuzzynav ARGS` with `stdin` written to its standard input.
pub fn with_stdin(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(BIN)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    // A refusal may come, and the child exit, before all of stdin is
    // written: a broken pipe then is the child being done, not a failure
    // (the status and stderr the caller checks say what happened).
    if let Err(e) = child.stdin.take().unwrap().write_all(stdin.as_bytes()) {
        assert_eq!(e.kind(), std::io::ErrorKind::BrokenPipe, "{e}");
    }
    child.wait_with_output().unwrap()
}

/// The path of a file under another crate's folder, from this crate's
/// (`../fuzzynav-engine/tests/fixtures`, `mamdani.fis`), as an argument.
pub fn crate_file(dir: &str, name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join(dir)
        .join(name)
        .to_string_lossy()
        .into_owned()
}
