//! Spec §16 on the command line: general fuzzy controllers (FLL run by the
//! general engine) imported by name binding, run, batched, evaluated and
//! exported through the real binary.

mod common;
use common::{input_error, ok, ok_quiet, temp_dir, with_stdin};
use serde_json::Value;
use std::path::PathBuf;

fn engine_fixture(name: &str) -> String {
    common::crate_file("../fuzzynav-engine/tests/fixtures", name)
}

fn preset_fll() -> String {
    let p =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../fuzzynav/src/scenario/mamdani-pd.fll");
    std::fs::read_to_string(p).unwrap()
}

fn robots(run: &str) -> Vec<Value> {
    let v: Value = serde_json::from_str(run).unwrap();
    v["robots"].as_array().unwrap().clone()
}

#[test]
fn the_mamdani_preset_is_listed_runs_and_exports_the_fll_it_runs() {
    assert!(ok_quiet(&["presets"]).lines().any(|l| l == "mamdani"));
    let r = robots(&ok_quiet(&["run", "mamdani"]));
    assert_eq!(r[3]["controller"], "mamdani");
    assert_eq!(
        (r[3]["reached"].as_bool(), r[3]["collided"].as_bool()),
        (Some(true), Some(false))
    );
    assert_eq!(
        ok_quiet(&[
            "export",
            "mamdani",
            "--format",
            "fll",
            "--controller",
            "mamdani"
        ]),
        preset_fll()
    );
    assert_eq!(
        input_error(&["export", "mamdani", "--format", "fis", "--controller", "mamdani"]),
        "error: --format fis: mamdani is a general fuzzy controller (fll), exported as the FLL it runs: use --format fll"
    );
    // A named paper-shaped controller exports as before; a missing name is one line.
    assert_eq!(
        ok_quiet(&[
            "export",
            "mamdani",
            "--format",
            "fis",
            "--controller",
            "fuzzy"
        ]),
        ok_quiet(&["export", "mamdani", "--format", "fis"])
    );
    assert_eq!(
        input_error(&["export", "mamdani", "--format", "fll", "--controller", "nope"]),
        "error: --controller must name one of the scenario's controllers (fuzzy, sign, saturation, mamdani), got \"nope\""
    );
}

#[test]
fn import_as_binds_inputs_by_name_and_the_result_runs_and_batches() {
    let dir = temp_dir("import_as");
    // A FIS file with inputs e and de and outputs omega and brake: stored as
    // the FLL the engine reads from it, steering by `omega`.
    let doc = ok_quiet(&[
        "import",
        &engine_fixture("mamdani.fis"),
        "--as",
        "mam",
        "--into",
        "paper-dynamic",
    ]);
    let v: Value = serde_json::from_str(&doc).unwrap();
    assert_eq!(v["version"], 3);
    let entry = &v["controllers"][3];
    assert_eq!(
        (entry["name"].as_str(), entry["kind"].as_str()),
        (Some("mam"), Some("fuzzy"))
    );
    assert!(entry["fll"]
        .as_str()
        .unwrap()
        .starts_with("Engine: mamdani\nInputVariable: e\n"));
    let path = dir.join("mam.json");
    std::fs::write(&path, &doc).unwrap();
    let file = path.to_str().unwrap();
    let r = robots(&ok_quiet(&["run", file]));
    assert_eq!(r.len(), 4);
    assert_eq!(r[3]["controller"], "mam");
    // Importing again under the same name replaces it, not adds a fifth.
    let again: Value = serde_json::from_str(&ok_quiet(&[
        "import",
        &engine_fixture("mamdani.fll"),
        "--as",
        "mam",
        "--into",
        file,
    ]))
    .unwrap();
    assert_eq!(again["controllers"].as_array().unwrap().len(), 4);
    // The batch runs it, the same bytes on one thread and on two.
    let batch = |threads| {
        ok(&[
            "batch",
            "--scenario",
            file,
            "--episodes",
            "6",
            "--threads",
            threads,
        ])
    };
    let (one, two) = (batch("1"), batch("2"));
    assert_eq!(one, two);
    let b: Value = serde_json::from_str(&one).unwrap();
    assert_eq!(b["summary"]["controllers"][3]["controller"], "mam");
    assert_eq!(b["summary"]["controllers"][3]["episodes"], 6);
}

