//! Controller values (spec §3), computed by hand.
//!
//! The default fuzzy controller has centres kπ/6 (k = −3..3) and width π/12,
//! so at an error e the set with centre c has z = (e − c)/(π/12), a whole or
//! half number at the errors used here, and μ = exp(−z²) is exp of an integer.

use fuzzynav::controller::clamp_error;
use fuzzynav::{Controller, FuzzyController, FuzzySet};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, FRAC_PI_4, FRAC_PI_6, PI};

mod common;

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

const TOL: f64 = 1e-14;

/// `close` at this file's tighter tolerance: every value here is a short sum
/// of exact exponentials.
fn close(a: f64, b: f64, what: &str) {
    common::close_within(a, b, TOL, what);
}

fn ex(k: f64) -> f64 {
    (-k).exp()
}

fn fuzzy() -> Controller {
    Controller::fuzzy(&FuzzyController::default())
}

fn sets(spec: &[(f64, f64, f64)]) -> FuzzyController {
    FuzzyController {
        sets: spec
            .iter()
            .enumerate()
            .map(|(i, &(center, width, _))| FuzzySet::gaussian(format!("S{i}"), center, width))
            .collect(),
        consequents: spec.iter().map(|&(_, _, y)| y).collect(),
        rules: None,
    }
}

/// The default controller is spec §3's: NL..PL at −π/2..π/2 step π/6,
/// width π/12, consequents −0.3..0.3 step 0.1.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn default_controller_is_the_specs() {
    let f = FuzzyController::default();
    let labels: Vec<&str> = f.sets.iter().map(|s| s.label.as_str()).collect();
    assert_eq!(labels, ["NL", "NM", "NS", "Z", "PS", "PM", "PL"]);
    let centers = [
        -FRAC_PI_2, -FRAC_PI_3, -FRAC_PI_6, 0.0, FRAC_PI_6, FRAC_PI_3, FRAC_PI_2,
    ];
    for (s, c) in f.sets.iter().zip(centers) {
        assert_eq!(
            s.membership,
            fuzzynav::Membership::Gaussian {
                center: c,
                width: PI / 12.0
            }
        );
    }
    assert_eq!(f.consequents, [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3]);
}

/// Eq. 8 has no factor 2: one width away from the centre μ = e^−1, two
/// widths away e^−4.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn membership_has_no_factor_two() {
    let f = FuzzyController::default();
    // Set 4 is PS, centre π/6, width π/12.
    close(f.membership(4, FRAC_PI_6), 1.0, "at centre");
    close(f.membership(4, FRAC_PI_6 + PI / 12.0), ex(1.0), "one width");
    close(f.membership(4, FRAC_PI_6 - PI / 6.0), ex(4.0), "two widths");
    let a = f.activations(FRAC_PI_6);
    assert_eq!(a.len(), 7);
    // z = (π/6 − kπ/6)/(π/12) = 2(1 − k) for k = −3..3: 8, 6, 4, 2, 0, −2, −4.
    let want = [
        ex(64.0),
        ex(36.0),
        ex(16.0),
        ex(4.0),
        1.0,
        ex(4.0),
        ex(16.0),
    ];
    for (g, w) in a.iter().zip(want) {
        close(*g, w, "activation");
    }
}

