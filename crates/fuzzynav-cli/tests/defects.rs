//! What a researcher trips over on the command line: numbers in refusals,
//! a controller file or a half-written document given as a scenario, the
//! trace CSV's numbers and rounding noise, an oversized controller file.

mod common;

use common::{input_error, ok, temp_dir};
use serde_json::Value;

fn write(dir: &std::path::Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write temp file");
    p.to_str().expect("UTF-8 path").to_string()
}

/// `paper-static` as `fuzzynav show` prints it, edited by `edit`.
fn paper_static(edit: impl FnOnce(&mut Value)) -> String {
    let mut v: Value = serde_json::from_str(&ok(&["show", "paper-static"])).unwrap();
    edit(&mut v);
    v.to_string()
}

#[test]
fn refusals_write_huge_and_tiny_numbers_short() {
    let dir = temp_dir("short_numbers");
    let wide = write(
        &dir,
        "wide.json",
        &paper_static(|v| v["fuzzy"]["sets"][0]["width"] = 1e308.into()),
    );
    assert_eq!(
        input_error(&["run", &wide]),
        format!("error: {wide}: fuzzy.sets[0].width must be <= 1000000, got 1e+308")
    );
    let thin = write(
        &dir,
        "thin.json",
        &paper_static(|v| v["fuzzy"]["sets"][2]["width"] = (-2.5e-300).into()),
    );
    assert_eq!(
        input_error(&["run", &thin]),
        format!("error: {thin}: fuzzy.sets[2].width must be > 0, got -2.5e-300")
    );
    // The command line's own bounds are written the same way.
    assert_eq!(
        input_error(&[
            "plan",
            "paper-static",
            "--x",
            "1e300",
            "--y",
            "0",
            "--heading",
            "0"
        ]),
        "error: --x must be within ±1000000, got 1e+300"
    );
    assert_eq!(
        input_error(&[
            "plan",
            "paper-static",
            "--x",
            "0",
            "--y",
            "0",
            "--heading",
            "0",
            "--t",
            "1e200"
        ]),
        "error: --t must be between 0 and 36000, got 1e+200"
    );
}

#[test]
fn controller_file_messages_write_huge_numbers_short() {
    let dir = temp_dir("short_numbers_files");
    let fis = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fuzzynav-formats/tests/data/fuzzylite-export.fis"
    ))
    .unwrap()
    .replace("Range=[-1.571 1.571]", "Range=[-1e308 1e308]");
    let wide = write(&dir, "wide.fis", &fis);
    let out = common::fuzzynav(&["import", &wide]);
    assert!(out.status.success());
    let warnings = String::from_utf8(out.stderr).unwrap();
    assert_eq!(
        warnings.lines().next(),
        Some("warning: the input range [-1e+308, 1e+308] is not [−π/2, π/2]: the parameters are imported unscaled, as radians of heading error"),
        "{warnings}"
    );
}

#[test]
fn a_controller_file_given_as_a_scenario_points_to_import() {
    let dir = temp_dir("controller_as_scenario");
    let fis = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fuzzynav-formats/tests/data/fuzzylite-export.fis"
    ))
    .unwrap();
    let fll = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fuzzynav-formats/tests/data/fuzzylite6.fll"
    ))
    .unwrap();
    let lab = write(&dir, "lab.fis", &fis);
    assert_eq!(
        input_error(&["run", &lab]),
        format!(
            "error: {lab} is a MATLAB .fis controller file, not a scenario: `fuzzynav import {lab}` turns it into one (add `--into SCENARIO` to choose the scenario it goes into)"
        )
    );
    // By its first line when the name does not say.
    let unnamed = write(&dir, "controller.txt", &fis);
    let e = input_error(&["batch", "--scenario", &unnamed, "--episodes", "1"]);
    assert!(
        e.starts_with(&format!(
            "error: {unnamed} is a MATLAB .fis controller file"
        )),
        "{e}"
    );
    let engine = write(&dir, "engine.fll", &fll);
    let e = input_error(&["import", &lab, "--into", &engine]);
    assert!(
        e.starts_with(&format!("error: {engine} is a fuzzylite .fll controller file, not a scenario: `fuzzynav import {engine}`")),
        "{e}"
    );
    // A scenario that merely has a controller file's name is read as one.
    let named = write(&dir, "scenario.fis", &ok(&["show", "paper-static"]));
    ok(&["run", &named]);
}

