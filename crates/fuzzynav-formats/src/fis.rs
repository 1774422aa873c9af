//! MATLAB's text FIS format (`readfis`/`writefis`, also written by fuzzylite's
//! `FisExporter`): `[System]`, `[Input1]`, `[Output1]`, `[Rules]`.
//!
//! Accepted as written, since they do not change the meaning: comments
//! (`%` lines; `%`, `#` and `//` after text), CRLF, keys in any case, values
//! quoted with `'…'`, `"…"` or not at all, `Version`, `DisableStructuralChecks`,
//! `AndMethod`/`OrMethod`/`ImpMethod`/`AggMethod` (they have nothing to act
//! on with one antecedent and constant consequents), fuzzylite's `Enabled=1`,
//! `LockRange`, `LockPrevious`/`LockValid` and `Default`, `NumMFs`/`NumRules`
//! (checked against the lists), rule indices written `1` or `1.000`, and
//! rules in the indexed form `1, 1 (1) : 1` or the verbose and symbolic
//! forms `If (e is NL) then (omega is NB) (1)`, `(e==NL) => (omega=NB) (1)`.
//! Everything else is refused with the line and the reason.

use crate::model::{Constant, Membership, Model, Rule, Set, Variable};
use crate::text::{self, clip, count, number, MAX_RULES, MAX_TERMS};
use crate::{Error, Warning};
use std::f64::consts::SQRT_2;

/// Which section a line belongs to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Section {
    System,
    Input,
    Output,
    Rules,
}

/// A membership function as read: (line, name, type, parameters).
type RawMf = (usize, String, String, Vec<f64>);

/// A variable section being read.
#[derive(Default)]
struct Var {
    name: Option<String>,
    range: Option<(f64, f64)>,
    num_mfs: Option<(usize, usize)>,
    lock: Option<usize>,
    /// (index k of `MFk`, line, name, type, parameters).
    mfs: Vec<(usize, usize, String, String, Vec<f64>)>,
}

/// A rule before its names or indices are resolved.
enum RawRule {
    Indexed {
        set: usize,
        consequent: usize,
        weight: f64,
    },
    Named {
        var_in: String,
        set: String,
        var_out: String,
        consequent: String,
        weight: f64,
    },
}

use fuzzynav_engine::fis::strip_comment;

/// `'x'`, `"x"` or `x` → `x`.
fn unquote(v: &str) -> &str {
    let v = v.trim();
    for q in ['\'', '"'] {
        if v.len() >= 2 && v.starts_with(q) && v.ends_with(q) {
            return &v[1..v.len() - 1];
        }
    }
    v
}

/// Numbers separated by spaces and/or commas inside `[…]`; a number may be
/// a simple multiple of π (`pi`, `-pi/2`, `3*pi/4`), as MATLAB users type
/// ranges, read by the general engine's FIS reader so both agree.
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
        .map(|t| match fuzzynav_engine::fis::pi_expression(t) {
            Some(v) => Ok(v),
            None => number(t, line, what),
        })
        .collect()
}

/// Reads a quoted or bare token up to `stop`; returns it and the rest after `stop`.
fn token_until(s: &str, stop: char) -> Option<(&str, &str)> {
    let s = s.trim_start();
    for q in ['\'', '"'] {
        if let Some(r) = s.strip_prefix(q) {
            let end = r.find(q)?;
            let rest = r[end + 1..].trim_start().strip_prefix(stop)?;
            return Some((&r[..end], rest));
        }
    }
    let end = s.find(stop)?;
    Some((s[..end].trim(), &s[end + 1..]))
}

/// `'name':'type',[params]`.
fn mf_value(v: &str, line: usize) -> Result<(String, String, Vec<f64>), Error> {
    let bad = || {
        Error::new(
            line,
            format!(
                "expected a membership function 'name':'type',[parameters], got \"{}\"",
                clip(v)
            ),
        )
    };
    let (name, rest) = token_until(v, ':').ok_or_else(bad)?;
    let (ty, rest) = token_until(rest, ',').ok_or_else(bad)?;
    let params = vector(rest, line, "parameters")?;
    Ok((text::label(name, line)?, ty.to_ascii_lowercase(), params))
}