/// Eq. 9 at e = π/6 (on PS): z = 8, 6, 4, 2, 0, −2, −4 for NL..PL, so
/// μ = e^−64, e^−36, e^−16, e^−4, 1, e^−4, e^−16 and
/// ω = (−0.3e^−64 − 0.2e^−36 − 0.1e^−16 + 0 + 0.1 + 0.2e^−4 + 0.3e^−16)
///   / (e^−64 + e^−36 + e^−16 + e^−4 + 1 + e^−4 + e^−16) ≈ 0.1: the
/// consequents are linear in the centre, so the symmetric pairs around PS
/// (Z/PM: 0 and 0.2, NS/PL: −0.1 and 0.3) average to PS's 0.1; only the far
/// NL/NM terms (e^−64, e^−36) pull it off, by less than 1e−15.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn eq9_at_ps_centre() {
    let num =
        -0.3 * ex(64.0) - 0.2 * ex(36.0) - 0.1 * ex(16.0) + 0.1 + 0.2 * ex(4.0) + 0.3 * ex(16.0);
    let den = ex(64.0) + ex(36.0) + ex(16.0) + ex(4.0) + 1.0 + ex(4.0) + ex(16.0);
    let want = num / den;
    assert!((want - 0.1).abs() < 1e-12, "hand value {want}");
    close(fuzzy().omega(FRAC_PI_6, 0.3), want, "ω(π/6)");
    // The law is odd: ω(−π/6) = −ω(π/6).
    close(fuzzy().omega(-FRAC_PI_6, 0.3), -want, "ω(−π/6)");
}

/// Eq. 9 at e = π/12, half-way between Z and PS: z = 7, 5, 3, 1, −1, −3, −5,
/// μ = e^−49, e^−25, e^−9, e^−1, e^−1, e^−9, e^−25;
/// ω = (−0.3e^−49 − 0.2e^−25 − 0.1e^−9 + 0 + 0.1e^−1 + 0.2e^−9 + 0.3e^−25)
///   / (e^−49 + 2e^−25 + 2e^−9 + 2e^−1) ≈ 0.05.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn eq9_between_z_and_ps() {
    let num = -0.3 * ex(49.0) - 0.2 * ex(25.0) - 0.1 * ex(9.0)
        + 0.1 * ex(1.0)
        + 0.2 * ex(9.0)
        + 0.3 * ex(25.0);
    let den = ex(49.0) + 2.0 * ex(25.0) + 2.0 * ex(9.0) + 2.0 * ex(1.0);
    let want = num / den;
    assert!((want - 0.05).abs() < 1e-4, "hand value {want}");
    close(fuzzy().omega(PI / 12.0, 0.3), want, "ω(π/12)");
}

/// Eq. 9 at e = −π/4, between NM and NS: z = 3, 1, −1, −3, −5, −7, −9,
/// μ = e^−9, e^−1, e^−1, e^−9, e^−25, e^−49, e^−81;
/// ω = (−0.3e^−9 − 0.2e^−1 − 0.1e^−1 + 0 + 0.1e^−25 + 0.2e^−49 + 0.3e^−81)
///   / (2e^−9 + 2e^−1 + e^−25 + e^−49 + e^−81) ≈ −0.15.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn eq9_between_nm_and_ns() {
    let num = -0.3 * ex(9.0) - 0.2 * ex(1.0) - 0.1 * ex(1.0)
        + 0.1 * ex(25.0)
        + 0.2 * ex(49.0)
        + 0.3 * ex(81.0);
    let den = 2.0 * ex(9.0) + 2.0 * ex(1.0) + ex(25.0) + ex(49.0) + ex(81.0);
    let want = num / den;
    assert!((want + 0.15).abs() < 1e-3, "hand value {want}");
    close(fuzzy().omega(-FRAC_PI_4, 0.3), want, "ω(−π/4)");
}

/// At e = 0 the rule base is symmetric: ω = 0 (up to rounding).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn eq9_at_zero_is_zero() {
    close(fuzzy().omega(0.0, 0.3), 0.0, "ω(0)");
}

