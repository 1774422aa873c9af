//! Reading an FLL file block by block, like the FIS reader's sections:
//! `InputVariable:`, `OutputVariable:` and `RuleBlock:` each have a reader
//! for their `key: value` lines (`Engine:`, `enabled:` and `description:`
//! are read here), then the rules are resolved against the variables'
//! terms. One pass over the lines, so that a file is refused for its first
//! problem in file order.

use crate::model::{Constant, Membership, Model, Rule, Set, Variable};
use crate::shape;
use crate::text::{self, clip, number, MAX_RULES, MAX_TERMS};
use crate::{Error, Format, Warning};

/// Which block a line belongs to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Block {
    Input,
    Output,
    Rules,
}

/// A rule before its names are resolved: (line, input, set, output, consequent, weight).
type RawRule = (usize, String, String, String, String, f64);

/// `true` or `false`, as fuzzylite writes them (no other spelling).
fn boolean(v: &str, ln: usize, key: &str) -> Result<bool, Error> {
    match v {
        "true" => Ok(true),
        "false" => Ok(false),
        _ => Err(Error::new(
            ln,
            format!("{key}: expected true or false, got \"{}\"", clip(v)),
        )),
    }
}

/// `min max`, with min < max.
fn range(v: &str, ln: usize) -> Result<(f64, f64), Error> {
    let t: Vec<&str> = v.split_whitespace().collect();
    if t.len() != 2 {
        return Err(Error::new(
            ln,
            format!("range: expected two numbers, got \"{}\"", clip(v)),
        ));
    }
    let (a, b) = (number(t[0], ln, "range")?, number(t[1], ln, "range")?);
    if a >= b {
        return Err(Error::new(
            ln,
            format!("range must have min < max, got {a} {b}"),
        ));
    }
    Ok((a, b))
}

/// The hedges fuzzylite knows; a rule using one is refused by name.
const HEDGES: &[&str] = &["not", "very", "somewhat", "extremely", "seldom", "any"];

/// Fuzzylite's S-norms that make grouped degrees add up like our Σ.
fn is_sum(snorm: &str) -> bool {
    matches!(snorm, "none" | "" | "UnboundedSum")
}

/// `if IN is A then OUT is B [with W]`, one antecedent.
fn rule(v: &str, ln: usize) -> Result<RawRule, Error> {
    let spaced = v.replace('(', " ( ").replace(')', " ) ");
    let mut toks: Vec<&str> = spaced.split_whitespace().collect();
    let form = || {
        Error::new(
            ln,
            format!(
                "expected a rule like `if e is A then omega is B [with w]`, got \"{}\"",
                clip(v)
            ),
        )
    };
    if toks.first() != Some(&"if") {
        return Err(form());
    }
    let then = toks.iter().position(|t| *t == "then").ok_or_else(form)?;
    for t in &toks {
        if *t == "and" || *t == "or" {
            return Err(Error::new(
                ln,
                format!("`{t}` in a rule is unsupported: one antecedent, one consequent"),
            ));
        }
        if HEDGES.contains(t) {
            return Err(Error::new(
                ln,
                format!("hedge `{t}` in a rule is unsupported"),
            ));
        }
    }
    // Parentheses around the single proposition mean nothing more.
    let ante: Vec<&str> = toks[1..then].to_vec();
    let ante: Vec<&str> = if ante.len() == 5 && ante[0] == "(" && ante[4] == ")" {
        ante[1..4].to_vec()
    } else {
        ante
    };
    if ante.len() != 3 || ante[1] != "is" {
        return Err(form());
    }
    let mut weight = 1.0;
    let with = toks.iter().position(|t| *t == "with");
    if let Some(w) = with {
        if w + 2 != toks.len() || w < then {
            return Err(form());
        }
        weight = text::weight(toks[w + 1], ln)?;
        toks.truncate(w);
    }
    let cons = &toks[then + 1..];
    if cons.len() != 3 || cons[1] != "is" {
        return Err(form());
    }
    Ok((
        ln,
        ante[0].into(),
        ante[2].into(),
        cons[0].into(),
        cons[2].into(),
        weight,
    ))
}

/// `NAME Class p1 p2 …`, the class and parameters split off; refused when
/// the variable (the `side`, input or output) already has `count` terms,
/// the most accepted.
fn term(v: &str, ln: usize, count: usize, side: &str) -> Result<(String, String, Vec<f64>), Error> {
    if count >= MAX_TERMS {
        return Err(Error::new(
            ln,
            format!("more than {MAX_TERMS} terms on the {side}"),
        ));
    }
    let t: Vec<&str> = v.split_whitespace().collect();
    if t.len() < 2 {
        return Err(Error::new(
            ln,
            format!(
                "term: expected `name Class parameters`, got \"{}\"",
                clip(v)
            ),
        ));
    }
    let class = t[1].to_string();
    // Functions take an expression, not numbers: refuse before parsing them.
    if class == "Function" || class == "Linear" {
        return Ok((text::label(t[0], ln)?, class, Vec::new()));
    }
    let p = t[2..]
        .iter()
        .map(|x| number(x, ln, &format!("{class} parameter")))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((text::label(t[0], ln)?, class, p))
}

