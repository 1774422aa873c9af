//! The engine: variables, rule blocks, activation, aggregation and
//! defuzzification, in pyfuzzylite 8.0.6's order of evaluation.

use crate::ops::{Hedge, SNorm, TNorm};
use crate::term::Term;

/// A fuzzy inference system: Mamdani, Takagi–Sugeno, Tsukamoto or a mix
/// (fuzzylite's hybrid), with any number of inputs and outputs.
#[derive(Clone, Debug)]
pub struct Engine {
    /// The engine's name (informative only).
    pub name: String,
    /// Inputs, in file order.
    pub inputs: Vec<InputVariable>,
    /// Outputs, in file order.
    pub outputs: Vec<OutputVariable>,
    /// Rule blocks, processed in file order.
    pub blocks: Vec<RuleBlock>,
}

/// What input and output variables share.
#[derive(Clone, Debug)]
pub struct Variable {
    /// Its name.
    pub name: String,
    /// A disabled input's propositions give 0; a disabled output is neither
    /// modified nor defuzzified.
    pub enabled: bool,
    /// Range minimum.
    pub minimum: f64,
    /// Range maximum.
    pub maximum: f64,
    /// Whether values are clipped to the range.
    pub lock_range: bool,
    /// Its terms, in file order.
    pub terms: Vec<Term>,
}

impl Variable {
    /// The index of the term of that name as a rule finds it: the last of
    /// that name (pyfuzzylite looks names up in a dictionary built in order).
    pub fn term_index(&self, name: &str) -> Option<usize> {
        self.terms.iter().rposition(|t| t.name == name)
    }

    pub(crate) fn lock(&self, v: f64) -> f64 {
        if self.lock_range {
            clip(v, self.minimum, self.maximum)
        } else {
            v
        }
    }
}

/// numpy's `clip`: NaN stays NaN.
pub(crate) fn clip(v: f64, lo: f64, hi: f64) -> f64 {
    if v.is_nan() {
        v
    } else {
        let v = if v < lo { lo } else { v };
        if v > hi {
            hi
        } else {
            v
        }
    }
}

/// pyfuzzylite's activated degree: NaN and −∞ become 0, +∞ becomes 1.
pub(crate) fn nan_to_num(x: f64) -> f64 {
    if x.is_nan() || x == f64::NEG_INFINITY {
        0.0
    } else if x == f64::INFINITY {
        1.0
    } else {
        x
    }
}

/// An input variable and its current value.
#[derive(Clone, Debug)]
pub struct InputVariable {
    /// Name, range, terms.
    pub var: Variable,
    /// The value set last (clipped if the range is locked); NaN at first.
    pub value: f64,
}

/// An output variable, its defuzzifier and its state.
#[derive(Clone, Debug)]
pub struct OutputVariable {
    /// Name, range, terms.
    pub var: Variable,
    /// The value given when the defuzzifier gives NaN (NaN: none).
    pub default: f64,
    /// Whether a NaN keeps the previous value instead.
    pub lock_previous: bool,
    /// How activated terms combine (also how a term activated twice adds up).
    pub aggregation: Option<SNorm>,
    /// How the fuzzy output becomes a number.
    pub defuzzifier: Defuzzifier,
    /// The value after the last `process`; NaN at first.
    pub value: f64,
    /// The activated terms of the current evaluation.
    pub(crate) fuzzy: Vec<Activated>,
}

/// One term activated by one rule.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Activated {
    pub(crate) term: usize,
    pub(crate) degree: f64,
    pub(crate) implication: Option<TNorm>,
}

/// The integral defuzzifiers (over `resolution` midpoints of the range).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Integral {
    /// Centre of gravity.
    Centroid,
    /// Where the area is halved.
    Bisector,
    /// Mean of the abscissae of the maximum.
    MeanOfMaximum,
    /// Smallest abscissa of the maximum.
    SmallestOfMaximum,
    /// Largest abscissa of the maximum.
    LargestOfMaximum,
}

/// A weighted defuzzifier's treatment of the terms (fuzzylite's `Type`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WeightedType {
    /// Inferred from the activated terms.
    Automatic,
    /// Terms evaluated (Constant, Linear).
    TakagiSugeno,
    /// Monotonic terms inverted at the degree.
    Tsukamoto,
}

/// A defuzzifier.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Defuzzifier {
    /// Over the range's midpoints.
    Integral(Integral, usize),
    /// Σwz / Σw.
    WeightedAverage(WeightedType),
    /// Σwz.
    WeightedSum(WeightedType),
}

impl Defuzzifier {
    /// Whether it integrates the aggregated output (a Mamdani output).
    pub fn is_integral(&self) -> bool {
        matches!(self, Defuzzifier::Integral(..))
    }
}

