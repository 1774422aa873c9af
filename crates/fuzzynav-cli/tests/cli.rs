//! Drives the real `fuzzynav` binary and checks the values it prints
//! (spec §7), not just that it runs.

use serde_json::Value;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, FRAC_PI_6, PI};
use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};

mod common;
use common::{fuzzynav, input_error, ok_quiet as ok, temp_dir, BIN};

fn json(args: &[&str]) -> Value {
    serde_json::from_str(&ok(args)).expect("stdout is JSON")
}

/// Runs a command with bad arguments: clap's usage, exit status 2.
fn usage_error(args: &[&str]) {
    let out = fuzzynav(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    // With no arguments at all clap prints the whole help instead of an error.
    assert!(
        stderr.contains("Usage") || stderr.contains("--help"),
        "{args:?}: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
}

fn write(dir: &std::path::Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write temp file");
    p.to_str().expect("UTF-8 path").to_string()
}

fn robot<'a>(run: &'a Value, kind: &str) -> &'a Value {
    run["robots"]
        .as_array()
        .expect("robots array")
        .iter()
        .find(|r| r["controller"] == kind)
        .unwrap_or_else(|| panic!("no {kind} robot"))
}

#[test]
fn presets_lists_every_preset_name() {
    let names: Vec<String> = ok(&["presets"]).lines().map(str::to_string).collect();
    // The command line has the general engine, so it lists its presets too.
    let expected: Vec<&str> = fuzzynav::scenario::all_presets().map(|p| p.0).collect();
    assert_eq!(names, expected);
    assert!(names.len() > fuzzynav::scenario::PRESETS.len());
    for required in ["paper-static", "paper-dynamic", "blind-spot"] {
        assert!(names.iter().any(|n| n == required));
    }
}

#[test]
fn show_prints_the_preset_document() {
    for (name, _) in fuzzynav::scenario::all_presets() {
        let text = ok(&["show", name]);
        let parsed = fuzzynav::Scenario::from_json(&text).expect("show output is a valid scenario");
        assert_eq!(Some(parsed), fuzzynav::scenario::preset(name));
    }
}

#[test]
fn paper_presets_reach_without_collision_and_fuzzy_removes_chattering() {
    for name in ["paper-static", "paper-dynamic"] {
        let run = json(&["run", name]);
        assert_eq!(run["scenario"], name);
        let robots = run["robots"].as_array().unwrap();
        assert!(robots.len() >= 2);
        for r in robots {
            let keys: Vec<&str> = r.as_object().unwrap().keys().map(String::as_str).collect();
            let mut keys = keys;
            keys.sort_unstable();
            assert_eq!(
                keys,
                [
                    "collided",
                    "controller",
                    "min_clearance",
                    "omega_sign_flips",
                    "omega_total_variation",
                    "path_length",
                    "reached",
                    "steps",
                    "time_to_goal"
                ]
            );
            assert_eq!(r["reached"], true, "{name}: {r}");
            assert_eq!(r["collided"], false, "{name}: {r}");
            assert!(r["min_clearance"].as_f64().unwrap() >= 0.0, "{name}: {r}");
            assert!(r["time_to_goal"].as_f64().unwrap() > 0.0);
            assert!(r["steps"].as_u64().unwrap() > 0);
        }
        let fuzzy = robot(&run, "fuzzy")["omega_total_variation"]
            .as_f64()
            .unwrap();
        let sign = robot(&run, "sign")["omega_total_variation"]
            .as_f64()
            .unwrap();
        assert!(
            fuzzy <= sign / 5.0,
            "{name}: fuzzy TV {fuzzy} vs sign TV {sign}"
        );
        // The CLI's metrics are the core's, bit for bit.
        let mut w = fuzzynav::World::new(fuzzynav::scenario::preset(name).unwrap()).unwrap();
        let expected = serde_json::to_value(w.run()).unwrap();
        assert_eq!(run["robots"], expected);
    }
}

