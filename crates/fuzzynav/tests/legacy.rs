//! A document without `shape` or `rules` gives bit for bit today's traces
//! (spec §8). `fixtures/legacy-digests.txt` was written by this very test
//! (`FUZZYNAV_WRITE_LEGACY=1`) on the engine *before* set shapes and rules
//! existed (commit "Record pre-shapes trace digests"), so any change to the
//! Gaussian path, the fallback or the clamp shows up here as a digest change.
//!
//! Each line is `name digest`, the digest an FNV-1a 64 hash of the trace
//! (spelled as the trace CSV was when the fixture was recorded, `{}` of
//! every float, shortest round-trip, so equal text means equal bits) or of
//! the bits of ω over a dense sweep of e. The test spells the rows itself,
//! so the digests pin the arithmetic, not the CSV's notation (which now
//! writes exponents, `1.2e-18`).
//!
//! Changed on purpose since, and why: a mirror-symmetric controller is now
//! evaluated as sign(e)·f(|e|), so that ω(0) is exactly 0 and ω(−e) exactly
//! −ω(e) instead of carrying the weighted average's rounding residue
//! (ω(0) was −5.8e-20 for the default controller, and that residue counted
//! as a sign flip of ω at step 1 on `paper-static`). Re-recorded for that:
//! every preset's `trace:` and `sweep:` (their default controller is
//! mirror-symmetric), `sweep:narrow-fallback` and both `subnormal` digests.
//! `overshoot` and `trace:narrow-fallback` are symmetric too but were odd
//! bit for bit already, so they kept theirs; the non-symmetric `uneven`,
//! `one-set` and `thirty-two` documents keep their pre-shapes digests, which
//! shows that the arithmetic of controllers that are not mirror-symmetric is
//! unchanged bit for bit.

use fuzzynav::scenario::{preset, PRESETS};
use fuzzynav::{Controller, ControllerKind, Scenario};

mod common;

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

const FIXTURE: &str = include_str!("fixtures/legacy-digests.txt");

fn fnv1a(bytes: &[u8], mut h: u64) -> u64 {
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// Hand-written fuzzy objects that exercise the Gaussian engine's corners:
/// unequal widths, the no-set-fires fallback, one set, 32 sets, subnormal μ.
const CONTROLLERS: &[(&str, &str)] = &[
    (
        "uneven",
        r#"{"sets":[{"label":"A","center":-1.2,"width":0.05},{"label":"B","center":-0.3,"width":0.7},
            {"label":"C","center":0.1,"width":0.02},{"label":"D","center":0.9,"width":0.4}],
            "consequents":[-0.25,0.05,-0.1,0.3]}"#,
    ),
    (
        "narrow-fallback",
        r#"{"sets":[{"label":"L","center":-1,"width":0.001},{"label":"Z","center":0,"width":0.001},
            {"label":"R","center":1,"width":0.001}],"consequents":[-0.3,0,0.3]}"#,
    ),
    (
        "one-set",
        r#"{"sets":[{"label":"Z","center":0.2,"width":0.03}],"consequents":[0.17]}"#,
    ),
    (
        "subnormal",
        r#"{"sets":[{"label":"L","center":-1.5,"width":0.04},{"label":"R","center":1.5,"width":0.04}],
            "consequents":[-0.3,0.3]}"#,
    ),
    (
        "overshoot",
        r#"{"sets":[{"label":"L","center":-0.8,"width":0.5},{"label":"R","center":0.8,"width":0.5}],
            "consequents":[-2.5,2.5]}"#,
    ),
];

fn thirty_two() -> String {
    let sets: Vec<String> = (0..32)
        .map(|i| {
            let c = -1.6 + 0.1 * i as f64;
            format!(
                r#"{{"label":"S{i}","center":{c},"width":{}}}"#,
                0.03 + 0.01 * (i % 5) as f64
            )
        })
        .collect();
    let ys: Vec<String> = (0..32)
        .map(|i| format!("{}", (i as f64 - 15.5) / 50.0))
        .collect();
    format!(
        r#"{{"sets":[{}],"consequents":[{}]}}"#,
        sets.join(","),
        ys.join(",")
    )
}

