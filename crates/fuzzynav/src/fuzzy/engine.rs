//! The compiled evaluator of a [`FuzzyController`] document.
//!
//! Two paths, chosen once when the engine is built:
//! - **paper**: every set Gaussian and rule i = set i → consequent i with
//!   weight 1 (no `rules`, or rules that say exactly that). This is the
//!   pre-shapes engine's arithmetic, operation for operation, so such
//!   documents keep their traces bit for bit, on flat arrays sized for the
//!   validator's 32 sets;
//! - **rules**: any shapes, explicit weighted rules, spec §8's weighted
//!   average. When every set is Gaussian it too weighs relative to the
//!   strongest set, so it stays exact where every μ is subnormal.
//!
//! Either path may also be **mirrored**: a controller that is its own mirror
//! image about e = 0 (the default one is) is evaluated as `sign(e)·f(|e|)`,
//! so that ω is exactly odd and ω(0) exactly 0; the check is made once, when
//! the engine is built.

use super::limits::MAX_SETS;
use super::{FuzzyController, Membership, Rule};
use crate::math::{exp, exp_neg_small};
use serde::Serialize;

/// `exp(−x)` is 0 for x above this (libm's documented underflow bound).
const EXP_UNDERFLOW: f64 = 745.133_219_101_941_1;

/// ln 2⁶⁰: relative weights `exp(−d)` with `d` above this are below 2⁻⁶⁰;
/// up to it, `exp_neg_small` gives libm's `exp(−d)` faster.
const SKIP_BELOW: f64 = crate::math::EXP_NEG_SMALL_MAX;

/// Whether no Gaussian set fires: Σμ = μ_max · Σ(μ_i/μ_max), the second
/// factor in [1, m], is 0 exactly when μ_max = exp(−z_min²) underflows (NaN
/// counts too).
#[inline]
fn no_set_fires(z2_min: f64) -> bool {
    z2_min.is_nan() || z2_min > EXP_UNDERFLOW
}

/// One fuzzy evaluation spelled out (the page's rule viewer and Eq. 9 readout).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Explanation {
    /// The heading error the controller read (a robot's controller, and
    /// `FuzzyController::explain`, clamp it to [−π/2, π/2] first).
    pub e: f64,
    /// Each set's activation μ_i(e).
    pub mu: Vec<f64>,
    /// Each rule's firing strength `w_r · μ_{if r}(e)`, in the order of the
    /// rules in force (without `rules`: μ_i).
    pub strength: Vec<f64>,
    /// Σ of the strengths (without `rules`: Σμ_i).
    pub sum_mu: f64,
    /// Σ strength·y (without `rules`: Σμ_i·y_i).
    pub sum_mu_y: f64,
    /// Whether no rule fired, so ω comes from the set nearest `e`.
    pub fallback: bool,
    /// With `fallback`, the set whose centre is nearest `e`.
    pub nearest: Option<usize>,
    /// The command: clamped to ±ω_max by `FuzzyController::explain`, the
    /// raw Sugeno output from [`FuzzyEngine::explanation`].
    pub omega: f64,
}

/// A fuzzy controller compiled for evaluation ([`FuzzyController::compile`]).
#[derive(Clone, Debug, PartialEq)]
pub struct FuzzyEngine {
    imp: Imp,
    /// For a mirror-symmetric controller ([`mirror_of`]), the set that
    /// mirrors each set; such an engine evaluates `sign(e)·f(|e|)`.
    mirror: Option<Vec<usize>>,
}

/// Bits of `v` with −0 read as +0, so that the mirror of 0 is 0.
fn key_bits(v: f64) -> u64 {
    (v + 0.0).to_bits()
}

