//! An engine written back as fuzzylite's FLL, so that what the engine runs
//! can be stored in a scenario, exported, edited and tuned (spec §16).
//!
//! Reading the text back with [`crate::fll::parse`] gives the same engine:
//! every number is written in its shortest round-trip form (`nan`, `inf`,
//! `-inf` as fuzzylite spells them), and rules are written from their
//! structure, with parentheses around every nested `and`/`or`, so a rule
//! read from a FIS file becomes the same rule in FLL's words.

use crate::engine::{
    Activation, Comparator, Conclusion, Defuzzifier, Engine, Expr, Integral, Rule, RuleBlock,
    VarRef, Variable, WeightedType,
};
use crate::ops::{Hedge, SNorm, TNorm};
use crate::term::{Shape, Term};
use std::fmt::Write;

/// A number as FLL reads it back exactly: the shortest form that round
/// trips (Rust's `Debug`, exponent outside 1e-5..1e16), without a trailing
/// `.0`.
pub fn number(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.into();
    }
    let s = format!("{x:?}");
    match s.strip_suffix(".0") {
        Some(t) => t.to_string(),
        None => s,
    }
}

impl Term {
    /// The parameters in fuzzylite's order, without the height: what
    /// [`Term::from_fuzzylite`] reads (Discrete's as x y pairs).
    pub fn parameters(&self) -> Vec<f64> {
        match &self.shape {
            Shape::Triangle(a, b, c) | Shape::Bell(a, b, c) => vec![*a, *b, *c],
            Shape::Trapezoid(a, b, c, d)
            | Shape::GaussianProduct(a, b, c, d)
            | Shape::PiShape(a, b, c, d)
            | Shape::SigmoidDifference(a, b, c, d)
            | Shape::SigmoidProduct(a, b, c, d) => vec![*a, *b, *c, *d],
            Shape::Rectangle(a, b)
            | Shape::Gaussian(a, b)
            | Shape::SShape(a, b)
            | Shape::ZShape(a, b)
            | Shape::Sigmoid(a, b)
            | Shape::Ramp(a, b)
            | Shape::Cosine(a, b)
            | Shape::Concave(a, b)
            | Shape::Spike(a, b)
            | Shape::Binary(a, b)
            | Shape::Arc(a, b)
            | Shape::SemiEllipse(a, b) => vec![*a, *b],
            Shape::Discrete(xs, ys) => xs.iter().zip(ys).flat_map(|(x, y)| [*x, *y]).collect(),
            Shape::Constant(c) => vec![*c],
            Shape::Linear(v) => v.clone(),
        }
    }

    /// The same term with other parameters (as [`Term::parameters`] lists
    /// them), keeping its name, class and height, or why they do not fit.
    pub fn with_parameters(&self, p: &[f64]) -> Result<Term, String> {
        let mut t = Term::from_fuzzylite(&self.name, self.class(), p)?;
        if !matches!(self.shape, Shape::Constant(_)) {
            t.height = self.height;
        }
        Ok(t)
    }
}

fn tnorm(t: Option<TNorm>) -> &'static str {
    t.map_or("none", TNorm::name)
}

fn snorm(s: Option<SNorm>) -> &'static str {
    s.map_or("none", SNorm::name)
}

fn hedge(h: Hedge) -> &'static str {
    match h {
        Hedge::Any => "any",
        Hedge::Extremely => "extremely",
        Hedge::Not => "not",
        Hedge::Seldom => "seldom",
        Hedge::Somewhat => "somewhat",
        Hedge::Very => "very",
    }
}

fn defuzzifier(d: Defuzzifier) -> String {
    let ty = |t: WeightedType| match t {
        WeightedType::Automatic => "Automatic",
        WeightedType::TakagiSugeno => "TakagiSugeno",
        WeightedType::Tsukamoto => "Tsukamoto",
    };
    match d {
        Defuzzifier::Integral(k, r) => {
            let name = match k {
                Integral::Centroid => "Centroid",
                Integral::Bisector => "Bisector",
                Integral::MeanOfMaximum => "MeanOfMaximum",
                Integral::SmallestOfMaximum => "SmallestOfMaximum",
                Integral::LargestOfMaximum => "LargestOfMaximum",
            };
            format!("{name} {r}")
        }
        Defuzzifier::WeightedAverage(t) => format!("WeightedAverage {}", ty(t)),
        Defuzzifier::WeightedSum(t) => format!("WeightedSum {}", ty(t)),
    }
}

fn activation(a: Activation) -> String {
    let cmp = |c: Comparator| match c {
        Comparator::Lt => "<",
        Comparator::Le => "<=",
        Comparator::Eq => "==",
        Comparator::Ne => "!=",
        Comparator::Ge => ">=",
        Comparator::Gt => ">",
    };
    match a {
        Activation::General => "General".into(),
        Activation::Proportional => "Proportional".into(),
        Activation::First(k, t) => format!("First {k} {}", number(t)),
        Activation::Last(k, t) => format!("Last {k} {}", number(t)),
        Activation::Highest(k) => format!("Highest {k}"),
        Activation::Lowest(k) => format!("Lowest {k}"),
        Activation::Threshold(c, t) => format!("Threshold {} {}", cmp(c), number(t)),
    }
}

fn term_line(out: &mut String, t: &Term) {
    let _ = write!(out, "  term: {} {}", t.name, t.class());
    for p in t.parameters() {
        let _ = write!(out, " {}", number(p));
    }
    if t.height != 1.0 && !matches!(t.shape, Shape::Constant(_)) {
        let _ = write!(out, " {}", number(t.height));
    }
    out.push('\n');
}

