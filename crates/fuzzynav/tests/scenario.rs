//! Scenario documents (spec §6): validation messages, defaults, presets.

use fuzzynav::controller::ControllerKind;
use fuzzynav::scenario::{limits, preset, PRESETS};
use fuzzynav::{FuzzySet, PlannerMode, Scenario, ScenarioError};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, FRAC_PI_6, PI};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// A small valid document, with `fuzzy`, `controllers`, the planner's `mode`
/// and the obstacles' `heading`/`speed` omitted.
const MINIMAL: &str = r#"{
  "name": "minimal",
  "dt": 0.1,
  "t_max": 60,
  "robot": { "speed": 0.2, "omega_max": 0.3, "wheel_base": 0.3, "radius": 0.15 },
  "start": { "x": 0, "y": 0, "heading": 1.5707963267948966 },
  "goal": { "x": 0, "y": 5 },
  "goal_tolerance": 0.2,
  "planner": { "disc_radius": 0.5, "safety_margin": 0.1 },
  "obstacles": [
    { "x": 0.3, "y": 2.5, "radius": 0.6 },
    { "x": -2, "y": 4, "radius": 0.4 },
    { "x": 2, "y": 4, "radius": 0.5 }
  ]
}"#;

fn minimal() -> Scenario {
    Scenario::from_json(MINIMAL).expect("MINIMAL is valid")
}

/// Replaces the first occurrence of `from` in MINIMAL.
fn edited(from: &str, to: &str) -> String {
    assert!(MINIMAL.contains(from), "{from} not in MINIMAL");
    MINIMAL.replacen(from, to, 1)
}

fn err_of(text: &str) -> ScenarioError {
    Scenario::from_json(text).expect_err("must be rejected")
}

/// One edit of [`minimal`] and what the validator must say of the result:
/// its whole message, or `None` for a valid document.
type Edit = (&'static str, fn(&mut Scenario), Option<&'static str>);

/// Applies each row's edit to a fresh [`minimal`] and checks the verdict,
/// naming the row on failure.
fn check_edits(cases: &[Edit]) {
    for (what, edit, want) in cases {
        let mut s = minimal();
        edit(&mut s);
        match (s.validate(), want) {
            (Ok(()), None) => {}
            (Err(e), Some(want)) => assert_eq!(e.to_string(), *want, "{what}"),
            (got, want) => panic!("{what}: got {got:?}, expected {want:?}"),
        }
    }
}

