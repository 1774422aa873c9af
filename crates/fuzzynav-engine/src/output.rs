//! An output variable's side of an evaluation: activation kept from rule
//! to rule, aggregation of the activated terms, and defuzzification (the
//! integral defuzzifiers at the file's resolution with numpy's summation
//! order, WeightedAverage and WeightedSum), as pyfuzzylite 8.0.6 does them.

use crate::engine::*;
use crate::ops::{SNorm, TNorm};
use crate::term::{nmax, nmin, Kind};

impl OutputVariable {
    /// A new output with no activation yet.
    pub fn new(
        var: Variable,
        defuzzifier: Defuzzifier,
        aggregation: Option<SNorm>,
        default: f64,
        lock_previous: bool,
    ) -> OutputVariable {
        OutputVariable {
            var,
            default,
            lock_previous,
            aggregation,
            defuzzifier,
            value: f64::NAN,
            fuzzy: Vec::new(),
        }
    }

    /// The activated terms grouped by term, in order of first activation,
    /// their degrees combined by the aggregation (a sum without one).
    /// pyfuzzylite groups by name; rules of an FLL file find a name's last
    /// term, so grouping by index is the same there, and keeps a FIS's
    /// terms of one name apart, as MATLAB does.
    fn grouped(&self) -> Vec<(usize, f64)> {
        let agg = self.aggregation.unwrap_or(SNorm::UnboundedSum);
        let mut out: Vec<(usize, f64)> = Vec::new();
        for a in &self.fuzzy {
            if let Some(g) = out.iter_mut().find(|g| g.0 == a.term) {
                g.1 = nan_to_num(agg.compute(g.1, a.degree));
            } else {
                out.push((a.term, a.degree));
            }
        }
        out
    }

    /// How strongly term `t` is activated so far (for rules that read an output).
    pub(crate) fn activation_degree(&self, t: usize) -> f64 {
        self.grouped()
            .into_iter()
            .find(|g| g.0 == t)
            .map_or(0.0, |g| g.1)
    }

    /// For the classic Mamdani output (every activation implied by
    /// `Minimum`, aggregated by `Maximum`): each activated term once, with
    /// the largest degree any rule gave it. The maximum over rules of
    /// min(d, μ(x)) is exactly min(max d, μ(x)) per term (min and max round
    /// nothing and propagate NaN whatever the order), so the aggregated
    /// output is the same to the bit with each term evaluated once per point
    /// instead of once per rule. `None` for any other engine.
    pub(crate) fn min_max_degrees(&self) -> Option<Vec<(usize, f64)>> {
        if self.aggregation != Some(SNorm::Maximum)
            || self.fuzzy.is_empty()
            || self
                .fuzzy
                .iter()
                .any(|a| a.implication != Some(TNorm::Minimum))
        {
            return None;
        }
        let mut best: Vec<(usize, f64)> = Vec::new();
        for a in &self.fuzzy {
            match best.iter_mut().find(|g| g.0 == a.term) {
                Some(g) => g.1 = nmax(g.1, a.degree),
                None => best.push((a.term, a.degree)),
            }
        }
        Some(best)
    }

    /// The aggregated output at `x` from [`Self::min_max_degrees`]'s terms.
    pub(crate) fn min_max_at(&self, best: &[(usize, f64)], x: f64, inputs: &[f64]) -> f64 {
        let mut y = 0.0;
        for &(t, d) in best {
            y = nmax(y, nmin(d, self.var.terms[t].membership(x, inputs)));
        }
        y
    }

    /// The aggregated fuzzy output at `x`.
    pub(crate) fn aggregated(&self, x: f64, inputs: &[f64]) -> f64 {
        let Some(agg) = self.aggregation else {
            return if self.fuzzy.is_empty() { 0.0 } else { f64::NAN };
        };
        let mut y = 0.0;
        for a in &self.fuzzy {
            let mu = self.var.terms[a.term].membership(x, inputs);
            let v = a.implication.map_or(f64::NAN, |t| t.compute(a.degree, mu));
            y = agg.compute(y, v);
        }
        y
    }

    pub(crate) fn defuzzify(&mut self, inputs: &[f64]) {
        if !self.var.enabled {
            return;
        }
        let mut value = self.crisp(inputs);
        let previous = self.value;
        if self.lock_previous && value.is_nan() {
            value = previous;
        }
        if !self.default.is_nan() && value.is_nan() {
            value = self.default;
        }
        self.value = self.var.lock(value);
    }

    /// The weighted defuzzifiers' treatment, inferred as pyfuzzylite does
    /// from the terms activated now.
    fn weighted_kind(&self, ty: WeightedType) -> Kind {
        match ty {
            WeightedType::TakagiSugeno => Kind::TakagiSugeno,
            WeightedType::Tsukamoto => Kind::Tsukamoto,
            WeightedType::Automatic => {
                // The reader refuses outputs whose rules conclude terms of
                // different kinds, so the first activated term decides.
                self.fuzzy
                    .first()
                    .map_or(Kind::Automatic, |a| self.var.terms[a.term].kind())
            }
        }
    }