/// `paper-static` with all three controllers and the given fuzzy object.
fn with_fuzzy(fuzzy: &str) -> Scenario {
    let mut v = common::paper_static_with_fuzzy(fuzzy);
    v["controllers"] = serde_json::json!(["fuzzy", "sign", "saturation"]);
    Scenario::from_json(&v.to_string()).unwrap()
}

/// Digest of ω's bits for 20 001 heading errors across [−2, 2] (so the input
/// clamp is covered too) and a few non-finite inputs.
fn sweep(s: &Scenario) -> u64 {
    let c = s.controller(ControllerKind::Fuzzy);
    let mut h = FNV_OFFSET;
    let mut es: Vec<f64> = (0..=20_000)
        .map(|k| -2.0 + 4.0 * k as f64 / 20_000.0)
        .collect();
    es.extend([f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, 1e-300]);
    for e in es {
        let w = c.omega(e, s.robot.omega_max);
        h = fnv1a(&w.to_bits().to_le_bytes(), h);
    }
    if let Controller::Fuzzy(f) = &c {
        for k in 0..=200 {
            let x = f.explain(-1.6 + 3.2 * k as f64 / 200.0, s.robot.omega_max);
            for m in &x.mu {
                h = fnv1a(&m.to_bits().to_le_bytes(), h);
            }
            h = fnv1a(&x.omega.to_bits().to_le_bytes(), h);
            h = fnv1a(&[u8::from(x.fallback)], h);
        }
    }
    h
}

/// The trace as the CSV spelled it when the fixture was recorded: `{}` of
/// every number, header first.
fn legacy_trace(s: &Scenario) -> String {
    let mut world = fuzzynav::World::new(s.clone()).unwrap();
    let mut out = String::from(fuzzynav::world::TRACE_CSV_HEADER);
    out.push('\n');
    while world.step_with(|r| {
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{}\n",
            r.t, r.kind, r.x, r.y, r.heading, r.omega, r.e, r.case
        ));
    }) {}
    out
}

fn digests() -> Vec<(String, u64)> {
    let mut out = Vec::new();
    for name in PRESETS.iter().map(|p| p.0) {
        let mut s = preset(name).unwrap();
        s.controllers = vec![
            ControllerKind::Fuzzy.into(),
            ControllerKind::Sign.into(),
            ControllerKind::Saturation.into(),
        ];
        let csv = legacy_trace(&s);
        out.push((format!("trace:{name}"), fnv1a(csv.as_bytes(), FNV_OFFSET)));
        out.push((format!("sweep:{name}"), sweep(&s)));
    }
    let big = thirty_two();
    let mut all: Vec<(&str, &str)> = CONTROLLERS.to_vec();
    all.push(("thirty-two", &big));
    for (name, fuzzy) in all {
        let s = with_fuzzy(fuzzy);
        let csv = legacy_trace(&s);
        out.push((format!("trace:{name}"), fnv1a(csv.as_bytes(), FNV_OFFSET)));
        out.push((format!("sweep:{name}"), sweep(&s)));
    }
    out
}

/// Also run on wasm32 in headless Chromium, where it checks that every
/// preset (and each controller document above) traces bit for bit as the
/// native build recorded: the core's same-bits-on-both-targets invariant.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn documents_without_shapes_or_rules_trace_as_before() {
    let got = digests();
    let text: String = got.iter().map(|(n, d)| format!("{n} {d:016x}\n")).collect();
    #[cfg(not(target_family = "wasm"))]
    if std::env::var_os("FUZZYNAV_WRITE_LEGACY").is_some() {
        std::fs::write(
            concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/fixtures/legacy-digests.txt"
            ),
            &text,
        )
        .unwrap();
        return;
    }
    let want: Vec<&str> = FIXTURE.lines().collect();
    assert_eq!(
        want.len(),
        got.len(),
        "fixture has a different set of cases"
    );
    for (line, have) in want.iter().zip(text.lines()) {
        assert_eq!(*line, have, "digest changed");
    }
}
