//! Editing an engine's FLL text in place (spec §16, the page's editor of
//! general controllers): the names of a term's parameters, the checks an
//! edited value must pass, and the text with that one number replaced.
//!
//! **Why in place.** [`crate::write::fll`] writes an engine back as text that
//! reads back as the same engine, but it drops comments and rewrites every
//! number and key in fuzzylite's layout. An edit of one parameter must not
//! change anything else the user wrote, so [`set_parameter`] replaces only
//! that number's token on its term's line and then checks that the new text
//! reads back as the old engine with just that parameter changed.

use crate::engine::{Engine, Variable};
use crate::term::{Shape, Term};
use crate::write::number;

/// What a parameter is, for checking an edited value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Role {
    /// A point on the variable's axis (±∞ allowed: fuzzylite's open shoulders).
    Position,
    /// A width or standard deviation: finite and > 0.
    Width,
    /// Any finite number (slopes, coefficients, ordinates, a direction).
    Free,
}

/// The roles of a term's parameters ([`Term::parameters`] order) and
/// whether its positions must stay in ascending order.
fn roles(t: &Term) -> (Vec<Role>, bool) {
    use Role::{Free as F, Position as P, Width as W};
    match &t.shape {
        Shape::Triangle(..) => (vec![P, P, P], true),
        Shape::Trapezoid(..) | Shape::PiShape(..) => (vec![P, P, P, P], true),
        Shape::Rectangle(..) | Shape::SShape(..) | Shape::ZShape(..) | Shape::SemiEllipse(..) => {
            (vec![P, P], true)
        }
        Shape::Gaussian(..) | Shape::Cosine(..) | Shape::Spike(..) => (vec![P, W], false),
        Shape::Sigmoid(..) => (vec![P, F], false),
        Shape::GaussianProduct(..) => (vec![P, W, P, W], false),
        Shape::Bell(..) => (vec![P, W, F], false),
        Shape::SigmoidDifference(..) | Shape::SigmoidProduct(..) => (vec![P, F, F, P], false),
        Shape::Ramp(..) | Shape::Concave(..) | Shape::Arc(..) => (vec![P, P], false),
        Shape::Binary(..) => (vec![P, F], false),
        Shape::Discrete(xs, _) => (xs.iter().flat_map(|_| [P, F]).collect(), true),
        Shape::Constant(_) => (vec![F], false),
        Shape::Linear(v) => (vec![F; v.len()], false),
    }
}

/// Which of a term's parameters ([`Term::parameters`] order) are points on
/// its variable's axis (what an editor may drag along it): a Triangle's
/// vertices, a Gaussian's mean, a Discrete's x, … but not a width, slope,
/// ordinate or coefficient.
pub fn positions(t: &Term) -> Vec<bool> {
    roles(t)
        .0
        .into_iter()
        .map(|r| r == Role::Position)
        .collect()
}

/// The names of a term's parameters, in [`Term::parameters`] order:
/// fuzzylite's own (`sd` for its `standardDeviation`), a Discrete's `x1 y1
/// x2 y2 …`, a Linear's the engine's input names (`inputs`) and then
/// `constant`.
pub fn parameter_names(t: &Term, inputs: &[&str]) -> Vec<String> {
    let fixed: &[&str] = match &t.shape {
        Shape::Triangle(..) => &["a", "b", "c"],
        Shape::Trapezoid(..) => &["a", "b", "c", "d"],
        Shape::PiShape(..) => &["bottomLeft", "topLeft", "topRight", "bottomRight"],
        Shape::Rectangle(..)
        | Shape::SShape(..)
        | Shape::ZShape(..)
        | Shape::Ramp(..)
        | Shape::Arc(..)
        | Shape::SemiEllipse(..) => &["start", "end"],
        Shape::Gaussian(..) => &["mean", "sd"],
        Shape::GaussianProduct(..) => &["meanA", "sdA", "meanB", "sdB"],
        Shape::Bell(..) => &["center", "width", "slope"],
        Shape::Sigmoid(..) => &["inflection", "slope"],
        Shape::SigmoidDifference(..) | Shape::SigmoidProduct(..) => {
            &["left", "rising", "falling", "right"]
        }
        Shape::Cosine(..) | Shape::Spike(..) => &["center", "width"],
        Shape::Concave(..) => &["inflection", "end"],
        Shape::Binary(..) => &["start", "direction"],
        Shape::Constant(_) => &["value"],
        Shape::Discrete(xs, _) => {
            return (1..=xs.len())
                .flat_map(|k| [format!("x{k}"), format!("y{k}")])
                .collect()
        }
        Shape::Linear(v) => {
            return (0..v.len())
                .map(|k| match inputs.get(k) {
                    Some(n) => n.to_string(),
                    None => "constant".to_string(),
                })
                .collect()
        }
    };
    fixed.iter().map(|s| s.to_string()).collect()
}

