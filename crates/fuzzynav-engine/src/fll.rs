//! fuzzylite's FLL, the whole language as pyfuzzylite 8.0.6's `FllImporter`
//! reads it: `Engine:`, `InputVariable:`, `OutputVariable:` and
//! `RuleBlock:` blocks of `key: value` lines, `#` comments.
//!
//! Two differences, both for files pyfuzzylite cannot run: a rule block
//! without `activation:` gets `General` (what fuzzylite's C++ library does;
//! pyfuzzylite stops), and rules may name variables defined further down.
//! Refused, each with its line: `Function` terms, unknown keys, names and
//! numbers, and the engines pyfuzzylite fails on when evaluating them
//! (see `text::check`).

use crate::engine::{
    Activation, Comparator, Defuzzifier, Engine, InputVariable, Integral, OutputVariable,
    RuleBlock, Variable, WeightedType,
};
use crate::ops::{SNorm, TNorm};
use crate::term::Term;
use crate::text::{self, clip, identifier, number, Lines};
use crate::Error;

#[derive(PartialEq, Clone, Copy)]
enum Section {
    None,
    Engine,
    Input,
    Output,
    Block,
}

/// An output's settings before its defuzzifier is known to exist.
struct OutDraft {
    var: Variable,
    default: f64,
    lock_previous: bool,
    aggregation: Option<SNorm>,
    defuzzifier: Option<Defuzzifier>,
}

fn boolean(v: &str, line: usize, key: &str) -> Result<bool, Error> {
    match v {
        "true" => Ok(true),
        "false" => Ok(false),
        _ => Err(Error::new(
            line,
            format!("{key}: expected true or false, got \"{}\"", clip(v)),
        )),
    }
}

fn tnorm(v: &str, line: usize, key: &str) -> Result<Option<TNorm>, Error> {
    if v.is_empty() || v == "none" {
        return Ok(None);
    }
    TNorm::from_name(v).map(Some).ok_or_else(|| {
        let known: Vec<&str> = TNorm::ALL.iter().map(|(n, _)| *n).collect();
        Error::new(
            line,
            format!(
                "{key}: unknown T-norm \"{}\" (known: {}, none)",
                clip(v),
                known.join(", ")
            ),
        )
    })
}

fn snorm(v: &str, line: usize, key: &str) -> Result<Option<SNorm>, Error> {
    if v.is_empty() || v == "none" {
        return Ok(None);
    }
    SNorm::from_name(v).map(Some).ok_or_else(|| {
        let known: Vec<&str> = SNorm::ALL.iter().map(|(n, _)| *n).collect();
        Error::new(
            line,
            format!(
                "{key}: unknown S-norm \"{}\" (known: {}, none)",
                clip(v),
                known.join(", ")
            ),
        )
    })
}

fn whole(tok: &str, line: usize, what: &str) -> Result<usize, Error> {
    tok.parse::<usize>().map_err(|_| {
        Error::new(
            line,
            format!("{what}: expected a whole number, got \"{}\"", clip(tok)),
        )
    })
}

