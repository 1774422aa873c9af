//! A start fitted to the saturation law: the shape every search kept finding.
//!
//! Tuned from the spec's default consequents, the search spends most of its
//! budget discovering that the sets next to Z must already command (nearly)
//! ω_max, and on a noisy objective it often stops short of that
//! (docs/tuner.md). The saturation boundary layer `ω = ω_max·clamp(e/b)` is as
//! safe as `sign` on every field set measured and about a fifth as rough, so
//! the tuner starts from the fuzzy controller closest to it and refines from
//! there.
//!
//! [`fit_saturation`] keeps the controller's sets (their number, kinds,
//! labels, centres and any explicit rules) and chooses two width factors
//! (one for the set nearest e = 0, one for all the others) and the
//! consequents: for each pair of factors on a fixed grid, the consequents
//! are the least-squares fit of the Sugeno output to the saturation law on
//! 91 evenly spaced errors in [−π/2, π/2], within ±ω_max (a consequent
//! beyond the bound is held at it and the others refitted); the pair with
//! the smallest squared error after the ω clamp wins (the first on ties).
//! Everything is `+ − × ÷`, `sqrt` and the core's own `exp`, so the fit is
//! the same number for number natively and on wasm32.

use crate::params::{width_of, with_width};
use fuzzynav::FuzzyController;
use std::f64::consts::FRAC_PI_2;

/// Errors sampled in [−π/2, π/2] (2° apart).
const SAMPLES: usize = 91;
/// Width factors tried: 2^(k/3) for k in this range (¼ to 8 times the width).
const WIDTH_STEPS: std::ops::RangeInclusive<i32> = -6..=9;
/// Ridge term of the normal equations, relative to their trace: keeps a fit
/// with nearly coincident sets solvable without changing a well-posed one.
const RIDGE: f64 = 1e-10;

