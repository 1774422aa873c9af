//! Rounding noise must not read as behaviour (spec §3, §5, §7): a
//! mirror-symmetric fuzzy controller is exactly odd, so ω(0) is 0 and no
//! residue of the weighted average counts as a turn or a sign flip; and the
//! trace CSV writes every number in its shortest round-trip form, with an
//! exponent where that is shorter.

use fuzzynav::scenario::preset;
use fuzzynav::{Controller, ControllerKind, FuzzyController, World};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// Heading errors across [−2, 2] (so the input clamp is crossed too), with
/// the points the paper's sets are centred on and a few tiny ones.
fn errors() -> Vec<f64> {
    let mut es: Vec<f64> = (0..=8000).map(|k| -2.0 + 4.0 * k as f64 / 8000.0).collect();
    es.extend((-3..=3).map(|k| k as f64 * std::f64::consts::FRAC_PI_6));
    es.extend([1.0, 1e-300, 5e-324, 2.2e-16, 1e-9, 0.5, 0.75]);
    es
}

/// Asserts ω(−e) = −ω(e) bit for bit over [`errors`], and ω(0) = +0.
fn assert_odd(c: &Controller, omega_max: f64, who: &str) {
    assert_eq!(
        c.omega(0.0, omega_max).to_bits(),
        0.0f64.to_bits(),
        "{who}: ω(0) = {:e}",
        c.omega(0.0, omega_max)
    );
    assert_eq!(
        c.omega(-0.0, omega_max).to_bits(),
        0.0f64.to_bits(),
        "{who}: ω(−0)"
    );
    for e in errors() {
        let (p, n) = (c.omega(e, omega_max), c.omega(-e, omega_max));
        assert_eq!(
            n.to_bits(),
            (0.0 - p).to_bits(),
            "{who}: ω({e}) = {p:e} but ω({}) = {n:e}",
            -e
        );
    }
}

