//! `fuzzynav sweep` (spec §13): every point of the grid is the batch on the
//! document with those values set, row for row; the SVG has one labelled
//! marker per point and controller; bad flags are one line naming them.

use serde_json::Value;

mod common;
use common::{input_error, ok, temp_dir};

const SUMMARY_COLUMNS: [&str; 11] = [
    "controller",
    "kind",
    "episodes",
    "reached",
    "success_rate",
    "collisions",
    "timeouts",
    "mean_path_length",
    "mean_time_to_goal",
    "mean_omega_total_variation",
    "mean_omega_sign_flips",
];

#[test]
fn each_row_equals_the_batch_on_the_document_with_its_values() {
    let dir = temp_dir("rows");
    let csv = dir.join("s.csv");
    let svg = dir.join("s.svg");
    let out = ok(&[
        "sweep",
        "paper-static",
        "--set",
        "saturation.boundary=0.3,0.6",
        "--set",
        "fuzzy.sets[*].width=0.2,0.4",
        "--seed",
        "2",
        "--episodes",
        "12",
        "--csv",
        csv.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    let v: Value = serde_json::from_str(&out).unwrap();
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 4);
    // The first --set varies slowest.
    let values: Vec<Value> = points.iter().map(|p| p["values"].clone()).collect();
    assert_eq!(
        values,
        [
            serde_json::json!([0.3, 0.2]),
            serde_json::json!([0.3, 0.4]),
            serde_json::json!([0.6, 0.2]),
            serde_json::json!([0.6, 0.4]),
        ]
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[..2], ["saturation.boundary", "fuzzy.sets[*].width"]);
    assert_eq!(header[2..], SUMMARY_COLUMNS);
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 4 * 3);

    // Point 3 (boundary 0.6, every width 0.4) against its own batch.
    let mut doc: Value = serde_json::from_str(&ok(&["show", "paper-static"])).unwrap();
    doc["saturation"]["boundary"] = 0.6.into();
    for set in doc["fuzzy"]["sets"].as_array_mut().unwrap() {
        set["width"] = 0.4.into();
    }
    let path = dir.join("point3.json");
    std::fs::write(&path, doc.to_string()).unwrap();
    let batch: Value = serde_json::from_str(&ok(&[
        "batch",
        "--scenario",
        path.to_str().unwrap(),
        "--seed",
        "2",
        "--episodes",
        "12",
    ]))
    .unwrap();
    assert_eq!(points[3]["summary"], batch["summary"]);
    assert_eq!(points[3]["scenario_sha256"], batch["scenario_sha256"]);
    let controllers = batch["summary"]["controllers"].as_array().unwrap();
    for (j, c) in controllers.iter().enumerate() {
        let row = &rows[3 * 3 + j];
        assert_eq!(row[..2], ["0.6", "0.4"]);
        for (k, col) in SUMMARY_COLUMNS.iter().enumerate() {
            let cell = row[2 + k];
            let want = if *col == "kind" {
                &c["controller"]
            } else {
                &c[*col]
            };
            match want {
                Value::String(s) => assert_eq!(cell, s),
                Value::Null => assert_eq!(cell, ""),
                n => assert_eq!(cell.parse::<f64>().unwrap(), n.as_f64().unwrap(), "{col}"),
            }
        }
    }

    // The figure: one labelled marker per point and controller, a legend
    // entry per controller.
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
    assert!(s.trim_end().ends_with("</svg>"));
    assert_eq!(s.matches("<g><title>").count(), 12);
    assert_eq!(s.matches("<circle").count(), 12 + 3);
    // Every point's values label its markers (coinciding markers share
    // one label, their values joined by " | ").
    for p in ["0.3, 0.2", "0.3, 0.4", "0.6, 0.2", "0.6, 0.4"] {
        assert!(
            s.contains(&format!(">{p}<"))
                || s.contains(&format!(" {p} |"))
                || s.contains(&format!("| {p}<"))
                || s.contains(&format!(">{p} |")),
            "{p}"
        );
        assert_eq!(
            s.matches(&format!(": {p} — ")).count(),
            3,
            "a tooltip per controller"
        );
    }
    assert!(s.contains("mean ω total variation") && s.contains("collision rate"));
}

