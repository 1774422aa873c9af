//! `fuzzynav tune` (spec §9): same bytes for any --threads, only `fuzzy`
//! changes in --out, and every bad flag is one line naming it, exit 1.

use serde_json::Value;

mod common;
use common::{input_error, ok, temp_dir};

const SMALL: [&str; 7] = [
    "tune",
    "paper-static",
    "--seed",
    "5",
    "--episodes",
    "8",
    "--budget",
];

#[test]
fn same_bytes_for_any_thread_count_and_only_fuzzy_changes() {
    let dir = temp_dir("threads");
    let mut outs = Vec::new();
    let mut reports = Vec::new();
    for threads in ["1", "2", "3"] {
        let out = dir.join(format!("t{threads}.json"));
        let mut args = SMALL.to_vec();
        args.extend(["14", "--threads", threads, "--out", out.to_str().unwrap()]);
        reports.push(ok(&args));
        outs.push(std::fs::read(&out).unwrap());
    }
    assert_eq!(outs[0], outs[1], "--threads 1 and 2 write the same file");
    assert_eq!(outs[0], outs[2], "--threads 1 and 3 write the same file");
    assert_eq!(reports[0], reports[1]);
    assert_eq!(reports[0], reports[2]);

    let tuned: Value = serde_json::from_slice(&outs[0]).unwrap();
    let base: Value = serde_json::from_str(&ok(&["show", "paper-static"])).unwrap();
    let (mut t, mut b) = (tuned.clone(), base.clone());
    for key in ["fuzzy", "name"] {
        t.as_object_mut().unwrap().remove(key);
        b.as_object_mut().unwrap().remove(key);
    }
    assert_eq!(t, b, "only fuzzy and the name differ");
    assert_eq!(tuned["name"], "paper-static-tuned");
    let report: Value = serde_json::from_str(&reports[0]).unwrap();
    assert_eq!(tuned["fuzzy"], report["best"]);
    assert_eq!(report["scenario"], "paper-static");
    assert_eq!(report["evaluations"], 14);
    for table in ["training", "validation"] {
        for who in ["start", "best", "sign", "saturation"] {
            let r = &report[table][who];
            assert!(r["objective"].is_number(), "{table}.{who}");
            assert!(r["collisions"].is_u64() && r["mean_omega_total_variation"].is_number());
        }
    }
    assert_eq!(report["validation"]["seed"], 1_000_005);
    // The defaults filled in, and how sure the validation is.
    assert_eq!(report["options"]["params"], "all");
    assert_eq!(report["options"]["symmetric"], true);
    assert_eq!(report["options"]["fields"], "mixed");
    assert_eq!(report["options"]["start"], "saturation");
    let c = &report["confidence"];
    for who in ["start", "best", "sign", "saturation"] {
        let iv = c["collision_rate"][who].as_array().unwrap();
        let rate = report["validation"][who]["collision_rate"]
            .as_f64()
            .unwrap();
        assert!(iv[0].as_f64().unwrap() <= rate && rate <= iv[1].as_f64().unwrap());
    }
    assert!(c["best_vs_sign"]["p_value"].is_number());
    assert!(c["summary"].as_str().unwrap().contains("sign"));
    assert!(report["front"].as_array().is_some_and(|f| !f.is_empty()));
    // The tuned file runs like any scenario.
    ok(&["run", dir.join("t1.json").to_str().unwrap()]);
}

#[test]
fn nothing_better_keeps_the_start_controller_unchanged() {
    let dir = temp_dir("nothing");
    let out = dir.join("same.json");
    let mut args = SMALL.to_vec();
    // --name keeps the start's name, so the file is the start's bytes.
    args.extend([
        "1",
        "--start",
        "current",
        "--out",
        out.to_str().unwrap(),
        "--name",
        "paper-static",
    ]);
    let report: Value = serde_json::from_str(&ok(&args)).unwrap();
    assert_eq!(report["improved"], false);
    assert!(report["message"]
        .as_str()
        .unwrap()
        .contains("kept unchanged"));
    let written = std::fs::read_to_string(&out).unwrap();
    assert_eq!(
        written,
        ok(&["show", "paper-static"]),
        "the start scenario, byte for byte"
    );
}