/// A set's parameters and its rules' `(weight, consequent)` pairs, as bits,
/// or those of its mirror image about e = 0 (`mirrored`): a Gaussian or bell
/// centre negated, a triangle's or trapezoid's vertices negated and
/// reversed, every consequent negated.
fn set_key(m: &Membership, rules: &[(f64, f64)], mirrored: bool) -> Vec<u64> {
    let sg = if mirrored { -1.0 } else { 1.0 };
    let (tag, params): (u64, Vec<f64>) = match *m {
        Membership::Gaussian { center, width } => (0, vec![sg * center, width]),
        Membership::Triangle { a, b, c } => {
            if mirrored {
                (1, vec![-c, -b, -a])
            } else {
                (1, vec![a, b, c])
            }
        }
        Membership::Trapezoid { a, b, c, d } => {
            if mirrored {
                (2, vec![-d, -c, -b, -a])
            } else {
                (2, vec![a, b, c, d])
            }
        }
        Membership::Bell {
            center,
            width,
            slope,
        } => (3, vec![sg * center, width, slope]),
    };
    let mut pairs: Vec<(u64, u64)> = rules
        .iter()
        .map(|&(w, y)| (key_bits(w), key_bits(sg * y)))
        .collect();
    pairs.sort_unstable();
    let mut key = vec![tag];
    key.extend(params.into_iter().map(key_bits));
    key.extend(pairs.into_iter().flat_map(|(w, y)| [w, y]));
    key
}

/// Whether the controller is its own mirror image: its sets, each with the
/// rules that read it, are the same collection as their reflections about
/// e = 0 with every consequent negated (exactly, bit for bit). Then
/// ω(−e) = −ω(e) holds in exact arithmetic, and the result maps each set to
/// the set that mirrors it (a set centred on 0 may mirror itself).
///
/// The check runs once per compile, that is once per edit.
fn mirror_of(f: &FuzzyController) -> Option<Vec<usize>> {
    let n = f.sets.len();
    if n == 0 {
        return None;
    }
    let mut rules: Vec<Vec<(f64, f64)>> = vec![Vec::new(); n];
    for r in f.effective_rules() {
        if r.set < n {
            let y = f.consequents.get(r.consequent).copied().unwrap_or(0.0);
            rules[r.set].push((r.weight, y));
        }
    }
    let keys: Vec<Vec<u64>> = (0..n)
        .map(|i| set_key(&f.sets[i].membership, &rules[i], false))
        .collect();
    let mirrored: Vec<Vec<u64>> = (0..n)
        .map(|i| set_key(&f.sets[i].membership, &rules[i], true))
        .collect();
    let mut by_key: Vec<usize> = (0..n).collect();
    by_key.sort_by(|&i, &j| keys[i].cmp(&keys[j]));
    let mut by_mirror: Vec<usize> = (0..n).collect();
    by_mirror.sort_by(|&i, &j| mirrored[i].cmp(&mirrored[j]));
    let mut mirror = vec![0; n];
    for (&a, &b) in by_key.iter().zip(&by_mirror) {
        if keys[a] != mirrored[b] {
            return None;
        }
        // Set b reflected is set a.
        mirror[b] = a;
    }
    Some(mirror)
}

#[derive(Clone, Debug, PartialEq)]
enum Imp {
    Paper(Box<Paper>),
    Rules(Rules),
}

/// The paper's controller: Gaussian sets, one rule per set, weight 1.
#[derive(Clone, Debug, PartialEq)]
struct Paper {
    n: usize,
    center: [f64; MAX_SETS],
    width: [f64; MAX_SETS],
    y: [f64; MAX_SETS],
}

/// Any shapes and explicit weighted rules.
#[derive(Clone, Debug, PartialEq)]
struct Rules {
    sets: Vec<Membership>,
    /// `(center, width)` of every set when all are Gaussian.
    gaussian: Option<Vec<(f64, f64)>>,
    /// Per rule: set index, weight, consequent value.
    rules: Vec<(usize, f64, f64)>,
    /// Per set: whether a rule with a positive weight reads it.
    ruled: Vec<bool>,
    /// Per set: ω when no rule fires and this set is nearest `e`: the
    /// weighted mean of its rules' consequents (the limit of the weighted
    /// average as only this set fires), 0 when no rule reads it.
    fallback: Vec<f64>,
}

