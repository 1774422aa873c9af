//! Reading a FIS file, section by section as fuzzylite's `FisImporter` does:
//! `[System]`, `[Input1]` and `[Output1]` each have a reader that takes their
//! `Key=value` lines and says, once the file is read, what they lack;
//! `[Rules]` has its own (`rules.rs`). The lines are read in one pass, each
//! handed to the reader of the section it stands in, so that a file with
//! several problems is refused for the first one in file order.

use super::rules::Rules;
use crate::model::{Constant, Membership, Model, Set, Variable};
use crate::shape;
use crate::text::{self, clip, count, number, MAX_RULES, MAX_TERMS};
use crate::{Error, Format, Warning};
use fuzzynav_engine::fis::strip_comment;

/// Which section a line belongs to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Section {
    System,
    Input,
    Output,
    Rules,
}

/// Parses a FIS file. Warnings (things accepted that the user should know)
/// are returned beside the model.
pub fn parse(src: &str) -> Result<(Model, Vec<Warning>), Error> {
    let lines = text::lines(src)?;
    let mut warnings = Vec::new();
    let mut section: Option<Section> = None;
    let mut seen: Vec<(Section, usize)> = Vec::new();
    let mut system = System::default();
    let mut input = Var::new(true);
    let mut output = Var::new(false);
    let mut rules = Rules::default();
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
            section = Some(header(l, ln, &mut seen)?);
            continue;
        }
        let Some(sec) = section else {
            return Err(Error::new(
                ln,
                format!("text before the first section: \"{}\"", clip(l)),
            ));
        };
        match sec {
            Section::Rules => rules.line(l, ln)?,
            Section::System => {
                let (key, value) = entry(l, ln)?;
                system.line(ln, key, value)?;
            }
            Section::Input => {
                let (key, value) = entry(l, ln)?;
                input.line(ln, key, value, &mut warnings)?;
            }
            Section::Output => {
                let (key, value) = entry(l, ln)?;
                output.line(ln, key, value, &mut warnings)?;
            }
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
    system.check(sec_line(Section::System).unwrap_or(1))?;

    let in_line = sec_line(Section::Input).unwrap_or(1);
    let out_line = sec_line(Section::Output).unwrap_or(1);
    let sets = input
        .sorted_mfs(in_line)?
        .into_iter()
        .map(|(ln, label, t, p)| input_shape(&t, &p, ln).map(|shape| (ln, Set { label, shape })))
        .collect::<Result<Vec<_>, _>>()?;
    let consequents = output
        .sorted_mfs(out_line)?
        .into_iter()
        .map(|(ln, label, t, p)| output_constant(&t, &p, ln).map(|value| Constant { label, value }))
        .collect::<Result<Vec<_>, _>>()?;
    let input = input.variable(in_line)?;
    let output = output.variable(out_line)?;

    let rules = rules.resolve(
        system.num_rules,
        sec_line(Section::Rules).unwrap_or(end),
        &sets,
        &consequents,
        &input.name,
        &output.name,
    )?;
    let (set_lines, sets): (Vec<usize>, Vec<Set>) = sets.into_iter().unzip();
    Ok((
        Model {
            name: system.name,
            input,
            output,
            sets,
            consequents,
            rules,
            set_lines,
        },
        warnings,
    ))
}

/// A section header `[…]`: the section it opens, recorded in `seen` with its
/// line. Only the sections of a one-input, one-output controller exist, and
/// each at most once.
fn header(l: &str, ln: usize, seen: &mut Vec<(Section, usize)>) -> Result<Section, Error> {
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
    Ok(s)
}

/// A `Key=value` line: the key as written and the value, both trimmed.
fn entry(l: &str, ln: usize) -> Result<(&str, &str), Error> {
    let (key, value) = l
        .split_once('=')
        .ok_or_else(|| Error::new(ln, format!("expected Key=value, got \"{}\"", clip(l))))?;
    Ok((key.trim(), value.trim()))
}

/// What `[System]` says that matters: the name, and the lines that name the
/// only type and defuzzifier accepted and the number of rules.
#[derive(Default)]
struct System {
    name: String,
    /// The line of `Type='sugeno'`.
    ty: Option<usize>,
    /// The line of `DefuzzMethod='wtaver'`.
    defuzz: Option<usize>,
    /// `NumRules` and its line, checked against `[Rules]` once it is read.
    num_rules: Option<(usize, usize)>,
}