/// e is clamped to [−π/2, π/2] before Eq. 9: ω(2) = ω(10) = ω(π/2) exactly,
/// and ω(π/2) is by hand (z = 12, 10, 8, 6, 4, 2, 0 for NL..PL):
/// (−0.3e^−144 − 0.2e^−100 − 0.1e^−64 + 0 + 0.1e^−16 + 0.2e^−4 + 0.3)
/// / (e^−144 + e^−100 + e^−64 + e^−36 + e^−16 + e^−4 + 1) ≈ 0.29820.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn error_is_clamped_to_half_pi() {
    let num =
        -0.3 * ex(144.0) - 0.2 * ex(100.0) - 0.1 * ex(64.0) + 0.1 * ex(16.0) + 0.2 * ex(4.0) + 0.3;
    let den = ex(144.0) + ex(100.0) + ex(64.0) + ex(36.0) + ex(16.0) + ex(4.0) + 1.0;
    let want = num / den;
    assert!((want - 0.29820).abs() < 1e-5, "hand value {want}");
    let c = fuzzy();
    close(c.omega(FRAC_PI_2, 0.3), want, "ω(π/2)");
    assert_eq!(c.omega(2.0, 0.3), c.omega(FRAC_PI_2, 0.3));
    assert_eq!(c.omega(10.0, 0.3), c.omega(FRAC_PI_2, 0.3));
    assert_eq!(c.omega(-3.0, 0.3), c.omega(-FRAC_PI_2, 0.3));
    close(c.omega(-3.0, 0.3), -want, "ω(−3)");
    assert_eq!(clamp_error(2.0), FRAC_PI_2);
    assert_eq!(clamp_error(-2.0), -FRAC_PI_2);
    assert_eq!(clamp_error(0.25), 0.25);
}

/// ω is clamped to ±omega_max: with omega_max = 0.1 the ≈0.298 at π/2 becomes
/// 0.1, while ω(π/12) ≈ 0.05 is untouched.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn omega_is_clamped() {
    let c = fuzzy();
    assert_eq!(c.omega(FRAC_PI_2, 0.1), 0.1);
    assert_eq!(c.omega(-FRAC_PI_2, 0.1), -0.1);
    assert_eq!(c.omega(PI / 12.0, 0.1), c.omega(PI / 12.0, 0.3));
    // A consequent beyond omega_max is clamped too: one wide set, y = 5.
    let big = Controller::fuzzy(&sets(&[(0.0, 10.0, 5.0)]));
    assert_eq!(big.omega(0.3, 0.3), 0.3);
}

/// One set far from e with a tiny width: μ = exp(−(1/0.001)²) = exp(−10⁶)
/// underflows to 0, Σμ = 0, so ω = the consequent of the nearest centre.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn fallback_when_no_set_fires() {
    let one = sets(&[(1.0, 1e-3, 0.25)]);
    assert_eq!(one.membership(0, 0.0), 0.0, "μ underflows");
    assert_eq!(Controller::fuzzy(&one).omega(0.0, 0.3), 0.25);
    // Two sets, centres −1 and 0.5: at e = 0 the nearest is 0.5 → 0.15.
    let two = sets(&[(-1.0, 1e-3, -0.2), (0.5, 1e-3, 0.15)]);
    assert_eq!(Controller::fuzzy(&two).omega(0.0, 0.3), 0.15);
    // The fallback is clamped to omega_max too.
    let far = sets(&[(1.0, 1e-3, 5.0)]);
    assert_eq!(Controller::fuzzy(&far).omega(0.0, 0.3), 0.3);
}

/// Fallback tie: centres −0.5 and 0.5 are both 0.5 from e = 0 → the lowest
/// index wins, ω = −0.2.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn fallback_tie_goes_to_lowest_index() {
    let f = sets(&[(-0.5, 1e-3, -0.2), (0.5, 1e-3, 0.15)]);
    assert_eq!(Controller::fuzzy(&f).omega(0.0, 0.3), -0.2);
    let g = sets(&[(0.5, 1e-3, 0.15), (-0.5, 1e-3, -0.2)]);
    assert_eq!(Controller::fuzzy(&g).omega(0.0, 0.3), 0.15);
}

/// The fallback uses the clamped e: centres 1 and 3, e = 5 → clamped to
/// π/2 ≈ 1.571, which is 0.571 from 1 and 1.429 from 3 → consequent of set 0
/// (the unclamped 5 would pick set 1).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn fallback_uses_clamped_error() {
    let f = sets(&[(1.0, 1e-3, 0.1), (3.0, 1e-3, 0.2)]);
    assert_eq!(Controller::fuzzy(&f).omega(5.0, 0.3), 0.1);
}