/// A `0`/`1` switch (fuzzylite writes `LockRange=0`, `Enabled=1`).
fn switch(v: &str, line: usize, key: &str) -> Result<bool, Error> {
    match unquote(v) {
        "0" | "0.0" | "0.000" => Ok(false),
        "1" | "1.0" | "1.000" => Ok(true),
        other => Err(Error::new(
            line,
            format!("{key}: expected 0 or 1, got \"{}\"", clip(other)),
        )),
    }
}

/// A rule index in the indexed form: a whole number ≥ 1 (`not`, "none" and
/// fuzzylite's hedge codes are refused by name).
fn rule_index(tok: &str, line: usize, what: &str) -> Result<usize, Error> {
    let v: f64 = tok.parse().map_err(|_| {
        Error::new(
            line,
            format!("rule {what}: expected an index, got \"{}\"", clip(tok)),
        )
    })?;
    if !v.is_finite() {
        return Err(Error::new(
            line,
            format!("rule {what} {} is not a finite index", clip(tok)),
        ));
    }
    if v < 0.0 {
        return Err(Error::new(
            line,
            format!("rule {what} {tok} is negated (`not`), which is unsupported"),
        ));
    }
    if v.fract() != 0.0 {
        return Err(Error::new(
            line,
            format!("rule {what} {tok} carries a hedge code (fuzzylite's .05/.2/.3…), which is unsupported"),
        ));
    }
    if v == 0.0 {
        return Err(Error::new(
            line,
            format!("rule {what} 0 (no membership function) is unsupported: every rule needs one"),
        ));
    }
    if v > MAX_TERMS as f64 {
        return Err(Error::new(
            line,
            format!(
                "rule {what} {} refers past the {MAX_TERMS} membership functions accepted",
                clip(tok)
            ),
        ));
    }
    Ok(v as usize)
}

/// `1, 1 (1) : 1` — one input index, one output index, weight, connective.
fn indexed_rule(s: &str, line: usize) -> Result<RawRule, Error> {
    let form = || {
        Error::new(
            line,
            format!("expected a rule like `1, 1 (1) : 1` or `If (e is A) then (omega is B) (1)`, got \"{}\"", clip(s)),
        )
    };
    let (left, conn) = s.split_once(':').ok_or_else(form)?;
    match conn.trim() {
        "1" | "2" | "1.000" | "2.000" | "1.0" | "2.0" => {}
        c => {
            return Err(Error::new(
                line,
                format!(
                    "rule connective \"{}\": expected 1 (and) or 2 (or)",
                    clip(c)
                ),
            ))
        }
    }
    let (body, w) = left.split_once('(').ok_or_else(form)?;
    let (w, after) = w.split_once(')').ok_or_else(form)?;
    if !after.trim().is_empty() {
        return Err(form());
    }
    let weight = text::weight(w.trim(), line)?;
    let (ins, outs) = body.split_once(',').ok_or_else(form)?;
    let ins: Vec<&str> = ins.split_whitespace().collect();
    let outs: Vec<&str> = outs.split_whitespace().collect();
    if ins.len() != 1 {
        return Err(Error::new(
            line,
            format!(
                "rule has {} antecedents: only one input (e) is supported",
                ins.len()
            ),
        ));
    }
    if outs.len() != 1 {
        return Err(Error::new(
            line,
            format!(
                "rule has {} consequents: only one output is supported",
                outs.len()
            ),
        ));
    }
    Ok(RawRule::Indexed {
        set: rule_index(ins[0], line, "input index")?,
        consequent: rule_index(outs[0], line, "output index")?,
        weight,
    })
}

