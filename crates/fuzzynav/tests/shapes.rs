//! Set shapes and explicit rules (spec §8): golden files computed outside the
//! engine (fixtures/shapes/generate.py), formulas written here independently
//! of the engine, the validator's messages, rule semantics, the schema
//! version, and the editor's handles.

use fuzzynav::fuzzy::{limits, HandleKind, Membership, Shape};
use fuzzynav::scenario::preset;
use fuzzynav::{Controller, ControllerKind, FuzzyController, FuzzySet, Rule, Scenario};
use std::f64::consts::FRAC_PI_2;

mod common;

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// `paper-static` with `fuzzy` replaced by this JSON object.
fn doc(fuzzy: &str) -> String {
    common::paper_static_with_fuzzy(fuzzy).to_string()
}

fn scenario(fuzzy: &str) -> Scenario {
    Scenario::from_json(&doc(fuzzy)).unwrap_or_else(|e| panic!("{e}"))
}

fn error(fuzzy: &str) -> String {
    Scenario::from_json(&doc(fuzzy))
        .expect_err("must be refused")
        .to_string()
}

macro_rules! golden {
    ($name:ident, $file:literal) => {
        #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
        fn $name() {
            let g: serde_json::Value =
                serde_json::from_str(include_str!(concat!("fixtures/shapes/", $file))).unwrap();
            let s = scenario(&g["fuzzy"].to_string());
            let c = s.controller(ControllerKind::Fuzzy);
            let samples = g["samples"].as_array().unwrap();
            assert!(samples.len() > 60);
            for p in samples {
                let (e, want) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
                let got = c.omega(e, 0.3);
                assert!(
                    (got - want).abs() <= 1e-12,
                    "{}: ω({e}) = {got}, golden {want}",
                    $file
                );
                // The document's own convenience path agrees bit for bit.
                assert_eq!(
                    s.fuzzy
                        .output(fuzzynav::controller::clamp_error(e))
                        .clamp(-0.3, 0.3),
                    got
                );
                assert_eq!(s.fuzzy.explain(e, 0.3).omega, got);
            }
        }
    };
}

golden!(golden_triangle, "triangle.json");
golden!(golden_trapezoid, "trapezoid.json");
golden!(golden_bell, "bell.json");
golden!(golden_gaussian, "gaussian.json");
golden!(golden_mixed_shapes_with_rules, "mixed-rules.json");

/// Each shape against a formula written here, not copied from the engine:
/// triangles and trapezoids as min/max of their flanks, the bell with std's
/// `powf`, the Gaussian with std's `exp`.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn memberships_match_independent_formulas() {
    let tri = |a: f64, b: f64, c: f64, x: f64| ((x - a) / (b - a)).min((c - x) / (c - b)).max(0.0);
    let trap = |a: f64, b: f64, c: f64, d: f64, x: f64| {
        ((x - a) / (b - a)).min(1.0).min((d - x) / (d - c)).max(0.0)
    };
    for k in 0..=400 {
        let x = -2.0 + 4.0 * k as f64 / 400.0;
        let t = Membership::Triangle {
            a: -0.7,
            b: 0.1,
            c: 0.4,
        };
        assert!(
            (t.eval(x) - tri(-0.7, 0.1, 0.4, x)).abs() < 1e-15,
            "triangle {x}"
        );
        let q = Membership::Trapezoid {
            a: -1.0,
            b: -0.2,
            c: 0.3,
            d: 1.1,
        };
        assert!(
            (q.eval(x) - trap(-1.0, -0.2, 0.3, 1.1, x)).abs() < 1e-15,
            "trapezoid {x}"
        );
        let bell = Membership::Bell {
            center: 0.2,
            width: 0.35,
            slope: 1.7,
        };
        let want = 1.0 / (1.0 + ((x - 0.2) / 0.35f64).abs().powf(3.4));
        assert!((bell.eval(x) - want).abs() < 1e-14, "bell {x}");
        let g = Membership::Gaussian {
            center: -0.3,
            width: 0.2,
        };
        let want = (-((x + 0.3) / 0.2f64).powi(2)).exp();
        assert!((g.eval(x) - want).abs() < 1e-14, "gaussian {x}");
    }
    // Landmarks: ½ at a bell's center ± width, e⁻¹ at a Gaussian's.
    let bell = Membership::Bell {
        center: 0.0,
        width: 0.5,
        slope: 3.0,
    };
    assert!((bell.eval(0.5) - 0.5).abs() < 1e-15);
    assert!((bell.eval(-0.5) - 0.5).abs() < 1e-15);
}