/// sign: ω = omega_max · sign(e), sign(0) = 0 (also for −0).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn sign_law() {
    let s = Controller::Sign;
    assert_eq!(s.omega(0.0, 0.3), 0.0);
    assert_eq!(s.omega(-0.0, 0.3), 0.0);
    assert_eq!(s.omega(1e-300, 0.3), 0.3);
    assert_eq!(s.omega(-1e-300, 0.3), -0.3);
    assert_eq!(s.omega(0.7, 0.5), 0.5);
    assert_eq!(s.omega(-3.0, 0.5), -0.5);
}

/// saturation: ω = omega_max · clamp(e/b, −1, 1). b = π/6, omega_max = 0.3:
/// e = π/12 → 0.15; e = −π/12 → −0.15; e = π/6 → 0.3; e = 1 → 0.3; e = −3 → −0.3.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn saturation_law() {
    let s = Controller::Saturation {
        boundary: FRAC_PI_6,
    };
    close(s.omega(PI / 12.0, 0.3), 0.15, "π/12");
    close(s.omega(-PI / 12.0, 0.3), -0.15, "−π/12");
    close(s.omega(FRAC_PI_6, 0.3), 0.3, "π/6");
    assert_eq!(s.omega(1.0, 0.3), 0.3);
    assert_eq!(s.omega(-3.0, 0.3), -0.3);
    assert_eq!(s.omega(0.0, 0.3), 0.0);
}

/// Regression (core bug found by this test, fixed in 6b69eb7): Eq. 9 with a
/// subnormal Σμ. One set, centre 0, width
/// 0.05, consequent 0.3. Whatever μ > 0 is, Σμy/Σμ = μ·0.3/μ = 0.3 (and if
/// Σμ were 0 the fallback would also give the nearest — the only — set's 0.3).
/// At e = 0.05·√z² with z² = 740, 744, 745, μ = exp(−z²) ≈ 4e−322, 1e−323,
/// 5e−324 are subnormal and μ·0.3 was rounded to a few units of 2^−1074, so
/// the implementation gave 0.294, 0.5 and 0 instead of 0.3 (0.5 is outside the
/// consequents' range). Weights relative to the largest one,
/// exp(z_min² − z_i²), keep Eq. 9 exact in value.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn eq9_with_subnormal_memberships() {
    let f = Controller::fuzzy(&sets(&[(0.0, 0.05, 0.3)]));
    for z2 in [700.0f64, 730.0, 740.0, 744.0, 745.0, 746.0] {
        let e = 0.05 * z2.sqrt();
        assert!(
            (f.omega(e, 1.0) - 0.3).abs() < 1e-12,
            "z² = {z2}: ω = {}",
            f.omega(e, 1.0)
        );
    }
}

/// The rule viewer's explanation is the same evaluation as the controller's:
/// e clamped, ω bit-identical to `Controller::omega`, Σμy/Σμ equal to ω where a
/// set fires, and the fallback flagged exactly where no set fires (one set of
/// width 1e-3 at 0: at e = 1, z² = 10⁶ and every μ is 0).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn explanation_matches_the_controller() {
    let f = FuzzyController::default();
    let c = Controller::fuzzy(&f.clone());
    for e in [-2.0, -1.0, -0.3, 0.0, 0.2, FRAC_PI_4, 1.5, 3.0] {
        let x = f.explain(e, 0.3);
        assert_eq!(x.e, clamp_error(e));
        assert_eq!(x.omega, c.omega(e, 0.3), "e = {e}");
        assert!(!x.fallback);
        assert_eq!(x.mu.len(), 7);
        close(x.sum_mu_y / x.sum_mu, x.omega, "Σμy/Σμ");
    }
    let lonely = sets(&[(0.0, 1e-3, 0.25)]);
    let x = lonely.explain(1.0, 0.3);
    assert!(x.fallback);
    assert_eq!(x.sum_mu, 0.0);
    assert_eq!(x.omega, 0.25);
    assert!(!lonely.explain(0.0005, 0.3).fallback);
}