/// The verbose `If (e is A) then (omega is B) (w)` and symbolic
/// `(e==A) => (omega=B) (w)` forms, one antecedent.
fn named_rule(s: &str, line: usize) -> Result<RawRule, Error> {
    if s.contains("~=") || s.contains(" not ") {
        return Err(Error::new(line, "`not` in a rule is unsupported".into()));
    }
    if s.contains('&') || s.contains('|') {
        return Err(Error::new(
            line,
            "`and`/`or` in a rule is unsupported: only one antecedent".into(),
        ));
    }
    let norm = s
        .replace("==", " is ")
        .replace("=>", " then ")
        .replace('=', " is ")
        .replace('(', " ( ")
        .replace(')', " ) ");
    let mut toks: Vec<&str> = norm.split_whitespace().collect();
    // An optional trailing weight `( w )`.
    let mut weight = 1.0;
    if toks.len() >= 3 && toks[toks.len() - 1] == ")" && toks[toks.len() - 3] == "(" {
        if let Ok(w) = text::weight(toks[toks.len() - 2], line) {
            weight = w;
            toks.truncate(toks.len() - 3);
        }
    }
    let toks: Vec<&str> = toks
        .into_iter()
        .filter(|t| *t != "(" && *t != ")")
        .collect();
    let lower: Vec<String> = toks.iter().map(|t| t.to_ascii_lowercase()).collect();
    if lower.iter().any(|t| t == "and" || t == "or") {
        return Err(Error::new(
            line,
            "`and`/`or` in a rule is unsupported: only one antecedent".into(),
        ));
    }
    if lower.iter().any(|t| t == "not") {
        return Err(Error::new(line, "`not` in a rule is unsupported".into()));
    }
    let toks: Vec<&str> = if lower.first().map(String::as_str) == Some("if") {
        toks[1..].to_vec()
    } else {
        toks
    };
    let lower: Vec<String> = toks.iter().map(|t| t.to_ascii_lowercase()).collect();
    let ok = toks.len() == 7 && lower[1] == "is" && lower[3] == "then" && lower[5] == "is";
    if !ok {
        return Err(Error::new(
            line,
            format!(
                "expected a rule like `If (e is A) then (omega is B) (1)`, got \"{}\"",
                clip(s)
            ),
        ));
    }
    Ok(RawRule::Named {
        var_in: toks[0].into(),
        set: toks[2].into(),
        var_out: toks[4].into(),
        consequent: toks[6].into(),
        weight,
    })
}