/// Degenerate edges follow fuzzylite: a = b gives μ(a) = 1, c = d gives
/// μ(d) = 1, and a point triangle is 1 at its point and 0 elsewhere.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn degenerate_edges_follow_fuzzylite() {
    let left = Membership::Triangle {
        a: 0.0,
        b: 0.0,
        c: 1.0,
    };
    assert_eq!(left.eval(0.0), 1.0);
    assert_eq!(left.eval(-1e-12), 0.0);
    assert_eq!(left.eval(0.5), 0.5);
    let right = Membership::Triangle {
        a: -1.0,
        b: 0.0,
        c: 0.0,
    };
    assert_eq!(right.eval(0.0), 1.0);
    assert_eq!(right.eval(1e-12), 0.0);
    let point = Membership::Triangle {
        a: 0.3,
        b: 0.3,
        c: 0.3,
    };
    assert_eq!(point.eval(0.3), 1.0);
    assert_eq!(point.eval(0.3 + 1e-9), 0.0);
    let q = Membership::Trapezoid {
        a: 0.0,
        b: 0.0,
        c: 1.0,
        d: 1.0,
    };
    assert_eq!(q.eval(0.0), 1.0);
    assert_eq!(q.eval(1.0), 1.0);
    assert_eq!(q.eval(1.0 + 1e-12), 0.0);
    let rect = Membership::Trapezoid {
        a: 0.2,
        b: 0.2,
        c: 0.2,
        d: 0.2,
    };
    assert_eq!(rect.eval(0.2), 1.0);
    // Every comparison with NaN is false, so NaN falls through each shape's
    // tests to its last branch: a triangle's is the falling edge
    // (c − e)/(c − b), which is NaN again, and a trapezoid's is the 0 beyond
    // d. Pinned, so that a change to either branch is seen.
    for m in [left, right, point] {
        assert!(m.eval(f64::NAN).is_nan(), "{m:?}");
    }
    for m in [q, rect] {
        assert_eq!(m.eval(f64::NAN), 0.0, "{m:?}");
    }
}