/// Exactly `n` parameters, or `n + 1` with a height of 1.
fn params(class: &str, p: &[f64], n: usize, ln: usize) -> Result<(), Error> {
    if p.len() == n + 1 {
        if p[n] != 1.0 {
            return Err(Error::new(
                ln,
                format!("{class} with height {}: only height 1 is supported", p[n]),
            ));
        }
    } else if p.len() != n {
        return Err(Error::new(
            ln,
            format!("{class} takes {n} parameters, got {}", p.len()),
        ));
    }
    Ok(())
}

/// An input term in the core's parameterisation, its class looked up in the
/// crate's shape table.
fn input_shape(class: &str, p: &[f64], ln: usize) -> Result<Membership, Error> {
    let what = format!("term class {}", clip(class));
    let row = shape::named(Format::Fll, class, ln, &what)?;
    params(class, p, row.arity, ln)?;
    row.read(Format::Fll, p, ln, class)
}

/// An output term: a constant only.
fn output_constant(class: &str, p: &[f64], ln: usize) -> Result<f64, Error> {
    match class {
        "Constant" => {
            if p.len() != 1 {
                return Err(Error::new(
                    ln,
                    format!("Constant takes 1 parameter, got {}", p.len()),
                ));
            }
            Ok(p[0])
        }
        "Linear" | "Function" => Err(Error::new(
            ln,
            format!(
                "{class} consequents are unsupported: only Constant (zero-order Takagi–Sugeno)"
            ),
        )),
        _ => Err(Error::new(
            ln,
            format!(
                "output term class {} is unsupported: only Constant (zero-order Takagi–Sugeno)",
                clip(class)
            ),
        )),
    }
}

/// Parses an FLL file. Warnings are returned beside the model.
pub fn parse(src: &str) -> Result<(Model, Vec<Warning>), Error> {
    let lines = text::lines(src)?;
    let mut warnings = Vec::new();
    let mut name = String::new();
    let mut block: Option<Block> = None;
    let mut block_lines: Vec<(Block, usize)> = Vec::new();
    let mut input = Input::default();
    let mut output = Output::default();
    let mut rule_block = RuleBlock::default();
    let mut any = false;

    for &(ln, raw) in &lines {
        let l = raw.split('#').next().unwrap_or("").trim();
        if l.is_empty() {
            continue;
        }
        any = true;
        let (key, value) = l
            .split_once(':')
            .ok_or_else(|| Error::new(ln, format!("expected `key: value`, got \"{}\"", clip(l))))?;
        let (key, value) = (key.trim(), value.trim());
        if let Some(b) = start(key, ln, &mut block_lines)? {
            block = Some(b);
            match b {
                Block::Input => input.name = text::label(value, ln)?,
                Block::Output => output.name = text::label(value, ln)?,
                Block::Rules => {}
            }
            continue;
        }
        match (block, key) {
            (None, "Engine") => name = text::label(value, ln)?,
            (_, "description") => {}
            (None, _) => {
                return Err(Error::new(ln, format!("`{}:` outside any block (expected Engine, InputVariable, OutputVariable or RuleBlock)", clip(key))))
            }
            (Some(_), "enabled") => {
                if !boolean(value, ln, key)? {
                    return Err(Error::new(ln, "enabled: false is unsupported (a disabled variable or rule block)".into()));
                }
            }
            (Some(Block::Input), _) => input.line(ln, key, value)?,
            (Some(Block::Output), _) => output.line(ln, key, value, &mut warnings)?,
            (Some(Block::Rules), _) => rule_block.line(ln, key, value)?,
        }
    }

    let end = text::end_line(&lines);
    if !any {
        return Err(Error::new(1, "the file is empty".into()));
    }
    let bl = |b: Block| block_lines.iter().find(|(x, _)| *x == b).map(|(_, l)| *l);
    let in_line = bl(Block::Input).ok_or_else(|| Error::new(end, "no InputVariable".into()))?;
    let out_line = bl(Block::Output).ok_or_else(|| Error::new(end, "no OutputVariable".into()))?;
    let rb_line = bl(Block::Rules).ok_or_else(|| Error::new(end, "no RuleBlock".into()))?;
    if output.defuzzifier.is_none() {
        return Err(Error::new(
            out_line,
            "the OutputVariable has no defuzzifier (only WeightedAverage is supported)".into(),
        ));
    }
    let in_range = input
        .range
        .ok_or_else(|| Error::new(in_line, "the InputVariable has no range".into()))?;
    let out_range = output
        .range
        .ok_or_else(|| Error::new(out_line, "the OutputVariable has no range".into()))?;
    if input.sets.is_empty() {
        return Err(Error::new(in_line, "the InputVariable has no terms".into()));
    }
    if output.consequents.is_empty() {
        return Err(Error::new(
            out_line,
            "the OutputVariable has no terms".into(),
        ));
    }
    let rules = rule_block.resolve(rb_line, &input, &output)?;
    let (set_lines, sets): (Vec<usize>, Vec<Set>) = input.sets.into_iter().unzip();
    Ok((
        Model {
            name,
            input: Variable {
                name: input.name,
                range: in_range,
                lock: input.lock,
            },
            output: Variable {
                name: output.name,
                range: out_range,
                lock: output.lock,
            },
            sets,
            consequents: output.consequents.into_iter().map(|c| c.1).collect(),
            rules,
            set_lines,
        },
        warnings,
    ))
}