#[test]
fn min_clearance_is_null_without_obstacles() {
    let dir = temp_dir("no_obstacles");
    let mut s = fuzzynav::scenario::preset("paper-static").unwrap();
    s.name = "empty field".into();
    s.obstacles.clear();
    let path = write(&dir, "empty.json", &s.to_json_pretty());
    let run = json(&["run", &path]);
    assert_eq!(run["scenario"], "empty field");
    for r in run["robots"].as_array().unwrap() {
        assert!(r["min_clearance"].is_null(), "{r}");
        assert_eq!(r["collided"], false);
        assert_eq!(r["reached"], true);
    }
}

/// spec §3 computed here from the formulas, not from the crate.
fn eq9(e: f64, omega_max: f64) -> f64 {
    let centers = [
        -FRAC_PI_2, -FRAC_PI_3, -FRAC_PI_6, 0.0, FRAC_PI_6, FRAC_PI_3, FRAC_PI_2,
    ];
    let ys = [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3];
    let width = PI / 12.0;
    let e = e.clamp(-FRAC_PI_2, FRAC_PI_2);
    let (mut num, mut den) = (0.0, 0.0);
    for (c, y) in centers.iter().zip(ys) {
        let mu = (-((e - c) / width).powi(2)).exp();
        num += mu * y;
        den += mu;
    }
    (num / den).clamp(-omega_max, omega_max)
}

fn parse_surface(text: &str) -> Vec<[f64; 3]> {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("e,fuzzy,sign"));
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            assert_eq!(v.len(), 3, "{l}");
            [v[0], v[1], v[2]]
        })
        .collect()
}

#[test]
fn surface_is_equation_9_and_the_sign_law() {
    let text = ok(&[
        "surface",
        "--from",
        "-1.6",
        "--to",
        "1.6",
        "--samples",
        "201",
    ]);
    let rows = parse_surface(&text);
    assert_eq!(rows.len(), 201);
    assert_eq!(rows[0][0], -1.6);
    assert_eq!(rows[200][0], 1.6);
    let omega_max = 0.3;
    for (i, [e, fuzzy, sign]) in rows.iter().copied().enumerate() {
        let spaced = -1.6 + 3.2 * i as f64 / 200.0;
        assert!((e - spaced).abs() < 1e-12, "row {i}: e = {e}");
        assert!(
            (fuzzy - eq9(e, omega_max)).abs() < 1e-12,
            "row {i}: e = {e}, fuzzy = {fuzzy}, eq9 = {}",
            eq9(e, omega_max)
        );
        let expected_sign = if e > 0.0 {
            omega_max
        } else if e < 0.0 {
            -omega_max
        } else {
            0.0
        };
        assert_eq!(sign, expected_sign, "row {i}");
    }
    // Odd symmetry, saturation at the universe's edges.
    assert!((rows[0][1] + rows[200][1]).abs() < 1e-12);
    assert!((rows[200][1] - eq9(FRAC_PI_2, omega_max)).abs() < 1e-15);
    // No scenario means the defaults: the same as the base preset.
    assert_eq!(
        text,
        ok(&[
            "surface",
            "paper-static",
            "--from",
            "-1.6",
            "--to",
            "1.6",
            "--samples",
            "201"
        ])
    );
}

#[test]
fn surface_uses_the_scenarios_controller() {
    let dir = temp_dir("surface_scenario");
    let mut s = fuzzynav::scenario::preset("paper-static").unwrap();
    s.robot.omega_max = 0.15;
    let path = write(&dir, "slow.json", &s.to_json_pretty());
    let rows = parse_surface(&ok(&[
        "surface",
        &path,
        "--from",
        "-2",
        "--to",
        "2",
        "--samples",
        "9",
    ]));
    assert_eq!(rows.len(), 9);
    assert_eq!(rows[0], [-2.0, -0.15, -0.15]);
    assert_eq!(rows[8], [2.0, 0.15, 0.15]);
    for [e, fuzzy, _] in rows {
        assert!((fuzzy - eq9(e, 0.15)).abs() < 1e-12);
    }
}