impl Paper {
    #[inline]
    fn output(&self, e: f64) -> (f64, Option<usize>) {
        let n = self.n;
        let (center, width, y) = (&self.center[..n], &self.width[..n], &self.y[..n]);
        // z² of every set, computed once; the order of every operation is the
        // pre-shapes engine's, so its traces are kept bit for bit.
        let mut z2s = [0.0f64; MAX_SETS];
        let z2s = &mut z2s[..n];
        let mut z2_min = f64::INFINITY;
        for i in 0..n {
            let z = (e - center[i]) / width[i];
            let z2 = z * z;
            z2s[i] = z2;
            z2_min = z2_min.min(z2);
        }
        // Σμ is 0 exactly when μ_max = exp(−z_min²) underflows; compare
        // instead of paying for that exp.
        if no_set_fires(z2_min) {
            let k = nearest(center.iter().copied(), e);
            return (y.get(k).copied().unwrap_or(0.0), Some(k));
        }
        let mut num = 0.0;
        let mut den = 0.0;
        for i in 0..n {
            let d = z2s[i] - z2_min;
            // A weight below 2⁻⁶⁰ cannot change Σw (≥ 1, the strongest set's
            // own weight) and moves Σwy by less than 2⁻⁶⁰·|y|: skip its exp,
            // which is most of the cost (typically 4 of the 7 default sets).
            // The strongest set's weight is exp(0) = 1 exactly.
            let w = if d == 0.0 {
                1.0
            } else if d > SKIP_BELOW {
                continue;
            } else {
                // libm's exp(−d) bit for bit, for d in (0, SKIP_BELOW].
                exp_neg_small(d)
            };
            num += w * y[i];
            den += w;
        }
        (num / den, None)
    }

    fn explain(&self, e: f64) -> (Vec<f64>, f64, f64) {
        let n = self.n;
        let mu: Vec<f64> = (0..n)
            .map(|i| {
                let z = (e - self.center[i]) / self.width[i];
                exp(-(z * z))
            })
            .collect();
        let sum_mu = mu.iter().sum();
        let sum_mu_y = mu.iter().zip(&self.y[..n]).map(|(m, y)| m * y).sum();
        (mu, sum_mu, sum_mu_y)
    }
}

/// The index whose centre is nearest `e` (ties → lowest index; 0 if none).
fn nearest(centers: impl Iterator<Item = f64>, e: f64) -> usize {
    let mut best = 0usize;
    let mut best_d = f64::INFINITY;
    for (i, c) in centers.enumerate() {
        let d = (c - e).abs();
        if i == 0 || d < best_d {
            best = i;
            best_d = d;
        }
    }
    best
}

impl Rules {
    fn new(f: &FuzzyController, rules: &[Rule]) -> Rules {
        let sets: Vec<Membership> = f.sets.iter().map(|s| s.membership).collect();
        let gaussian = sets
            .iter()
            .map(|m| match *m {
                Membership::Gaussian { center, width } => Some((center, width)),
                _ => None,
            })
            .collect();
        let rules: Vec<(usize, f64, f64)> = rules
            .iter()
            .filter(|r| r.set < sets.len())
            .map(|r| {
                let y = f.consequents.get(r.consequent).copied().unwrap_or(0.0);
                (r.set, r.weight, y)
            })
            .collect();
        let mut ruled = vec![false; sets.len()];
        let mut sw = vec![0.0; sets.len()];
        let mut swy = vec![0.0; sets.len()];
        for &(s, w, y) in &rules {
            if w > 0.0 {
                ruled[s] = true;
                sw[s] += w;
                swy[s] += w * y;
            }
        }
        let fallback = sw
            .iter()
            .zip(&swy)
            .map(|(&w, &wy)| if w > 0.0 { wy / w } else { 0.0 })
            .collect();
        Rules {
            sets,
            gaussian,
            rules,
            ruled,
            fallback,
        }
    }

    fn fallback(&self, e: f64) -> (f64, Option<usize>) {
        if self.sets.is_empty() {
            return (0.0, None);
        }
        let k = nearest(self.sets.iter().map(Membership::center), e);
        (self.fallback[k], Some(k))
    }