fn variable_lines(out: &mut String, v: &Variable) {
    let _ = writeln!(out, "  enabled: {}", v.enabled);
    let _ = writeln!(out, "  range: {} {}", number(v.minimum), number(v.maximum));
    let _ = writeln!(out, "  lock-range: {}", v.lock_range);
}

/// The name of the variable a proposition reads.
fn var_name(e: &Engine, r: VarRef) -> &str {
    match r {
        VarRef::Input(i) => &e.inputs[i].var.name,
        VarRef::Output(o) => &e.outputs[o].var.name,
    }
}

fn expr(e: &Engine, x: &Expr, out: &mut String) {
    match x {
        Expr::Prop { var, hedges, term } => {
            let _ = write!(out, "{} is", var_name(e, *var));
            for h in hedges {
                let _ = write!(out, " {}", hedge(*h));
            }
            if let Some(t) = term {
                let terms = match var {
                    VarRef::Input(i) => &e.inputs[*i].var.terms,
                    VarRef::Output(o) => &e.outputs[*o].var.terms,
                };
                let _ = write!(out, " {}", terms[*t].name);
            }
        }
        Expr::And(a, b) | Expr::Or(a, b) => {
            let op = if matches!(x, Expr::And(..)) {
                "and"
            } else {
                "or"
            };
            for (i, side) in [a, b].into_iter().enumerate() {
                if i == 1 {
                    let _ = write!(out, " {op} ");
                }
                let nested = !matches!(**side, Expr::Prop { .. });
                if nested {
                    out.push('(');
                }
                expr(e, side, out);
                if nested {
                    out.push(')');
                }
            }
        }
    }
}

/// A rule in FLL's words, from its structure.
pub fn rule_text(e: &Engine, r: &Rule) -> String {
    let mut out = String::from("if ");
    expr(e, &r.antecedent, &mut out);
    out.push_str(" then ");
    for (
        i,
        Conclusion {
            output,
            hedges,
            term,
        },
    ) in r.consequent.iter().enumerate()
    {
        if i > 0 {
            out.push_str(" and ");
        }
        let o = &e.outputs[*output].var;
        let _ = write!(out, "{} is", o.name);
        for h in hedges {
            let _ = write!(out, " {}", hedge(*h));
        }
        let _ = write!(out, " {}", o.terms[*term].name);
    }
    if r.weight != 1.0 {
        let _ = write!(out, " with {}", number(r.weight));
    }
    out
}

/// Why the engine cannot be written as FLL without changing its meaning:
/// FLL's rules find variables and terms by name, so names must be unique
/// (a FIS file may repeat them; its rules use indices).
fn check_names(e: &Engine) -> Result<(), String> {
    let vars: Vec<&Variable> = e
        .inputs
        .iter()
        .map(|v| &v.var)
        .chain(e.outputs.iter().map(|v| &v.var))
        .collect();
    for (i, v) in vars.iter().enumerate() {
        if vars[..i].iter().any(|w| w.name == v.name) {
            return Err(format!(
                "two variables are named {}: FLL's rules name variables, so names must be unique",
                v.name
            ));
        }
        for (j, t) in v.terms.iter().enumerate() {
            if v.terms[..j].iter().any(|u| u.name == t.name) {
                return Err(format!(
                    "variable {} has two terms named {}: FLL's rules name terms, so names must be unique",
                    v.name, t.name
                ));
            }
        }
    }
    Ok(())
}

fn block_lines(out: &mut String, e: &Engine, b: &RuleBlock) {
    let _ = writeln!(out, "{}", format!("RuleBlock: {}", b.name).trim_end());
    let _ = writeln!(out, "  enabled: {}", b.enabled);
    let _ = writeln!(out, "  conjunction: {}", tnorm(b.conjunction));
    let _ = writeln!(out, "  disjunction: {}", snorm(b.disjunction));
    let _ = writeln!(out, "  implication: {}", tnorm(b.implication));
    let _ = writeln!(out, "  activation: {}", activation(b.activation));
    for r in &b.rules {
        let _ = writeln!(out, "  rule: {}", rule_text(e, r));
    }
}

/// The engine as FLL text, in fuzzylite's layout (two-space indents, every
/// key written), or why it cannot be written without changing its meaning.
pub fn fll(e: &Engine) -> Result<String, String> {
    check_names(e)?;
    let mut out = String::new();
    let _ = writeln!(out, "{}", format!("Engine: {}", e.name).trim_end());
    for v in &e.inputs {
        let _ = writeln!(out, "InputVariable: {}", v.var.name);
        variable_lines(&mut out, &v.var);
        for t in &v.var.terms {
            term_line(&mut out, t);
        }
    }
    for o in &e.outputs {
        let _ = writeln!(out, "OutputVariable: {}", o.var.name);
        variable_lines(&mut out, &o.var);
        let _ = writeln!(out, "  aggregation: {}", snorm(o.aggregation));
        let _ = writeln!(out, "  defuzzifier: {}", defuzzifier(o.defuzzifier));
        let _ = writeln!(out, "  default: {}", number(o.default));
        let _ = writeln!(out, "  lock-previous: {}", o.lock_previous);
        for t in &o.var.terms {
            term_line(&mut out, t);
        }
    }
    for b in &e.blocks {
        block_lines(&mut out, e, b);
    }
    Ok(out)
}