    fn weighted(&self, ty: WeightedType, inputs: &[f64]) -> (f64, f64) {
        let kind = self.weighted_kind(ty);
        let mut sum = if self.fuzzy.is_empty() { f64::NAN } else { 0.0 };
        let mut weights = 0.0;
        for (t, w) in self.grouped() {
            let term = &self.var.terms[t];
            let z = if kind == Kind::Tsukamoto {
                term.tsukamoto(w).unwrap_or(f64::NAN)
            } else {
                term.membership(w, inputs)
            };
            sum += w * z;
            weights += w;
        }
        (sum, weights)
    }

    fn crisp(&self, inputs: &[f64]) -> f64 {
        match self.defuzzifier {
            Defuzzifier::WeightedAverage(ty) => {
                let (s, w) = self.weighted(ty, inputs);
                s / w
            }
            Defuzzifier::WeightedSum(ty) => {
                let (s, w) = self.weighted(ty, inputs);
                (s / w) * w
            }
            Defuzzifier::Integral(kind, resolution) => {
                let (lo, hi) = (self.var.minimum, self.var.maximum);
                let dx = (hi - lo) / resolution as f64;
                let xs = (0..resolution).map(|i| lo + (i as f64 + 0.5) * dx);
                let pts: Vec<(f64, f64)> = match self.min_max_degrees() {
                    Some(best) => xs.map(|x| (x, self.min_max_at(&best, x, inputs))).collect(),
                    None => xs.map(|x| (x, self.aggregated(x, inputs))).collect(),
                };
                integral(kind, &pts)
            }
        }
    }
}

/// numpy's pairwise summation (as `ndarray.sum` adds a contiguous row), so
/// the centroid's sums round as pyfuzzylite's do.
fn pairwise_sum(a: &[f64]) -> f64 {
    let n = a.len();
    if n < 8 {
        let mut res = 0.0;
        for &v in a {
            res += v;
        }
        res
    } else if n <= 128 {
        let mut r = [a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]];
        let mut i = 8;
        while i < n - n % 8 {
            for k in 0..8 {
                r[k] += a[i + k];
            }
            i += 8;
        }
        let mut res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        while i < n {
            res += a[i];
            i += 1;
        }
        res
    } else {
        let mut n2 = n / 2;
        n2 -= n2 % 8;
        pairwise_sum(&a[..n2]) + pairwise_sum(&a[n2..])
    }
}

/// The integral defuzzifiers on the sampled aggregate, as pyfuzzylite
/// computes them (NaN when nothing is activated).
fn integral(kind: Integral, pts: &[(f64, f64)]) -> f64 {
    match kind {
        Integral::Centroid => {
            let xy: Vec<f64> = pts.iter().map(|&(x, y)| x * y).collect();
            let y: Vec<f64> = pts.iter().map(|&(_, y)| y).collect();
            pairwise_sum(&xy) / pairwise_sum(&y)
        }
        Integral::Bisector => {
            // nancumsum: NaN counts as 0.
            let mut acc = 0.0;
            let cum: Vec<f64> = pts
                .iter()
                .map(|&(_, y)| {
                    if !y.is_nan() {
                        acc += y;
                    }
                    acc
                })
                .collect();
            let total = *cum.last().unwrap_or(&f64::NAN);
            let d: Vec<f64> = cum.iter().map(|c| (c / total - 0.5).abs()).collect();
            // numpy's min propagates NaN, and nothing equals NaN.
            let mut m = f64::INFINITY;
            for &v in &d {
                if v.is_nan() {
                    return f64::NAN;
                }
                if v < m {
                    m = v;
                }
            }
            let sel: Vec<f64> = pts
                .iter()
                .zip(&d)
                .filter(|(_, &v)| v == m)
                .map(|(p, _)| p.0)
                .collect();
            mean(&sel)
        }
        Integral::MeanOfMaximum | Integral::SmallestOfMaximum | Integral::LargestOfMaximum => {
            let mut m = f64::NEG_INFINITY;
            for &(_, y) in pts {
                m = nmax(m, y);
            }
            let sel: Vec<f64> = pts
                .iter()
                .filter(|&&(_, y)| y > 0.0 && y == m)
                .map(|p| p.0)
                .collect();
            if sel.is_empty() {
                return f64::NAN;
            }
            match kind {
                Integral::MeanOfMaximum => mean(&sel),
                Integral::SmallestOfMaximum => sel.iter().copied().fold(f64::INFINITY, f64::min),
                _ => sel.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            }
        }
    }
}

/// numpy's `nanmean` of finite selections: the pairwise sum over the count.
fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        pairwise_sum(v) / v.len() as f64
    }
}