/// `n` Gaussian sets 0.1 apart from −1.5, each with consequent 0.
fn n_sets(s: &mut Scenario, n: usize) {
    s.fuzzy.sets = (0..n)
        .map(|i| FuzzySet::gaussian(format!("S{i}"), -1.5 + i as f64 * 0.1, 0.1))
        .collect();
    s.fuzzy.consequents = vec![0.0; n];
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn negative_radius_names_path_and_value() {
    let text = edited(
        r#""x": 2, "y": 4, "radius": 0.5"#,
        r#""x": 2, "y": 4, "radius": -1"#,
    );
    let e = err_of(&text);
    assert_eq!(e.path, "obstacles[2].radius");
    assert_eq!(e.to_string(), "obstacles[2].radius must be > 0, got -1");
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn nan_and_infinity_via_struct_edit() {
    check_edits(&[
        (
            "obstacles[1].x = NaN",
            |s| s.obstacles[1].x = f64::NAN,
            Some("obstacles[1].x must be a finite number, got NaN"),
        ),
        (
            "robot.speed = ∞",
            |s| s.robot.speed = f64::INFINITY,
            Some("robot.speed must be a finite number, got Infinity"),
        ),
        (
            "start.heading = −∞",
            |s| s.start.heading = f64::NEG_INFINITY,
            Some("start.heading must be a finite number, got -Infinity"),
        ),
        (
            "dt = NaN",
            |s| s.dt = f64::NAN,
            Some("dt must be a finite number, got NaN"),
        ),
        (
            "fuzzy.consequents[3] = NaN",
            |s| s.fuzzy.consequents[3] = f64::NAN,
            Some("fuzzy.consequents[3] must be a finite number, got NaN"),
        ),
    ]);
}

/// JSON cannot spell NaN; a number too big for f64 is a parse error at its path.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn out_of_range_number_names_path() {
    let e = err_of(&edited(r#""dt": 0.1"#, r#""dt": 1e400"#));
    assert_eq!(e.path, "dt");
    let e = err_of(&edited(r#""dt": 0.1"#, r#""dt": "fast""#));
    assert_eq!(e.path, "dt");
    assert!(e.to_string().starts_with("dt "), "{e}");
}

/// A misspelt field anywhere is refused: the message names it, and the path
/// leads to where it stands.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn unknown_field_is_rejected_with_path() {
    // (the field, MINIMAL's text, its replacement, the path's start)
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            "sped",
            r#""radius": 0.15 }"#,
            r#""radius": 0.15, "sped": 1 }"#,
            "robot",
        ),
        (
            "colour",
            r#""name": "minimal","#,
            r#""name": "minimal", "colour": 1,"#,
            "",
        ),
        (
            "spead",
            r#"{ "x": -2, "y": 4, "radius": 0.4 }"#,
            r#"{ "x": -2, "y": 4, "radius": 0.4, "spead": 0 }"#,
            "obstacles[1]",
        ),
    ];
    for (field, from, to, path) in cases {
        let e = err_of(&edited(from, to));
        assert!(e.path.starts_with(path), "{field}: path {:?}", e.path);
        assert!(e.message.contains(field), "{field}: {e}");
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn duplicate_and_unknown_controllers() {
    let text = MINIMAL.replacen(
        "\n}",
        ",\n  \"controllers\": [\"fuzzy\", \"sign\", \"fuzzy\"]\n}",
        1,
    );
    let e = err_of(&text);
    assert_eq!(e.to_string(), "controllers[2] names \"fuzzy\" twice");
    check_edits(&[(
        "no controllers",
        |s| s.controllers.clear(),
        Some("controllers must name at least one controller"),
    )]);
    let text = MINIMAL.replacen("\n}", ",\n  \"controllers\": [\"sign\", \"pid\"]\n}", 1);
    let e = err_of(&text);
    assert_eq!(e.path, "controllers[1]");
}

/// Counts and lengths at their limits and one past: 1 to 32 sets, one
/// consequent per set, at most 10⁶ steps and t_max ≤ 36000, names and labels
/// of at most 200 characters (not bytes).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn count_and_length_limits() {
    check_edits(&[
        (
            "33 sets",
            |s| n_sets(s, 33),
            Some("fuzzy.sets must have 1 to 32 sets, got 33"),
        ),
        ("32 sets are allowed", |s| n_sets(s, 32), None),
        (
            "0 sets",
            |s| n_sets(s, 0),
            Some("fuzzy.sets must have 1 to 32 sets, got 0"),
        ),
        (
            "a consequent short",
            |s| {
                s.fuzzy.consequents.pop();
            },
            Some("fuzzy.consequents must have one value per set (7), got 6"),
        ),
        (
            // 36000 / 0.01 = 3.6e6 steps > 1e6.
            "3.6e6 steps",
            |s| (s.t_max, s.dt) = (36_000.0, 0.01),
            Some("t_max gives 3600000 steps at dt = 0.01, at most 1000000 allowed"),
        ),
        (
            // 36000 / 0.036 = 1e6 steps, exactly the limit.
            "1e6 steps are allowed",
            |s| (s.t_max, s.dt) = (36_000.0, 0.036),
            None,
        ),
        (
            "t_max = 36001",
            |s| (s.t_max, s.dt) = (36_001.0, 0.1),
            Some("t_max must be <= 36000, got 36001"),
        ),
        (
            "a 200-character, 400-byte name is allowed",
            |s| s.name = "é".repeat(200),
            None,
        ),
        (
            "a 201-character name",
            |s| s.name = "x".repeat(201),
            Some("name must be at most 200 characters, got 201"),
        ),
        (
            "a 201-character label",
            |s| s.fuzzy.sets[2].label = "y".repeat(201),
            Some("fuzzy.sets[2].label must be at most 200 characters, got 201"),
        ),
    ]);
}

/// A document over 1 MiB is refused before parsing, even if it is valid JSON
/// (here MINIMAL padded with spaces to 1 MiB + 1 byte).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn document_over_one_mebibyte() {
    assert_eq!(limits::MAX_DOCUMENT_BYTES, 1 << 20);
    let mut text = MINIMAL.to_string();
    text.push_str(&" ".repeat((1 << 20) - text.len()));
    assert_eq!(text.len(), 1 << 20);
    assert!(
        Scenario::from_json(&text).is_ok(),
        "exactly 1 MiB is allowed"
    );
    text.push(' ');
    let e = err_of(&text);
    assert_eq!(e.path, "");
    assert_eq!(
        e.to_string(),
        "document must be at most 1048576 bytes, got 1048577"
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn range_messages() {
    check_edits(&[
        ("dt = 0", |s| s.dt = 0.0, Some("dt must be > 0, got 0")),
        (
            "robot.speed = −0.5",
            |s| s.robot.speed = -0.5,
            Some("robot.speed must be >= 0, got -0.5"),
        ),
        (
            "obstacles[0].speed = −1",
            |s| s.obstacles[0].speed = -1.0,
            Some("obstacles[0].speed must be >= 0, got -1"),
        ),
        (
            "fuzzy.sets[6].width = 0",
            |s| {
                s.fuzzy.sets[6].membership = fuzzynav::Membership::Gaussian {
                    center: 1.0,
                    width: 0.0,
                }
            },
            Some("fuzzy.sets[6].width must be > 0, got 0"),
        ),
        (
            "goal.x = 2e6",
            |s| s.goal.x = 2e6,
            Some("goal.x must be within ±1000000, got 2000000"),
        ),
    ]);
    // Trailing garbage after the document is an error for the whole document.
    let e = err_of(&format!("{MINIMAL} x"));
    assert_eq!(e.path, "");
}

/// Omitted `fuzzy` → spec §3's seven sets; omitted `controllers` → fuzzy and
/// sign; omitted obstacle heading/speed → 0 (static); omitted mode → paper.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn omitted_fields_take_spec_defaults() {
    let s = minimal();
    assert_eq!(s.controllers, [ControllerKind::Fuzzy, ControllerKind::Sign]);
    assert_eq!(s.planner.mode, PlannerMode::Paper);
    for o in &s.obstacles {
        assert_eq!((o.heading, o.speed), (0.0, 0.0));
    }
    let centers = [
        -FRAC_PI_2, -FRAC_PI_3, -FRAC_PI_6, 0.0, FRAC_PI_6, FRAC_PI_3, FRAC_PI_2,
    ];
    assert_eq!(s.fuzzy.sets.len(), 7);
    for (set, c) in s.fuzzy.sets.iter().zip(centers) {
        let fuzzynav::Membership::Gaussian { center, width } = set.membership else {
            panic!("not Gaussian")
        };
        assert!((center - c).abs() < 1e-15);
        assert!((width - PI / 12.0).abs() < 1e-15);
    }
    assert_eq!(s.fuzzy.consequents, [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3]);
}

/// spec §6's example document is valid as printed.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn spec_example_document_is_valid() {
    let text = r#"{
  "name": "paper-static",
  "dt": 0.1,
  "t_max": 300,
  "robot": { "speed": 0.2, "omega_max": 0.3, "wheel_base": 0.3, "radius": 0.15 },
  "start": { "x": 0, "y": 0, "heading": 1.5707963267948966 },
  "goal": { "x": 0, "y": 12 },
  "goal_tolerance": 0.2,
  "planner": { "disc_radius": 0.5, "safety_margin": 0.1, "mode": "paper" },
  "obstacles": [ { "x": 0.3, "y": 2.5, "radius": 0.6, "heading": 0, "speed": 0 } ],
  "fuzzy": {
    "sets": [ { "label": "NL", "center": -1.5707963267948966, "width": 0.2617993877991494 } ],
    "consequents": [ -0.3 ]
  },
  "controllers": ["fuzzy", "sign"]
}"#;
    let s = Scenario::from_json(text).expect("the spec example is valid");
    assert_eq!(s.steps(), 3000);
    assert_eq!(s.fuzzy.sets.len(), 1);
    assert_eq!(s.obstacles.len(), 1);
}

/// Every preset validates and round-trips through to_json_pretty/from_json
/// unchanged (and its JSON is stable).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn presets_validate_and_round_trip() {
    let names: Vec<&str> = PRESETS.iter().map(|(n, _)| *n).collect();
    for required in ["paper-static", "paper-dynamic", "blind-spot"] {
        assert!(names.contains(&required), "missing preset {required}");
    }
    for name in names {
        let s = preset(name).expect("listed preset exists");
        assert_eq!(s.name, name);
        s.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
        let text = s.to_json_pretty();
        let back = Scenario::from_json(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(back, s, "{name}");
        assert_eq!(back.to_json_pretty(), text, "{name}");
    }
    assert!(preset("no-such-preset").is_none());
}

/// The paper presets' fixed facts (spec §6).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn paper_preset_facts() {
    let s = preset("paper-static").unwrap();
    assert_eq!((s.start.x, s.start.y), (0.0, 0.0));
    assert!((s.start.heading - FRAC_PI_2).abs() < 1e-15);
    assert_eq!((s.goal.x, s.goal.y), (0.0, 12.0));
    assert_eq!(s.obstacles.len(), 5);
    assert!(s.obstacles.iter().all(|o| o.speed == 0.0));

    let d = preset("paper-dynamic").unwrap();
    assert_eq!((d.start.x, d.start.y), (0.0, 0.0));
    assert!((d.start.heading - PI / 4.0).abs() < 1e-15);
    assert_eq!((d.goal.x, d.goal.y), (8.0, 10.0));
    let table2 = [
        (2.0, 4.0, -PI / 4.0, 0.05),
        (13.0, 6.0, -PI, 0.05),
        (4.0, 8.0, -PI / 4.0, 0.1),
    ];
    assert_eq!(d.obstacles.len(), 3);
    for (o, (x, y, h, v)) in d.obstacles.iter().zip(table2) {
        assert_eq!((o.x, o.y, o.speed), (x, y, v));
        assert!((o.heading - h).abs() < 1e-15);
    }
}