/// The term with parameter `i` set to `v`, or why not, in words that read
/// after the parameter's name (`must be at least a = -0.8, …`): NaN is
/// refused everywhere; a width must be finite and > 0; a position may be
/// ±∞ but must keep an ordered term's points in order (a ≤ b ≤ c, a
/// Discrete's x ascending); anything else must be finite.
pub fn with_parameter(t: &Term, i: usize, v: f64, inputs: &[&str]) -> Result<Term, String> {
    let mut p = t.parameters();
    if i >= p.len() {
        return Err(format!(
            "is no parameter of {} {}, which has {}",
            t.class(),
            t.name,
            p.len()
        ));
    }
    if v.is_nan() {
        return Err("must be a number".into());
    }
    let (roles, ordered) = roles(t);
    let names = parameter_names(t, inputs);
    match roles[i] {
        Role::Width if !(v.is_finite() && v > 0.0) => {
            return Err(format!("must be a finite number > 0, got {}", number(v)))
        }
        Role::Free if !v.is_finite() => {
            return Err(format!("must be a finite number, got {}", number(v)))
        }
        Role::Position if ordered => {
            let before = (0..i).rev().find(|&k| roles[k] == Role::Position);
            let after = (i + 1..p.len()).find(|&k| roles[k] == Role::Position);
            if let Some(k) = before.filter(|&k| v < p[k]) {
                return Err(format!(
                    "must be at least {} = {}, so the term's points stay in order; got {}",
                    names[k],
                    number(p[k]),
                    number(v)
                ));
            }
            if let Some(k) = after.filter(|&k| v > p[k]) {
                return Err(format!(
                    "must be at most {} = {}, so the term's points stay in order; got {}",
                    names[k],
                    number(p[k]),
                    number(v)
                ));
            }
        }
        _ => {}
    }
    p[i] = v;
    t.with_parameters(&p)
}

/// Variable `v` of the engine, counting its inputs first, then its outputs.
pub fn variable(e: &Engine, v: usize) -> Option<&Variable> {
    let n = e.inputs.len();
    if v < n {
        Some(&e.inputs[v].var)
    } else {
        e.outputs.get(v - n).map(|o| &o.var)
    }
}

fn variable_mut(e: &mut Engine, v: usize) -> Option<&mut Variable> {
    let n = e.inputs.len();
    if v < n {
        Some(&mut e.inputs[v].var)
    } else {
        e.outputs.get_mut(v - n).map(|o| &mut o.var)
    }
}