/// `Centroid 200`, `WeightedAverage TakagiSugeno`, `none`.
pub(crate) fn defuzzifier(v: &str, line: usize) -> Result<Option<Defuzzifier>, Error> {
    if v.is_empty() || v == "none" {
        return Ok(None);
    }
    let mut it = v.splitn(2, char::is_whitespace);
    let name = it.next().unwrap_or("");
    let params = it.next().unwrap_or("").trim();
    let integral = match name {
        "Centroid" => Some(Integral::Centroid),
        "Bisector" => Some(Integral::Bisector),
        "MeanOfMaximum" => Some(Integral::MeanOfMaximum),
        "SmallestOfMaximum" => Some(Integral::SmallestOfMaximum),
        "LargestOfMaximum" => Some(Integral::LargestOfMaximum),
        _ => None,
    };
    if let Some(kind) = integral {
        let mut resolution = if params.is_empty() {
            1000
        } else {
            whole(params, line, "defuzzifier resolution")?
        };
        // pyfuzzylite reads a resolution of 0 as its default.
        if resolution == 0 {
            resolution = 1000;
        }
        if resolution > text::MAX_RESOLUTION {
            return Err(Error::new(
                line,
                format!(
                    "defuzzifier resolution {resolution} is more than the {} accepted",
                    text::MAX_RESOLUTION
                ),
            ));
        }
        return Ok(Some(Defuzzifier::Integral(kind, resolution)));
    }
    let ty = match params {
        "" | "Automatic" => WeightedType::Automatic,
        "TakagiSugeno" => WeightedType::TakagiSugeno,
        "Tsukamoto" => WeightedType::Tsukamoto,
        other => {
            return Err(Error::new(
                line,
                format!(
                    "defuzzifier type \"{}\" is unknown (Automatic, TakagiSugeno or Tsukamoto)",
                    clip(other)
                ),
            ))
        }
    };
    match name {
        "WeightedAverage" => Ok(Some(Defuzzifier::WeightedAverage(ty))),
        "WeightedSum" => Ok(Some(Defuzzifier::WeightedSum(ty))),
        _ => Err(Error::new(
            line,
            format!(
                "unknown defuzzifier \"{}\" (Centroid, Bisector, MeanOfMaximum, SmallestOfMaximum, LargestOfMaximum, WeightedAverage, WeightedSum)",
                clip(name)
            ),
        )),
    }
}

fn activation(v: &str, line: usize) -> Result<Option<Activation>, Error> {
    if v.is_empty() || v == "none" {
        return Ok(None);
    }
    let mut it = v.splitn(2, char::is_whitespace);
    let name = it.next().unwrap_or("");
    let params: Vec<&str> = it.next().unwrap_or("").split_whitespace().collect();
    let bad = |what: &str| {
        Error::new(
            line,
            format!(
                "activation {name}: expected {what}, got \"{}\"",
                clip(&params.join(" "))
            ),
        )
    };
    Ok(Some(match name {
        "General" | "Proportional" if !params.is_empty() => {
            return Err(bad("no parameters"));
        }
        "General" => Activation::General,
        "Proportional" => Activation::Proportional,
        "First" | "Last" => {
            let (k, t) = match params.as_slice() {
                [] => (1, 0.0),
                [k, t] => (
                    whole(k, line, "number of rules")?,
                    number(t, line, "activation threshold")?,
                ),
                _ => return Err(bad("a number of rules and a threshold")),
            };
            if name == "First" {
                Activation::First(k, t)
            } else {
                Activation::Last(k, t)
            }
        }
        "Highest" | "Lowest" => {
            let k = match params.as_slice() {
                [] => 1,
                [k] => whole(k, line, "number of rules")?,
                _ => return Err(bad("a number of rules")),
            };
            if name == "Highest" {
                Activation::Highest(k)
            } else {
                Activation::Lowest(k)
            }
        }
        "Threshold" => match params.as_slice() {
            [] => Activation::Threshold(Comparator::Gt, 0.0),
            [c, t] => Activation::Threshold(
                Comparator::from_symbol(c)
                    .ok_or_else(|| bad("a comparator (<, <=, ==, !=, >=, >) and a threshold"))?,
                number(t, line, "activation threshold")?,
            ),
            _ => return Err(bad("a comparator (<, <=, ==, !=, >=, >) and a threshold")),
        },
        _ => {
            return Err(Error::new(
                line,
                format!(
                    "unknown activation \"{}\" (General, First, Last, Threshold, Highest, Lowest, Proportional)",
                    clip(name)
                ),
            ))
        }
    }))
}