#[test]
fn import_as_refuses_an_unbound_input_and_a_taken_name() {
    let dir = temp_dir("import_refusals");
    let bad = preset_fll()
        .replace("InputVariable: de", "InputVariable: speed")
        .replace(" de is ", " speed is ");
    let path = dir.join("bad.fll");
    std::fs::write(&path, bad).unwrap();
    assert_eq!(
        input_error(&["import", path.to_str().unwrap(), "--as", "pd"]),
        "error: controllers[3].fll has input speed, which is bound to no signal: name it e, de, d or g (or heading_error, heading_error_rate, obstacle_distance, goal_distance)"
    );
    let good = dir.join("pd.fll");
    std::fs::write(&good, preset_fll()).unwrap();
    assert_eq!(
        input_error(&["import", good.to_str().unwrap(), "--as", "sign"]),
        "error: --as \"sign\" names the scenario's sign controller: choose another name"
    );
    assert_eq!(
        input_error(&["import", good.to_str().unwrap(), "--as", "Bad Name"]),
        "error: controllers[3].name must be 1 to 40 characters of a-z 0-9 - _ ., got \"Bad Name\""
    );
}

#[test]
fn eval_of_a_general_controller_reads_its_inputs_and_clamps_as_the_robot() {
    let dir = temp_dir("eval_general");
    let fll = dir.join("pd.fll");
    std::fs::write(&fll, preset_fll()).unwrap();
    let points = "de,e\n0,0.2\n-1,0.2\n0.5,-0.1\n0,-1.4\n";
    let robot = with_stdin(&["eval", "mamdani", "--controller", "mamdani"], points);
    assert!(
        robot.status.success(),
        "{}",
        String::from_utf8_lossy(&robot.stderr)
    );
    let file = with_stdin(&["eval", fll.to_str().unwrap()], points);
    assert!(file.status.success());
    let rows = |o: &[u8]| -> Vec<f64> {
        String::from_utf8(o.to_vec())
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.parse().unwrap())
            .collect()
    };
    let (robot, file) = (rows(&robot.stdout), rows(&file.stdout));
    assert_eq!(robot.len(), 4);
    for (r, f) in robot.iter().zip(&file) {
        // The file's output range reaches ±0.45; the robot clamps at ±0.3.
        assert_eq!(*r, f.clamp(-0.3, 0.3));
    }
    assert_eq!(robot[3], -0.3);
    let out = with_stdin(
        &["eval", "mamdani", "--controller", "mamdani"],
        "e,x\n0,0\n",
    );
    assert_eq!(
        String::from_utf8(out.stderr).unwrap().trim_end(),
        "error: stdin line 1: \"x\" is not an input of mamdani (inputs: e,de)"
    );
}

#[test]
fn tune_controller_tunes_a_general_one_and_writes_back_only_its_fll() {
    let dir = temp_dir("tune_general");
    let out = dir.join("tuned.json");
    let args = |threads: &'static str| {
        vec![
            "tune",
            "mamdani",
            "--seed",
            "3",
            "--controller",
            "mamdani",
            "--episodes",
            "4",
            "--budget",
            "3",
            "--finalists",
            "0",
            "--threads",
            threads,
        ]
    };
    let mut with_out = args("2");
    with_out.extend(["--out", out.to_str().unwrap()]);
    let report = ok(&with_out);
    assert_eq!(report, ok(&args("1")), "the same bytes on any --threads");
    let r: Value = serde_json::from_str(&report).unwrap();
    assert_eq!(r["controller"], "mamdani");
    assert_eq!(r["options"]["start"], "current");
    let best = r["best"].as_str().expect("the best is FLL text");
    let tuned: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let mut want: Value = serde_json::from_str(&ok_quiet(&["show", "mamdani"])).unwrap();
    want["controllers"][3]["fll"] = Value::from(best);
    want["name"] = Value::from("mamdani-tuned");
    assert_eq!(tuned, want);
    assert_eq!(robots(&ok_quiet(&["run", out.to_str().unwrap()])).len(), 4);
    assert_eq!(
        input_error(&["tune", "mamdani", "--seed", "1", "--controller", "mamdani", "--start", "saturation"]),
        "error: --start must be current for a general controller (the saturation fit is the paper's controller's)"
    );
}