/// Validator messages for every new field: one line naming the path.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn validator_names_every_new_field() {
    let cases: &[(&str, &str)] = &[
        (
            r#"{"sets":[{"label":"T","shape":"triangle","a":0,"b":-0.5,"c":1}],"consequents":[0]}"#,
            "fuzzy.sets[0].b must be >= a (0), got -0.5",
        ),
        (
            r#"{"sets":[{"label":"T","shape":"triangle","a":0,"b":0.5,"c":0.2}],"consequents":[0]}"#,
            "fuzzy.sets[0].c must be >= b (0.5), got 0.2",
        ),
        (
            r#"{"sets":[{"label":"A","center":0,"width":1},{"label":"Q","shape":"trapezoid","a":-1,"b":0,"c":0.5,"d":0.4}],"consequents":[0,0]}"#,
            "fuzzy.sets[1].d must be >= c (0.5), got 0.4",
        ),
        (
            r#"{"sets":[{"label":"Q","shape":"trapezoid","a":-2e6,"b":0,"c":0.5,"d":1}],"consequents":[0]}"#,
            "fuzzy.sets[0].a must be within ±1000000, got -2000000",
        ),
        (
            r#"{"sets":[{"label":"B","shape":"bell","center":0,"width":0,"slope":2}],"consequents":[0]}"#,
            "fuzzy.sets[0].width must be > 0, got 0",
        ),
        (
            r#"{"sets":[{"label":"B","shape":"bell","center":0,"width":0.3,"slope":-1}],"consequents":[0]}"#,
            "fuzzy.sets[0].slope must be > 0, got -1",
        ),
        (
            r#"{"sets":[{"label":"B","shape":"bell","center":0,"width":0.3,"slope":1001}],"consequents":[0]}"#,
            "fuzzy.sets[0].slope must be <= 1000, got 1001",
        ),
        (
            r#"{"sets":[{"label":"B","shape":"bell","center":5e6,"width":0.3,"slope":1}],"consequents":[0]}"#,
            "fuzzy.sets[0].center must be within ±1000000, got 5000000",
        ),
        (
            r#"{"sets":[{"label":"A","center":0,"width":1}],"consequents":[0,1],"rules":[{"if":1,"then":0}]}"#,
            "fuzzy.rules[0].if must be a set index below 1, got 1",
        ),
        (
            r#"{"sets":[{"label":"A","center":0,"width":1}],"consequents":[0,1],"rules":[{"if":0,"then":0},{"if":0,"then":2}]}"#,
            "fuzzy.rules[1].then must be a consequent index below 2, got 2",
        ),
        (
            r#"{"sets":[{"label":"A","center":0,"width":1}],"consequents":[0],"rules":[{"if":0,"then":0,"weight":1.5}]}"#,
            "fuzzy.rules[0].weight must be <= 1, got 1.5",
        ),
        (
            r#"{"sets":[{"label":"A","center":0,"width":1}],"consequents":[0],"rules":[{"if":0,"then":0,"weight":-0.1}]}"#,
            "fuzzy.rules[0].weight must be >= 0, got -0.1",
        ),
        (
            r#"{"sets":[{"label":"A","center":0,"width":1}],"consequents":[0,1]}"#,
            "fuzzy.consequents must have one value per set (1), got 2",
        ),
    ];
    for (fuzzy, want) in cases {
        assert_eq!(&error(fuzzy), want, "for {fuzzy}");
    }
    // Too many consequents or rules, with rules present: documents too long
    // to write out, so built here.
    let many: Vec<String> = (0..33).map(|i| format!("{i}e-3")).collect();
    let rules: Vec<&str> = (0..limits::MAX_RULES + 1)
        .map(|_| r#"{"if":0,"then":0}"#)
        .collect();
    let built = [
        (
            "33 consequents",
            format!(
                r#"{{"sets":[{{"label":"A","center":0,"width":1}}],"consequents":[{}],"rules":[]}}"#,
                many.join(",")
            ),
            "fuzzy.consequents must have at most 32 values, got 33",
        ),
        (
            "1025 rules",
            format!(
                r#"{{"sets":[{{"label":"A","center":0,"width":1}}],"consequents":[0],"rules":[{}]}}"#,
                rules.join(",")
            ),
            "fuzzy.rules must have at most 1024 rules, got 1025",
        ),
    ];
    for (what, fuzzy, want) in built {
        assert_eq!(error(&fuzzy), want, "for {what}");
    }
}

/// Parse errors name the set and say what the shape takes.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn parse_errors_name_the_set() {
    let cases: &[(&str, &str)] = &[
        (
            r#"{"sets":[{"label":"Z","center":0,"width":1,"a":0}],"consequents":[0]}"#,
            "fuzzy.sets[0] is invalid: set \"Z\" is a gaussian, which has no `a` (it takes center, width)",
        ),
        (
            r#"{"sets":[{"label":"T","shape":"triangle","a":0,"b":0.5}],"consequents":[0]}"#,
            "fuzzy.sets[0] is invalid: set \"T\" is a triangle and needs `c` (it takes a, b, c)",
        ),
        (
            r#"{"sets":[{"label":"S","shape":"sigmoid","a":0}],"consequents":[0]}"#,
            "fuzzy.sets[0] is invalid: set \"S\" has unknown shape \"sigmoid\" (known: gaussian, triangle, trapezoid, bell)",
        ),
        (
            r#"{"sets":[{"label":"B","shape":"bell","center":0,"width":1,"slope":2,"d":1}],"consequents":[0]}"#,
            "fuzzy.sets[0] is invalid: set \"B\" is a bell, which has no `d` (it takes center, width, slope)",
        ),
        (
            r#"{"sets":[{"label":"Z","center":0,"width":1,"colour":1}],"consequents":[0]}"#,
            "fuzzy.sets[0].colour is invalid: unknown field `colour`",
        ),
        (
            r#"{"sets":[{"label":"Z","center":0,"width":1}],"consequents":[0],"rules":[{"if":0,"then":0,"w":1}]}"#,
            "fuzzy.rules[0].w is invalid: unknown field `w`",
        ),
        (
            r#"{"sets":[{"label":"Z","center":0,"width":1}],"consequents":[0],"rules":[{"if":-1,"then":0}]}"#,
            "fuzzy.rules[0].if is invalid",
        ),
    ];
    for (fuzzy, want) in cases {
        let got = error(fuzzy);
        assert!(
            got.starts_with(want),
            "for {fuzzy}:\n got {got}\nwant {want}"
        );
    }
}