/// Parses a FIS file. Warnings (things accepted that the user should know)
/// are returned beside the model.
pub fn parse(src: &str) -> Result<(Model, Vec<Warning>), Error> {
    let lines = text::lines(src)?;
    let mut warnings = Vec::new();
    let mut section: Option<Section> = None;
    let mut seen: Vec<(Section, usize)> = Vec::new();
    let mut name = String::new();
    let mut ty: Option<usize> = None;
    let mut defuzz: Option<usize> = None;
    let mut num_rules: Option<(usize, usize)> = None;
    let mut input = Var::default();
    let mut output = Var::default();
    let mut rules: Vec<(usize, RawRule)> = Vec::new();
    let mut any = false;

    for &(ln, raw) in &lines {
        let trimmed = raw.trim();
        if trimmed.starts_with('%') {
            continue;
        }
        let l = strip_comment(trimmed);
        if l.is_empty() {
            continue;
        }
        any = true;
        if l.starts_with('[') {
            let inner = l
                .strip_prefix('[')
                .and_then(|r| r.strip_suffix(']'))
                .ok_or_else(|| Error::new(ln, format!("malformed section header \"{}\"", clip(l))))?
                .trim();
            let lower = inner.to_ascii_lowercase();
            let s = match lower.as_str() {
                "system" => Section::System,
                "rules" => Section::Rules,
                "input1" => Section::Input,
                "output1" => Section::Output,
                _ if lower.starts_with("input") => {
                    return Err(Error::new(
                        ln,
                        format!("[{inner}]: only one input is supported (the heading error e)"),
                    ))
                }
                _ if lower.starts_with("output") => {
                    return Err(Error::new(
                        ln,
                        format!("[{inner}]: only one output is supported (ω)"),
                    ))
                }
                _ => return Err(Error::new(ln, format!("unknown section [{}]", clip(inner)))),
            };
            if let Some((_, first)) = seen.iter().find(|(x, _)| *x == s) {
                return Err(Error::new(
                    ln,
                    format!("section [{inner}] appears twice (first on line {first})"),
                ));
            }
            seen.push((s, ln));
            section = Some(s);
            continue;
        }
        let Some(sec) = section else {
            return Err(Error::new(
                ln,
                format!("text before the first section: \"{}\"", clip(l)),
            ));
        };
        if sec == Section::Rules {
            if rules.len() >= MAX_RULES {
                return Err(Error::new(ln, format!("more than {MAX_RULES} rules")));
            }
            let first = l
                .split_whitespace()
                .next()
                .unwrap_or("")
                .to_ascii_lowercase();
            let r = if first == "if" || l.starts_with('(') && (l.contains("==") || l.contains("=>"))
            {
                named_rule(l, ln)?
            } else {
                indexed_rule(l, ln)?
            };
            rules.push((ln, r));
            continue;
        }
        let (key, value) = l
            .split_once('=')
            .ok_or_else(|| Error::new(ln, format!("expected Key=value, got \"{}\"", clip(l))))?;
        let key_raw = key.trim();
        let key = key_raw.to_ascii_lowercase();
        let value = value.trim();
        match sec {
            Section::System => match key.as_str() {
                "name" => name = text::label(unquote(value), ln)?,
                "type" => {
                    let t = unquote(value).to_ascii_lowercase();
                    match t.as_str() {
                        "sugeno" => ty = Some(ln),
                        "mamdani" => {
                            return Err(Error::new(
                                ln,
                                "Type 'mamdani' is unsupported: only zero-order Sugeno systems (constant consequents)".into(),
                            ))
                        }
                        _ => {
                            return Err(Error::new(
                                ln,
                                format!("Type '{}' is unsupported: only 'sugeno'", clip(&t)),
                            ))
                        }
                    }
                }
                "version" | "disablestructuralchecks" => {}
                "numinputs" => {
                    let n = count(unquote(value), ln, "NumInputs", 0, usize::MAX >> 12)?;
                    if n != 1 {
                        return Err(Error::new(
                            ln,
                            format!("NumInputs={n} is unsupported: only one input (the heading error e)"),
                        ));
                    }
                }
                "numoutputs" => {
                    let n = count(unquote(value), ln, "NumOutputs", 0, usize::MAX >> 12)?;
                    if n != 1 {
                        return Err(Error::new(
                            ln,
                            format!("NumOutputs={n} is unsupported: only one output (ω)"),
                        ));
                    }
                }
                "numrules" => {
                    num_rules = Some((count(unquote(value), ln, "NumRules", 0, MAX_RULES)?, ln))
                }
                // With one antecedent there is nothing to combine, and a
                // Sugeno system's implication and aggregation do not enter
                // its weighted average of constants.
                "andmethod" | "ormethod" | "impmethod" | "aggmethod" => {}
                "defuzzmethod" => {
                    let d = unquote(value).to_ascii_lowercase();
                    match d.as_str() {
                        "wtaver" => defuzz = Some(ln),
                        "wtsum" => {
                            return Err(Error::new(
                                ln,
                                "DefuzzMethod 'wtsum' (weighted sum, Σwz without dividing by Σw) is unsupported: only 'wtaver'".into(),
                            ))
                        }
                        _ => {
                            return Err(Error::new(
                                ln,
                                format!("DefuzzMethod '{}' is unsupported: only 'wtaver' (weighted average)", clip(&d)),
                            ))
                        }
                    }
                }
                _ => {
                    return Err(Error::new(
                        ln,
                        format!("unknown key {} in [System]", clip(key_raw)),
                    ))
                }
            },
            Section::Input | Section::Output => {
                let is_in = sec == Section::Input;
                let var = if is_in { &mut input } else { &mut output };
                let sname = if is_in { "[Input1]" } else { "[Output1]" };
                match key.as_str() {
                    "name" => var.name = Some(text::label(unquote(value), ln)?),
                    "range" => {
                        let r = vector(value, ln, "Range")?;
                        if r.len() != 2 || r[0] >= r[1] {
                            return Err(Error::new(
                                ln,
                                format!(
                                    "Range must be [min max] with min < max, got {}",
                                    clip(value)
                                ),
                            ));
                        }
                        var.range = Some((r[0], r[1]));
                    }
                    "nummfs" => {
                        var.num_mfs = Some((count(unquote(value), ln, "NumMFs", 1, MAX_TERMS)?, ln))
                    }
                    "enabled" => {
                        if !switch(value, ln, "Enabled")? {
                            return Err(Error::new(
                                ln,
                                format!(
                                    "Enabled=0 (a disabled variable in {sname}) is unsupported"
                                ),
                            ));
                        }
                    }
                    "lockrange" => {
                        var.lock = switch(value, ln, "LockRange")?.then_some(ln);
                    }
                    "lockprevious" | "lockvalid" if !is_in => {
                        if switch(value, ln, key_raw)? {
                            warnings.push(Warning::new(ln, format!(
                                "{key_raw}=1 is ignored: when no rule fires the playground uses the nearest set's rule (spec §3)"
                            )));
                        }
                    }
                    "default" if !is_in => {
                        let v = unquote(value);
                        if !v.eq_ignore_ascii_case("nan") {
                            number(v, ln, "Default")?;
                            warnings.push(Warning::new(ln, format!(
                                "Default={v} is ignored: when no rule fires the playground uses the nearest set's rule (spec §3)"
                            )));
                        }
                    }
                    _ if key.starts_with("mf") && key.len() > 2 => {
                        let k = count(&key[2..], ln, &format!("{key_raw} index"), 1, MAX_TERMS)?;
                        if let Some(prev) = var.mfs.iter().find(|m| m.0 == k) {
                            return Err(Error::new(
                                ln,
                                format!("MF{k} defined twice (first on line {})", prev.1),
                            ));
                        }
                        let (n, t, p) = mf_value(value, ln)?;
                        var.mfs.push((k, ln, n, t, p));
                    }
                    _ => {
                        return Err(Error::new(
                            ln,
                            format!("unknown key {} in {sname}", clip(key_raw)),
                        ))
                    }
                }
            }
            Section::Rules => unreachable!("handled above"),
        }
    }

    let end = text::end_line(&lines);
    if !any {
        return Err(Error::new(1, "the file is empty".into()));
    }
    let sec_line = |s: Section| seen.iter().find(|(x, _)| *x == s).map(|(_, l)| *l);
    for (s, n) in [
        (Section::System, "[System]"),
        (Section::Input, "[Input1]"),
        (Section::Output, "[Output1]"),
    ] {
        if sec_line(s).is_none() {
            return Err(Error::new(end, format!("missing section {n}")));
        }
    }
    let sys = sec_line(Section::System).unwrap_or(1);
    if ty.is_none() {
        return Err(Error::new(
            sys,
            "[System] has no Type (only 'sugeno' is supported)".into(),
        ));
    }
    if defuzz.is_none() {
        return Err(Error::new(
            sys,
            "[System] has no DefuzzMethod (only 'wtaver' is supported)".into(),
        ));
    }

    let in_line = sec_line(Section::Input).unwrap_or(1);
    let out_line = sec_line(Section::Output).unwrap_or(1);
    let sets = collect_mfs(&input, in_line, "[Input1]")?
        .into_iter()
        .map(|(ln, label, t, p)| input_shape(&t, &p, ln).map(|shape| (ln, Set { label, shape })))
        .collect::<Result<Vec<_>, _>>()?;
    let consequents = collect_mfs(&output, out_line, "[Output1]")?
        .into_iter()
        .map(|(ln, label, t, p)| output_constant(&t, &p, ln).map(|value| Constant { label, value }))
        .collect::<Result<Vec<_>, _>>()?;
    let in_range = input
        .range
        .ok_or_else(|| Error::new(in_line, "[Input1] has no Range".into()))?;
    let out_range = output
        .range
        .ok_or_else(|| Error::new(out_line, "[Output1] has no Range".into()))?;
    let in_name = input.name.clone().unwrap_or_else(|| "input1".into());
    let out_name = output.name.clone().unwrap_or_else(|| "output1".into());

    let rules_line = sec_line(Section::Rules).unwrap_or(end);
    if let Some((n, ln)) = num_rules {
        if n != rules.len() {
            return Err(Error::new(
                ln,
                format!("NumRules={n} but [Rules] lists {}", rules.len()),
            ));
        }
    }
    if rules.is_empty() {
        return Err(Error::new(
            rules_line,
            "no rules: the controller needs at least one".into(),
        ));
    }
    let find = |list: &[String], want: &str, ln: usize, what: &str| -> Result<usize, Error> {
        let hits: Vec<usize> = (0..list.len()).filter(|&i| list[i] == want).collect();
        match hits.as_slice() {
            [i] => Ok(*i),
            [] => Err(Error::new(
                ln,
                format!("rule names {what} \"{}\", which is not defined", clip(want)),
            )),
            _ => Err(Error::new(
                ln,
                format!(
                    "rule names {what} \"{}\", which is defined more than once",
                    clip(want)
                ),
            )),
        }
    };
    let set_names: Vec<String> = sets.iter().map(|(_, s)| s.label.clone()).collect();
    let out_names: Vec<String> = consequents.iter().map(|c| c.label.clone()).collect();
    let mut out_rules = Vec::with_capacity(rules.len());
    for (ln, r) in rules {
        let rule = match r {
            RawRule::Indexed {
                set,
                consequent,
                weight,
            } => {
                if set > sets.len() {
                    return Err(Error::new(
                        ln,
                        format!(
                            "rule input index {set}, but [Input1] has {} MFs",
                            sets.len()
                        ),
                    ));
                }
                if consequent > consequents.len() {
                    return Err(Error::new(
                        ln,
                        format!(
                            "rule output index {consequent}, but [Output1] has {} MFs",
                            consequents.len()
                        ),
                    ));
                }
                Rule {
                    set: set - 1,
                    consequent: consequent - 1,
                    weight,
                }
            }
            RawRule::Named {
                var_in,
                set,
                var_out,
                consequent,
                weight,
            } => {
                if var_in != in_name {
                    return Err(Error::new(
                        ln,
                        format!(
                            "rule names input \"{}\", but the input is \"{in_name}\"",
                            clip(&var_in)
                        ),
                    ));
                }
                if var_out != out_name {
                    return Err(Error::new(
                        ln,
                        format!(
                            "rule names output \"{}\", but the output is \"{out_name}\"",
                            clip(&var_out)
                        ),
                    ));
                }
                Rule {
                    set: find(&set_names, &set, ln, "input MF")?,
                    consequent: find(&out_names, &consequent, ln, "output MF")?,
                    weight,
                }
            }
        };
        out_rules.push(rule);
    }
    let (set_lines, sets): (Vec<usize>, Vec<Set>) = sets.into_iter().unzip();
    Ok((
        Model {
            name,
            input: Variable {
                name: in_name,
                range: in_range,
                lock: input.lock,
            },
            output: Variable {
                name: out_name,
                range: out_range,
                lock: output.lock,
            },
            sets,
            consequents,
            rules: out_rules,
            set_lines,
        },
        warnings,
    ))
}