impl System {
    /// Reads one `Key=value` line of `[System]` (`key_raw` as written).
    fn line(&mut self, ln: usize, key_raw: &str, value: &str) -> Result<(), Error> {
        let key = key_raw.to_ascii_lowercase();
        match key.as_str() {
            "name" => self.name = text::label(unquote(value), ln)?,
            "type" => {
                let t = unquote(value).to_ascii_lowercase();
                match t.as_str() {
                    "sugeno" => self.ty = Some(ln),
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
                        format!(
                            "NumInputs={n} is unsupported: only one input (the heading error e)"
                        ),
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
                self.num_rules = Some((count(unquote(value), ln, "NumRules", 0, MAX_RULES)?, ln))
            }
            // With one antecedent there is nothing to combine, and a
            // Sugeno system's implication and aggregation do not enter
            // its weighted average of constants.
            "andmethod" | "ormethod" | "impmethod" | "aggmethod" => {}
            "defuzzmethod" => {
                let d = unquote(value).to_ascii_lowercase();
                match d.as_str() {
                    "wtaver" => self.defuzz = Some(ln),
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
        }
        Ok(())
    }

    /// Refuses a `[System]` (its header on `line`) that does not say it is a
    /// Sugeno system averaging its rules: nothing is assumed.
    fn check(&self, line: usize) -> Result<(), Error> {
        if self.ty.is_none() {
            return Err(Error::new(
                line,
                "[System] has no Type (only 'sugeno' is supported)".into(),
            ));
        }
        if self.defuzz.is_none() {
            return Err(Error::new(
                line,
                "[System] has no DefuzzMethod (only 'wtaver' is supported)".into(),
            ));
        }
        Ok(())
    }
}

/// A membership function as read: (line, name, type, parameters).
type RawMf = (usize, String, String, Vec<f64>);

/// A variable section being read: `[Input1]` or `[Output1]`.
struct Var {
    /// `[Input1]` rather than `[Output1]`: only the output has a default and
    /// its locks.
    is_in: bool,
    name: Option<String>,
    range: Option<(f64, f64)>,
    num_mfs: Option<(usize, usize)>,
    lock: Option<usize>,
    /// (index k of `MFk`, line, name, type, parameters).
    mfs: Vec<(usize, usize, String, String, Vec<f64>)>,
}

impl Var {
    /// An empty `[Input1]` (`is_in`) or `[Output1]`.
    fn new(is_in: bool) -> Var {
        Var {
            is_in,
            name: None,
            range: None,
            num_mfs: None,
            lock: None,
            mfs: Vec::new(),
        }
    }

    /// The section's header, as the messages name it.
    fn title(&self) -> &'static str {
        if self.is_in {
            "[Input1]"
        } else {
            "[Output1]"
        }
    }

    /// Reads one `Key=value` line of the section (`key_raw` as written);
    /// keys accepted but ignored add to `warnings`.
    fn line(
        &mut self,
        ln: usize,
        key_raw: &str,
        value: &str,
        warnings: &mut Vec<Warning>,
    ) -> Result<(), Error> {
        let key = key_raw.to_ascii_lowercase();
        let is_in = self.is_in;
        let sname = self.title();
        match key.as_str() {
            "name" => self.name = Some(text::label(unquote(value), ln)?),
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
                self.range = Some((r[0], r[1]));
            }
            "nummfs" => {
                self.num_mfs = Some((count(unquote(value), ln, "NumMFs", 1, MAX_TERMS)?, ln))
            }
            "enabled" => {
                if !switch(value, ln, "Enabled")? {
                    return Err(Error::new(
                        ln,
                        format!("Enabled=0 (a disabled variable in {sname}) is unsupported"),
                    ));
                }
            }
            "lockrange" => {
                self.lock = switch(value, ln, "LockRange")?.then_some(ln);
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
                if let Some(prev) = self.mfs.iter().find(|m| m.0 == k) {
                    return Err(Error::new(
                        ln,
                        format!("MF{k} defined twice (first on line {})", prev.1),
                    ));
                }
                let (n, t, p) = mf_value(value, ln)?;
                self.mfs.push((k, ln, n, t, p));
            }
            _ => {
                return Err(Error::new(
                    ln,
                    format!("unknown key {} in {sname}", clip(key_raw)),
                ))
            }
        }
        Ok(())
    }

    /// The MFs in index order (the section's header is on `sec_line`),
    /// checked against `NumMFs`.
    fn sorted_mfs(&self, sec_line: usize) -> Result<Vec<RawMf>, Error> {
        let sname = self.title();
        let mut mfs: Vec<_> = self.mfs.iter().collect();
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
        if let Some((n, ln)) = self.num_mfs {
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

    /// The variable, once its MFs are taken: a range is required, a name is
    /// not (MATLAB's default names stand in).
    fn variable(self, sec_line: usize) -> Result<Variable, Error> {
        let range = self
            .range
            .ok_or_else(|| Error::new(sec_line, format!("{} has no Range", self.title())))?;
        let name = self
            .name
            .unwrap_or_else(|| if self.is_in { "input1" } else { "output1" }.into());
        Ok(Variable {
            name,
            range,
            lock: self.lock,
        })
    }
}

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

/// Exactly `n` parameters for type `t`.
fn arity(t: &str, p: &[f64], n: usize, ln: usize) -> Result<(), Error> {
    if p.len() != n {
        return Err(Error::new(
            ln,
            format!("'{t}' takes {n} parameters, got {}", p.len()),
        ));
    }
    Ok(())
}

/// An input MF in the core's parameterisation, its type looked up in the
/// crate's shape table.
fn input_shape(t: &str, p: &[f64], ln: usize) -> Result<Membership, Error> {
    if t == "constant" || t == "linear" {
        return Err(Error::new(
            ln,
            format!("'{t}' is an output function, not an input membership function"),
        ));
    }
    let what = format!("membership function type '{}'", clip(t));
    let row = shape::named(Format::Fis, t, ln, &what)?;
    arity(t, p, row.arity, ln)?;
    row.read(Format::Fis, p, ln, &format!("'{t}'"))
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