    /// The weighted average, its Σ of strengths and Σ strength·y, or the
    /// fallback's value (with the nearest set) when no rule fires.
    fn eval(&self, e: f64) -> (f64, f64, f64, Option<usize>) {
        match &self.gaussian {
            Some(g) => {
                // Relative to the strongest *ruled* set, as the paper path
                // does, so the ratio stays exact where every μ is subnormal.
                let z2 = |i: usize| {
                    let (c, w) = g[i];
                    let z = (e - c) / w;
                    z * z
                };
                let mut z2_min = f64::INFINITY;
                for (i, &r) in self.ruled.iter().enumerate() {
                    if r {
                        z2_min = z2_min.min(z2(i));
                    }
                }
                if no_set_fires(z2_min) {
                    let (v, k) = self.fallback(e);
                    return (v, 0.0, 0.0, k);
                }
                let scale = exp(-z2_min);
                let (mut num, mut den) = (0.0, 0.0);
                for &(s, w, y) in &self.rules {
                    // A weight-0 rule adds nothing, and its set may be nearer
                    // than the strongest ruled one (exp would overflow).
                    if w == 0.0 {
                        continue;
                    }
                    let s = w * exp(z2_min - z2(s));
                    num += s * y;
                    den += s;
                }
                (num / den, den * scale, num * scale, None)
            }
            None => {
                let (mut num, mut den) = (0.0, 0.0);
                for &(s, w, y) in &self.rules {
                    let s = w * self.sets[s].eval(e);
                    num += s * y;
                    den += s;
                }
                let v = num / den;
                if den.is_nan() || den <= 0.0 || !v.is_finite() {
                    let (v, k) = self.fallback(e);
                    return (v, den, num, k);
                }
                (v, den, num, None)
            }
        }
    }
}

impl FuzzyEngine {
    /// Compiles a controller (see the module docs for the two paths).
    pub fn new(f: &FuzzyController) -> FuzzyEngine {
        let n = f.sets.len();
        let identity = match &f.rules {
            None => true,
            Some(r) => {
                r.len() == n
                    && r.iter()
                        .enumerate()
                        .all(|(i, r)| r.set == i && r.consequent == i && r.weight == 1.0)
            }
        };
        let all_gaussian = f
            .sets
            .iter()
            .all(|s| matches!(s.membership, Membership::Gaussian { .. }));
        if identity && all_gaussian && n <= MAX_SETS && f.consequents.len() == n {
            let mut p = Paper {
                n,
                center: [0.0; MAX_SETS],
                width: [1.0; MAX_SETS],
                y: [0.0; MAX_SETS],
            };
            for (i, s) in f.sets.iter().enumerate() {
                if let Membership::Gaussian { center, width } = s.membership {
                    p.center[i] = center;
                    p.width[i] = width;
                }
                p.y[i] = f.consequents[i];
            }
            return FuzzyEngine {
                imp: Imp::Paper(Box::new(p)),
                mirror: mirror_of(f),
            };
        }
        FuzzyEngine {
            imp: Imp::Rules(Rules::new(f, &f.effective_rules())),
            mirror: mirror_of(f),
        }
    }

    /// Whether the controller is mirror-symmetric, so that the engine
    /// evaluates `sign(e)·f(|e|)` and ω is exactly odd (spec §3).
    pub fn is_mirrored(&self) -> bool {
        self.mirror.is_some()
    }

    /// The output and the fallback's nearest set, as the chosen path computes
    /// them at `e`, before any mirroring.
    #[inline]
    fn raw(&self, e: f64) -> (f64, Option<usize>) {
        match &self.imp {
            Imp::Paper(p) => p.output(e),
            Imp::Rules(r) => {
                let (v, _, _, k) = r.eval(e);
                (v, k)
            }
        }
    }

    /// A mirrored engine's Eq. 9 sums (Σμ, Σμy) where they differ from the
    /// plain ones, so that the readout's Σμy / Σμ is the ω it shows: for
    /// e < 0 those at −e (`at_minus_e`) with Σμy negated, at e = 0 Σμy = 0.
    fn mirrored_sums(&self, e: f64, at_minus_e: impl FnOnce() -> (f64, f64)) -> Option<(f64, f64)> {
        self.mirror.as_ref()?;
        if e < 0.0 {
            let (sum_mu, sum_mu_y) = at_minus_e();
            Some((sum_mu, 0.0 - sum_mu_y))
        } else if e == 0.0 {
            Some((at_minus_e().0, 0.0))
        } else {
            None
        }
    }