#[test]
fn surface_survives_a_closed_pipe() {
    // Like `fuzzynav surface … | head -1`: the reader goes away early.
    let mut child = Command::new(BIN)
        .args([
            "surface",
            "--from",
            "-1",
            "--to",
            "1",
            "--samples",
            "1000000",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert_eq!(first, "e,fuzzy,sign\n");
    // The reader (and with it the pipe) is dropped here.
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
}

/// Bearing of `n` from the robot at the origin heading north, as spec §2.
fn bearing_north(n: (f64, f64)) -> f64 {
    n.1.atan2(n.0) - FRAC_PI_2
}

#[test]
fn plan_gives_the_expected_case() {
    let dir = temp_dir("plan");
    // Robot at the origin heading north, disc R = 1 centred at Ω = (0, 1).
    // One obstacle of radius 0.3 (inflated: + 0.1 robot + 0.1 margin = 0.5)
    // moving east at 0.6 m/s: at t = 0 it is at (−0.6, 1) on the left, at
    // t = 1 at Ω (wholly inside C: not seen), at t = 2 at (0.6, 1) on the right.
    let doc = r#"{
        "name": "plan test",
        "dt": 0.1,
        "t_max": 10,
        "robot": { "speed": 0.2, "omega_max": 0.3, "wheel_base": 0.3, "radius": 0.1 },
        "start": { "x": 0, "y": 0, "heading": 1.5707963267948966 },
        "goal": { "x": 3, "y": 10 },
        "goal_tolerance": 0.2,
        "planner": { "disc_radius": 1, "safety_margin": 0.1 },
        "obstacles": [ { "x": -0.6, "y": 1, "radius": 0.3, "heading": 0, "speed": 0.6 } ]
    }"#;
    let path = write(&dir, "plan.json", doc);
    let base = ["plan", &path, "--x", "0", "--y", "0", "--heading"];
    let heading = "1.5707963267948966";

    // Circle C (Ω = (0, 1), R = 1) meets the inflated obstacle (c, 0.5) at
    // distance a = (R² − r² + d²) / 2d from Ω along Ω→c, ±h across.
    let (r_disc, r, d) = (1.0f64, 0.5f64, 0.6f64);
    let a = (r_disc * r_disc - r * r + d * d) / (2.0 * d);
    let h = (r_disc * r_disc - a * a).sqrt();

    // t = 0: obstacle on the left, both edges positive; the lower is nearest
    // the heading → I = 1, case 1, φ = −π/2.
    let p = json(&[&base[..], &[heading]].concat());
    let lo = bearing_north((-a, 1.0 + h));
    let hi = bearing_north((-a, 1.0 - h));
    let theta: Vec<f64> = p["theta"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(theta.len(), 2);
    assert!((theta[0] - lo).abs() < 1e-12 && (theta[1] - hi).abs() < 1e-12);
    assert_eq!(p["index"], 1);
    assert_eq!(p["case"], 1);
    assert_eq!(p["phi"].as_f64().unwrap(), -FRAC_PI_2);
    let e = (lo - FRAC_PI_2) / 2.0;
    assert!((p["e"].as_f64().unwrap() - e).abs() < 1e-12);
    assert!((p["gamma"].as_f64().unwrap() - (FRAC_PI_2 + e)).abs() < 1e-12);

    // t = 2: mirrored on the right; the upper edge is nearest → I = 2 = n,
    // case 3, φ = +π/2.
    let p = json(&[&base[..], &[heading, "--t", "2"]].concat());
    let hi = bearing_north((a, 1.0 + h));
    assert_eq!(p["index"], 2);
    assert_eq!(p["case"], 3);
    assert_eq!(p["phi"].as_f64().unwrap(), FRAC_PI_2);
    assert!((p["e"].as_f64().unwrap() - (hi + FRAC_PI_2) / 2.0).abs() < 1e-12);

    // t = 1: the obstacle sits at Ω, wholly inside C: the paper's blind spot,
    // case 0, aim at the goal with atan2.
    let p = json(&[&base[..], &[heading, "--t", "1"]].concat());
    assert_eq!(p["case"], 0);
    assert!(p["index"].is_null() && p["phi"].is_null());
    assert_eq!(p["theta"].as_array().unwrap().len(), 0);
    let goal_e = 10.0f64.atan2(3.0) - FRAC_PI_2;
    assert!((p["e"].as_f64().unwrap() - goal_e).abs() < 1e-12);

    // Heading south with the goal north: atan2 keeps the quadrant (|e| > π/2).
    let p = json(&[&base[..], &["-1.5707963267948966", "--t", "1"]].concat());
    assert_eq!(p["case"], 0);
    let e = p["e"].as_f64().unwrap();
    assert!((e - (10.0f64.atan2(3.0) + FRAC_PI_2)).abs() < 1e-12, "{e}");
}

#[test]
fn trace_has_one_row_per_robot_per_step_and_matches_the_core() {
    let dir = temp_dir("trace");
    for name in ["paper-static", "paper-dynamic"] {
        let trace = dir.join(format!("{name}.csv"));
        let trace_arg = trace.to_str().unwrap();
        let run = json(&["run", name, "--trace", trace_arg]);
        let text = std::fs::read_to_string(&trace).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("t,controller,x,y,heading,omega,e,case"));
        let rows: Vec<&str> = lines.collect();
        let steps: u64 = run["robots"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["steps"].as_u64().unwrap())
            .sum();
        assert_eq!(rows.len() as u64, steps);
        for row in &rows {
            assert_eq!(row.split(',').count(), 8, "{row}");
        }
        for r in run["robots"].as_array().unwrap() {
            let kind = r["controller"].as_str().unwrap();
            let n = rows
                .iter()
                .filter(|row| row.split(',').nth(1) == Some(kind))
                .count();
            assert_eq!(n as u64, r["steps"].as_u64().unwrap(), "{kind}");
        }
        // Byte for byte what the wasm API's traceCsv returns.
        let core = fuzzynav::world::trace_csv(&fuzzynav::scenario::preset(name).unwrap()).unwrap();
        assert_eq!(text, core);
        // The metrics do not change when a trace is written.
        assert_eq!(run, json(&["run", name]));
    }
}

#[test]
fn bad_input_is_one_error_line_and_status_1() {
    let dir = temp_dir("bad_input");
    let missing = dir.join("missing.json");
    let missing = missing.to_str().unwrap();
    let malformed = write(&dir, "malformed.json", "{\n  \"name\": \"x\",\n");
    let good = fuzzynav::scenario::preset("paper-static")
        .unwrap()
        .to_json_pretty();
    let negative = write(
        &dir,
        "negative.json",
        &good.replacen("\"radius\": 0.6", "\"radius\": -1", 1),
    );
    let unknown = write(
        &dir,
        "unknown.json",
        &good.replacen("\"omega_max\"", "\"colour\": 1, \"omega_max\"", 1),
    );
    let nan_like = write(&dir, "big.json", &good.replacen("0.6", "1e999", 1));
    let not_text = dir.join("binary.json");
    std::fs::write(&not_text, [0xff, 0xfe, 0x00]).unwrap();
    let not_text = not_text.to_str().unwrap();
    let dir_arg = dir.to_str().unwrap();

    // Every subcommand that reads a scenario, with every kind of bad input.
    let scenario_commands: [&[&str]; 3] = [
        &["run"],
        &["surface", "--from", "-1", "--to", "1", "--samples", "3"],
        &["plan", "--x", "0", "--y", "0", "--heading", "0"],
    ];
    for cmd in scenario_commands {
        let with = |file: &str| {
            let mut v: Vec<&str> = vec![cmd[0], file];
            v.extend_from_slice(&cmd[1..]);
            input_error(&v)
        };
        let e = with(missing);
        assert!(e.contains(missing) && e.contains("no such file"), "{e}");
        let e = with(&malformed);
        assert!(e.contains("malformed.json") && e.contains("EOF"), "{e}");
        // A field error names the file, then the field as the core does.
        let e = with(&negative);
        assert_eq!(
            e,
            format!("error: {negative}: obstacles[0].radius must be > 0, got -1")
        );
        let e = with(&unknown);
        assert!(
            e.starts_with(&format!(
                "error: {unknown}: robot.colour is invalid: unknown field `colour`"
            )),
            "{e}"
        );
        let e = with(&nan_like);
        assert!(e.contains("obstacles[0].radius"), "{e}");
        let e = with(not_text);
        assert!(e.contains("binary.json") && e.contains("UTF-8"), "{e}");
        let e = with(dir_arg);
        assert!(e.contains("cannot read") && e.contains(dir_arg), "{e}");
        let e = with("no-such-preset");
        assert!(
            e.contains("no-such-preset") && e.contains("paper-static"),
            "{e}"
        );
    }

    let e = input_error(&["show", "no-such-preset"]);
    assert!(e.contains("unknown preset \"no-such-preset\""), "{e}");
    // `show` takes presets only, not files.
    input_error(&["show", &negative]);

    let e = input_error(&[
        "run",
        "paper-static",
        "--trace",
        &format!("{missing}/x.csv"),
    ]);
    assert!(e.contains("cannot write") && e.contains("x.csv"), "{e}");

    // Numbers clap parses but the contract rejects.
    for (args, flag) in [
        (
            vec!["surface", "--from", "inf", "--to", "1", "--samples", "3"],
            "--from",
        ),
        (
            vec!["surface", "--from", "0", "--to", "NaN", "--samples", "3"],
            "--to",
        ),
        (
            vec!["surface", "--from", "0", "--to", "1", "--samples", "1"],
            "--samples",
        ),
        (
            vec!["surface", "--from", "0", "--to", "1", "--samples", "0"],
            "--samples",
        ),
        (
            vec![
                "surface",
                "--from",
                "0",
                "--to",
                "1",
                "--samples",
                "99999999",
            ],
            "--samples",
        ),
        (
            vec![
                "plan",
                "paper-static",
                "--x",
                "nan",
                "--y",
                "0",
                "--heading",
                "0",
            ],
            "--x",
        ),
        (
            vec![
                "plan",
                "paper-static",
                "--x",
                "0",
                "--y",
                "-inf",
                "--heading",
                "0",
            ],
            "--y",
        ),
        (
            vec![
                "plan",
                "paper-static",
                "--x",
                "0",
                "--y",
                "0",
                "--heading",
                "inf",
            ],
            "--heading",
        ),
        (
            vec![
                "plan",
                "paper-static",
                "--x",
                "0",
                "--y",
                "0",
                "--heading",
                "0",
                "--t",
                "-1",
            ],
            "--t",
        ),
        (
            vec![
                "plan",
                "paper-static",
                "--x",
                "1e300",
                "--y",
                "0",
                "--heading",
                "0",
            ],
            "--x",
        ),
        (
            vec!["surface", "--from=-inf", "--to", "1", "--samples", "3"],
            "--from",
        ),
        (vec!["batch", "--episodes", "0"], "--episodes"),
        (vec!["batch", "--threads", "0"], "--threads"),
    ] {
        let e = input_error(&args);
        assert!(e.starts_with(&format!("error: {flag} ")), "{e}");
    }

    // Batch configuration files.
    let e = input_error(&["batch", "--config", missing]);
    assert!(e.contains(missing), "{e}");
    let cfg = write(&dir, "cfg.json", r#"{"radius": {"min": 0.5, "max": 0.1}}"#);
    assert_eq!(
        input_error(&["batch", "--config", &cfg]),
        format!("error: {cfg}: radius.max must be >= min (0.5), got 0.1")
    );
    let cfg = write(
        &dir,
        "cfg2.json",
        r#"{"speed": {"min": 0, "max": 1, "mux": 2}}"#,
    );
    let e = input_error(&["batch", "--config", &cfg]);
    assert!(
        e.starts_with(&format!(
            "error: {cfg}: speed.mux is invalid: unknown field `mux`"
        )),
        "{e}"
    );
    let cfg = write(&dir, "cfg3.json", "{\"seed\": 1");
    let e = input_error(&["batch", "--config", &cfg]);
    assert!(e.contains("cfg3.json"), "{e}");
}

#[test]
fn bad_arguments_are_usage_and_status_2() {
    usage_error(&[]);
    usage_error(&["frobnicate"]);
    usage_error(&["presets", "extra"]);
    usage_error(&["show"]);
    usage_error(&["run"]);
    usage_error(&["run", "paper-static", "--trace"]);
    usage_error(&["run", "paper-static", "--speed", "3"]);
    usage_error(&["surface", "--from", "-1", "--to", "1"]);
    usage_error(&["surface", "--from", "x", "--to", "1", "--samples", "3"]);
    usage_error(&["surface", "--from", "0", "--to", "1", "--samples", "-3"]);
    usage_error(&["surface", "--from", "0", "--to", "1", "--samples", "2.5"]);
    usage_error(&["plan", "paper-static", "--x", "0", "--y", "0"]);
    usage_error(&[
        "plan",
        "paper-static",
        "--x",
        "one",
        "--y",
        "0",
        "--heading",
        "0",
    ]);
    usage_error(&["batch", "--seed", "-1"]);
    usage_error(&["batch", "--episodes", "many"]);
}

#[test]
fn batch_is_reproducible_for_any_thread_count() {
    let a = ok(&["batch", "--seed", "7", "--episodes", "40"]);
    let b = ok(&["batch", "--seed", "7", "--episodes", "40"]);
    assert_eq!(a, b, "same seed, same output");
    let one = ok(&["batch", "--seed", "7", "--episodes", "40", "--threads", "1"]);
    assert_eq!(a, one, "--threads 1 equals the default");
    let three = ok(&["batch", "--seed", "7", "--episodes", "40", "--threads", "3"]);
    assert_eq!(a, three, "--threads 3 equals the default");
    let other = ok(&["batch", "--seed", "8", "--episodes", "40"]);
    assert_ne!(a, other, "different seeds differ");

    let v: Value = serde_json::from_str(&a).unwrap();
    assert_eq!(v["config"]["seed"], 7);
    assert_eq!(v["config"]["episodes"], 40);
    let summary = &v["summary"];
    assert_eq!(summary["episodes"], 40);
    // The CLI's parallel summary equals the core's serial one.
    let cfg = fuzzynav::batch::BatchConfig {
        seed: 7,
        episodes: 40,
        ..Default::default()
    };
    let serial = fuzzynav::batch::run_batch(&fuzzynav::batch::default_base(), &cfg).unwrap();
    // Pairs included (the core computes them, so the page's batch has them too).
    assert_eq!(summary, &serde_json::to_value(&serial).unwrap());
    assert_eq!(summary["pairs"].as_array().unwrap().len(), 3);
    for c in summary["controllers"].as_array().unwrap() {
        let reached = c["reached"].as_u64().unwrap();
        assert_eq!(reached + c["timeouts"].as_u64().unwrap(), 40);
        let rate = c["success_rate"].as_f64().unwrap();
        assert_eq!(rate, reached as f64 / 40.0);
        let h = &c["path_length_histogram"];
        assert_eq!(h["min"], 10.0);
        assert_eq!(h["bin_width"], 0.5);
        let binned: u64 = h["counts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .sum::<u64>()
            + h["below"].as_u64().unwrap()
            + h["above"].as_u64().unwrap();
        assert_eq!(binned, reached);
    }

    // A configuration file gives the same result as the flags, which override it.
    let dir = temp_dir("batch_config");
    let cfg = write(&dir, "cfg.json", r#"{"seed": 3, "episodes": 5}"#);
    assert_eq!(
        a,
        ok(&["batch", "--config", &cfg, "--seed", "7", "--episodes", "40"])
    );
    assert_eq!(
        ok(&["batch", "--config", &cfg]),
        ok(&["batch", "--seed", "3", "--episodes", "5"])
    );
}
