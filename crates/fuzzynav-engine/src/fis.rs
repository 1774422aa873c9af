//! MATLAB's text FIS, read as fuzzylite's `FisImporter` reads it into an
//! engine: `[System]` (the and/or/implication/aggregation methods and the
//! defuzzifier of every block and output), `[InputN]`, `[OutputN]`, and
//! `[Rules]` in the indexed form `1 2, 3 (1) : 1`, where a negative index
//! is `not`, a fractional part a hedge (.01 seldom, .05 somewhat, .2 very,
//! .3 extremely, .4 very very, .99 any) and 0 leaves the variable out.
//!
//! Integral defuzzifiers sample fuzzylite's default 1000 midpoints, and
//! every block activates with `General`, as fuzzylite imports a FIS.
//! Numbers may be written as simple multiples of π (`pi`, `-pi/2`,
//! `3*pi/4`), since MATLAB users type ranges so.
//!
//! Refused, each with its line: MATLAB's custom method names, membership
//! types neither MATLAB nor fuzzylite defines, the verbose rule forms, and
//! anything `text::check` refuses.

use crate::engine::{
    Activation, Conclusion, Defuzzifier, Engine, Expr, InputVariable, Integral, OutputVariable,
    Rule, RuleBlock, VarRef, Variable, WeightedType,
};
use crate::ops::{Hedge, SNorm, TNorm};
use crate::term::Term;
use crate::text::{self, clip, identifier, Lines};
use crate::Error;
use std::f64::consts::PI;

/// A number, or a simple multiple of π: `[+-][k[*]]pi[/n]`.
pub fn number(tok: &str, line: usize, what: &str) -> Result<f64, Error> {
    if let Ok(v) = tok.parse::<f64>() {
        return Ok(v);
    }
    pi_expression(tok).ok_or_else(|| {
        Error::new(
            line,
            format!("{what}: expected a number or k*pi/n, got \"{}\"", clip(tok)),
        )
    })
}

/// `pi`, `-pi/2`, `2*pi`, `3pi/4`, `+0.5*pi/3` → the value; anything else → None.
pub fn pi_expression(tok: &str) -> Option<f64> {
    let (sign, rest) = match tok.as_bytes().first()? {
        b'-' => (-1.0, &tok[1..]),
        b'+' => (1.0, &tok[1..]),
        _ => (1.0, tok),
    };
    let at = rest.find("pi")?;
    let (k, after) = (&rest[..at], &rest[at + 2..]);
    let k = k.strip_suffix('*').unwrap_or(k);
    let plain = |s: &str| -> Option<f64> {
        if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit() || b == b'.') {
            return None;
        }
        s.parse::<f64>().ok().filter(|v| v.is_finite() && *v > 0.0)
    };
    let k = if k.is_empty() { 1.0 } else { plain(k)? };
    let n = if after.is_empty() {
        1.0
    } else {
        plain(after.strip_prefix('/')?)?
    };
    Some(sign * (k * PI / n))
}

/// Cuts a trailing comment (`%`, `#` or `//` outside quotes) and trims.
/// Public because the paper controller's reader (`fuzzynav-formats`) reads
/// the same lines.
pub fn strip_comment(s: &str) -> &str {
    let mut quote: Option<char> = None;
    let mut prev = '\0';
    for (i, c) in s.char_indices() {
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None => {
                if c == '\'' || c == '"' {
                    quote = Some(c);
                } else if c == '%' || c == '#' {
                    return s[..i].trim();
                } else if c == '/' && prev == '/' {
                    return s[..i - 1].trim();
                }
            }
        }
        prev = c;
    }
    s.trim()
}

fn vector(v: &str, line: usize, what: &str) -> Result<Vec<f64>, Error> {
    let v = v.trim();
    let inner = v
        .strip_prefix('[')
        .and_then(|r| r.strip_suffix(']'))
        .ok_or_else(|| {
            Error::new(
                line,
                format!("{what}: expected [numbers], got \"{}\"", clip(v)),
            )
        })?;
    inner
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .map(|t| number(t, line, what))
        .collect()
}