    /// A mirrored engine's output where it differs from [`Self::raw`]: for
    /// e < 0 the negated output at −e (with the nearest set mirrored), at
    /// e = 0 exactly 0. `None` where the raw output stands (e > 0, NaN, or
    /// a controller that is not mirror-symmetric).
    #[inline]
    fn mirrored(&self, e: f64) -> Option<(f64, Option<usize>)> {
        let mirror = self.mirror.as_ref()?;
        if e < 0.0 {
            let (v, k) = self.raw(-e);
            // 0 − v, not −v: an output of 0 stays +0, so ω never reads −0.
            Some((0.0 - v, k.map(|k| mirror[k])))
        } else if e == 0.0 {
            Some((0.0, self.raw(e).1))
        } else {
            None
        }
    }

    /// Whether the engine runs the paper's fast all-Gaussian path.
    pub fn is_paper_path(&self) -> bool {
        matches!(self.imp, Imp::Paper(_))
    }

    /// Raw Sugeno output for an already clamped `e`, before the ω clamp.
    ///
    /// If no rule fires (Σ w μ is 0 or not finite), ω is taken from the set
    /// whose centre is nearest `e` (ties → lowest index): its rules' weighted
    /// mean consequent, 0 if no rule reads it (spec §3, §8). So ω is always
    /// defined and never NaN.
    ///
    /// A mirror-symmetric controller ([`Self::is_mirrored`]) is evaluated as
    /// `sign(e)·f(|e|)`: ω(0) is exactly 0 and ω(−e) exactly −ω(e), where the
    /// weighted average's rounding would otherwise leave a residue such as
    /// ω(0) = −5.8e-20 that reads as a turn and as a sign flip. For e > 0,
    /// and for every controller that is not mirror-symmetric, the
    /// arithmetic is the chosen path's, bit for bit.
    #[inline]
    pub fn output(&self, e: f64) -> f64 {
        match self.mirrored(e) {
            Some((v, _)) => v,
            None => self.raw(e).0,
        }
    }

    /// The rule viewer's account of one evaluation at an already clamped
    /// `e`, with `omega` the raw output [`FuzzyEngine::output`] gives: the
    /// clamps are the controller's, so this module reads nothing of it
    /// (`FuzzyEngine::explain` applies them).
    pub fn explanation(&self, e: f64) -> Explanation {
        match &self.imp {
            Imp::Paper(p) => {
                let (v, nearest) = self.mirrored(e).unwrap_or_else(|| p.output(e));
                let (mu, sum_mu, sum_mu_y) = p.explain(e);
                let (sum_mu, sum_mu_y) = match self.mirrored_sums(e, || {
                    let (_, a, b) = p.explain(-e);
                    (a, b)
                }) {
                    Some(sums) => sums,
                    None => (sum_mu, sum_mu_y),
                };
                Explanation {
                    e,
                    strength: mu.clone(),
                    mu,
                    sum_mu,
                    sum_mu_y,
                    fallback: nearest.is_some(),
                    nearest,
                    omega: v,
                }
            }
            Imp::Rules(r) => {
                let (v, sum_mu, sum_mu_y, nearest) = r.eval(e);
                let (v, nearest) = self.mirrored(e).unwrap_or((v, nearest));
                let (sum_mu, sum_mu_y) = match self.mirrored_sums(e, || {
                    let (_, a, b, _) = r.eval(-e);
                    (a, b)
                }) {
                    Some(sums) => sums,
                    None => (sum_mu, sum_mu_y),
                };
                let mu: Vec<f64> = r.sets.iter().map(|m| m.eval(e)).collect();
                let strength = r.rules.iter().map(|&(s, w, _)| w * mu[s]).collect();
                Explanation {
                    e,
                    mu,
                    strength,
                    sum_mu,
                    sum_mu_y,
                    fallback: nearest.is_some(),
                    nearest,
                    omega: v,
                }
            }
        }
    }
}
