//! What both readers share: the checks on the raw text, numbers, names, and
//! the checks that make an engine runnable.

use crate::engine::{Defuzzifier, Engine, Expr, WeightedType};
use crate::term::{Kind, Shape};
use crate::Error;

/// Largest file accepted, in bytes (the scenario document's own limit).
pub const MAX_FILE_BYTES: usize = 1 << 20;
/// Most midpoints an integral defuzzifier may sample.
pub const MAX_RESOLUTION: usize = 1_000_000;

/// Numbered lines (1-based), after checking the size and that the text
/// holds no control characters. CRLF and LF end a line.
pub fn lines(text: &str) -> Result<Vec<(usize, &str)>, Error> {
    if text.len() > MAX_FILE_BYTES {
        return Err(Error::new(
            1,
            format!(
                "the file is longer than {MAX_FILE_BYTES} bytes ({} bytes): not a controller file",
                text.len()
            ),
        ));
    }
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
    let mut out = Vec::new();
    for (i, l) in text.split('\n').enumerate() {
        let l = l.strip_suffix('\r').unwrap_or(l);
        if let Some(c) = l.chars().find(|&c| (c < ' ' && c != '\t') || c == '\u{7f}') {
            return Err(Error::new(
                i + 1,
                format!(
                    "binary data (control byte 0x{:02X}): not a text file",
                    c as u32
                ),
            ));
        }
        out.push((i + 1, l));
    }
    Ok(out)
}

/// At most 60 characters of user text, for messages.
pub fn clip(s: &str) -> String {
    let mut out: String = s.chars().take(60).collect();
    if s.chars().count() > 60 {
        out.push('…');
    }
    out
}

/// A number as fuzzylite reads one (`nan`, `inf`, `-inf` included).
pub fn number(tok: &str, line: usize, what: &str) -> Result<f64, Error> {
    tok.parse::<f64>().map_err(|_| {
        Error::new(
            line,
            format!("{what}: expected a number, got \"{}\"", clip(tok)),
        )
    })
}

/// fuzzylite's `Op.as_identifier`: letters, digits and `_` only, `_` first
/// if it would start with a digit, `_` if nothing is left.
pub fn identifier(name: &str) -> String {
    let mut s: String = name
        .chars()
        .filter(|c| c.is_alphanumeric() || *c == '_')
        .collect();
    if s.is_empty() {
        s.push('_');
    }
    if s.starts_with(|c: char| c.is_numeric()) {
        s.insert(0, '_');
    }
    s
}

/// Where each part of an engine was written, for refusals found after
/// reading.
#[derive(Default, Clone, Debug)]
pub struct Lines {
    /// Each input's line.
    pub inputs: Vec<usize>,
    /// Each output's line.
    pub outputs: Vec<usize>,
    /// Each output's term lines.
    pub output_terms: Vec<Vec<usize>>,
    /// Each input's term lines.
    pub input_terms: Vec<Vec<usize>>,
    /// Each block's line.
    pub blocks: Vec<usize>,
    /// Each block's rule lines.
    pub rules: Vec<Vec<usize>>,
}

fn uses(e: &Expr, and: &mut bool, or: &mut bool) {
    match e {
        Expr::Prop { .. } => {}
        Expr::And(l, r) => {
            *and = true;
            uses(l, and, or);
            uses(r, and, or);
        }
        Expr::Or(l, r) => {
            *or = true;
            uses(l, and, or);
            uses(r, and, or);
        }
    }
}

