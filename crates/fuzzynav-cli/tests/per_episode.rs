//! `fuzzynav batch --per-episode FILE.csv` (spec §13): one row per episode
//! and controller, and summing the rows gives the summary exactly.

use serde_json::Value;

mod common;
use common::{input_error, ok, temp_dir};

const HEADER: &str = "episode,controller,kind,obstacles,reached,collided,timed_out,time_to_goal,path_length,min_clearance,omega_total_variation,omega_sign_flips";

/// One parsed row of the per-episode CSV.
struct Row {
    episode: u64,
    controller: String,
    kind: String,
    obstacles: u64,
    reached: bool,
    collided: bool,
    timed_out: bool,
    time_to_goal: Option<f64>,
    path_length: f64,
    min_clearance: Option<f64>,
    tv: f64,
    flips: u64,
}

fn bit(s: &str) -> bool {
    match s {
        "1" => true,
        "0" => false,
        _ => panic!("not 0/1: {s}"),
    }
}

fn opt(s: &str) -> Option<f64> {
    (!s.is_empty()).then(|| s.parse().unwrap())
}

fn parse(text: &str) -> Vec<Row> {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(HEADER));
    lines
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            assert_eq!(c.len(), 12, "{l}");
            Row {
                episode: c[0].parse().unwrap(),
                controller: c[1].to_string(),
                kind: c[2].to_string(),
                obstacles: c[3].parse().unwrap(),
                reached: bit(c[4]),
                collided: bit(c[5]),
                timed_out: bit(c[6]),
                time_to_goal: opt(c[7]),
                path_length: c[8].parse().unwrap(),
                min_clearance: opt(c[9]),
                tv: c[10].parse().unwrap(),
                flips: c[11].parse().unwrap(),
            }
        })
        .collect()
}

#[test]
fn summing_the_rows_gives_the_summary_exactly() {
    let dir = temp_dir("sums");
    let csv = dir.join("episodes.csv");
    let args = [
        "batch",
        "--seed",
        "5",
        "--episodes",
        "37",
        "--scenario",
        "paper-dynamic",
    ];
    let plain = ok(&args);
    let mut with = args.to_vec();
    with.extend(["--per-episode", csv.to_str().unwrap()]);
    assert_eq!(ok(&with), plain, "the summary does not change");
    let v: Value = serde_json::from_str(&plain).unwrap();
    let summary = &v["summary"];
    let rows = parse(&std::fs::read_to_string(&csv).unwrap());
    let controllers: Vec<&str> = summary["controllers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["controller"].as_str().unwrap())
        .collect();
    assert_eq!(controllers, ["fuzzy", "sign", "saturation"]);
    assert_eq!(rows.len(), 37 * 3);
    // Episode-major, controllers in document order.
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.episode, (k / 3) as u64);
        assert_eq!(r.controller, controllers[k % 3]);
        assert_eq!(r.kind, controllers[k % 3]);
        assert_eq!(r.timed_out, !r.reached);
        assert_eq!(r.time_to_goal.is_some(), r.reached);
    }
    // Obstacles once per episode.
    let obstacles: u64 = rows.iter().step_by(3).map(|r| r.obstacles).sum();
    assert_eq!(
        summary["mean_obstacles"].as_f64().unwrap(),
        obstacles as f64 / 37.0
    );
    for (j, c) in summary["controllers"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
    {
        let mine: Vec<&Row> = rows.iter().skip(j).step_by(3).collect();
        let count = |f: fn(&Row) -> bool| mine.iter().filter(|r| f(r)).count() as u64;
        assert_eq!(c["reached"].as_u64().unwrap(), count(|r| r.reached));
        assert_eq!(c["collisions"].as_u64().unwrap(), count(|r| r.collided));
        assert_eq!(c["timeouts"].as_u64().unwrap(), count(|r| r.timed_out));
        // Sums in episode order, as the summary adds them.
        let reached = count(|r| r.reached) as f64;
        let (mut path, mut time, mut tv, mut flips) = (0.0, 0.0, 0.0, 0u64);
        for r in &mine {
            if r.reached {
                path += r.path_length;
                time += r.time_to_goal.unwrap();
            }
            tv += r.tv;
            flips += r.flips;
        }
        assert_eq!(c["mean_path_length"].as_f64().unwrap(), path / reached);
        assert_eq!(c["mean_time_to_goal"].as_f64().unwrap(), time / reached);
        assert_eq!(c["mean_omega_total_variation"].as_f64().unwrap(), tv / 37.0);
        assert_eq!(
            c["mean_omega_sign_flips"].as_f64().unwrap(),
            flips as f64 / 37.0
        );
        assert!(mine.iter().all(|r| r.min_clearance.is_some()));
    }
}

#[test]
fn a_field_without_obstacles_has_empty_clearance_cells() {
    let dir = temp_dir("empty");
    let cfg = dir.join("cfg.json");
    std::fs::write(&cfg, r#"{"obstacle_count": {"min": 0, "max": 1}}"#).unwrap();
    let csv = dir.join("e.csv");
    ok(&[
        "batch",
        "--config",
        cfg.to_str().unwrap(),
        "--episodes",
        "12",
        "--per-episode",
        csv.to_str().unwrap(),
    ]);
    let rows = parse(&std::fs::read_to_string(&csv).unwrap());
    assert!(rows.iter().any(|r| r.obstacles == 0));
    for r in &rows {
        assert_eq!(r.min_clearance.is_none(), r.obstacles == 0);
    }
}

#[test]
fn a_bad_per_episode_path_is_refused_before_the_run() {
    let dir = temp_dir("bad");
    let missing = dir.join("no/such/dir/e.csv");
    let e = input_error(&[
        "batch",
        "--episodes",
        "3",
        "--per-episode",
        missing.to_str().unwrap(),
    ]);
    assert!(e.starts_with("error: --per-episode "), "{e}");
    assert!(e.contains("does not exist"), "{e}");
    let e = input_error(&[
        "batch",
        "--episodes",
        "3",
        "--per-episode",
        dir.to_str().unwrap(),
    ]);
    assert!(
        e.starts_with("error: --per-episode ") && e.ends_with("is a directory"),
        "{e}"
    );
}