/// How the rules of a block are chosen and weighted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Activation {
    /// Every rule.
    General,
    /// The first `rules` rules (in order) whose degree is > 0 and ≥ `threshold`.
    First(usize, f64),
    /// The same from the last rule backwards.
    Last(usize, f64),
    /// The `rules` rules of highest degree > 0.
    Highest(usize),
    /// The `rules` rules of lowest degree > 0.
    Lowest(usize),
    /// The rules of degree > 0, each divided by their sum.
    Proportional,
    /// The rules whose degree compares so with the threshold.
    Threshold(Comparator, f64),
}

/// A comparison of `Threshold`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Comparator {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `==`
    Eq,
    /// `!=`
    Ne,
    /// `>=`
    Ge,
    /// `>`
    Gt,
}

impl Comparator {
    /// The comparator written so (`<`, `<=`, `==`, `!=`, `>=`, `>`).
    pub fn from_symbol(s: &str) -> Option<Comparator> {
        Some(match s {
            "<" => Comparator::Lt,
            "<=" => Comparator::Le,
            "==" => Comparator::Eq,
            "!=" => Comparator::Ne,
            ">=" => Comparator::Ge,
            ">" => Comparator::Gt,
            _ => return None,
        })
    }

    fn test(self, a: f64, b: f64) -> bool {
        match self {
            Comparator::Lt => a < b,
            Comparator::Le => a <= b,
            Comparator::Eq => a == b,
            Comparator::Ne => a != b,
            Comparator::Ge => a >= b,
            Comparator::Gt => a > b,
        }
    }
}

/// A rule block.
#[derive(Clone, Debug)]
pub struct RuleBlock {
    /// Its name (may be empty).
    pub name: String,
    /// A disabled block is skipped.
    pub enabled: bool,
    /// `and`.
    pub conjunction: Option<TNorm>,
    /// `or`.
    pub disjunction: Option<SNorm>,
    /// How a degree shapes a Mamdani output term.
    pub implication: Option<TNorm>,
    /// Which rules fire.
    pub activation: Activation,
    /// The rules, in file order.
    pub rules: Vec<Rule>,
}

/// How one rule fired in an evaluation ([`Engine::process_explained`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Firing {
    /// The rule's degree: its weight times its antecedent's degree, as its
    /// block's activation method compares it (before `Proportional`
    /// divides it by the sum).
    pub degree: f64,
    /// Whether the activation method triggered its conclusions.
    pub triggered: bool,
}

impl Firing {
    /// Not evaluated (a disabled block).
    const NONE: Firing = Firing {
        degree: f64::NAN,
        triggered: false,
    };
}

/// Which variable a proposition reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarRef {
    /// An input, by index.
    Input(usize),
    /// An output (its activation so far), by index.
    Output(usize),
}

/// An antecedent.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// `variable is hedges… term` (no term after `any`).
    Prop {
        /// The variable.
        var: VarRef,
        /// Hedges as written, outermost first.
        hedges: Vec<Hedge>,
        /// The term's index in the variable (`None` after `any`).
        term: Option<usize>,
    },
    /// `left and right`.
    And(Box<Expr>, Box<Expr>),
    /// `left or right`.
    Or(Box<Expr>, Box<Expr>),
}

/// `output is hedges… term`.
#[derive(Clone, Debug, PartialEq)]
pub struct Conclusion {
    /// The output's index.
    pub output: usize,
    /// Hedges as written, outermost first.
    pub hedges: Vec<Hedge>,
    /// The term's index in the output.
    pub term: usize,
}

/// A rule.
#[derive(Clone, Debug, PartialEq)]
pub struct Rule {
    /// The condition.
    pub antecedent: Expr,
    /// What it concludes.
    pub consequent: Vec<Conclusion>,
    /// The weight its degree is multiplied by.
    pub weight: f64,
    /// Its text as written (for messages).
    pub text: String,
}