fn tnorm(v: &str, line: usize, key: &str) -> Result<Option<TNorm>, Error> {
    Ok(Some(match v {
        "" => return Ok(None),
        "min" => TNorm::Minimum,
        "prod" => TNorm::AlgebraicProduct,
        "bounded_difference" => TNorm::BoundedDifference,
        "drastic_product" => TNorm::DrasticProduct,
        "einstein_product" => TNorm::EinsteinProduct,
        "hamacher_product" => TNorm::HamacherProduct,
        "nilpotent_minimum" => TNorm::NilpotentMinimum,
        other => TNorm::from_name(other).ok_or_else(|| {
            Error::new(
                line,
                format!("{key} \"{}\" is not supported (min, prod or a fuzzylite T-norm; custom MATLAB functions are not)", clip(other)),
            )
        })?,
    }))
}

fn snorm(v: &str, line: usize, key: &str) -> Result<Option<SNorm>, Error> {
    Ok(Some(match v {
        "" => return Ok(None),
        "max" => SNorm::Maximum,
        "probor" => SNorm::AlgebraicSum,
        "sum" => SNorm::UnboundedSum,
        "bounded_sum" => SNorm::BoundedSum,
        "normalized_sum" => SNorm::NormalizedSum,
        "drastic_sum" => SNorm::DrasticSum,
        "einstein_sum" => SNorm::EinsteinSum,
        "hamacher_sum" => SNorm::HamacherSum,
        "nilpotent_maximum" => SNorm::NilpotentMaximum,
        other => SNorm::from_name(other).ok_or_else(|| {
            Error::new(
                line,
                format!("{key} \"{}\" is not supported (max, probor, sum or a fuzzylite S-norm; custom MATLAB functions are not)", clip(other)),
            )
        })?,
    }))
}

fn defuzz(v: &str, line: usize) -> Result<Option<Defuzzifier>, Error> {
    let i = |k| Some(Defuzzifier::Integral(k, 1000));
    Ok(match v {
        "" => None,
        "centroid" => i(Integral::Centroid),
        "bisector" => i(Integral::Bisector),
        "mom" => i(Integral::MeanOfMaximum),
        "som" => i(Integral::SmallestOfMaximum),
        "lom" => i(Integral::LargestOfMaximum),
        "wtaver" => Some(Defuzzifier::WeightedAverage(WeightedType::Automatic)),
        "wtsum" => Some(Defuzzifier::WeightedSum(WeightedType::Automatic)),
        other => crate::fll::defuzzifier(other, line).map_err(|_| {
            Error::new(
                line,
                format!("DefuzzMethod \"{}\" is not supported (centroid, bisector, mom, som, lom, wtaver, wtsum)", clip(other)),
            )
        })?,
    })
}

