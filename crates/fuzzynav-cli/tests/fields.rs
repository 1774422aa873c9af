//! `fuzzynav batch --fields FILE.jsonl` (spec §13): the user's own fields,
//! each equal to `fuzzynav run` on the scenario with that field, and a bad
//! line refused as `FILE:LINE: …` before anything runs.

use serde_json::{json, Value};

mod common;
use common::{fuzzynav, input_error, ok, temp_dir};

/// The three lines used below: paper-static's own obstacles, a field with a
/// moving obstacle, and one with its own start and goal.
fn lines() -> Vec<Value> {
    let base: Value = serde_json::from_str(&ok(&["show", "paper-static"])).unwrap();
    vec![
        json!({ "obstacles": base["obstacles"] }),
        json!({ "obstacles": [
            {"x": 0.3, "y": 6.0, "radius": 0.6, "heading": 3.0, "speed": 0.05},
            {"x": -1.0, "y": 9.0, "radius": 0.4, "heading": 0.0, "speed": 0.0}
        ]}),
        json!({
            "obstacles": [{"x": 1.0, "y": 5.0, "radius": 0.5, "heading": 0.0, "speed": 0.0}],
            "start": {"x": 1.0, "y": 0.0, "heading": std::f64::consts::FRAC_PI_2},
            "goal": {"x": 1.0, "y": 11.0}
        }),
    ]
}

#[test]
fn each_field_runs_as_the_scenario_with_it_would() {
    let dir = temp_dir("equal");
    let file = dir.join("mine.jsonl");
    let text: String = lines().iter().map(|l| format!("{l}\n")).collect();
    std::fs::write(&file, &text).unwrap();
    let csv = dir.join("e.csv");
    let v: Value = serde_json::from_str(&ok(&[
        "batch",
        "--fields",
        file.to_str().unwrap(),
        "--per-episode",
        csv.to_str().unwrap(),
    ]))
    .unwrap();
    assert_eq!(v["summary"]["episodes"], 3);
    assert_eq!(v["fields"]["episodes"], 3);
    assert_eq!(v["fields"]["file"], file.to_str().unwrap());
    assert_eq!(
        v["fields"]["controllers"],
        json!(["fuzzy", "sign", "saturation"])
    );
    assert!(v.get("config").is_none());
    // The file's SHA-256, as sha256sum computes it.
    if let Ok(out) = std::process::Command::new("sha256sum").arg(&file).output() {
        let want = String::from_utf8(out.stdout).unwrap();
        assert_eq!(
            v["fields"]["sha256"],
            want.split_whitespace().next().unwrap()
        );
    }
    let rows: Vec<Vec<String>> = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    assert_eq!(rows.len(), 9);
    let base: Value = serde_json::from_str(&ok(&["show", "paper-static"])).unwrap();
    for (i, line) in lines().iter().enumerate() {
        let mut doc = base.clone();
        for (k, val) in line.as_object().unwrap() {
            doc[k] = val.clone();
        }
        let path = dir.join(format!("scene{i}.json"));
        std::fs::write(&path, doc.to_string()).unwrap();
        let run: Value = serde_json::from_str(&ok(&["run", path.to_str().unwrap()])).unwrap();
        for (j, robot) in run["robots"].as_array().unwrap().iter().enumerate() {
            let row = &rows[i * 3 + j];
            assert_eq!(row[0], i.to_string());
            assert_eq!(row[1], robot["controller"].as_str().unwrap());
            assert_eq!(
                row[3],
                line["obstacles"].as_array().unwrap().len().to_string()
            );
            assert_eq!(row[4] == "1", robot["reached"].as_bool().unwrap());
            assert_eq!(row[5] == "1", robot["collided"].as_bool().unwrap());
            let real = |s: &str| s.parse::<f64>().unwrap();
            assert_eq!(
                real(&row[8]),
                robot["path_length"].as_f64().unwrap(),
                "episode {i}"
            );
            assert_eq!(
                real(&row[10]),
                robot["omega_total_variation"].as_f64().unwrap()
            );
            assert_eq!(row[11], robot["omega_sign_flips"].to_string());
        }
    }
}