fn term(v: &str, line: usize) -> Result<Term, Error> {
    let mut it = v.split_whitespace();
    let (Some(name), Some(class)) = (it.next(), it.next()) else {
        return Err(Error::new(
            line,
            format!("expected `term: NAME TYPE parameters`, got \"{}\"", clip(v)),
        ));
    };
    if class == "Function" {
        return Err(Error::new(
            line,
            format!("term {name}: the term type Function (formulas) is not supported"),
        ));
    }
    let params = it
        .map(|t| number(t, line, "term parameter"))
        .collect::<Result<Vec<f64>, Error>>()?;
    Term::from_fuzzylite(&identifier(name), class, &params)
        .map_err(|m| Error::new(line, format!("term {name}: {m}")))
}

/// Reads an FLL file into a runnable engine.
pub fn parse(src: &str) -> Result<Engine, Error> {
    parse_at(src).map(|(e, _)| e)
}

/// [`parse`], also saying where each part was written (for editing the
/// text in place, `crate::edit`).
pub(crate) fn parse_at(src: &str) -> Result<(Engine, Lines), Error> {
    let lines = text::lines(src)?;
    let mut engine = Engine {
        name: String::new(),
        inputs: Vec::new(),
        outputs: Vec::new(),
        blocks: Vec::new(),
    };
    let mut at = Lines::default();
    let mut outs: Vec<OutDraft> = Vec::new();
    // Rule texts, resolved once every variable is known.
    let mut rule_texts: Vec<Vec<(usize, String)>> = Vec::new();
    let mut activations: Vec<Option<Activation>> = Vec::new();
    let mut section = Section::None;
    let mut seen_engine = false;
    let new_var = |name: &str| Variable {
        name: identifier(name),
        enabled: true,
        minimum: f64::NEG_INFINITY,
        maximum: f64::INFINITY,
        lock_range: false,
        terms: Vec::new(),
    };
    for (ln, raw) in lines {
        let l = raw.split('#').next().unwrap_or("").trim();
        if l.is_empty() {
            continue;
        }
        let Some((key, value)) = l.split_once(':') else {
            return Err(Error::new(
                ln,
                format!("expected `key: value`, got \"{}\"", clip(l)),
            ));
        };
        let (key, value) = (key.trim(), value.trim());
        match key {
            "Engine" => {
                if seen_engine {
                    return Err(Error::new(ln, "a second `Engine:`: one engine per file"));
                }
                seen_engine = true;
                engine.name = value.to_string();
                section = Section::Engine;
                continue;
            }
            "InputVariable" => {
                engine.inputs.push(InputVariable {
                    var: new_var(value),
                    value: f64::NAN,
                });
                at.inputs.push(ln);
                at.input_terms.push(Vec::new());
                section = Section::Input;
                continue;
            }
            "OutputVariable" => {
                outs.push(OutDraft {
                    var: new_var(value),
                    default: f64::NAN,
                    lock_previous: false,
                    aggregation: None,
                    defuzzifier: None,
                });
                at.outputs.push(ln);
                at.output_terms.push(Vec::new());
                section = Section::Output;
                continue;
            }
            "RuleBlock" => {
                engine.blocks.push(RuleBlock {
                    name: value.to_string(),
                    enabled: true,
                    conjunction: None,
                    disjunction: None,
                    implication: None,
                    activation: Activation::General,
                    rules: Vec::new(),
                });
                rule_texts.push(Vec::new());
                activations.push(None);
                at.blocks.push(ln);
                section = Section::Block;
                continue;
            }
            _ => {}
        }
        if key == "description" && section != Section::None {
            continue;
        }
        let unknown =
            |what: &str| Error::new(ln, format!("`{}:` is not a key of {what}", clip(key)));
        match section {
            Section::None => {
                return Err(Error::new(
                    ln,
                    format!(
                        "`{}:` outside any block (expected Engine, InputVariable, OutputVariable or RuleBlock)",
                        clip(key)
                    ),
                ))
            }
            Section::Engine => return Err(unknown("Engine (name, description)")),
            Section::Input | Section::Output => {
                let var = if section == Section::Input {
                    &mut engine.inputs.last_mut().expect("in an input section").var
                } else {
                    &mut outs.last_mut().expect("in an output section").var
                };
                match key {
                    "enabled" => var.enabled = boolean(value, ln, key)?,
                    "range" => {
                        let v: Vec<&str> = value.split_whitespace().collect();
                        let [lo, hi] = v.as_slice() else {
                            return Err(Error::new(
                                ln,
                                format!("range: expected two numbers, got \"{}\"", clip(value)),
                            ));
                        };
                        var.minimum = number(lo, ln, "range minimum")?;
                        var.maximum = number(hi, ln, "range maximum")?;
                    }
                    "lock-range" => var.lock_range = boolean(value, ln, key)?,
                    "term" => {
                        var.terms.push(term(value, ln)?);
                        if section == Section::Input {
                            at.input_terms.last_mut().expect("input lines").push(ln);
                        } else {
                            at.output_terms.last_mut().expect("output lines").push(ln);
                        }
                    }
                    _ if section == Section::Output => {
                        let o = outs.last_mut().expect("in an output section");
                        match key {
                            "default" => o.default = number(value, ln, "default")?,
                            "lock-previous" => o.lock_previous = boolean(value, ln, key)?,
                            "lock-valid" => {
                                return Err(Error::new(
                                    ln,
                                    "`lock-valid:` is fuzzylite 5's name: write `lock-previous:`",
                                ))
                            }
                            "aggregation" => o.aggregation = snorm(value, ln, key)?,
                            "accumulation" => {
                                return Err(Error::new(
                                    ln,
                                    "`accumulation:` is fuzzylite 5's name: write `aggregation:`",
                                ))
                            }
                            "defuzzifier" => o.defuzzifier = defuzzifier(value, ln)?,
                            _ => {
                                return Err(unknown(
                                    "OutputVariable (enabled, range, lock-range, aggregation, defuzzifier, default, lock-previous, term)",
                                ))
                            }
                        }
                    }
                    _ => {
                        return Err(unknown(
                            "InputVariable (enabled, range, lock-range, term)",
                        ))
                    }
                }
            }
            Section::Block => {
                let b = engine.blocks.last_mut().expect("in a block section");
                match key {
                    "enabled" => b.enabled = boolean(value, ln, key)?,
                    "conjunction" => b.conjunction = tnorm(value, ln, key)?,
                    "disjunction" => b.disjunction = snorm(value, ln, key)?,
                    "implication" => b.implication = tnorm(value, ln, key)?,
                    "activation" => {
                        *activations.last_mut().expect("block activations") =
                            activation(value, ln)?
                    }
                    "rule" => rule_texts
                        .last_mut()
                        .expect("block rules")
                        .push((ln, value.to_string())),
                    _ => {
                        return Err(unknown(
                            "RuleBlock (enabled, conjunction, disjunction, implication, activation, rule)",
                        ))
                    }
                }
            }
        }
    }
    for (o, d) in outs.into_iter().enumerate() {
        let Some(defuzzifier) = d.defuzzifier else {
            return Err(Error::new(
                at.outputs[o],
                format!("output {} has no defuzzifier", d.var.name),
            ));
        };
        engine.outputs.push(OutputVariable::new(
            d.var,
            defuzzifier,
            d.aggregation,
            d.default,
            d.lock_previous,
        ));
    }
    for (b, a) in activations.into_iter().enumerate() {
        engine.blocks[b].activation = a.unwrap_or(Activation::General);
    }
    for (b, texts) in rule_texts.into_iter().enumerate() {
        let mut lines = Vec::new();
        for (ln, t) in texts {
            let rule = crate::rules::parse(&t, &engine)
                .map_err(|m| Error::new(ln, format!("rule: {m}")))?;
            engine.blocks[b].rules.push(rule);
            lines.push(ln);
        }
        at.rules.push(lines);
    }
    text::check(&engine, &at)?;
    Ok((engine, at))
}