#[test]
fn text_values_and_single_entries_of_lists_can_be_swept() {
    let dir = temp_dir("text");
    let mut doc: Value = serde_json::from_str(&ok(&["show", "paper-static"])).unwrap();
    doc["controllers"] = serde_json::json!(["fuzzy", "sign"]);
    let path = dir.join("two.json");
    std::fs::write(&path, doc.to_string()).unwrap();
    let out = ok(&[
        "sweep",
        path.to_str().unwrap(),
        "--set",
        "planner.mode=paper,extent",
        "--set",
        "controllers[1]=sign,saturation",
        "--seed",
        "1",
        "--episodes",
        "2",
    ]);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        v["sets"][0]["values"],
        serde_json::json!(["paper", "extent"])
    );
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 4);
    let names = |p: &Value| -> Vec<String> {
        p["summary"]["controllers"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["controller"].as_str().unwrap().to_string())
            .collect()
    };
    assert_eq!(names(&points[0]), ["fuzzy", "sign"]);
    assert_eq!(names(&points[1]), ["fuzzy", "saturation"]);
    // Making a controller appear twice is refused as the validator says.
    let e = input_error(&[
        "sweep",
        "paper-static",
        "--set",
        "controllers[1]=fuzzy",
        "--seed",
        "1",
        "--episodes",
        "2",
    ]);
    assert_eq!(
        e,
        "error: --set controllers[1]=\"fuzzy\": controllers[1] names \"fuzzy\" twice"
    );
}

#[test]
fn bad_sets_and_flags_are_one_line_naming_them() {
    let base = ["sweep", "paper-static", "--seed", "1", "--episodes", "2"];
    let with_set = |set: &str| {
        let mut a = base.to_vec();
        a.extend(["--set", set]);
        input_error(&a)
    };
    assert!(with_set("saturation.boundary")
        .starts_with("error: --set saturation.boundary: must be PATH=V1,V2,…"));
    assert_eq!(
        with_set("saturation.boundary=0.3,-1"),
        "error: --set saturation.boundary=-1: saturation.boundary must be > 0, got -1"
    );
    assert!(with_set("colour.hue=1")
        .starts_with("error: --set colour.hue=1: colour is not in the document (fields there: "));
    assert_eq!(
        with_set("fuzzy.sets[9].width=0.3"),
        "error: --set fuzzy.sets[9].width=0.3: fuzzy.sets[9] is past the end of fuzzy.sets (7 entries)"
    );
    assert!(with_set("planner.radius=1").starts_with(
        "error: --set planner.radius=1: planner.radius is invalid: unknown field `radius`"
    ));
    assert!(with_set("fuzzy.sets[x].width=1")
        .starts_with("error: --set fuzzy.sets[x].width=1: [x] must be an index or [*]"));
    assert_eq!(
        with_set("saturation.boundary=0.3,,0.4"),
        "error: --set saturation.boundary=0.3,,0.4: has an empty value"
    );
    let hundred: Vec<String> = (1..=101).map(|i| format!("{}", i as f64 / 100.0)).collect();
    let big = format!("saturation.boundary={}", hundred.join(","));
    let mut a = base.to_vec();
    a.extend(["--set", &big, "--set", &big]);
    assert!(input_error(&a).starts_with("error: --set: the grid has more than 10000 points"));

    let set = ["--set", "saturation.boundary=0.3"];
    for (flag, value) in [("--seed", "-1"), ("--episodes", "0"), ("--threads", "0")] {
        let mut a = vec!["sweep", "paper-static"];
        for (f, v) in [("--seed", "1"), ("--episodes", "2"), ("--threads", "1")] {
            a.extend([f, if f == flag { value } else { v }]);
        }
        a.extend(set);
        let e = input_error(&a);
        assert!(
            e.starts_with(&format!("error: {flag} must be a whole number")),
            "{e}"
        );
    }
    let mut a = base.to_vec();
    a.extend(set);
    a.extend(["--csv", "/no/such/dir/s.csv"]);
    assert!(input_error(&a).starts_with("error: --csv /no/such/dir/s.csv: directory"));
}