#[test]
fn a_bad_line_is_refused_with_its_file_and_line_and_nothing_runs() {
    let dir = temp_dir("bad");
    let good = lines()[1].to_string();
    let csv = dir.join("never.csv");
    let cases: Vec<(&str, String, String)> = vec![
        (
            "radius",
            format!("{good}\n{{\"obstacles\": [{{\"x\": 0, \"y\": 5, \"radius\": -1, \"heading\": 0, \"speed\": 0}}]}}\n"),
            ":2: obstacles[0].radius must be > 0, got -1".into(),
        ),
        (
            "unknown",
            "{\"obstacles\": [], \"colour\": 1}\n".into(),
            ":1: colour is invalid: unknown field `colour`".into(),
        ),
        (
            "missing",
            format!("{good}\n{good}\n{{}}\n"),
            ":3: is invalid: missing field `obstacles`".into(),
        ),
        ("json", format!("{good}\n{{\"obstacles\": [\n"), ":2: ".into()),
        ("blank", format!("{good}\n\n{good}\n"), ":2: is empty".into()),
        (
            "start",
            "{\"obstacles\": [], \"start\": {\"x\": 1e9, \"y\": 0, \"heading\": 0}}\n".into(),
            ":1: start.x must be".into(),
        ),
    ];
    for (name, text, want) in cases {
        let file = dir.join(format!("{name}.jsonl"));
        std::fs::write(&file, text).unwrap();
        let shown = file.to_str().unwrap();
        let e = input_error(&[
            "batch",
            "--fields",
            shown,
            "--per-episode",
            csv.to_str().unwrap(),
        ]);
        assert!(
            e.starts_with(&format!("error: {shown}{want}")),
            "{name}: {e}"
        );
        assert!(!csv.exists(), "{name}: nothing ran");
    }
    let empty = dir.join("empty.jsonl");
    std::fs::write(&empty, "\n\n").unwrap();
    let e = input_error(&["batch", "--fields", empty.to_str().unwrap()]);
    assert!(e.contains("holds no fields"), "{e}");
    let e = input_error(&["batch", "--fields", "/no/such/fields.jsonl"]);
    assert!(
        e.starts_with("error: --fields: cannot read /no/such/fields.jsonl"),
        "{e}"
    );
}

#[test]
fn trailing_blank_lines_are_ignored_and_flags_that_choose_episodes_are_refused() {
    let dir = temp_dir("flags");
    let file = dir.join("f.jsonl");
    std::fs::write(&file, format!("{}\n\n  \n", lines()[1])).unwrap();
    let f = file.to_str().unwrap();
    let v: Value = serde_json::from_str(&ok(&["batch", "--fields", f])).unwrap();
    assert_eq!(v["summary"]["episodes"], 1);
    for flag in [["--seed", "3"], ["--episodes", "4"], ["--config", f]] {
        let e = input_error(&["batch", "--fields", f, flag[0], flag[1]]);
        assert!(
            e.starts_with(&format!(
                "error: --fields cannot be combined with {}",
                flag[0]
            )),
            "{e}"
        );
    }
    // The scenario's controllers run on the fields.
    let mut s = fuzzynav::scenario::preset("paper-static").unwrap();
    s.controllers = vec![fuzzynav::ControllerKind::Sign.into()];
    let scenario = dir.join("sign.json");
    std::fs::write(&scenario, s.to_json_pretty()).unwrap();
    let out = fuzzynav(&[
        "batch",
        "--fields",
        f,
        "--scenario",
        scenario.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["fields"]["controllers"], json!(["sign"]));
    assert_eq!(v["summary"]["controllers"].as_array().unwrap().len(), 1);
}