/// spec §8's weighted average: ω = Σ w μ y / Σ w μ, computed by hand here.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn rules_are_a_weighted_average() {
    let s = scenario(
        r#"{"sets":[{"label":"L","shape":"triangle","a":-1,"b":0,"c":1},
                    {"label":"R","shape":"triangle","a":0,"b":1,"c":2}],
            "consequents":[-0.2,0.1,0.25],
            "rules":[{"if":0,"then":0,"weight":0.5},{"if":0,"then":2},{"if":1,"then":1,"weight":0.2}]}"#,
    );
    let c = s.controller(ControllerKind::Fuzzy);
    for e in [0.0, 0.25, 0.5, 0.75, 1.0] {
        let (ml, mr): (f64, f64) = (1.0 - e, e);
        let num = 0.5 * ml * -0.2 + 1.0 * ml * 0.25 + 0.2 * mr * 0.1;
        let den = 0.5 * ml + 1.0 * ml + 0.2 * mr;
        let want = (num / den).clamp(-0.3, 0.3);
        assert!((c.omega(e, 0.3) - want).abs() < 1e-15, "e = {e}");
        let x = s.fuzzy.explain(e, 0.3);
        assert_eq!(x.strength.len(), 3);
        assert!((x.strength[0] - 0.5 * ml).abs() < 1e-15);
        assert!((x.sum_mu - den).abs() < 1e-15);
        assert!(!x.fallback);
    }
    // A consequent above ω_max is clamped.
    assert_eq!(
        scenario(
            r#"{"sets":[{"label":"A","center":0,"width":1}],"consequents":[5],"rules":[{"if":0,"then":0}]}"#
        )
        .controller(ControllerKind::Fuzzy)
        .omega(0.1, 0.3),
        0.3
    );
}

/// Explicit identity rules (i → i, weight 1) run the paper's path: the trace
/// is bit for bit the rule-less one. Rules that differ do change it.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn identity_rules_are_bit_identical_to_no_rules() {
    let base = preset("paper-static").unwrap();
    let mut ruled = base.clone();
    ruled.fuzzy.rules = Some(
        (0..7)
            .map(|i| Rule {
                set: i,
                consequent: i,
                weight: 1.0,
            })
            .collect(),
    );
    assert!(ruled.fuzzy.compile().is_paper_path());
    let a = fuzzynav::world::trace_csv(&base).unwrap();
    assert_eq!(fuzzynav::world::trace_csv(&ruled).unwrap(), a);
    // Weight 0.999 on one rule takes the general path and still agrees to
    // rounding near that rule, but is not the same run bit for bit.
    let mut w = ruled.clone();
    w.fuzzy.rules.as_mut().unwrap()[3].weight = 0.5;
    assert!(!w.fuzzy.compile().is_paper_path());
    assert_ne!(fuzzynav::world::trace_csv(&w).unwrap(), a);
    // The all-Gaussian rules path with identity-equivalent weights agrees with
    // the paper path to rounding everywhere.
    let mut shuffled = base.clone();
    shuffled.fuzzy.rules = Some(
        (0..7)
            .rev()
            .map(|i| Rule {
                set: i,
                consequent: i,
                weight: 1.0,
            })
            .collect(),
    );
    assert!(!shuffled.fuzzy.compile().is_paper_path());
    let (p, q) = (
        base.controller(ControllerKind::Fuzzy),
        shuffled.controller(ControllerKind::Fuzzy),
    );
    for k in 0..=1000 {
        let e = -FRAC_PI_2 + std::f64::consts::PI * k as f64 / 1000.0;
        assert!((p.omega(e, 0.3) - q.omega(e, 0.3)).abs() < 1e-15, "e = {e}");
    }
}