/// Refuses what pyfuzzylite could not evaluate: operators a rule needs but
/// its block lacks, Mamdani outputs without aggregation or implication,
/// weighted outputs mixing kinds of terms, Linear terms of the wrong length.
pub fn check(engine: &Engine, at: &Lines) -> Result<(), Error> {
    if engine.outputs.is_empty() {
        return Err(Error::new(1, "the engine has no output variable"));
    }
    let n_in = engine.inputs.len();
    for (vars, lines) in [
        (
            engine.inputs.iter().map(|v| &v.var).collect::<Vec<_>>(),
            &at.input_terms,
        ),
        (
            engine.outputs.iter().map(|v| &v.var).collect::<Vec<_>>(),
            &at.output_terms,
        ),
    ] {
        for (v, tl) in vars.iter().zip(lines) {
            for (t, &ln) in v.terms.iter().zip(tl) {
                if let Shape::Linear(k) = &t.shape {
                    if k.len() != n_in && k.len() != n_in + 1 {
                        return Err(Error::new(
                            ln,
                            format!(
                                "Linear term {} has {} coefficients; the engine has {n_in} inputs, so it needs {n_in} or {} (the last one a constant)",
                                t.name,
                                k.len(),
                                n_in + 1
                            ),
                        ));
                    }
                }
            }
        }
    }
    // Which outputs' terms the rules conclude, and where.
    let mut concluded: Vec<Vec<(usize, usize)>> = vec![Vec::new(); engine.outputs.len()];
    for (b, block) in engine.blocks.iter().enumerate() {
        for (r, rule) in block.rules.iter().enumerate() {
            let ln = at.rules[b][r];
            let (mut and, mut or) = (false, false);
            uses(&rule.antecedent, &mut and, &mut or);
            if and && block.conjunction.is_none() {
                return Err(Error::new(
                    ln,
                    "the rule uses `and` but its block has no conjunction (conjunction: none)",
                ));
            }
            if or && block.disjunction.is_none() {
                return Err(Error::new(
                    ln,
                    "the rule uses `or` but its block has no disjunction (disjunction: none)",
                ));
            }
            for c in &rule.consequent {
                let out = &engine.outputs[c.output];
                if out.defuzzifier.is_integral() && block.implication.is_none() {
                    return Err(Error::new(
                        ln,
                        format!(
                            "the rule concludes {}, which has an integral defuzzifier, but its block has no implication (implication: none)",
                            out.var.name
                        ),
                    ));
                }
                concluded[c.output].push((c.term, ln));
            }
        }
    }
    for (o, out) in engine.outputs.iter().enumerate() {
        let ln = at.outputs[o];
        let terms = &concluded[o];
        match out.defuzzifier {
            Defuzzifier::Integral(..) => {
                if out.aggregation.is_none() && !terms.is_empty() {
                    return Err(Error::new(
                        ln,
                        format!(
                            "output {} has an integral defuzzifier but no aggregation (aggregation: none)",
                            out.var.name
                        ),
                    ));
                }
            }
            Defuzzifier::WeightedAverage(ty) | Defuzzifier::WeightedSum(ty) => match ty {
                WeightedType::Automatic => {
                    let kind = |t: usize| out.var.terms[t].kind();
                    if let Some(&(first, _)) = terms.first() {
                        if let Some(&(t, rl)) = terms.iter().find(|(t, _)| kind(*t) != kind(first))
                        {
                            return Err(Error::new(
                                rl,
                                format!(
                                    "output {} mixes terms a weighted defuzzifier treats differently ({} {} and {} {}); pyfuzzylite cannot infer its type",
                                    out.var.name,
                                    out.var.terms[first].class(),
                                    out.var.terms[first].name,
                                    out.var.terms[t].class(),
                                    out.var.terms[t].name
                                ),
                            ));
                        }
                    }
                }
                WeightedType::Tsukamoto => {
                    if let Some(&(t, rl)) = terms
                        .iter()
                        .find(|(t, _)| out.var.terms[*t].kind() != Kind::Tsukamoto)
                    {
                        return Err(Error::new(
                            rl,
                            format!(
                                "output {} is Tsukamoto but term {} ({}) is not monotonic",
                                out.var.name,
                                out.var.terms[t].name,
                                out.var.terms[t].class()
                            ),
                        ));
                    }
                }
                WeightedType::TakagiSugeno => {}
            },
        }
    }
    Ok(())
}