#[test]
fn text_that_is_not_json_names_the_file_and_no_field() {
    let dir = temp_dir("not_json");
    // serde_path_to_error was inside an array when the syntax error came, so
    // it said "[0]"; the fault is the text's.
    let list = write(&dir, "list.json", "[oops]\n");
    assert_eq!(
        input_error(&["run", &list]),
        format!("error: {list} is not valid JSON (expected value at line 1 column 2)")
    );
    let cut = write(&dir, "cut.json", r#"{"name": "half a docu"#);
    assert_eq!(
        input_error(&["run", &cut]),
        format!("error: {cut} is not valid JSON (EOF while parsing a string at line 1 column 21)")
    );
    let trailing = write(
        &dir,
        "trailing.json",
        &(ok(&["show", "paper-static"]) + "}"),
    );
    let e = input_error(&["run", &trailing]);
    assert!(
        e.starts_with(&format!(
            "error: {trailing} is not valid JSON (trailing characters at line"
        )),
        "{e}"
    );
}

#[test]
fn a_missing_field_is_named_by_its_own_path() {
    let dir = temp_dir("missing_field");
    let partial = write(
        &dir,
        "partial.json",
        &paper_static(|v| {
            v.as_object_mut().unwrap().remove("t_max");
        }),
    );
    assert_eq!(
        input_error(&["run", &partial]),
        format!("error: {partial}: t_max is missing")
    );
    let nested = write(
        &dir,
        "nested.json",
        &paper_static(|v| {
            v["obstacles"][1].as_object_mut().unwrap().remove("radius");
        }),
    );
    assert_eq!(
        input_error(&["run", &nested]),
        format!("error: {nested}: obstacles[1].radius is missing")
    );
    let robot = write(
        &dir,
        "robot.json",
        &paper_static(|v| {
            v["robot"].as_object_mut().unwrap().remove("omega_max");
        }),
    );
    assert_eq!(
        input_error(&["tune", &robot, "--seed", "1", "--episodes", "1"]),
        format!("error: {robot}: robot.omega_max is missing")
    );
}

#[test]
fn the_trace_csv_is_short_round_trip_and_free_of_rounding_noise() {
    let dir = temp_dir("trace_numbers");
    let trace = dir.join("trace.csv");
    let trace = trace.to_str().unwrap();
    let run: Value = serde_json::from_str(&ok(&["run", "paper-static", "--trace", trace])).unwrap();
    let csv = std::fs::read_to_string(trace).unwrap();
    let fuzzy: Vec<&str> = csv.lines().filter(|l| l.contains(",fuzzy,")).collect();
    // Aimed straight at the goal, the mirror-symmetric default controller
    // commands exactly 0, where its weighted average left −5.8e-20.
    assert_eq!(fuzzy[0], "0.0,fuzzy,0.0,0.0,1.5707963267948966,0.0,0.0,0");
    assert_eq!(
        fuzzy[1],
        "0.1,fuzzy,1.2246467991473534e-18,0.020000000000000004,1.5707963267948966,1.2702423117839012e-17,2.220446049250313e-16,0"
    );
    for line in csv.lines().skip(1) {
        for field in line.split(',') {
            assert!(field.len() <= 24, "{field} in {line}");
        }
    }
    // The flips the metrics count are the trace's, and none is between
    // commands that the kinematics treat as straight ahead (|ω| ≤ 1e-12).
    let omega: Vec<f64> = fuzzy
        .iter()
        .map(|l| l.split(',').nth(5).unwrap().parse().unwrap())
        .collect();
    let flips: Vec<usize> = (1..omega.len())
        .filter(|&k| omega[k] * omega[k - 1] < 0.0)
        .collect();
    let robot = run["robots"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["controller"] == "fuzzy")
        .unwrap();
    assert_eq!(robot["omega_sign_flips"].as_u64(), Some(flips.len() as u64));
    for k in flips {
        assert!(
            omega[k].abs().min(omega[k - 1].abs()) > 1e-12,
            "step {k}: {} → {}",
            omega[k - 1],
            omega[k]
        );
    }
    // `surface` spells its numbers the same way, and the default controller
    // is odd there too.
    let surface = ok(&["surface", "--from", "-1", "--to", "1", "--samples", "3"]);
    assert_eq!(
        surface,
        "e,fuzzy,sign\n-1.0,-0.19725137740363333,-0.3\n0.0,0.0,0.0\n1.0,0.19725137740363333,0.3\n"
    );
}

#[test]
fn an_oversized_controller_file_is_refused_without_a_line_number() {
    let dir = temp_dir("oversized_controller");
    // 1.2 MiB of short comment lines: the 1 MiB limit falls on line 50 462,
    // which is no line's fault.
    let mut text = String::from("[System]\n");
    for i in 0..60_000 {
        text.push_str(&format!("% comment line {i}\n"));
    }
    let big = write(&dir, "big.fis", &text);
    assert_eq!(
        input_error(&["import", &big]),
        "error: the file is larger than 1 MiB (1048576 bytes): not a controller file"
    );
}