#[test]
fn every_bad_flag_is_one_line_naming_it() {
    let dir = temp_dir("flags");
    let mut lopsided = fuzzynav::scenario::preset("paper-static").unwrap();
    lopsided.fuzzy.consequents[0] = -0.25;
    let lop = dir.join("lopsided.json");
    std::fs::write(&lop, lopsided.to_json_pretty()).unwrap();
    let mut shuffled = fuzzynav::scenario::preset("paper-static").unwrap();
    shuffled.fuzzy.sets.swap(2, 3);
    let shuf = dir.join("shuffled.json");
    std::fs::write(&shuf, shuffled.to_json_pretty()).unwrap();
    let missing_dir = dir.join("no/such/dir/out.json");
    let lop = lop.to_str().unwrap();
    let shuf = shuf.to_str().unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--seed", "-1"], "--seed"),
        (vec!["--seed", "x"], "--seed"),
        (vec!["--episodes", "0"], "--episodes"),
        (vec!["--episodes", "10001"], "--episodes"),
        (vec!["--episodes", "2.5"], "--episodes"),
        (vec!["--budget", "0"], "--budget"),
        (vec!["--budget", "10001"], "--budget"),
        (vec!["--threads", "0"], "--threads"),
        (vec!["--threads", "99999"], "--threads"),
        (vec!["--params", "slopes"], "--params"),
        (vec!["--margin", "0.6"], "--margin"),
        (vec!["--margin", "NaN"], "--margin"),
        (vec!["--z", "-1"], "--z"),
        (vec!["--z", "6"], "--z"),
        (vec!["--fields", "wide"], "--fields"),
        (vec!["--start", "sign"], "--start"),
        (vec!["--finalists", "51"], "--finalists"),
        (vec!["--episodes", "1"], "--episodes"),
        (vec!["--out", missing_dir.to_str().unwrap()], "--out"),
        (vec!["--out", dir.to_str().unwrap()], "--out"),
    ];
    for (extra, flag) in cases {
        let mut args = vec!["tune", "paper-static"];
        for (name, default) in [("--seed", "1"), ("--episodes", "5")] {
            if extra[0] != name {
                args.extend([name, default]);
            }
        }
        args.extend(extra.iter().copied());
        let e = input_error(&args);
        assert!(e.starts_with(&format!("error: {flag} ")), "{args:?}: {e}");
    }
    let e = input_error(&[
        "tune",
        lop,
        "--seed",
        "1",
        "--episodes",
        "5",
        "--symmetric",
        "--start",
        "current",
    ]);
    assert!(e.starts_with("error: --symmetric "), "{e}");
    let e = input_error(&[
        "tune",
        shuf,
        "--seed",
        "1",
        "--episodes",
        "5",
        "--params",
        "centers",
    ]);
    assert!(e.starts_with("error: --params centers: "), "{e}");
    let e = input_error(&["tune", "nowhere", "--seed", "1", "--episodes", "5"]);
    assert!(
        e.starts_with("error: nowhere: no such file, nor a preset name"),
        "{e}"
    );
}

#[test]
fn name_names_the_tuned_scenario_and_is_checked_like_a_name() {
    let dir = temp_dir("name");
    let out = dir.join("named.json");
    let mut args = SMALL.to_vec();
    args.extend(["3", "--out", out.to_str().unwrap(), "--name", "my variant"]);
    ok(&args);
    let tuned: Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!(tuned["name"], "my variant");
    let long = "x".repeat(201);
    let mut args = SMALL.to_vec();
    args.extend(["3", "--name", &long]);
    assert_eq!(
        input_error(&args),
        "error: --name must be at most 200 characters, got 201"
    );
}
