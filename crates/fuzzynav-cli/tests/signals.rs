//! SIGINT and SIGTERM stop `batch`, `sweep` and `tune` keeping what is done
//! (spec §13): real signals sent to a child process with the `kill`
//! command, as a terminal, `timeout` or a job launcher would.
#![cfg(target_os = "linux")]

use serde_json::Value;
use std::io::Read;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

mod common;
use common::{ok, temp_dir, BIN};

/// Starts `fuzzynav ARGS` with piped stdout and stderr.
fn start(args: &[&str]) -> Child {
    Command::new(BIN)
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts")
}

/// Waits until the child catches SIGINT and SIGTERM (bits 2 and 15 of
/// SigCgt in /proc/PID/status), so a signal sent now reaches its handler
/// rather than killing it; then lets it work `settle` longer.
fn wait_until_listening(child: &Child, settle: Duration) {
    let status = format!("/proc/{}/status", child.id());
    let t0 = Instant::now();
    loop {
        let text = std::fs::read_to_string(&status).unwrap_or_default();
        let caught = text
            .lines()
            .find_map(|l| l.strip_prefix("SigCgt:"))
            .and_then(|m| u64::from_str_radix(m.trim(), 16).ok())
            .unwrap_or(0);
        let both = (1 << (2 - 1)) | (1 << (15 - 1));
        if caught & both == both {
            break;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "the child never listened"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(settle);
}

fn kill(child: &Child, signal: &str) {
    let ok = Command::new("kill")
        .args([format!("-{signal}"), child.id().to_string()])
        .status()
        .expect("kill runs")
        .success();
    assert!(ok, "kill -{signal}");
}

/// Waits for the child and returns (exit code, stdout, stderr).
fn finish(mut child: Child) -> (Option<i32>, String, String) {
    let mut out = String::new();
    let mut err = String::new();
    child
        .stdout
        .take()
        .unwrap()
        .read_to_string(&mut out)
        .unwrap();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    (status.code(), out, err)
}

/// A batch that would take hours in a debug build.
const LONG_BATCH: [&str; 5] = ["batch", "--seed", "3", "--episodes", "1000000"];

#[test]
fn sigint_twice_at_once_stops_a_batch_keeping_the_episodes_done() {
    let dir = temp_dir("batch_int");
    let csv = dir.join("e.csv");
    let mut args = LONG_BATCH.to_vec();
    args.extend(["--per-episode", csv.to_str().unwrap()]);
    let child = start(&args);
    wait_until_listening(&child, Duration::from_millis(1500));
    // One Ctrl-C seen twice, as by a whole process group: one signal.
    kill(&child, "INT");
    std::thread::sleep(Duration::from_millis(50));
    kill(&child, "INT");
    let (code, out, err) = finish(child);
    assert_eq!(code, Some(130), "{err}");
    assert!(!err.contains("interrupted twice"), "{err}");
    assert!(err.contains("batch: stopped by SIGINT after"), "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["stopped"], true);
    assert_eq!(v["config"]["episodes"], 1_000_000, "the batch asked for");
    let done = v["summary"]["episodes"].as_u64().unwrap();
    assert!(done < 1_000_000);
    let rows = std::fs::read_to_string(&csv).unwrap().lines().count() as u64;
    assert_eq!(rows, 1 + 3 * done, "the CSV holds the episodes done");
    if done > 0 {
        // The episodes done are episodes 0..done: their batch, unstopped.
        let n = done.to_string();
        let full: Value =
            serde_json::from_str(&ok(&["batch", "--seed", "3", "--episodes", &n])).unwrap();
        assert_eq!(v["summary"], full["summary"]);
        assert!(full.get("stopped").is_none());
    }
}

#[test]
fn sigterm_stops_a_batch_with_143() {
    let child = start(&LONG_BATCH);
    wait_until_listening(&child, Duration::from_millis(500));
    kill(&child, "TERM");
    let (code, out, err) = finish(child);
    assert_eq!(code, Some(143), "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["stopped"], true);
    assert!(err.contains("stopped by SIGTERM"), "{err}");
}

/// A tune whose budget lasts far longer than the test.
fn long_tune(out: &std::path::Path, episodes: &'static str) -> Vec<String> {
    [
        "tune",
        "paper-static",
        "--seed",
        "5",
        "--episodes",
        episodes,
        "--budget",
        "10000",
        "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([out.to_str().unwrap().to_string()])
    .collect()
}

#[test]
fn timeout_s_int_stops_a_tune_once_and_writes_the_best_so_far() {
    let dir = temp_dir("tune_timeout");
    let tuned = dir.join("tuned.json");
    // `timeout` signals the child and then its whole process group, so the
    // tune receives SIGINT twice within microseconds.
    let mut cmd = Command::new("timeout");
    cmd.args(["--preserve-status", "-s", "INT", "5", BIN]);
    cmd.args(long_tune(&tuned, "20"));
    let out = cmd.output().expect("timeout runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(!err.contains("interrupted twice"), "{err}");
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["stopped"], true);
    assert!(report["evaluations"].as_u64().unwrap() < 10000);
    let s: Value = serde_json::from_str(&std::fs::read_to_string(&tuned).unwrap()).unwrap();
    assert_eq!(s["fuzzy"], report["best"]);
    assert_eq!(s["name"], "paper-static-tuned");
}

#[test]
fn sigterm_stops_a_tune_with_143_and_writes_it() {
    let dir = temp_dir("tune_term");
    let tuned = dir.join("tuned.json");
    let args = long_tune(&tuned, "20");
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let child = start(&args);
    wait_until_listening(&child, Duration::from_millis(1000));
    kill(&child, "TERM");
    let (code, out, err) = finish(child);
    assert_eq!(code, Some(143), "{err}");
    let report: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(report["stopped"], true);
    assert!(tuned.exists(), "the best so far is written");
}

#[test]
fn a_second_signal_a_second_later_leaves_at_once_writing_nothing() {
    let dir = temp_dir("tune_twice");
    let tuned = dir.join("tuned.json");
    // Enough validation episodes that the tune is still validating when
    // the second signal comes.
    let args = long_tune(&tuned, "400");
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let child = start(&args);
    wait_until_listening(&child, Duration::from_millis(200));
    kill(&child, "INT");
    std::thread::sleep(Duration::from_millis(1300));
    kill(&child, "INT");
    let (code, out, err) = finish(child);
    assert_eq!(code, Some(130), "{err}");
    assert!(
        err.contains("error: interrupted twice, nothing written"),
        "{err}"
    );
    assert!(out.is_empty(), "{out}");
    assert!(!tuned.exists());
}

#[test]
fn sigint_stops_a_sweep_keeping_the_points_done() {
    let dir = temp_dir("sweep_int");
    let csv = dir.join("s.csv");
    let child = start(&[
        "sweep",
        "paper-static",
        "--set",
        "saturation.boundary=0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9",
        "--seed",
        "1",
        "--episodes",
        "100000",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    wait_until_listening(&child, Duration::from_millis(500));
    kill(&child, "INT");
    let (code, out, err) = finish(child);
    assert_eq!(code, Some(130), "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["stopped"], true);
    let points = v["points"].as_array().unwrap().len();
    assert!(points < 8);
    let rows = std::fs::read_to_string(&csv).unwrap().lines().count();
    assert_eq!(rows, 1 + 3 * points);
}
