//! Named controllers on the command line (spec §12): `run`, the trace,
//! `batch` (summary, pairs, per-episode rows) and `tune --controller` on a
//! version-3 document with four controllers, two of them fuzzy variants.

use serde_json::{json, Value};

mod common;
use common::{input_error, ok, temp_dir};

const NAMES: [&str; 4] = ["fuzzy", "fuzzy-wide", "sign", "sat-45"];
const KINDS: [&str; 4] = ["fuzzy", "fuzzy", "sign", "saturation"];

/// `paper-static` as a version-3 document with four controllers; written
/// to `dir`, its path returned with the document.
fn four(dir: &std::path::Path) -> (String, Value) {
    let mut v: Value = serde_json::from_str(&ok(&["show", "paper-static"])).unwrap();
    let mut wide = v["fuzzy"].clone();
    for c in wide["consequents"].as_array_mut().unwrap() {
        *c = json!(c.as_f64().unwrap() * 0.6);
    }
    for s in wide["sets"].as_array_mut().unwrap() {
        s["width"] = json!(s["width"].as_f64().unwrap() * 2.0);
    }
    v["version"] = json!(3);
    v["name"] = json!("four");
    v["controllers"] = json!([
        "fuzzy",
        { "name": "fuzzy-wide", "kind": "fuzzy", "fuzzy": wide },
        "sign",
        { "name": "sat-45", "kind": "saturation", "boundary": std::f64::consts::FRAC_PI_4 }
    ]);
    let path = dir.join("four.json");
    std::fs::write(&path, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    (path.to_str().unwrap().to_string(), v)
}

fn json(text: &str) -> Value {
    serde_json::from_str(text).unwrap()
}

#[test]
fn run_and_trace_name_every_robot_and_give_its_kind() {
    let dir = temp_dir("run");
    let (doc, _) = four(&dir);
    let trace = dir.join("trace.csv");
    let run = json(&ok(&["run", &doc, "--trace", trace.to_str().unwrap()]));
    let robots = run["robots"].as_array().unwrap();
    let got: Vec<(&str, &str)> = robots
        .iter()
        .map(|r| {
            (
                r["controller"].as_str().unwrap(),
                r["kind"].as_str().unwrap(),
            )
        })
        .collect();
    let want: Vec<(&str, &str)> = NAMES.into_iter().zip(KINDS).collect();
    assert_eq!(got, want);
    // The two fuzzy variants drive differently.
    assert_ne!(robots[0]["path_length"], robots[1]["path_length"]);
    assert_ne!(robots[3]["omega_total_variation"], json!(null));

    let csv = std::fs::read_to_string(&trace).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,controller,x,y,heading,omega,e,case"));
    let first: Vec<&str> = lines
        .by_ref()
        .take(4)
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    assert_eq!(first, NAMES, "the first step's rows, in document order");
    for l in csv.lines().skip(1) {
        let name = l.split(',').nth(1).unwrap();
        assert!(NAMES.contains(&name), "{l}");
    }
    // run's robots are the trace's: as many rows per name as steps.
    for (r, name) in robots.iter().zip(NAMES) {
        let rows = csv
            .lines()
            .filter(|l| l.split(',').nth(1) == Some(name))
            .count();
        assert_eq!(rows as u64, r["steps"].as_u64().unwrap(), "{name}");
    }
}

#[test]
fn batch_summarises_four_named_controllers_and_six_pairs() {
    let dir = temp_dir("batch");
    let (doc, _) = four(&dir);
    let per = dir.join("per.csv");
    let out = json(&ok(&[
        "batch",
        "--scenario",
        &doc,
        "--seed",
        "3",
        "--episodes",
        "4",
        "--threads",
        "2",
        "--per-episode",
        per.to_str().unwrap(),
    ]));
    let controllers = out["summary"]["controllers"].as_array().unwrap();
    let got: Vec<(&str, &str)> = controllers
        .iter()
        .map(|c| {
            (
                c["controller"].as_str().unwrap(),
                c["kind"].as_str().unwrap(),
            )
        })
        .collect();
    let want: Vec<(&str, &str)> = NAMES.into_iter().zip(KINDS).collect();
    assert_eq!(got, want);
    for c in controllers {
        assert_eq!(c["episodes"], 4);
    }
    let pairs: Vec<(&str, &str)> = out["summary"]["pairs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p["a"].as_str().unwrap(), p["b"].as_str().unwrap()))
        .collect();
    let mut want = Vec::new();
    for (i, a) in NAMES.iter().enumerate() {
        for b in &NAMES[i + 1..] {
            want.push((*a, *b));
        }
    }
    assert_eq!(pairs, want);
    assert_eq!(pairs.len(), 6);

    let csv = std::fs::read_to_string(&per).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 16);
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r[0], (i / 4).to_string());
        assert_eq!(r[1], NAMES[i % 4], "{r:?}");
        assert_eq!(r[2], KINDS[i % 4], "{r:?}");
    }
    // The fuzzy variants' total variations differ (their own parameters ran).
    let tv = |j: usize| {
        controllers[j]["mean_omega_total_variation"]
            .as_f64()
            .unwrap()
    };
    assert_ne!(tv(0), tv(1));
}