/// The FLL text `src` with parameter `param` of term `term` of variable
/// `var` (inputs first, then outputs) set to `value`, every other byte as
/// it was (only that number's token on the term's line is rewritten, in
/// its shortest round-trip form), or one line saying why not, naming the
/// field (`term N of de: end must be …`). The result reads back as the
/// engine of `src` with that one parameter changed; the same value gives
/// `src` itself.
pub fn set_parameter(
    src: &str,
    var: usize,
    term: usize,
    param: usize,
    value: f64,
) -> Result<String, String> {
    let (engine, at) = crate::fll::parse_at(src).map_err(|e| {
        format!(
            "the controller cannot be read at line {}: {}",
            e.line, e.message
        )
    })?;
    let inputs: Vec<&str> = engine.inputs.iter().map(|v| v.var.name.as_str()).collect();
    let n_vars = engine.inputs.len() + engine.outputs.len();
    let v = variable(&engine, var)
        .ok_or_else(|| format!("variable {var}: the controller has {n_vars} variables"))?;
    let t = v.terms.get(term).ok_or_else(|| {
        format!(
            "term {term} of {}: the variable has {} terms",
            v.name,
            v.terms.len()
        )
    })?;
    let field = |p: usize| {
        parameter_names(t, &inputs)
            .get(p)
            .cloned()
            .unwrap_or_else(|| format!("parameter {}", p + 1))
    };
    let edited = with_parameter(t, param, value, &inputs)
        .map_err(|m| format!("term {} of {}: {} {m}", t.name, v.name, field(param)))?;
    if t.parameters()[param].to_bits() == value.to_bits() {
        return Ok(src.to_string());
    }
    let line = if var < engine.inputs.len() {
        at.input_terms[var][term]
    } else {
        at.output_terms[var - engine.inputs.len()][term]
    };
    let out = replace_token(src, line, 2 + param, &number(value))
        .ok_or_else(|| format!("line {line} is not the term line it was read from"))?;
    // The new text must be the old engine with just that parameter changed.
    let mut want = engine.clone();
    if let Some(w) = variable_mut(&mut want, var) {
        w.terms[term] = edited;
    }
    match crate::fll::parse(&out) {
        Ok(got) if format!("{got:?}") == format!("{want:?}") => Ok(out),
        Ok(_) => Err(format!(
            "term {} of {}: {} could not be written on line {line} without changing something else",
            t.name,
            v.name,
            field(param)
        )),
        Err(e) => Err(format!(
            "term {} of {}: {} = {} makes line {}: {}",
            t.name,
            v.name,
            field(param),
            number(value),
            e.line,
            e.message
        )),
    }
}