/// The block a key of `InputVariable`, `OutputVariable` or `RuleBlock`
/// starts, recorded in `seen` with its line; `None` for any other key. Only
/// one of each is supported.
fn start(key: &str, ln: usize, seen: &mut Vec<(Block, usize)>) -> Result<Option<Block>, Error> {
    let b = match key {
        "InputVariable" => Block::Input,
        "OutputVariable" => Block::Output,
        "RuleBlock" => Block::Rules,
        _ => return Ok(None),
    };
    if let Some((_, first)) = seen.iter().find(|(x, _)| *x == b) {
        let what = match b {
            Block::Input => {
                "a second InputVariable: only one input (the heading error e) is supported"
            }
            Block::Output => "a second OutputVariable: only one output (ω) is supported",
            Block::Rules => "a second RuleBlock is unsupported",
        };
        return Err(Error::new(
            ln,
            format!("{what} (the first is on line {first})"),
        ));
    }
    seen.push((b, ln));
    Ok(Some(b))
}

/// The refusal of a key the block `bname` does not have.
fn unknown(ln: usize, key: &str, bname: &str) -> Error {
    Error::new(ln, format!("unknown key `{}` in {bname}", clip(key)))
}

/// What the `InputVariable` block says.
#[derive(Default)]
struct Input {
    name: String,
    range: Option<(f64, f64)>,
    /// The line of `lock-range: true`.
    lock: Option<usize>,
    /// The terms, each with its line.
    sets: Vec<(usize, Set)>,
}

impl Input {
    /// Reads one `key: value` line of the block (other than `enabled` and
    /// `description`, which every block has).
    fn line(&mut self, ln: usize, key: &str, value: &str) -> Result<(), Error> {
        match key {
            "range" => self.range = Some(range(value, ln)?),
            "lock-range" => self.lock = boolean(value, ln, key)?.then_some(ln),
            "term" => {
                let (label, class, p) = term(value, ln, self.sets.len(), "input")?;
                let shape = input_shape(&class, &p, ln)?;
                self.sets.push((ln, Set { label, shape }));
            }
            _ => return Err(unknown(ln, key, "InputVariable")),
        }
        Ok(())
    }
}

/// What the `OutputVariable` block says.
#[derive(Default)]
struct Output {
    name: String,
    range: Option<(f64, f64)>,
    /// The line of `lock-range: true`.
    lock: Option<usize>,
    /// The constant terms, each with its line.
    consequents: Vec<(usize, Constant)>,
    /// The line of the (accepted) defuzzifier.
    defuzzifier: Option<usize>,
    /// The aggregation (or fuzzylite 5's accumulation) and its line.
    aggregation: Option<(usize, String)>,
}