/// A MATLAB (or fuzzylite-exported) membership function as a fuzzylite term.
fn mf(name: &str, ty: &str, p: &[f64], line: usize) -> Result<Term, Error> {
    // MATLAB's parameter orders differ from fuzzylite's for these; the rest
    // match (the height, fuzzylite's extension, comes last in both).
    let mut q = p.to_vec();
    // Old MATLAB files pad every parameter list with zeros to the longest
    // one (`'gaussmf',[0.2 0.5 0 0]`); MATLAB reads only what the type takes.
    if let Some(n) = matlab_arity(ty) {
        if q.len() > n && q[n..].iter().all(|&v| v == 0.0) {
            q.truncate(n);
        }
    }
    let p = q.clone();
    let class = match ty {
        "trimf" => "Triangle",
        "trapmf" => "Trapezoid",
        "gbellmf" => {
            if p.len() >= 3 {
                q[0] = p[2];
                q[1] = p[0];
                q[2] = p[1];
            }
            "Bell"
        }
        "gaussmf" => {
            if p.len() >= 2 {
                q.swap(0, 1);
            }
            "Gaussian"
        }
        "gauss2mf" => {
            if p.len() >= 4 {
                q.swap(0, 1);
                q.swap(2, 3);
            }
            "GaussianProduct"
        }
        "sigmf" => {
            if p.len() >= 2 {
                q.swap(0, 1);
            }
            "Sigmoid"
        }
        "dsigmf" | "psigmf" => {
            if p.len() >= 4 {
                q.swap(0, 1);
            }
            if ty == "dsigmf" {
                "SigmoidDifference"
            } else {
                "SigmoidProduct"
            }
        }
        "pimf" => "PiShape",
        "smf" => "SShape",
        "zmf" => "ZShape",
        "constant" => "Constant",
        "linear" => "Linear",
        "binarymf" => "Binary",
        "concavemf" => "Concave",
        "cosinemf" => "Cosine",
        "discretemf" => "Discrete",
        "rampmf" => "Ramp",
        "rectmf" => "Rectangle",
        "spikemf" => "Spike",
        "function" => {
            return Err(Error::new(
                line,
                "membership type function (formulas) is not supported",
            ))
        }
        other => other,
    };
    Term::from_fuzzylite(&identifier(name), class, &q).map_err(|m| {
        let m = if m.starts_with("unknown term type") {
            format!("membership type \"{}\" is not supported", clip(ty))
        } else {
            m
        };
        Error::new(line, format!("MF {name}: {m}"))
    })
}

/// How many parameters a MATLAB membership type takes.
fn matlab_arity(ty: &str) -> Option<usize> {
    Some(match ty {
        "trimf" | "gbellmf" => 3,
        "trapmf" | "gauss2mf" | "dsigmf" | "psigmf" | "pimf" => 4,
        "gaussmf" | "sigmf" | "smf" | "zmf" => 2,
        "constant" => 1,
        _ => return None,
    })
}

#[derive(PartialEq, Clone, Copy)]
enum Section {
    None,
    System,
    Input,
    Output,
    Rules,
}

/// A variable section being read.
struct Var {
    line: usize,
    var: Variable,
    term_lines: Vec<usize>,
    default: f64,
    lock_previous: bool,
}

fn switch(v: &str, line: usize, key: &str) -> Result<bool, Error> {
    match v.parse::<f64>().ok() {
        Some(x) if is_eq(x, 0.0) => Ok(false),
        Some(x) if is_eq(x, 1.0) => Ok(true),
        _ => Err(Error::new(
            line,
            format!("{key}: expected 0 or 1, got \"{}\"", clip(v)),
        )),
    }
}

/// fuzzylite's equality of codes (within 1e-6).
fn is_eq(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-6
}

/// A rule code as (hedges, term index or None for `any`).
fn proposition(
    code: f64,
    var: &Variable,
    line: usize,
) -> Result<(Vec<Hedge>, Option<usize>), Error> {
    let int_part = code.abs().floor() as i64 - 1;
    let frac = code.abs() % 1.0;
    if int_part >= var.terms.len() as i64 {
        return Err(Error::new(
            line,
            format!(
                "rule code {code} refers past the {} terms of {}",
                var.terms.len(),
                var.name
            ),
        ));
    }
    let mut hedges = Vec::new();
    if code < 0.0 {
        hedges.push(Hedge::Not);
    }
    if is_eq(frac, 0.01) {
        hedges.push(Hedge::Seldom);
    } else if is_eq(frac, 0.05) {
        hedges.push(Hedge::Somewhat);
    } else if is_eq(frac, 0.2) {
        hedges.push(Hedge::Very);
    } else if is_eq(frac, 0.3) {
        hedges.push(Hedge::Extremely);
    } else if is_eq(frac, 0.4) {
        hedges.push(Hedge::Very);
        hedges.push(Hedge::Very);
    } else if is_eq(frac, 0.99) {
        hedges.push(Hedge::Any);
    } else if !is_eq(frac, 0.0) {
        return Err(Error::new(
            line,
            format!("rule code {code}: no hedge has the code {frac:.3} (.01 seldom, .05 somewhat, .2 very, .3 extremely, .4 very very, .99 any)"),
        ));
    }
    let is_any = hedges.last() == Some(&Hedge::Any);
    if int_part < 0 {
        if !is_any {
            return Err(Error::new(
                line,
                format!("rule code {code} names no term of {}", var.name),
            ));
        }
        return Ok((hedges, None));
    }
    if is_any {
        return Err(Error::new(
            line,
            format!("rule code {code}: `any` (.99) takes no term, write 0.99"),
        ));
    }
    Ok((hedges, Some(int_part as usize)))
}