/// The no-set-fires fallback with rules: the nearest set's rules' weighted
/// mean consequent; a set without rules gives 0; an empty rule list gives 0.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn fallback_with_rules() {
    let s = scenario(
        r#"{"sets":[{"label":"L","shape":"triangle","a":-1.5,"b":-1.2,"c":-0.9},
                    {"label":"R","shape":"triangle","a":0.9,"b":1.2,"c":1.5},
                    {"label":"U","shape":"trapezoid","a":-0.1,"b":-0.05,"c":0.05,"d":0.1}],
            "consequents":[-0.2,0.1,0.3],
            "rules":[{"if":0,"then":0},{"if":1,"then":1,"weight":0.5},{"if":1,"then":2,"weight":0.25},
                     {"if":2,"then":2,"weight":0}]}"#,
    );
    let c = s.controller(ControllerKind::Fuzzy);
    // Between the sets, nearest L (centre −1.2): its one rule.
    assert_eq!(c.omega(-0.7, 0.3), -0.2);
    // Nearest R: (0.5·0.1 + 0.25·0.3) / 0.75.
    assert!((c.omega(0.7, 0.3) - (0.5 * 0.1 + 0.25 * 0.3) / 0.75).abs() < 1e-15);
    // U fires but its only rule has weight 0: nothing fires, U is nearest, 0.
    assert_eq!(c.omega(0.0, 0.3), 0.0);
    let x = s.fuzzy.explain(0.0, 0.3);
    assert!(x.fallback);
    assert_eq!(x.nearest, Some(2));
    let none =
        scenario(r#"{"sets":[{"label":"A","center":0,"width":1}],"consequents":[0.2],"rules":[]}"#);
    assert_eq!(none.controller(ControllerKind::Fuzzy).omega(0.0, 0.3), 0.0);
    // All-Gaussian with rules: far from every centre (μ underflows), the
    // nearest set's rule — even though the nearest set by μ has no rule.
    let g = scenario(
        r#"{"sets":[{"label":"A","center":-1,"width":0.01},{"label":"B","center":1,"width":0.01}],
            "consequents":[-0.1,0.1],"rules":[{"if":1,"then":1}]}"#,
    );
    let c = g.controller(ControllerKind::Fuzzy);
    assert_eq!(c.omega(-0.9, 0.3), 0.0, "A is nearest and has no rule");
    assert_eq!(c.omega(0.9, 0.3), 0.1);
    // Subnormal μ still fires (weighted relative to the strongest set).
    let sub = scenario(
        r#"{"sets":[{"label":"A","center":-1,"width":0.04},{"label":"B","center":1,"width":0.04}],
            "consequents":[-0.1,0.1],"rules":[{"if":0,"then":0,"weight":0.5},{"if":1,"then":1}]}"#,
    );
    let x = sub.fuzzy.explain(0.0, 0.3);
    assert!(!x.fallback);
    assert!((x.omega - (0.1 - 0.05) / 1.5).abs() < 1e-15, "{}", x.omega);
}

/// Schema version: absent = 1 and not written; shapes or rules raise it to 2;
/// a newer one than 3 (spec §12) is refused.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn schema_version() {
    let plain = preset("paper-static").unwrap();
    assert_eq!(plain.version, 1);
    assert!(!plain.to_json_pretty().contains("\"version\""));
    let s = scenario(
        r#"{"sets":[{"label":"T","shape":"triangle","a":-1,"b":0,"c":1}],"consequents":[0]}"#,
    );
    assert_eq!(s.version, 2);
    let text = s.to_json_pretty();
    assert!(text.starts_with("{\n  \"version\": 2,"), "{text}");
    assert!(text.contains("\"shape\": \"triangle\""));
    assert_eq!(Scenario::from_json(&text).unwrap(), s);
    let mut v: serde_json::Value = serde_json::from_str(&plain.to_json_pretty()).unwrap();
    v["version"] = 4.into();
    assert_eq!(
        Scenario::from_json(&v.to_string()).unwrap_err().to_string(),
        "version must be 1 to 3 (this fuzzynav reads schema versions up to 3), got 4"
    );
    v["version"] = 0.into();
    assert!(Scenario::from_json(&v.to_string())
        .unwrap_err()
        .to_string()
        .starts_with("version must be 1 to 3"));
    v["version"] = 2.into();
    assert_eq!(Scenario::from_json(&v.to_string()).unwrap().version, 2);
    v["version"] = 1.5.into();
    assert!(Scenario::from_json(&v.to_string())
        .unwrap_err()
        .to_string()
        .starts_with("version is invalid"));
}

