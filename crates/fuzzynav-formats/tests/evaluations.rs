//! Imported controllers evaluated against formulas written here from
//! MATLAB's and fuzzylite's definitions (trimf, trapmf, gbellmf, gaussmf and
//! the weighted average), not from the engine's, at the numbers the files
//! print.

use std::f64::consts::{FRAC_PI_2, PI};

mod common;
use common::{import, read};

/// Evaluations of the non-Gaussian golden files against MATLAB's and
/// fuzzylite's definitions (trimf, trapmf, gbellmf; Σwμz/Σwμ over rules),
/// with the numbers as the files print them.
#[test]
fn evaluations_of_every_shape_match_the_definitions() {
    fn tri(x: f64, a: f64, b: f64, c: f64) -> f64 {
        if x < a || x > c {
            0.0
        } else if x == b {
            1.0
        } else if x < b {
            (x - a) / (b - a)
        } else {
            (c - x) / (c - b)
        }
    }
    fn trap(x: f64, a: f64, b: f64, c: f64, d: f64) -> f64 {
        if x < a || x > d {
            0.0
        } else if x < b {
            (x - a) / (b - a)
        } else if x <= c {
            1.0
        } else {
            (d - x) / (d - c)
        }
    }
    // MATLAB's gbellmf(x, [a b c]): width a, slope b, centre c.
    fn gbell(x: f64, a: f64, b: f64, c: f64) -> f64 {
        1.0 / (1.0 + ((x - c) / a).abs().powf(2.0 * b))
    }
    let avg = |terms: &[(f64, f64)]| {
        let den: f64 = terms.iter().map(|t| t.0).sum();
        terms.iter().map(|t| t.0 * t.1).sum::<f64>() / den
    };
    let h = FRAC_PI_2;
    for k in 0..=400 {
        let e = -h + PI * k as f64 / 400.0;
        let cases: [(&str, f64); 3] = [
            (
                "triangle",
                avg(&[
                    (tri(e, -h, -h, 0.0), -0.25),
                    (0.5 * tri(e, -0.5, 0.0, 0.5), 0.0),
                    (tri(e, 0.0, h, h), 0.25),
                ]),
            ),
            (
                "trapezoid",
                avg(&[
                    (trap(e, -2.0, -h, -0.7, -0.1), -0.2),
                    (trap(e, -0.4, -0.1, 0.1, 0.4), 0.0),
                    (trap(e, 0.1, 0.7, h, 2.0), 0.2),
                ]),
            ),
            (
                "bell",
                avg(&[
                    (0.75 * gbell(e, 0.4, 2.5, -1.0), -0.3),
                    (gbell(e, 0.25, 1.0, 0.0), 0.0),
                    (0.75 * gbell(e, 0.4, 2.5, 1.0), 0.3),
                    (0.125 * gbell(e, 0.25, 1.0, 0.0), 0.3),
                ]),
            ),
        ];
        for (name, want) in cases {
            if !want.is_finite() {
                continue; // no rule fires: the playground's fallback, not Eq. 9
            }
            for f in ["fis", "fll"] {
                let file = format!("golden/{name}.{f}");
                let s = import(&read(&file), &file).unwrap().scenario;
                let got = s.fuzzy.output(e);
                assert!(
                    (got - want).abs() <= 1e-12,
                    "{file} at e = {e}: engine {got}, formula {want}"
                );
            }
        }
    }
}

/// MATLAB's gaussmf, `exp(−(x − c)²/(2σ²))`, with σ and c as written in the
/// file, and the weighted average Σwμz/Σwμ: written from MATLAB's
/// documentation, not from the engine.
fn matlab_sugeno(e: f64, mfs: &[(f64, f64)], z: &[f64]) -> f64 {
    let mut num = 0.0;
    let mut den = 0.0;
    for ((sigma, c), z) in mfs.iter().zip(z) {
        let mu = (-(e - c) * (e - c) / (2.0 * sigma * sigma)).exp();
        num += mu * z;
        den += mu;
    }
    num / den
}

#[test]
// The numbers are the file's, as written (1.0472, not π/3).
#[allow(clippy::approx_constant)]
fn evaluations_match_matlab_formula() {
    let imported = import(&read("matlab-style.fis"), "matlab-style.fis").unwrap();
    let f = &imported.scenario.fuzzy;
    let mfs = [(0.4, -1.0472), (0.25, 0.0), (0.4, 1.0472)];
    let z = [-0.25, 0.0, 0.25];
    for k in 0..=200 {
        let e = -FRAC_PI_2 + PI * k as f64 / 200.0;
        let want = matlab_sugeno(e, &mfs, &z);
        let got = f.output(e);
        assert!(
            (got - want).abs() <= 1e-12,
            "e = {e}: engine {got}, formula {want}"
        );
    }
    // One point by hand: at e = 0 only symmetry matters, ω = 0.
    assert_eq!(f.output(0.0).abs(), 0.0);
}