impl Engine {
    /// The input's index by name.
    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.inputs.iter().position(|v| v.var.name == name)
    }

    /// Sets input `i` (clipped to its range if it is locked).
    pub fn set_input(&mut self, i: usize, value: f64) {
        let v = &mut self.inputs[i];
        v.value = v.var.lock(value);
    }

    /// Output `i`'s value after the last [`Engine::process`].
    pub fn output(&self, i: usize) -> f64 {
        self.outputs[i].value
    }

    /// Runs the rule blocks and defuzzifies every output.
    pub fn process(&mut self) {
        self.run(None);
    }

    /// [`Engine::process`], also saying how each rule fired (per block, per
    /// rule, in file order): the rule viewer's numbers, as the evaluation
    /// computed them, so a rule reading an output sees it as the rules
    /// before it left it. A disabled block's rules have degree NaN and are
    /// not triggered.
    pub fn process_explained(&mut self) -> Vec<Vec<Firing>> {
        let mut log: Vec<Vec<Firing>> = self
            .blocks
            .iter()
            .map(|b| vec![Firing::NONE; b.rules.len()])
            .collect();
        self.run(Some(&mut log));
        log
    }

    fn run(&mut self, mut log: Option<&mut Vec<Vec<Firing>>>) {
        for o in &mut self.outputs {
            o.fuzzy.clear();
        }
        let inputs: Vec<f64> = self.inputs.iter().map(|v| v.value).collect();
        for b in 0..self.blocks.len() {
            if self.blocks[b].enabled {
                let rec = log.as_deref_mut().map(|l| &mut l[b][..]);
                self.activate(b, &inputs, rec);
            }
        }
        for o in &mut self.outputs {
            o.defuzzify(&inputs);
        }
    }

    /// The degree of the rule's antecedent times its weight.
    fn degree(&self, b: usize, r: usize, inputs: &[f64]) -> f64 {
        let block = &self.blocks[b];
        let rule = &block.rules[r];
        rule.weight * self.eval(&rule.antecedent, block, inputs)
    }

    fn eval(&self, e: &Expr, block: &RuleBlock, inputs: &[f64]) -> f64 {
        match e {
            Expr::Prop { var, hedges, term } => {
                let v = match *var {
                    VarRef::Input(i) => &self.inputs[i].var,
                    VarRef::Output(o) => &self.outputs[o].var,
                };
                if !v.enabled {
                    return 0.0;
                }
                if hedges.last() == Some(&Hedge::Any) {
                    return hedges.iter().rev().fold(f64::NAN, |x, h| h.apply(x));
                }
                let Some(t) = *term else {
                    return f64::NAN;
                };
                let mu = match *var {
                    VarRef::Input(i) => self.inputs[i].var.terms[t].membership(inputs[i], inputs),
                    VarRef::Output(o) => self.outputs[o].activation_degree(t),
                };
                hedges.iter().rev().fold(mu, |x, h| h.apply(x))
            }
            Expr::And(l, r) => {
                let (a, b) = (self.eval(l, block, inputs), self.eval(r, block, inputs));
                // The reader refuses `and` without a conjunction.
                block.conjunction.map_or(f64::NAN, |t| t.compute(a, b))
            }
            Expr::Or(l, r) => {
                let (a, b) = (self.eval(l, block, inputs), self.eval(r, block, inputs));
                block.disjunction.map_or(f64::NAN, |s| s.compute(a, b))
            }
        }
    }

    /// Adds the rule's conclusions at `degree` to the outputs' fuzzy values.
    fn trigger(&mut self, b: usize, r: usize, degree: f64) {
        let implication = self.blocks[b].implication;
        let mut degree = degree;
        for k in 0..self.blocks[b].rules[r].consequent.len() {
            let c = &self.blocks[b].rules[r].consequent[k];
            let out = &mut self.outputs[c.output];
            if out.var.enabled {
                // pyfuzzylite hedges the degree in place, so a second
                // conclusion sees the first one's hedges too.
                for h in c.hedges.iter().rev() {
                    degree = h.apply(degree);
                }
                out.fuzzy.push(Activated {
                    term: c.term,
                    degree: nan_to_num(degree),
                    implication,
                });
            }
        }
    }

    fn activate(&mut self, b: usize, inputs: &[f64], mut log: Option<&mut [Firing]>) {
        let n = self.blocks[b].rules.len();
        // What the rule viewer is told: each degree as computed, each trigger.
        let seen = |log: &mut Option<&mut [Firing]>, r: usize, d: f64| {
            if let Some(l) = log.as_deref_mut() {
                l[r].degree = d;
            }
        };
        let fired = |log: &mut Option<&mut [Firing]>, r: usize| {
            if let Some(l) = log.as_deref_mut() {
                l[r].triggered = true;
            }
        };
        match self.blocks[b].activation {
            Activation::General => {
                for r in 0..n {
                    let d = self.degree(b, r, inputs);
                    seen(&mut log, r, d);
                    self.trigger(b, r, d);
                    fired(&mut log, r);
                }
            }
            Activation::First(k, thr) | Activation::Last(k, thr) => {
                let first = matches!(self.blocks[b].activation, Activation::First(..));
                let mut activated = 0;
                for i in 0..n {
                    let r = if first { i } else { n - 1 - i };
                    let d = self.degree(b, r, inputs);
                    seen(&mut log, r, d);
                    if activated < k && d > 0.0 && d >= thr {
                        self.trigger(b, r, d);
                        fired(&mut log, r);
                        activated += 1;
                    }
                }
            }
            Activation::Highest(k) | Activation::Lowest(k) => {
                let highest = matches!(self.blocks[b].activation, Activation::Highest(_));
                let mut chosen: Vec<(f64, usize)> = Vec::new();
                for r in 0..n {
                    let d = self.degree(b, r, inputs);
                    seen(&mut log, r, d);
                    if d > 0.0 {
                        chosen.push((if highest { -d } else { d }, r));
                    }
                }
                // A heap of (key, index) pops the smallest key, then index.
                chosen.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                for &(key, r) in chosen.iter().take(k) {
                    let d = if highest { -key } else { key };
                    self.trigger(b, r, d);
                    fired(&mut log, r);
                }
            }
            Activation::Proportional => {
                let mut chosen: Vec<(usize, f64)> = Vec::new();
                let mut sum = 0.0;
                for r in 0..n {
                    let d = self.degree(b, r, inputs);
                    seen(&mut log, r, d);
                    if d > 0.0 {
                        chosen.push((r, d));
                        sum += d;
                    }
                }
                for (r, d) in chosen {
                    self.trigger(b, r, d / sum);
                    fired(&mut log, r);
                }
            }
            Activation::Threshold(cmp, thr) => {
                for r in 0..n {
                    let d = self.degree(b, r, inputs);
                    seen(&mut log, r, d);
                    if cmp.test(d, thr) {
                        self.trigger(b, r, d);
                        fired(&mut log, r);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod min_max_tests {
    /// The classic Mamdani shortcut gives the aggregated output of the
    /// general fold, to the bit, at every sample of every output.
    #[test]
    fn the_min_max_shortcut_is_the_general_fold_bit_for_bit() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/");
        let mut checked = 0;
        for name in [
            "mamdani.fll",
            "mamdani.fis",
            "norms.fll",
            "defuzzifiers.fll",
        ] {
            let text = std::fs::read_to_string(format!("{dir}{name}")).unwrap();
            let mut e = crate::parse(name, &text).unwrap();
            for k in 0..60 {
                for i in 0..e.inputs.len() {
                    let v = &e.inputs[i].var;
                    let x =
                        v.minimum + (v.maximum - v.minimum) * ((k * 13 + i * 7) % 59) as f64 / 58.0;
                    e.set_input(i, x);
                }
                e.process();
                let inputs: Vec<f64> = e.inputs.iter().map(|v| v.value).collect();
                for o in &e.outputs {
                    let Some(best) = o.min_max_degrees() else {
                        continue;
                    };
                    for j in 0..101 {
                        let x = o.var.minimum + (o.var.maximum - o.var.minimum) * j as f64 / 100.0;
                        let y = o.min_max_at(&best, x, &inputs);
                        assert_eq!(
                            y.to_bits(),
                            o.aggregated(x, &inputs).to_bits(),
                            "{name} x={x}"
                        );
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 10_000, "{checked}");
    }
}

#[cfg(test)]
mod firing_tests {
    use super::Firing;

    /// The rule viewer's record is the evaluation's own: `process_explained`
    /// gives the outputs `process` gives, to the bit, and each rule's degree
    /// is its weight times its antecedent (min for `and`, max for `or`,
    /// `not` as 1 − μ).
    #[test]
    fn explained_processing_is_processing_and_says_each_rules_degree() {
        let src = "Engine: t\nInputVariable: e\n  range: -1 1\n  term: N Triangle -1 -0.5 0\n  term: P Triangle 0 0.5 1\nInputVariable: de\n  range: -1 1\n  term: N Triangle -1 -0.5 0\n  term: P Triangle 0 0.5 1\nOutputVariable: w\n  range: -1 1\n  aggregation: Maximum\n  defuzzifier: Centroid 100\n  default: 0\n  term: L Triangle -1 -0.5 0\n  term: R Triangle 0 0.5 1\nRuleBlock: b\n  conjunction: Minimum\n  disjunction: Maximum\n  implication: Minimum\n  activation: General\n  rule: if e is N and de is N then w is L\n  rule: if e is P or de is not N then w is R with 0.5\n  rule: if e is very P then w is R\n";
        let mut a = crate::fll::parse(src).unwrap();
        let mut b = a.clone();
        let (e, de) = (-0.3, -0.2);
        for eng in [&mut a, &mut b] {
            eng.set_input(0, e);
            eng.set_input(1, de);
        }
        a.process();
        let fired = b.process_explained();
        assert_eq!(a.output(0).to_bits(), b.output(0).to_bits());
        let mu_n = |x: f64| if x <= -0.5 { (x + 1.0) / 0.5 } else { -x / 0.5 };
        let want = [mu_n(e).min(mu_n(de)), 0.5 * 0.0f64.max(1.0 - mu_n(de)), 0.0];
        let got: Vec<f64> = fired[0].iter().map(|f| f.degree).collect();
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-15, "{got:?} {want:?}");
        }
        assert!(fired[0].iter().all(|f| f.triggered));
        assert_eq!(fired.len(), 1);
        assert_ne!(fired[0][0], Firing::NONE);
    }
}