/// The MFs of a variable in index order, checked against `NumMFs`.
fn collect_mfs(var: &Var, sec_line: usize, sname: &str) -> Result<Vec<RawMf>, Error> {
    let mut mfs: Vec<_> = var.mfs.iter().collect();
    mfs.sort_by_key(|m| m.0);
    if mfs.is_empty() {
        return Err(Error::new(
            sec_line,
            format!("{sname} has no membership functions"),
        ));
    }
    for (i, m) in mfs.iter().enumerate() {
        if m.0 != i + 1 {
            return Err(Error::new(
                m.1,
                format!("MF{} without MF{} in {sname}", m.0, i + 1),
            ));
        }
    }
    if let Some((n, ln)) = var.num_mfs {
        if n != mfs.len() {
            return Err(Error::new(
                ln,
                format!("NumMFs={n} but {sname} defines {}", mfs.len()),
            ));
        }
    }
    Ok(mfs
        .into_iter()
        .map(|m| (m.1, m.2.clone(), m.3.clone(), m.4.clone()))
        .collect())
}

fn arity(t: &str, p: &[f64], n: usize, ln: usize) -> Result<(), Error> {
    if p.len() != n {
        return Err(Error::new(
            ln,
            format!("'{t}' takes {n} parameters, got {}", p.len()),
        ));
    }
    Ok(())
}