/// Solves `a·x = b` (n × n, row-major) by Gaussian elimination with partial
/// pivoting; `None` if singular.
fn solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for col in 0..n {
        let mut p = col;
        for r in col + 1..n {
            if a[r][col].abs() > a[p][col].abs() {
                p = r;
            }
        }
        if a[p][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, p);
        b.swap(col, p);
        let pivot = a[col].clone();
        for r in col + 1..n {
            let f = a[r][col] / pivot[col];
            if f != 0.0 {
                for (x, p) in a[r][col..].iter_mut().zip(&pivot[col..]) {
                    *x -= f * p;
                }
                b[r] -= f * b[col];
            }
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let mut s = b[r];
        for c in r + 1..n {
            s -= a[r][c] * x[c];
        }
        x[r] = s / a[r][r];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// Least squares of `target` on the `basis` functions with every coefficient
/// within ±`bound`: coefficients that leave the bound are held at it and the
/// rest refitted, until none leaves it (at most once per coefficient).
fn bounded_fit(basis: &[Vec<f64>], target: &[f64], bound: f64) -> Option<Vec<f64>> {
    let k = basis.len();
    let mut held: Vec<Option<f64>> = vec![None; k];
    for _ in 0..=k {
        let free: Vec<usize> = (0..k).filter(|&i| held[i].is_none()).collect();
        let rest: Vec<f64> = (0..target.len())
            .map(|s| {
                target[s]
                    - (0..k)
                        .filter_map(|i| held[i].map(|v| v * basis[i][s]))
                        .sum::<f64>()
            })
            .collect();
        let mut a = vec![vec![0.0; free.len()]; free.len()];
        let mut b = vec![0.0; free.len()];
        for (r, &i) in free.iter().enumerate() {
            for (c, &j) in free.iter().enumerate() {
                a[r][c] = (0..target.len()).map(|s| basis[i][s] * basis[j][s]).sum();
            }
            b[r] = (0..target.len()).map(|s| basis[i][s] * rest[s]).sum();
        }
        let trace: f64 = (0..free.len()).map(|i| a[i][i]).sum();
        for (i, row) in a.iter_mut().enumerate() {
            row[i] += RIDGE * trace.max(1e-300);
        }
        let x = if free.is_empty() {
            Vec::new()
        } else {
            solve(a, b)?
        };
        let mut y: Vec<f64> = held.iter().map(|h| h.unwrap_or(0.0)).collect();
        for (r, &i) in free.iter().enumerate() {
            y[i] = x[r];
        }
        let out: Vec<usize> = free
            .iter()
            .copied()
            .filter(|&i| y[i].abs() > bound)
            .collect();
        if out.is_empty() {
            return Some(y);
        }
        for i in out {
            held[i] = Some(y[i].clamp(-bound, bound));
        }
    }
    None
}

/// Whether set `i` and set `m − 1 − i` are mirror images (the test
/// [`crate::Space`] applies for `symmetric`).
/// The consequents are to be fitted, so only the sets count: they are tested
/// with odd consequents in their place.
fn mirrored(f: &FuzzyController) -> bool {
    let m = f.sets.len();
    let mut g = f.clone();
    g.consequents = (0..m).map(|i| i as f64 - (m as f64 - 1.0) / 2.0).collect();
    crate::params::is_mirrored(&g)
}

/// The controller with `start`'s sets, widths scaled by a common factor and
/// consequents fitted to `ω_max·clamp(e/boundary, −1, 1)` (see the module
/// documentation). Consequents are clamped to ±`omega_max`, made exactly odd
/// when the sets are mirrored, and put in ascending order when `start`'s are
/// ascending. A controller whose sets have no width, or whose fit is
/// singular for every factor, is returned with fitted consequents only, or
/// unchanged.
pub fn fit_saturation(start: &FuzzyController, omega_max: f64, boundary: f64) -> FuzzyController {
    let m = start.sets.len();
    let grid: Vec<f64> = (0..SAMPLES)
        .map(|j| -FRAC_PI_2 + (j as f64) * (2.0 * FRAC_PI_2) / ((SAMPLES - 1) as f64))
        .collect();
    let target: Vec<f64> = grid
        .iter()
        .map(|e| omega_max * (e / boundary).clamp(-1.0, 1.0))
        .collect();
    let symmetric = mirrored(start);
    let monotone = start.consequents.windows(2).all(|w| w[0] <= w[1]);
    let scalable = start.sets.iter().all(|s| width_of(s).is_some());
    let steps: Vec<f64> = if scalable {
        WIDTH_STEPS
            .map(|k| fuzzynav::math::exp(k as f64 / 3.0 * std::f64::consts::LN_2))
            .collect()
    } else {
        vec![1.0]
    };
    // The sets nearest e = 0 (one, or a mirrored pair) get a factor of their own.
    let nearest = start
        .sets
        .iter()
        .map(|s| s.membership.center().abs())
        .fold(f64::INFINITY, f64::min);
    let inner: Vec<bool> = start
        .sets
        .iter()
        .map(|s| s.membership.center().abs() <= nearest)
        .collect();
    let mut best: Option<(f64, FuzzyController)> = None;
    for (inner_factor, outer_factor) in steps
        .iter()
        .flat_map(|&a| steps.iter().map(move |&b| (a, b)))
    {
        let mut f = start.clone();
        for (s, &is_inner) in f.sets.iter_mut().zip(&inner) {
            let factor = if is_inner { inner_factor } else { outer_factor };
            if factor != 1.0 {
                let w0 = width_of(s).unwrap_or(1.0);
                *s = with_width(s, (w0 * factor).min(std::f64::consts::PI.max(w0)));
            }
        }
        let k = f.consequents.len();
        if k == 0 || m == 0 {
            return start.clone();
        }
        // The Sugeno output is linear in the consequents: its k-th basis
        // function is the output with consequent k at 1 and the rest at 0.
        let basis: Vec<Vec<f64>> = (0..k)
            .map(|i| {
                let mut g = f.clone();
                g.consequents = (0..k).map(|j| f64::from(u8::from(i == j))).collect();
                let engine = g.compile();
                grid.iter().map(|&e| engine.output(e)).collect()
            })
            .collect();
        let Some(mut y) = bounded_fit(&basis, &target, omega_max) else {
            continue;
        };
        if symmetric && k == m {
            for i in 0..k / 2 {
                let j = k - 1 - i;
                let v = 0.5 * (y[j] - y[i]);
                y[i] = -v;
                y[j] = v;
            }
            if k % 2 == 1 {
                y[k / 2] = 0.0;
            }
        }
        for v in y.iter_mut() {
            *v = v.clamp(-omega_max, omega_max);
        }
        if monotone {
            y.sort_by(f64::total_cmp);
        }
        f.consequents = y;
        let engine = f.compile();
        let err: f64 = grid
            .iter()
            .zip(&target)
            .map(|(&e, &t)| {
                let w = engine.output(e).clamp(-omega_max, omega_max);
                (w - t) * (w - t)
            })
            .sum();
        if best.as_ref().map_or(true, |(b, _)| err < *b) {
            best = Some((err, f));
        }
    }
    best.map_or_else(|| start.clone(), |(_, f)| f)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The fit is close to the saturation law everywhere (within a tenth of
    /// ω_max) and much closer than the spec's default consequents are.
    #[test]
    fn the_default_sets_fit_the_saturation_law_closely() {
        let start = FuzzyController::default();
        let f = fit_saturation(&start, 0.3, PI / 6.0);
        let sat = |e: f64| 0.3 * (e / (PI / 6.0)).clamp(-1.0, 1.0);
        let worst = |c: &FuzzyController| {
            (0..=90)
                .map(|k| -FRAC_PI_2 + k as f64 * PI / 90.0)
                .map(|e| (c.output(e).clamp(-0.3, 0.3) - sat(e)).abs())
                .fold(0.0, f64::max)
        };
        assert!(worst(&f) < 0.03, "fit off by {}", worst(&f));
        assert!(worst(&start) > 0.1, "the default is far: {}", worst(&start));
        f.validate().unwrap();
        // Odd and rising, like the start.
        for i in 0..7 {
            assert_eq!(f.consequents[i], -f.consequents[6 - i]);
        }
        assert!(f.consequents.windows(2).all(|w| w[0] <= w[1]));
        // The sets are the start's but for one width factor for Z and one
        // for the rest.
        let r = width_of(&f.sets[0]).unwrap() / width_of(&start.sets[0]).unwrap();
        for (i, (a, b)) in f.sets.iter().zip(&start.sets).enumerate() {
            assert_eq!(a.label, b.label);
            assert_eq!(a.membership.center(), b.membership.center());
            let q = width_of(a).unwrap() / width_of(b).unwrap();
            assert!(i == 3 || (q - r).abs() < 1e-12);
        }
    }

    /// A narrower boundary layer gets steeper consequents near Z.
    #[test]
    fn the_fit_follows_the_boundary() {
        let start = FuzzyController::default();
        let narrow = fit_saturation(&start, 0.3, PI / 12.0);
        let wide = fit_saturation(&start, 0.3, PI / 3.0);
        assert!(narrow.output(0.3) > wide.output(0.3));
        assert!(narrow.output(0.1) > wide.output(0.1));
    }
}
