//! Regression tests from fuzzing (fuzz/, target `scenario`). Each test holds
//! the input that crashed the fuzz target, reduced by hand to what matters.

use fuzzynav::{Scenario, World};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// Wraps a `fuzzy` object into an otherwise small valid document.
fn doc_with_fuzzy(fuzzy: &str) -> String {
    format!(
        r#"{{
  "name": "regression",
  "dt": 0.1,
  "t_max": 20,
  "robot": {{ "speed": 0.2, "omega_max": 0.3, "wheel_base": 0.3, "radius": 0.15 }},
  "start": {{ "x": 0, "y": 0, "heading": 1.5707963267948966 }},
  "goal": {{ "x": 0, "y": 3 }},
  "goal_tolerance": 0.2,
  "planner": {{ "disc_radius": 0.5, "safety_margin": 0.1, "mode": "paper" }},
  "obstacles": [ {{ "x": 0.3, "y": 1.5, "radius": 0.4 }} ],
  "fuzzy": {fuzzy}
}}"#
    )
}

fn round_trips(text: &str) {
    let s = Scenario::from_json(text).expect("valid document");
    let exported = s.to_json_pretty();
    let back = Scenario::from_json(&exported).expect("export imports");
    assert_eq!(back, s, "export/import changed the document:\n{exported}");
    // Export is a fixed point, to the bit (== would not see a zero's sign).
    assert_eq!(back.to_json_pretty(), exported);
    let mut w = World::new(back).unwrap();
    w.run();
}

/// Fuzz crash 26f0cdb9 (first minutes of fuzzing): the `crossing` preset with
/// one digit of a set centre changed, −1.0471975511965979 → …978. serde_json's
/// default float parser is not correctly rounded: it read "-1.0471975511965978"
/// as the f64 printed "-1.0471975511965979", and that text back as a different
/// f64 (…598), so an exported document did not import to itself. Even the
/// default controller's NM centre (−π/3, printed "-1.0471975511965979") did
/// not survive the round trip. Fixed by serde_json's `float_roundtrip`
/// feature.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn fuzz_26f0cdb9_float_text_round_trip() {
    for center in ["-1.0471975511965978", "-1.0471975511965979"] {
        let fuzzy = format!(
            r#"{{ "sets": [ {{ "label": "NM", "center": {center}, "width": 0.2617993877991494 }} ],
               "consequents": [ -0.2 ] }}"#
        );
        round_trips(&doc_with_fuzzy(&fuzzy));
    }
    // The text parses to the correctly rounded f64, as Rust's own parser does.
    let s = Scenario::from_json(&doc_with_fuzzy(
        r#"{ "sets": [ { "label": "NM", "center": -1.0471975511965979, "width": 0.2617993877991494 } ],
             "consequents": [ -0.2 ] }"#,
    ))
    .unwrap();
    assert_eq!(
        s.fuzzy.sets[0].membership.center(),
        -std::f64::consts::FRAC_PI_3
    );
    assert_eq!(
        s.fuzzy.sets[0].membership.center(),
        "-1.0471975511965979".parse::<f64>().unwrap()
    );
}

/// The whole crashing input, verbatim: the `crossing` preset with the NM
/// centre's last digit changed.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn fuzz_26f0cdb9_verbatim() {
    // The artifact is byte for byte the preset's export with that one digit
    // changed (checked against the artifact when this test was written).
    let text = fuzzynav::scenario::preset("crossing")
        .unwrap()
        .to_json_pretty()
        .replace("-1.0471975511965979", "-1.0471975511965978");
    assert!(text.contains("-1.0471975511965978"));
    round_trips(&text);
}