/// Reads a FIS file into a runnable engine.
pub fn parse(src: &str) -> Result<Engine, Error> {
    let lines = text::lines(src)?;
    let mut section = Section::None;
    let mut name = String::new();
    let (mut and, mut or, mut imp, mut agg) = (None, None, None, None);
    let mut defuzzifier: Option<Defuzzifier> = None;
    let mut system_line = 1;
    let mut inputs: Vec<(usize, Var)> = Vec::new();
    let mut outputs: Vec<(usize, Var)> = Vec::new();
    let mut rule_lines: Vec<(usize, String)> = Vec::new();
    let mut rules_line = 1;
    for (ln, raw) in lines {
        let l = strip_comment(raw);
        if l.is_empty() {
            continue;
        }
        if l.starts_with('[') {
            let header = l.trim_end_matches(']');
            if l == "[System]" {
                section = Section::System;
                system_line = ln;
            } else if l == "[Rules]" {
                section = Section::Rules;
                rules_line = ln;
            } else if let Some(k) = header.strip_prefix("[Input") {
                let k = k
                    .parse::<usize>()
                    .map_err(|_| Error::new(ln, format!("unknown section {}", clip(l))))?;
                inputs.push((k, new_var(ln)));
                section = Section::Input;
            } else if let Some(k) = header.strip_prefix("[Output") {
                let k = k
                    .parse::<usize>()
                    .map_err(|_| Error::new(ln, format!("unknown section {}", clip(l))))?;
                outputs.push((k, new_var(ln)));
                section = Section::Output;
            } else {
                return Err(Error::new(ln, format!("unknown section {}", clip(l))));
            }
            continue;
        }
        if section == Section::Rules {
            rule_lines.push((ln, l.to_string()));
            continue;
        }
        let clean = l.replace(['\'', '"'], "");
        let Some((key, value)) = clean.split_once('=') else {
            return Err(Error::new(
                ln,
                format!("expected `Key=value`, got \"{}\"", clip(l)),
            ));
        };
        let (key, value) = (key.trim(), value.trim());
        match section {
            Section::None => {
                return Err(Error::new(
                    ln,
                    format!(
                        "\"{}\" is outside any section ([System], [Input1], …)",
                        clip(l)
                    ),
                ))
            }
            Section::System => match key {
                "Name" => name = value.to_string(),
                "Type"
                | "Version"
                | "NumInputs"
                | "NumOutputs"
                | "NumRules"
                | "DisableStructuralChecks" => {}
                "AndMethod" => and = tnorm(value, ln, key)?,
                "OrMethod" => or = snorm(value, ln, key)?,
                "ImpMethod" => imp = tnorm(value, ln, key)?,
                "AggMethod" => agg = snorm(value, ln, key)?,
                "DefuzzMethod" => defuzzifier = defuzz(value, ln)?,
                _ => {
                    return Err(Error::new(
                        ln,
                        format!("`{}` is not a key of [System]", clip(key)),
                    ))
                }
            },
            Section::Input | Section::Output => {
                let v = if section == Section::Input {
                    &mut inputs.last_mut().expect("in an input section").1
                } else {
                    &mut outputs.last_mut().expect("in an output section").1
                };
                if key.starts_with("MF") {
                    let bad = || {
                        Error::new(
                            ln,
                            format!(
                                "expected MFk='name':'type',[parameters], got \"{}\"",
                                clip(l)
                            ),
                        )
                    };
                    let (tname, rest) = value.split_once(':').ok_or_else(bad)?;
                    let (ty, params) = rest.split_once(',').ok_or_else(bad)?;
                    let params = vector(params, ln, "parameters")?;
                    v.var.terms.push(mf(tname.trim(), ty.trim(), &params, ln)?);
                    v.term_lines.push(ln);
                    continue;
                }
                match key {
                    "Name" => v.var.name = identifier(value),
                    "Range" => {
                        let r = vector(value, ln, "Range")?;
                        let [lo, hi] = r.as_slice() else {
                            return Err(Error::new(
                                ln,
                                format!("Range: expected [min max], got \"{}\"", clip(value)),
                            ));
                        };
                        v.var.minimum = *lo;
                        v.var.maximum = *hi;
                    }
                    "NumMFs" => {}
                    "Enabled" => v.var.enabled = switch(value, ln, key)?,
                    "LockRange" => v.var.lock_range = switch(value, ln, key)?,
                    "Default" if section == Section::Output => v.default = number(value, ln, key)?,
                    "LockPrevious" | "LockValid" if section == Section::Output => {
                        v.lock_previous = switch(value, ln, key)?
                    }
                    _ => {
                        return Err(Error::new(
                            ln,
                            format!("`{}` is not a key of a variable section", clip(key)),
                        ))
                    }
                }
            }
            Section::Rules => unreachable!("rules are read above"),
        }
    }
    inputs.sort_by_key(|(k, _)| *k);
    outputs.sort_by_key(|(k, _)| *k);
    for (what, list) in [("Input", &inputs), ("Output", &outputs)] {
        for (i, (k, v)) in list.iter().enumerate() {
            if *k != i + 1 {
                return Err(Error::new(
                    v.line,
                    format!("[{what}{k}] is out of sequence: sections are numbered 1, 2, … without gaps"),
                ));
            }
        }
    }
    let Some(defuzzifier) = defuzzifier else {
        return Err(Error::new(system_line, "[System] has no DefuzzMethod"));
    };
    let mut at = Lines::default();
    let mut engine = Engine {
        name,
        inputs: Vec::new(),
        outputs: Vec::new(),
        blocks: Vec::new(),
    };
    for (_, v) in inputs {
        at.inputs.push(v.line);
        at.input_terms.push(v.term_lines);
        engine.inputs.push(InputVariable {
            var: v.var,
            value: f64::NAN,
        });
    }
    for (_, v) in outputs {
        at.outputs.push(v.line);
        at.output_terms.push(v.term_lines);
        // MATLAB ignores AggMethod in a Sugeno system (each rule's weight
        // counts once); fuzzylite's importer would instead combine the
        // degrees of a term concluded twice by AggMethod.
        let aggregation = if defuzzifier.is_integral() { agg } else { None };
        engine.outputs.push(OutputVariable::new(
            v.var,
            defuzzifier,
            aggregation,
            v.default,
            v.lock_previous,
        ));
    }
    let mut block = RuleBlock {
        name: String::new(),
        enabled: true,
        conjunction: and,
        disjunction: or,
        implication: imp,
        activation: Activation::General,
        rules: Vec::new(),
    };
    let mut lines = Vec::new();
    for (ln, l) in rule_lines {
        block.rules.push(rule(&l, ln, &engine)?);
        lines.push(ln);
    }
    let _ = rules_line;
    engine.blocks.push(block);
    at.blocks.push(rules_line);
    at.rules.push(lines);
    text::check(&engine, &at)?;
    Ok(engine)
}