impl Output {
    /// Reads one `key: value` line of the block (other than `enabled` and
    /// `description`); keys accepted but ignored add to `warnings`.
    fn line(
        &mut self,
        ln: usize,
        key: &str,
        value: &str,
        warnings: &mut Vec<Warning>,
    ) -> Result<(), Error> {
        match key {
            "range" => self.range = Some(range(value, ln)?),
            "lock-range" => self.lock = boolean(value, ln, key)?.then_some(ln),
            "lock-previous" | "lock-valid" => {
                if boolean(value, ln, key)? {
                    warnings.push(Warning::new(ln, format!(
                        "{key}: true is ignored: when no rule fires the playground uses the nearest set's rule (spec §3)"
                    )));
                }
            }
            "default" => {
                if !value.eq_ignore_ascii_case("nan") {
                    number(value, ln, "default")?;
                    warnings.push(Warning::new(ln, format!(
                        "default: {value} is ignored: when no rule fires the playground uses the nearest set's rule (spec §3)"
                    )));
                }
            }
            "defuzzifier" => {
                let t: Vec<&str> = value.split_whitespace().collect();
                match t.as_slice() {
                    ["WeightedAverage"] | ["WeightedAverage", "TakagiSugeno" | "Automatic"] => self.defuzzifier = Some(ln),
                    ["WeightedAverage", "Tsukamoto"] => {
                        return Err(Error::new(ln, "WeightedAverage Tsukamoto is unsupported: only Takagi–Sugeno".into()))
                    }
                    ["WeightedSum", ..] => {
                        return Err(Error::new(ln, "WeightedSum (Σwz without dividing by Σw) is unsupported: only WeightedAverage".into()))
                    }
                    _ => {
                        return Err(Error::new(
                            ln,
                            format!("defuzzifier {} is unsupported: only WeightedAverage (zero-order Takagi–Sugeno)", clip(value)),
                        ))
                    }
                }
            }
            "aggregation" | "accumulation" => self.aggregation = Some((ln, value.to_string())),
            "term" => {
                let (label, class, p) = term(value, ln, self.consequents.len(), "output")?;
                let value = output_constant(&class, &p, ln)?;
                self.consequents.push((ln, Constant { label, value }));
            }
            _ => return Err(unknown(ln, key, "OutputVariable")),
        }
        Ok(())
    }
}

/// What the `RuleBlock` says: its rules, not yet resolved.
#[derive(Default)]
struct RuleBlock {
    rules: Vec<RawRule>,
}

impl RuleBlock {
    /// Reads one `key: value` line of the block (other than `enabled` and
    /// `description`).
    fn line(&mut self, ln: usize, key: &str, value: &str) -> Result<(), Error> {
        match key {
            // Nothing to conjoin or disjoin with one antecedent, and a
            // Takagi–Sugeno average does not use the implication.
            "conjunction" | "disjunction" | "implication" => {}
            "activation" => {
                let t = value.split_whitespace().next().unwrap_or("");
                match t {
                    "" | "none" | "General" => {}
                    "First" | "Last" | "Highest" | "Lowest" | "Proportional" | "Threshold" => {
                        return Err(Error::new(
                            ln,
                            format!(
                                "activation {} is unsupported: only General (every rule fires)",
                                clip(value)
                            ),
                        ))
                    }
                    // fuzzylite 5 wrote the implication T-norm here.
                    _ => {}
                }
            }
            "rule" => {
                if self.rules.len() >= MAX_RULES {
                    return Err(Error::new(ln, format!("more than {MAX_RULES} rules")));
                }
                self.rules.push(rule(value, ln)?);
            }
            _ => return Err(unknown(ln, key, "RuleBlock")),
        }
        Ok(())
    }

    /// The rules against the variables: there must be one (the block's
    /// header on `rb_line` is blamed if not), each must name the input and
    /// output and one of their terms, and an aggregation other than a sum
    /// is refused when two rules share a consequent.
    fn resolve(self, rb_line: usize, input: &Input, output: &Output) -> Result<Vec<Rule>, Error> {
        let rules = self.rules;
        let (in_name, out_name) = (&input.name, &output.name);
        let consequents = &output.consequents;
        if rules.is_empty() {
            return Err(Error::new(
                rb_line,
                "no rules: the controller needs at least one".into(),
            ));
        }
        let set_names: Vec<&str> = input.sets.iter().map(|x| x.1.label.as_str()).collect();
        let out_names: Vec<&str> = consequents.iter().map(|x| x.1.label.as_str()).collect();
        let mut out_rules = Vec::new();
        for (ln, vi, s, vo, c, weight) in &rules {
            if vi != in_name {
                return Err(Error::new(
                    *ln,
                    format!(
                        "rule names input `{}`, but the input is `{in_name}`",
                        clip(vi)
                    ),
                ));
            }
            if vo != out_name {
                return Err(Error::new(
                    *ln,
                    format!(
                        "rule names output `{}`, but the output is `{out_name}`",
                        clip(vo)
                    ),
                ));
            }
            out_rules.push(Rule {
                set: text::named_once(&set_names, s, *ln, "input term", '`')?,
                consequent: text::named_once(&out_names, c, *ln, "output term", '`')?,
                weight: *weight,
            });
        }
        if let Some((ln, agg)) = &output.aggregation {
            if !is_sum(agg) {
                for (i, r) in out_rules.iter().enumerate() {
                    if out_rules[..i].iter().any(|q| q.consequent == r.consequent) {
                        return Err(Error::new(*ln, format!(
                            "aggregation {} with two rules sharing the consequent `{}` (line {}): fuzzylite 7+ and pyfuzzylite 8 combine them with it, fuzzylite 6 adds them; only none or UnboundedSum is unambiguous",
                            clip(agg), consequents[r.consequent].1.label, rules[i].0
                        )));
                    }
                }
            }
        }
        Ok(out_rules)
    }
}