#[test]
fn tune_controller_changes_only_that_controller() {
    let dir = temp_dir("tune");
    let (doc, before) = four(&dir);
    let out = dir.join("tuned.json");
    let report = json(&ok(&[
        "tune",
        &doc,
        "--controller",
        "fuzzy-wide",
        "--seed",
        "5",
        "--episodes",
        "4",
        "--budget",
        "6",
        "--threads",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]));
    assert_eq!(report["controller"], "fuzzy-wide");
    let tuned = json(&std::fs::read_to_string(&out).unwrap());
    assert_eq!(tuned["controllers"][1]["fuzzy"], report["best"]);
    assert_eq!(tuned["name"], "four-tuned");
    let (mut t, mut b) = (tuned.clone(), before.clone());
    for v in [&mut t, &mut b] {
        v.as_object_mut().unwrap().remove("name");
        v["controllers"][1].as_object_mut().unwrap().remove("fuzzy");
    }
    assert_eq!(t, b, "only controllers[1].fuzzy (and the name) differ");
    assert_eq!(
        tuned["fuzzy"], before["fuzzy"],
        "the top-level fuzzy is kept"
    );

    // By default the first fuzzy controller, here the string "fuzzy": the
    // top-level fuzzy is tuned and the object keeps its own.
    let out2 = dir.join("tuned-first.json");
    let report2 = json(&ok(&[
        "tune",
        &doc,
        "--seed",
        "5",
        "--episodes",
        "4",
        "--budget",
        "6",
        "--threads",
        "2",
        "--out",
        out2.to_str().unwrap(),
    ]));
    assert_eq!(report2["controller"], "fuzzy");
    let tuned2 = json(&std::fs::read_to_string(&out2).unwrap());
    assert_eq!(tuned2["fuzzy"], report2["best"]);
    assert_eq!(tuned2["controllers"], before["controllers"]);
}

#[test]
fn tune_refuses_a_bad_controller_naming_the_flag() {
    let dir = temp_dir("refuse");
    let (doc, _) = four(&dir);
    let args = |name: &'static str| {
        vec![
            "tune".to_string(),
            doc.clone(),
            "--controller".into(),
            name.into(),
            "--seed".into(),
            "1".into(),
            "--episodes".into(),
            "2".into(),
            "--budget".into(),
            "1".into(),
        ]
    };
    let run = |name| {
        let a = args(name);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        input_error(&a)
    };
    assert_eq!(
        run("sign"),
        "error: --controller must name a fuzzy controller, got \"sign\", of kind sign"
    );
    assert_eq!(
        run("sat-45"),
        "error: --controller must name a fuzzy controller, got \"sat-45\", of kind saturation"
    );
    assert_eq!(
        run("nope"),
        "error: --controller must name one of the scenario's controllers (fuzzy, fuzzy-wide, sign, sat-45), got \"nope\""
    );
}

#[test]
fn objects_in_an_old_document_are_refused_naming_the_field() {
    let dir = temp_dir("old");
    let (_, mut v) = four(&dir);
    v.as_object_mut().unwrap().remove("version");
    let path = dir.join("old.json");
    std::fs::write(&path, v.to_string()).unwrap();
    let p = path.to_str().unwrap();
    assert_eq!(
        input_error(&["run", p]),
        format!(
            "error: {p}: controllers[1] is an object: objects need \"version\": 3, got version 1"
        )
    );
    // A batch configuration's objects run on the scenario: the file is named.
    let cfg = dir.join("cfg.json");
    std::fs::write(
        &cfg,
        r#"{"controllers": ["sign", {"name": "s2", "kind": "saturation", "boundary": 0.3}]}"#,
    )
    .unwrap();
    let c = cfg.to_str().unwrap();
    assert_eq!(
        input_error(&["batch", "--config", c, "--episodes", "1"]),
        format!(
            "error: {c}: controllers[1] is an object: objects need \"version\": 3, got version 1"
        )
    );
    let (doc, _) = four(&dir);
    let out = json(&ok(&[
        "batch",
        "--config",
        c,
        "--episodes",
        "1",
        "--scenario",
        &doc,
    ]));
    let names: Vec<&str> = out["summary"]["controllers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["controller"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["sign", "s2"]);
}

#[test]
fn figures_draw_each_named_controller_in_its_own_style() {
    let dir = temp_dir("figure");
    let (doc, _) = four(&dir);
    let out = dir.join("omega.svg");
    ok(&[
        "figure",
        &doc,
        "--kind",
        "omega",
        "--out",
        out.to_str().unwrap(),
    ]);
    let svg = std::fs::read_to_string(&out).unwrap();
    for name in NAMES {
        assert!(svg.contains(&format!(">{name}<")), "legend names {name}");
    }
    // Four robots, four colours: today's three and the fourth slot's green.
    for colour in ["#0072b2", "#d55e00", "#7b4fa6", "#009e73"] {
        assert_eq!(
            svg.matches(&format!("stroke=\"{colour}\"")).count(),
            2,
            "{colour}"
        );
    }
}

/// spec §13's `controllers[2].boundary` path: a sweep varies one object's
/// own parameter, and only its robot's rows change.
#[test]
fn sweep_varies_one_objects_own_boundary() {
    let dir = temp_dir("sweep");
    let (doc, _) = four(&dir);
    let csv = dir.join("sweep.csv");
    ok(&[
        "sweep",
        &doc,
        "--set",
        "controllers[3].boundary=0.3,0.6",
        "--seed",
        "1",
        "--episodes",
        "2",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 8);
    for (i, name) in NAMES.iter().enumerate() {
        let (a, b) = (&rows[i], &rows[i + 4]);
        assert_eq!((a[1], b[1]), (*name, *name));
        assert_eq!((a[2], b[2]), (KINDS[i], KINDS[i]));
        if *name == "sat-45" {
            assert_ne!(a[3..], b[3..], "{name} changes with its boundary");
        } else {
            assert_eq!(a[3..], b[3..], "{name} does not");
        }
    }
}