/// An input MF in the core's parameterisation.
fn input_shape(t: &str, p: &[f64], ln: usize) -> Result<Membership, Error> {
    let shape = match t {
        "gaussmf" => {
            arity(t, p, 2, ln)?;
            Membership::Gaussian { center: p[1], width: p[0] * SQRT_2 }
        }
        "trimf" => {
            arity(t, p, 3, ln)?;
            Membership::Triangle { a: p[0], b: p[1], c: p[2] }
        }
        "trapmf" => {
            arity(t, p, 4, ln)?;
            Membership::Trapezoid { a: p[0], b: p[1], c: p[2], d: p[3] }
        }
        "gbellmf" => {
            arity(t, p, 3, ln)?;
            Membership::Bell { center: p[2], width: p[0], slope: p[1] }
        }
        "constant" | "linear" => {
            return Err(Error::new(ln, format!("'{t}' is an output function, not an input membership function")))
        }
        _ => {
            return Err(Error::new(
                ln,
                format!("membership function type '{}' is unsupported (supported: gaussmf, trimf, trapmf, gbellmf)", clip(t)),
            ))
        }
    };
    if let Some(p) = crate::model::problem(&shape) {
        return Err(Error::new(ln, format!("'{t}': {p}")));
    }
    Ok(shape)
}