fn new_var(line: usize) -> Var {
    Var {
        line,
        var: Variable {
            name: String::new(),
            enabled: true,
            minimum: f64::NEG_INFINITY,
            maximum: f64::INFINITY,
            lock_range: false,
            terms: Vec::new(),
        },
        term_lines: Vec::new(),
        default: f64::NAN,
        lock_previous: false,
    }
}

/// `1 2, 3 (1) : 1`.
fn rule(l: &str, ln: usize, engine: &Engine) -> Result<Rule, Error> {
    let bad = || {
        Error::new(
            ln,
            format!(
                "expected a rule `inputs, outputs (weight) : 1|2` (the indexed form; verbose rules are not read), got \"{}\"",
                clip(l)
            ),
        )
    };
    let (ins, rest) = l.split_once(',').ok_or_else(bad)?;
    let (outs, connector) = rest.split_once(':').ok_or_else(bad)?;
    let open = outs.find('(').ok_or_else(bad)?;
    let close = outs.rfind(')').ok_or_else(bad)?;
    if close < open || !outs[close + 1..].trim().is_empty() {
        return Err(bad());
    }
    let mut weight = number(outs[open + 1..close].trim(), ln, "rule weight")?;
    // fuzzylite's importer reads a weight within 1e-6 of 1 as 1.
    if is_eq(weight, 1.0) {
        weight = 1.0;
    }
    let codes = |s: &str| -> Result<Vec<f64>, Error> {
        s.split_whitespace()
            .map(|t| number(t, ln, "rule index"))
            .collect()
    };
    let ins = codes(ins)?;
    let outs = codes(&outs[..open])?;
    if ins.len() != engine.inputs.len() {
        return Err(Error::new(
            ln,
            format!(
                "the rule has {} input indices, the system {} inputs",
                ins.len(),
                engine.inputs.len()
            ),
        ));
    }
    if outs.len() != engine.outputs.len() {
        return Err(Error::new(
            ln,
            format!(
                "the rule has {} output indices, the system {} outputs",
                outs.len(),
                engine.outputs.len()
            ),
        ));
    }
    let or = match connector.trim() {
        "1" => false,
        "2" => true,
        other => {
            return Err(Error::new(
                ln,
                format!(
                    "rule connective \"{}\": expected 1 (and) or 2 (or)",
                    clip(other)
                ),
            ))
        }
    };
    let mut antecedent: Option<Expr> = None;
    for (i, &code) in ins.iter().enumerate() {
        if is_eq(code, 0.0) {
            continue;
        }
        let (hedges, term) = proposition(code, &engine.inputs[i].var, ln)?;
        let p = Expr::Prop {
            var: VarRef::Input(i),
            hedges,
            term,
        };
        antecedent = Some(match antecedent {
            None => p,
            Some(l) if or => Expr::Or(Box::new(l), Box::new(p)),
            Some(l) => Expr::And(Box::new(l), Box::new(p)),
        });
    }
    let antecedent = antecedent
        .ok_or_else(|| Error::new(ln, "the rule has no antecedent (every input index is 0)"))?;
    let mut consequent = Vec::new();
    for (o, &code) in outs.iter().enumerate() {
        if is_eq(code, 0.0) {
            continue;
        }
        let (hedges, term) = proposition(code, &engine.outputs[o].var, ln)?;
        let Some(term) = term else {
            return Err(Error::new(ln, "a consequent needs a term, not `any`"));
        };
        consequent.push(Conclusion {
            output: o,
            hedges,
            term,
        });
    }
    if consequent.is_empty() {
        return Err(Error::new(
            ln,
            "the rule has no consequent (every output index is 0)",
        ));
    }
    Ok(Rule {
        antecedent,
        consequent,
        weight,
        text: l.to_string(),
    })
}
