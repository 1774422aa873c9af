//! `fuzzynav batch --scenario` (spec §9): the batch runs the given scenario's
//! controllers on random fields along its own route.

use serde_json::Value;

mod common;
use common::{fuzzynav, ok, temp_dir};

fn controller<'a>(v: &'a Value, name: &str) -> &'a Value {
    v["summary"]["controllers"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["controller"] == name)
        .unwrap()
}

#[test]
fn steeper_consequents_change_fuzzy_and_leave_sign_byte_identical() {
    let mut s = fuzzynav::scenario::preset("paper-static").unwrap();
    for y in &mut s.fuzzy.consequents {
        *y *= 1.5;
    }
    let dir = temp_dir("steep");
    let path = dir.join("steep.json");
    std::fs::write(&path, s.to_json_pretty()).unwrap();
    let args = ["batch", "--seed", "1", "--episodes", "40"];
    let plain: Value = serde_json::from_str(&ok(&args)).unwrap();
    let mut steep_args = args.to_vec();
    steep_args.extend(["--scenario", path.to_str().unwrap()]);
    let steep: Value = serde_json::from_str(&ok(&steep_args)).unwrap();
    assert_ne!(controller(&plain, "fuzzy"), controller(&steep, "fuzzy"));
    assert_eq!(
        controller(&plain, "sign").to_string(),
        controller(&steep, "sign").to_string()
    );
    assert_eq!(
        controller(&plain, "saturation").to_string(),
        controller(&steep, "saturation").to_string()
    );
    assert_eq!(plain["config"], steep["config"]);
    assert_eq!(steep["scenario"], "paper-static");
}

#[test]
fn the_default_scenario_is_paper_static() {
    let args = ["batch", "--seed", "4", "--episodes", "10"];
    let mut with = args.to_vec();
    with.extend(["--scenario", "paper-static"]);
    assert_eq!(ok(&args), ok(&with));
    let v: Value = serde_json::from_str(&ok(&args)).unwrap();
    assert_eq!(v["scenario"], "paper-static");
    assert_eq!(v["config"]["field_y"]["min"], 1.5);
    assert_eq!(v["config"]["field_y"]["max"], 10.5);
}

#[test]
fn another_scenario_draws_along_its_own_route_and_bins_by_it() {
    // crossing: route (0, 0) → (0, 14), 14 m.
    let v: Value = serde_json::from_str(&ok(&[
        "batch",
        "--seed",
        "2",
        "--episodes",
        "5",
        "--scenario",
        "crossing",
    ]))
    .unwrap();
    assert_eq!(v["scenario"], "crossing");
    assert_eq!(v["config"]["field_y"]["max"], 12.5);
    let h = &controller(&v, "sign")["path_length_histogram"];
    assert_eq!(h["min"].as_f64().unwrap(), 10.0 * (14.0 / 12.0));
    assert_eq!(h["bin_width"].as_f64().unwrap(), 0.5 * (14.0 / 12.0));
}

#[test]
fn a_bad_scenario_is_one_line_naming_it() {
    let out = fuzzynav(&["batch", "--episodes", "3", "--scenario", "no-such-thing"]);
    assert_eq!(out.status.code(), Some(1));
    let e = String::from_utf8(out.stderr).unwrap();
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(
        e.starts_with("error: no-such-thing: no such file, nor a preset name"),
        "{e}"
    );
}

fn kinds(v: &Value) -> Vec<String> {
    v["summary"]["controllers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["controller"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn the_scenarios_controllers_run_in_the_batch_as_in_run() {
    let mut s = fuzzynav::scenario::preset("paper-static").unwrap();
    s.controllers = vec![
        fuzzynav::controller::ControllerKind::Saturation.into(),
        fuzzynav::controller::ControllerKind::Sign.into(),
    ];
    let dir = temp_dir("controllers");
    let path = dir.join("two.json");
    std::fs::write(&path, s.to_json_pretty()).unwrap();
    let file = path.to_str().unwrap();
    let run: Value = serde_json::from_str(&ok(&["run", file])).unwrap();
    let ran: Vec<&str> = run["robots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["controller"].as_str().unwrap())
        .collect();
    assert_eq!(ran, ["saturation", "sign"]);
    let args = [
        "batch",
        "--seed",
        "3",
        "--episodes",
        "6",
        "--scenario",
        file,
    ];
    let v: Value = serde_json::from_str(&ok(&args)).unwrap();
    assert_eq!(kinds(&v), ["saturation", "sign"], "document order");
    assert_eq!(
        v["config"]["controllers"],
        serde_json::json!(["saturation", "sign"])
    );
    // The same robots on the same fields as in the three-controller batch.
    let all: Value =
        serde_json::from_str(&ok(&["batch", "--seed", "3", "--episodes", "6"])).unwrap();
    assert_eq!(controller(&v, "sign"), controller(&all, "sign"));
    // A configuration file that lists controllers still chooses them.
    let cfg = dir.join("cfg.json");
    std::fs::write(&cfg, r#"{"controllers": ["fuzzy"]}"#).unwrap();
    let mut with_cfg = args.to_vec();
    with_cfg.extend(["--config", cfg.to_str().unwrap()]);
    let v: Value = serde_json::from_str(&ok(&with_cfg)).unwrap();
    assert_eq!(kinds(&v), ["fuzzy"]);
    // One that does not list them leaves the scenario's.
    std::fs::write(&cfg, r#"{"clearance": 0.5}"#).unwrap();
    let v: Value = serde_json::from_str(&ok(&with_cfg)).unwrap();
    assert_eq!(kinds(&v), ["saturation", "sign"]);
}