/// Serialization: Gaussians are written exactly as before shapes existed;
/// every shape round-trips.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn sets_round_trip() {
    let g = FuzzySet::gaussian("Z", 0.0, 0.25);
    assert_eq!(
        serde_json::to_string(&g).unwrap(),
        r#"{"label":"Z","center":0.0,"width":0.25}"#
    );
    let f = FuzzyController {
        sets: vec![
            g,
            FuzzySet {
                label: "T".into(),
                membership: Membership::Triangle {
                    a: -0.1,
                    b: 0.2,
                    c: 0.3,
                },
            },
            FuzzySet {
                label: "Q".into(),
                membership: Membership::Trapezoid {
                    a: -1.0,
                    b: -0.5,
                    c: 0.5,
                    d: 1.0,
                },
            },
            FuzzySet {
                label: "B".into(),
                membership: Membership::Bell {
                    center: 0.1,
                    width: 0.3,
                    slope: 2.0,
                },
            },
        ],
        consequents: vec![0.0, 0.1],
        rules: Some(vec![
            Rule {
                set: 3,
                consequent: 1,
                weight: 0.75,
            },
            Rule {
                set: 0,
                consequent: 0,
                weight: 1.0,
            },
        ]),
    };
    f.validate().unwrap();
    let text = serde_json::to_string(&f).unwrap();
    assert!(text.contains(r#"{"label":"T","shape":"triangle","a":-0.1,"b":0.2,"c":0.3}"#));
    assert!(text.contains(r#"{"if":3,"then":1,"weight":0.75}"#));
    let back: FuzzyController = serde_json::from_str(&text).unwrap();
    assert_eq!(back, f);
    // Weight defaults to 1.
    let r: Rule = serde_json::from_str(r#"{"if":2,"then":0}"#).unwrap();
    assert_eq!(r.weight, 1.0);
}

/// The editor's handles lie on the curve, and dragging a handle to where it
/// already is gives the same set back; drags keep vertices in order.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn handles_lie_on_the_curve_and_keep_order() {
    let sets = [
        Membership::Gaussian {
            center: 0.1,
            width: 0.3,
        },
        Membership::Triangle {
            a: -0.4,
            b: 0.0,
            c: 0.5,
        },
        Membership::Trapezoid {
            a: -0.6,
            b: -0.2,
            c: 0.3,
            d: 0.8,
        },
        Membership::Bell {
            center: -0.2,
            width: 0.25,
            slope: 2.5,
        },
    ];
    for m in sets {
        let hs = m.handles();
        assert_eq!(hs.len(), m.shape().params().len().clamp(3, 4));
        for (i, h) in hs.iter().enumerate() {
            assert!(
                (m.eval(h.e) - h.mu).abs() < 1e-12,
                "{:?} handle {i}: μ({}) = {} ≠ {}",
                m.shape(),
                h.e,
                m.eval(h.e),
                h.mu
            );
            let back = m.with_handle(i, h.e, limits::MAX_SLOPE);
            for (p, q) in back.params().iter().zip(m.params()) {
                assert!(
                    (p - q).abs() < 1e-12,
                    "{:?} handle {i}: {back:?}",
                    m.shape()
                );
            }
        }
    }
    // Vertices cannot pass their neighbours.
    let t = Membership::Triangle {
        a: -0.4,
        b: 0.0,
        c: 0.5,
    };
    assert_eq!(
        t.with_handle(0, 0.3, 1000.0),
        Membership::Triangle {
            a: 0.0,
            b: 0.0,
            c: 0.5
        }
    );
    assert_eq!(
        t.with_handle(1, 0.9, 1000.0),
        Membership::Triangle {
            a: -0.4,
            b: 0.5,
            c: 0.5
        }
    );
    assert_eq!(
        t.with_handle(2, -1.0, 1000.0),
        Membership::Triangle {
            a: -0.4,
            b: 0.0,
            c: 0.0
        }
    );
    let q = Membership::Trapezoid {
        a: -0.6,
        b: -0.2,
        c: 0.3,
        d: 0.8,
    };
    assert_eq!(
        q.with_handle(2, -0.5, 1000.0),
        Membership::Trapezoid {
            a: -0.6,
            b: -0.2,
            c: -0.2,
            d: 0.8
        }
    );
    // Widths stay positive; the slope moves with its handle and stays in range.
    let g = Membership::Gaussian {
        center: 0.0,
        width: 0.3,
    };
    assert_eq!(
        g.with_handle(2, -1.0, 1000.0),
        Membership::Gaussian {
            center: 0.0,
            width: fuzzynav::fuzzy::MIN_DRAG
        }
    );
    let b = Membership::Bell {
        center: 0.0,
        width: 0.5,
        slope: 2.0,
    };
    assert_eq!(b.handles()[2].kind, HandleKind::Slope);
    let Membership::Bell { slope: steeper, .. } = b.with_handle(2, -0.45, 1000.0) else {
        panic!()
    };
    let Membership::Bell { slope: flatter, .. } = b.with_handle(2, -0.05, 1000.0) else {
        panic!()
    };
    assert!(steeper > 2.0 && flatter < 2.0, "{steeper} {flatter}");
    let Membership::Bell { slope: s, .. } = b.with_handle(2, -0.5, 1000.0) else {
        panic!()
    };
    assert!(s <= 1000.0 && s > 100.0);
    // Every dragged set passes the validator.
    for m in sets {
        for i in 0..m.handles().len() {
            for e in [-3.0, -0.5, 0.0, 0.2, 3.0] {
                let f = FuzzyController {
                    sets: vec![FuzzySet {
                        label: "X".into(),
                        membership: m.with_handle(i, e, limits::MAX_SLOPE),
                    }],
                    consequents: vec![0.0],
                    rules: None,
                };
                f.validate()
                    .unwrap_or_else(|err| panic!("{:?} {i} {e}: {err}", m.shape()));
            }
        }
    }
}

/// Changing the shape keeps the centre and the half-height crossings.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn with_shape_keeps_centre_and_half_height() {
    let g = Membership::Gaussian {
        center: 0.3,
        width: 0.2,
    };
    let h = g.half_width();
    assert!((g.eval(0.3 + h) - 0.5).abs() < 1e-12);
    for shape in Shape::ALL {
        let m = g.with_shape(shape);
        assert_eq!(m.shape(), shape);
        assert!((m.center() - 0.3).abs() < 1e-15, "{shape:?}");
        assert!((m.eval(0.3 + h) - 0.5).abs() < 1e-12, "{shape:?}");
        assert!((m.eval(0.3 - h) - 0.5).abs() < 1e-12, "{shape:?}");
        assert!((m.with_shape(Shape::Gaussian).params()[1] - 0.2).abs() < 1e-12);
    }
    // shifted / scaled.
    let t = Membership::Triangle {
        a: -0.2,
        b: 0.0,
        c: 0.4,
    };
    assert_eq!(t.shifted(0.1).params(), vec![-0.2 + 0.1, 0.1, 0.4 + 0.1]);
    assert_eq!(t.scaled(2.0).params(), vec![-0.4, 0.0, 0.8]);
}

/// Mixed shapes run in a world, natively as in wasm; ω stays within ±ω_max.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn mixed_shapes_run() {
    let g: serde_json::Value =
        serde_json::from_str(include_str!("fixtures/shapes/mixed-rules.json")).unwrap();
    let s = scenario(&g["fuzzy"].to_string());
    let c = Controller::fuzzy(&s.fuzzy);
    for k in 0..=100 {
        let w = c.omega(-2.0 + 0.04 * k as f64, s.robot.omega_max);
        assert!(w.abs() <= s.robot.omega_max && w.is_finite());
    }
    let mut w = fuzzynav::World::new(s).unwrap();
    let m = w.run();
    assert!(m.iter().all(|m| m.steps > 0));
}