/// An output MF: a constant only.
fn output_constant(t: &str, p: &[f64], ln: usize) -> Result<f64, Error> {
    match t {
        "constant" => {
            arity(t, p, 1, ln)?;
            Ok(p[0])
        }
        "linear" => Err(Error::new(
            ln,
            "'linear' consequents are unsupported: only 'constant' (zero-order Sugeno)".into(),
        )),
        _ => Err(Error::new(
            ln,
            format!(
                "output function type '{}' is unsupported: only 'constant' (zero-order Sugeno)",
                clip(t)
            ),
        )),
    }
}

/// Prints a model as a FIS file MATLAB's `readfis` and fuzzylite read back.
/// Floats are printed at full round-trip precision; names are made safe
/// (see [`text::safe_names`]).
pub fn write(m: &Model) -> String {
    use std::fmt::Write as _;
    let set_names = text::safe_names(m.sets.iter().map(|s| s.label.as_str()), text::SET_PREFIX);
    let out_names = text::safe_names(m.consequents.iter().map(|c| c.label.as_str()), "y");
    let in_name = text::safe_names([m.input.name.as_str()], "in").remove(0);
    let out_name = text::safe_names([m.output.name.as_str()], "out").remove(0);
    let mut s = String::new();
    let _ = writeln!(s, "[System]");
    let _ = writeln!(s, "Name='{}'", text::safe_title(&m.name));
    let _ = writeln!(s, "Type='sugeno'");
    let _ = writeln!(s, "Version=2.0");
    let _ = writeln!(s, "NumInputs=1");
    let _ = writeln!(s, "NumOutputs=1");
    let _ = writeln!(s, "NumRules={}", m.rules.len());
    let _ = writeln!(s, "AndMethod='prod'");
    let _ = writeln!(s, "OrMethod='probor'");
    let _ = writeln!(s, "ImpMethod='prod'");
    let _ = writeln!(s, "AggMethod='sum'");
    let _ = writeln!(s, "DefuzzMethod='wtaver'");
    let _ = writeln!(s);
    let _ = writeln!(s, "[Input1]");
    let _ = writeln!(s, "Name='{in_name}'");
    let _ = writeln!(s, "Range=[{} {}]", m.input.range.0, m.input.range.1);
    let _ = writeln!(s, "NumMFs={}", m.sets.len());
    for (i, (set, name)) in m.sets.iter().zip(&set_names).enumerate() {
        let (t, p) = match set.shape {
            Membership::Gaussian { center, width } => ("gaussmf", vec![sigma_of(width), center]),
            Membership::Triangle { a, b, c } => ("trimf", vec![a, b, c]),
            Membership::Trapezoid { a, b, c, d } => ("trapmf", vec![a, b, c, d]),
            Membership::Bell {
                center,
                width,
                slope,
            } => ("gbellmf", vec![width, slope, center]),
        };
        let p: Vec<String> = p.iter().map(|v| format!("{v}")).collect();
        let _ = writeln!(s, "MF{}='{name}':'{t}',[{}]", i + 1, p.join(" "));
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "[Output1]");
    let _ = writeln!(s, "Name='{out_name}'");
    let _ = writeln!(s, "Range=[{} {}]", m.output.range.0, m.output.range.1);
    let _ = writeln!(s, "NumMFs={}", m.consequents.len());
    for (i, (c, name)) in m.consequents.iter().zip(&out_names).enumerate() {
        let _ = writeln!(s, "MF{}='{name}':'constant',[{}]", i + 1, c.value);
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "[Rules]");
    for r in &m.rules {
        let _ = writeln!(s, "{}, {} ({}) : 1", r.set + 1, r.consequent + 1, r.weight);
    }
    s
}

/// σ = width/√2, chosen among the nearest doubles so that reading it back
/// (σ·√2) gives `width` exactly whenever such a σ exists: an exported
/// controller then imports bit for bit.
pub fn sigma_of(width: f64) -> f64 {
    let s = width / SQRT_2;
    if s * SQRT_2 == width {
        return s;
    }
    for c in [
        next_toward(s, f64::INFINITY),
        next_toward(s, f64::NEG_INFINITY),
    ] {
        if c * SQRT_2 == width {
            return c;
        }
    }
    s
}

/// The adjacent double in the direction of `to` (finite positive inputs).
fn next_toward(x: f64, to: f64) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    let bits = x.to_bits();
    let up = (to > x) == (x > 0.0);
    f64::from_bits(if up { bits + 1 } else { bits - 1 })
}
