//! Small statistics for comparing controllers on the same episodes: the
//! Wilson interval of a rate, the exact two-sided McNemar test of paired
//! yes/no outcomes, and a mean with its normal 95 % interval.
//!
//! The batch summary's `pairs` (spec §13) and the tuner's report (how sure
//! it is of its answer) both use these, so one place defines the formulas.
//! Everything is computed through [`crate::math`], in a fixed order, so the
//! same inputs give the same bits natively and in wasm.

use crate::math;

/// The normal quantile of the 95 % intervals: spec §13 writes 1.96.
pub const Z95: f64 = 1.96;

/// The Wilson score interval at 95 % for `successes` out of `trials`.
///
/// Unlike the normal ("Wald") interval it stays inside [0, 1] and is not
/// empty at 0 or n successes, which is where collision counts often are.
/// With no trials nothing is known, so the interval is [0, 1].
pub fn wilson95(successes: u64, trials: u64) -> [f64; 2] {
    if trials == 0 {
        return [0.0, 1.0];
    }
    let n = trials as f64;
    let p = successes.min(trials) as f64 / n;
    let z2 = Z95 * Z95;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = Z95 * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denom;
    [(centre - half).max(0.0), (centre + half).min(1.0)]
}

/// The exact two-sided McNemar p-value of `only_a` and `only_b` discordant
/// pairs (episodes where only a, or only b, had the event).
///
/// `p = min(1, 2 · Σ_{k=0}^{min(only_a, only_b)} C(n, k) / 2^n)` with
/// `n = only_a + only_b`, and 1 when n = 0 (spec §13). The terms are summed
/// in log space, so the answer neither overflows nor underflows for the
/// millions of episodes a sharded batch can have.
pub fn mcnemar_exact_p(only_a: u64, only_b: u64) -> f64 {
    let n = only_a + only_b;
    if n == 0 {
        return 1.0;
    }
    let m = only_a.min(only_b);
    let ln2n = n as f64 * math::ln(2.0);
    // ln C(n, k) - n ln 2 for k = 0..=m, built up term by term; the largest
    // is the last one (k ≤ n/2), so it is the shift of the log-sum-exp.
    let mut ln_terms = Vec::with_capacity(m as usize + 1);
    let mut ln_c = 0.0;
    for k in 0..=m {
        if k > 0 {
            ln_c += math::ln((n - k + 1) as f64) - math::ln(k as f64);
        }
        ln_terms.push(ln_c - ln2n);
    }
    let top = ln_terms[ln_terms.len() - 1];
    let sum: f64 = ln_terms.iter().map(|&t| math::exp(t - top)).sum();
    let ln_tail = top + math::ln(sum);
    (2.0 * math::exp(ln_tail)).min(1.0)
}

/// A running mean and sample variance (Welford), fed in a fixed order.
///
/// Callers push values in episode order, so a sharded batch merged later
/// gives the same bits as the batch run in one piece.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MeanAcc {
    n: u64,
    mean: f64,
    m2: f64,
}

impl MeanAcc {
    /// An empty accumulator.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds one value.
    pub fn push(&mut self, x: f64) {
        self.n += 1;
        let delta = x - self.mean;
        self.mean += delta / self.n as f64;
        self.m2 += delta * (x - self.mean);
    }

    /// How many values were pushed.
    pub fn count(&self) -> u64 {
        self.n
    }

    /// The mean (0 with no values).
    pub fn mean(&self) -> f64 {
        self.mean
    }

    /// The sample standard deviation (divisor n − 1), or `None` below two
    /// values, where it is not defined.
    pub fn sample_sd(&self) -> Option<f64> {
        (self.n >= 2).then(|| (self.m2 / (self.n - 1) as f64).sqrt())
    }

    /// `[mean − 1.96 s/√n, mean + 1.96 s/√n]` (spec §13), or `None` below
    /// two values: one episode says nothing about the spread.
    pub fn ci95(&self) -> Option<[f64; 2]> {
        let s = self.sample_sd()?;
        let half = Z95 * s / (self.n as f64).sqrt();
        Some([self.mean - half, self.mean + half])
    }
}