fn fuzzy(json: &str) -> FuzzyController {
    let f: FuzzyController = serde_json::from_str(json).unwrap();
    f.validate().unwrap();
    f
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn the_default_controller_is_exactly_odd() {
    let f = FuzzyController::default();
    assert!(f.compile().is_mirrored());
    let c = Controller::fuzzy(&f);
    // The weighted average of the seven sets rounds to −5.8e-20 at e = 0 and
    // misses −ω(−1) by an ulp at e = 1 when summed left to right.
    assert_eq!(c.omega(1.0, 0.3), -c.omega(-1.0, 0.3));
    assert_odd(&c, 0.3, "default");
    // The rule viewer's ω is the robot's, and its Eq. 9 readout shows the
    // same symmetry: Σμy is exactly 0 at e = 0 and negated at −e.
    for e in [-1.0, -0.3, 0.0, 0.3, 1.0] {
        let x = f.explain(e, 0.3);
        assert_eq!(x.omega.to_bits(), c.omega(e, 0.3).to_bits(), "explain({e})");
        let m = f.explain(-e, 0.3);
        assert_eq!(m.sum_mu.to_bits(), x.sum_mu.to_bits(), "Σμ at ±{e}");
        assert_eq!(
            m.sum_mu_y.to_bits(),
            (0.0 - x.sum_mu_y).to_bits(),
            "Σμy at ±{e}"
        );
    }
    assert_eq!(f.explain(0.0, 0.3).sum_mu_y.to_bits(), 0.0f64.to_bits());
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn mirrored_shapes_rules_and_any_set_order_are_exactly_odd() {
    // Triangles, trapezoids and bells listed out of order, with explicit
    // weighted rules: each set's mirror image (vertices negated and
    // reversed) carries the negated consequents with the same weights.
    let f = fuzzy(
        r#"{"sets":[
            {"label":"PB","shape":"trapezoid","a":0.6,"b":0.9,"c":1.6,"d":1.7},
            {"label":"Z","shape":"bell","center":0,"width":0.2,"slope":2},
            {"label":"NS","shape":"triangle","a":-0.8,"b":-0.3,"c":0.1},
            {"label":"NB","shape":"trapezoid","a":-1.7,"b":-1.6,"c":-0.9,"d":-0.6},
            {"label":"PS","shape":"triangle","a":-0.1,"b":0.3,"c":0.8}],
          "consequents":[0.3,-0.07,0,0.07,-0.3,0.11,-0.11],
          "rules":[{"if":0,"then":0},{"if":1,"then":2},{"if":2,"then":1,"weight":0.6},
                   {"if":2,"then":6,"weight":0.25},{"if":3,"then":4},
                   {"if":4,"then":3,"weight":0.6},{"if":4,"then":5,"weight":0.25}]}"#,
    );
    assert!(f.compile().is_mirrored());
    assert_odd(&Controller::fuzzy(&f), 0.3, "shapes and rules");

    // Gaussians in scrambled order, with a duplicated pair, on the paper's
    // fast path; and sets so narrow that nothing fires between them, where
    // the fallback's tie-break (the lowest index) would otherwise pick a
    // side.
    let g = fuzzy(
        r#"{"sets":[{"label":"A","center":0.5,"width":0.3},{"label":"B","center":0,"width":0.2},
            {"label":"C","center":-0.5,"width":0.3},{"label":"D","center":-0.5,"width":0.3},
            {"label":"E","center":0.5,"width":0.3}],"consequents":[0.2,0,-0.2,-0.2,0.2]}"#,
    );
    assert!(g.compile().is_paper_path() && g.compile().is_mirrored());
    assert_odd(&Controller::fuzzy(&g), 0.3, "scrambled Gaussians");
    let narrow = fuzzy(
        r#"{"sets":[{"label":"L","center":-1,"width":0.001},{"label":"R","center":1,"width":0.001}],
            "consequents":[-0.3,0.3]}"#,
    );
    let c = Controller::fuzzy(&narrow);
    assert_odd(&c, 0.3, "narrow fallback");
    let x = narrow.explain(-0.4, 0.3);
    assert!(x.fallback);
    assert_eq!(
        (x.nearest, x.omega),
        (Some(0), -0.3),
        "the nearest set of −0.4 is L"
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn controllers_that_are_not_mirror_symmetric_keep_their_arithmetic() {
    let sym = FuzzyController::default();
    // The default plus a set far outside the universe that never weighs in
    // (its relative weight is below 2⁻⁶⁰ everywhere): the same sums, but no
    // longer its own mirror image.
    let mut far = sym.clone();
    far.sets
        .push(fuzzynav::FuzzySet::gaussian("far", 1000.0, 0.01));
    far.consequents.push(0.0);
    // One centre an ulp off breaks the symmetry too.
    let mut ulp = sym.clone();
    if let fuzzynav::Membership::Gaussian { center, .. } = &mut ulp.sets[4].membership {
        *center = f64::from_bits(center.to_bits() + 1);
    }
    assert!(!far.compile().is_mirrored());
    assert!(!ulp.compile().is_mirrored());
    let (c_sym, c_far) = (Controller::fuzzy(&sym), Controller::fuzzy(&far));
    // For e > 0 the mirrored engine computes exactly what the plain
    // weighted average computes; only e ≤ 0 is reflected.
    for e in errors().into_iter().filter(|&e| e > 0.0) {
        assert_eq!(
            c_sym.omega(e, 0.3).to_bits(),
            c_far.omega(e, 0.3).to_bits(),
            "ω({e})"
        );
    }
    // Without the symmetry, the weighted average's own residue stays.
    assert_ne!(c_far.omega(0.0, 0.3), 0.0);
}

/// The fuzzy robot's commands on `paper-static`.
fn fuzzy_commands(name: &str) -> Vec<f64> {
    let mut s = preset(name).unwrap();
    s.controllers = vec![ControllerKind::Fuzzy.into()];
    let mut w = World::new(s).unwrap();
    let mut omega = Vec::new();
    while w.step_with(|r| omega.push(r.omega)) {}
    omega
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn no_sign_flip_of_omega_is_rounding_noise() {
    for name in ["paper-static", "paper-dynamic"] {
        let omega = fuzzy_commands(name);
        // paper-static starts aimed straight at the goal: e = 0, so ω = 0.
        if name == "paper-static" {
            assert_eq!(
                omega[0].to_bits(),
                0.0f64.to_bits(),
                "{name}: ω_0 = {:e}",
                omega[0]
            );
        }
        // A flip is counted where ω_k·ω_{k−1} < 0 (spec §5); none may be
        // between commands at or below the 1e-12 rad/s under which the
        // kinematics drive straight (spec §4): those are rounding residue.
        for k in 1..omega.len() {
            let (a, b) = (omega[k - 1], omega[k]);
            assert!(
                !(a * b < 0.0 && a.abs().min(b.abs()) <= 1e-12),
                "{name}: step {k} flips from {a:e} to {b:e}"
            );
        }
    }
}

/// Splits a trace CSV row into its fields.
fn fields(row: &str) -> Vec<&str> {
    row.split(',').collect()
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn the_trace_csv_writes_shortest_round_trip_numbers_with_exponents() {
    let mut s = preset("paper-static").unwrap();
    s.controllers = vec![ControllerKind::Fuzzy.into()];
    let csv = fuzzynav::world::trace_csv(&s).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some(fuzzynav::world::TRACE_CSV_HEADER));
    assert_eq!(
        lines.next(),
        Some("0.0,fuzzy,0.0,0.0,1.5707963267948966,0.0,0.0,0")
    );
    // Step 1: x has drifted by V·τ·cos(π/2), about 1.2e-18 m.
    let row1 = fields(lines.next().unwrap());
    assert_eq!(row1[2], "1.2246467991473534e-18");

    // Every number reads back as the same bits as the world's own record,
    // and none is written with a run of leading zeros.
    let mut world = World::new(s).unwrap();
    let mut records = Vec::new();
    while world.step_with(|r| records.push(*r)) {}
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), records.len());
    let mut exponents = 0;
    for (row, r) in rows.iter().zip(&records) {
        let f = fields(row);
        assert_eq!(f.len(), 8, "{row}");
        for (text, v) in [f[0], f[2], f[3], f[4], f[5], f[6]]
            .iter()
            .zip([r.t, r.x, r.y, r.heading, r.omega, r.e])
        {
            assert_eq!(
                text.parse::<f64>().unwrap().to_bits(),
                v.to_bits(),
                "{text} in {row}"
            );
            assert!(text.len() <= 24, "{text} in {row}");
            let digits = text.trim_start_matches('-');
            assert!(!digits.starts_with("0.00000"), "{text} in {row}");
            exponents += usize::from(text.contains('e'));
        }
        assert_eq!(row, &r.csv_row(r.kind.name()));
    }
    assert!(exponents > 0);
}