/// `src` with the `k`-th whitespace-separated token after the `key:` of
/// 1-based line `line` (before any `#` comment) replaced by `with`.
fn replace_token(src: &str, line: usize, k: usize, with: &str) -> Option<String> {
    // Line numbers count as `text::lines` counts them: after a BOM, by '\n'.
    let body_at = if src.starts_with('\u{FEFF}') { 3 } else { 0 };
    let mut start = body_at;
    for _ in 1..line {
        start += src[start..].find('\n')? + 1;
    }
    let end = src[start..].find('\n').map_or(src.len(), |i| start + i);
    let l = &src[start..end];
    let content = l.split('#').next().unwrap_or("");
    let colon = content.find(':')?;
    let mut at = colon + 1;
    let mut count = 0;
    let rest = &content[at..];
    let mut chars = rest.char_indices().peekable();
    while let Some(&(i, c)) = chars.peek() {
        if c.is_whitespace() {
            chars.next();
            continue;
        }
        let from = i;
        let mut to = rest.len();
        while let Some(&(j, d)) = chars.peek() {
            if d.is_whitespace() {
                to = j;
                break;
            }
            chars.next();
        }
        if count == k {
            at += from;
            let token_end = colon + 1 + to;
            let mut out = String::with_capacity(src.len() + with.len());
            out.push_str(&src[..start + at]);
            out.push_str(with);
            out.push_str(&src[start + token_end..]);
            return Some(out);
        }
        count += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    const PD: &str = include_str!("../../fuzzynav/src/scenario/mamdani-pd.fll");

    fn changed_lines(a: &str, b: &str) -> Vec<(String, String)> {
        a.split('\n')
            .zip(b.split('\n'))
            .filter(|(x, y)| x != y)
            .map(|(x, y)| (x.to_string(), y.to_string()))
            .collect()
    }

    #[test]
    fn one_number_of_one_line_changes_and_comments_stay() {
        // de (variable 1), term N (ZShape -0.6 0), its end.
        let out = set_parameter(PD, 1, 0, 1, 0.125).unwrap();
        assert_eq!(
            changed_lines(PD, &out),
            vec![(
                "  term: N ZShape -0.6 0".to_string(),
                "  term: N ZShape -0.6 0.125".to_string()
            )]
        );
        assert!(out.starts_with("# The `mamdani` preset's controller"));
        let e = crate::fll::parse(&out).unwrap();
        assert_eq!(e.inputs[1].var.terms[0].parameters(), vec![-0.6, 0.125]);
        // The output omega (variable 2): term PB's top.
        let out = set_parameter(&out, 2, 4, 1, 0.25).unwrap();
        assert_eq!(changed_lines(PD, &out).len(), 2);
        assert!(out.contains("  term: PB Triangle 0.15 0.25 0.45\n"));
        // The same value again: the same text.
        assert_eq!(set_parameter(&out, 2, 4, 1, 0.25).unwrap(), out);
    }

    #[test]
    fn a_comment_crlf_a_bom_and_a_height_are_kept() {
        let src = "\u{FEFF}Engine: x\r\nInputVariable: e\r\n  range: -1 1\r\n  term:   A   Triangle -1 0 1 0.5   # mine\r\nOutputVariable: w\r\n  range: -1 1\r\n  aggregation: Maximum\r\n  defuzzifier: Centroid 10\r\n  term: Z Triangle -1 0 1\r\nRuleBlock:\r\n  implication: Minimum\r\n  rule: if e is A then w is Z\r\n";
        let out = set_parameter(src, 0, 0, 2, 0.75).unwrap();
        assert_eq!(out, src.replace("-1 0 1 0.5", "-1 0 0.75 0.5"));
        let t = &crate::fll::parse(&out).unwrap().inputs[0].var.terms[0];
        assert_eq!((t.parameters(), t.height), (vec![-1.0, 0.0, 0.75], 0.5));
    }

    #[test]
    fn refusals_name_the_field_and_say_why() {
        let err = |v, t, p, x| set_parameter(PD, v, t, p, x).unwrap_err();
        assert_eq!(
            err(1, 0, 1, -0.7),
            "term N of de: end must be at least start = -0.6, so the term's points stay in order; got -0.7"
        );
        assert_eq!(
            err(0, 1, 0, -0.3),
            "term NS of e: a must be at most b = -0.35, so the term's points stay in order; got -0.3"
        );
        assert_eq!(
            err(2, 0, 0, f64::NAN),
            "term NB of omega: a must be a number"
        );
        assert_eq!(err(0, 9, 0, 1.0), "term 9 of e: the variable has 5 terms");
        assert_eq!(
            err(5, 0, 0, 1.0),
            "variable 5: the controller has 3 variables"
        );
        assert!(err(1, 0, 7, 1.0).starts_with("term N of de: parameter 8 is no parameter"));
        // A position may be an open shoulder; a width may not be 0.
        assert!(set_parameter(PD, 1, 0, 0, f64::NEG_INFINITY).is_ok());
        let g = PD.replace("term: Z Triangle -0.4 0 0.4", "term: Z Gaussian 0 0.2");
        assert_eq!(
            set_parameter(&g, 1, 1, 1, 0.0).unwrap_err(),
            "term Z of de: sd must be a finite number > 0, got 0"
        );
        assert!(set_parameter(&g, 1, 1, 1, 0.3)
            .unwrap()
            .contains("term: Z Gaussian 0 0.3\n"));
        let z = &crate::fll::parse(&g).unwrap().inputs[1].var.terms[1];
        assert_eq!(
            positions(z),
            [true, false],
            "a Gaussian's mean moves, its sd does not"
        );
    }

    #[test]
    fn every_parameter_of_every_fixture_term_can_be_set_in_place() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/");
        let mut checked = 0;
        for name in std::fs::read_dir(dir).unwrap() {
            let path = name.unwrap().path();
            if path.extension().and_then(|x| x.to_str()) != Some("fll") {
                continue;
            }
            let src = std::fs::read_to_string(&path).unwrap();
            let e = crate::fll::parse(&src).unwrap();
            let inputs: Vec<&str> = e.inputs.iter().map(|v| v.var.name.as_str()).collect();
            for v in 0..e.inputs.len() + e.outputs.len() {
                let var = variable(&e, v).unwrap();
                for (k, t) in var.terms.iter().enumerate() {
                    let p = t.parameters();
                    assert_eq!(
                        parameter_names(t, &inputs).len(),
                        p.len(),
                        "{path:?} {}",
                        t.name
                    );
                    for (i, &pi) in p.iter().enumerate() {
                        // The value it has (always allowed), nudged where
                        // that keeps it valid.
                        let same = set_parameter(&src, v, k, i, pi);
                        assert_eq!(same.as_deref(), Ok(src.as_str()), "{path:?} {} {i}", t.name);
                        let x = if pi.is_finite() { pi + 1e-6 } else { 0.0 };
                        if let Ok(edited) = with_parameter(t, i, x, &inputs) {
                            let out = set_parameter(&src, v, k, i, x).unwrap();
                            let back = crate::fll::parse(&out).unwrap();
                            assert_eq!(variable(&back, v).unwrap().terms[k], edited);
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(checked > 50, "{checked}");
    }
}
