//! The statistics of `fuzzynav::stats` against independent computations:
//! the McNemar p by exact big-integer summation of binomial coefficients,
//! the Wilson interval against values worked out by hand, and the running
//! mean and deviation against the two-pass formulas.

use fuzzynav::stats::{mcnemar_exact_p, wilson95, MeanAcc};

mod common;
use common::close_within;

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// C(n, k) exactly, for n ≤ 120 (the largest, C(120, 60) ≈ 9.7e34, fits u128).
fn binom(n: u128, k: u128) -> u128 {
    let mut c: u128 = 1;
    for i in 0..k {
        c = c * (n - i) / (i + 1);
    }
    c
}

/// The spec's formula, summed exactly in integers, divided once at the end.
fn mcnemar_direct(a: u64, b: u64) -> f64 {
    let n = u128::from(a + b);
    if n == 0 {
        return 1.0;
    }
    let m = u128::from(a.min(b));
    let tail: u128 = (0..=m).map(|k| binom(n, k)).sum();
    let p = 2.0 * (tail as f64) / 2f64.powi(n as i32);
    p.min(1.0)
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn mcnemar_equals_direct_summation() {
    for a in 0..=60u64 {
        for b in 0..=60u64 {
            let got = mcnemar_exact_p(a, b);
            let want = mcnemar_direct(a, b);
            // Relative, since p spans many orders of magnitude.
            assert!(
                (got - want).abs() <= 1e-12 * want.max(1e-300),
                "mcnemar({a}, {b}) = {got}, direct summation gives {want}"
            );
        }
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn mcnemar_is_symmetric_and_one_when_balanced_or_empty() {
    assert_eq!(mcnemar_exact_p(0, 0), 1.0);
    assert_eq!(mcnemar_exact_p(7, 7), 1.0);
    for (a, b) in [(3, 11), (0, 9), (120, 80), (5_000, 5_210)] {
        assert_eq!(mcnemar_exact_p(a, b), mcnemar_exact_p(b, a));
    }
    // 0 against 9 discordant pairs: 2 / 2^9.
    close_within(mcnemar_exact_p(0, 9), 2.0 / 512.0, 1e-15, "mcnemar(0, 9)");
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn mcnemar_stays_finite_for_millions_of_pairs() {
    // 2^-2,000,000 underflows any direct evaluation; the log-space sum does not.
    let p = mcnemar_exact_p(1_000_000, 1_000_000);
    assert_eq!(p, 1.0);
    let p = mcnemar_exact_p(1_000_000, 1_010_000);
    assert!(p > 0.0 && p < 1e-6, "p = {p}");
    assert_eq!(
        mcnemar_exact_p(0, 2_000_000),
        0.0,
        "underflows to 0, never NaN"
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn wilson_matches_hand_computed_values() {
    // 0 of 10: [0, z²/(n + z²)].
    let [lo, hi] = wilson95(0, 10);
    assert_eq!(lo, 0.0);
    close_within(hi, 3.8416 / 13.8416, 1e-12, "wilson(0, 10) upper");
    // 5 of 10: centred on 0.5, half-width z·√(1/40 + z²/400) / (1 + z²/10).
    let [lo, hi] = wilson95(5, 10);
    let half = 1.96 * (0.025f64 + 3.8416 / 400.0).sqrt() / 1.38416;
    close_within(lo, 0.5 - half, 1e-12, "wilson(5, 10) lower");
    close_within(hi, 0.5 + half, 1e-12, "wilson(5, 10) upper");
    // n of n mirrors 0 of n.
    let [lo, hi] = wilson95(10, 10);
    close_within(lo, 1.0 - 3.8416 / 13.8416, 1e-12, "wilson(10, 10) lower");
    assert_eq!(hi, 1.0);
    assert_eq!(wilson95(0, 0), [0.0, 1.0], "no trials: nothing known");
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn wilson_contains_the_rate_and_narrows_with_n() {
    for (k, n) in [(1u64, 7u64), (13, 200), (130, 2000), (1300, 20000)] {
        let [lo, hi] = wilson95(k, n);
        let p = k as f64 / n as f64;
        assert!(lo < p && p < hi, "{k}/{n}: [{lo}, {hi}]");
    }
    let w = |k, n| {
        let [lo, hi] = wilson95(k, n);
        hi - lo
    };
    assert!(w(130, 2000) < w(13, 200));
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn running_mean_and_interval_equal_the_two_pass_formulas() {
    let xs: Vec<f64> = (0..1000)
        .map(|i| ((i * 37 % 101) as f64 - 50.0) * 0.173)
        .collect();
    let mut acc = MeanAcc::new();
    for &x in &xs {
        acc.push(x);
    }
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0);
    let half = 1.96 * var.sqrt() / n.sqrt();
    assert_eq!(acc.count(), 1000);
    close_within(acc.mean(), mean, 1e-12, "mean");
    let [lo, hi] = acc.ci95().expect("1000 values have an interval");
    close_within(lo, mean - half, 1e-12, "ci lower");
    close_within(hi, mean + half, 1e-12, "ci upper");

    let mut one = MeanAcc::new();
    assert_eq!(one.ci95(), None, "no values");
    one.push(3.5);
    assert_eq!(one.mean(), 3.5);
    assert_eq!(one.ci95(), None, "one value has no spread");
}
