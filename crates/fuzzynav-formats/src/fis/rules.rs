//! The `[Rules]` section of a FIS file: each line read as a rule in the
//! indexed form `1, 1 (1) : 1` or the verbose and symbolic forms, then every
//! rule resolved against the variables once the whole file is read (a rule
//! may name a membership function defined further down).

use crate::model::{Constant, Rule, Set};
use crate::text::{self, clip, MAX_RULES, MAX_TERMS};
use crate::Error;

/// The rules as read, each with its line, not yet resolved.
#[derive(Default)]
pub(super) struct Rules(Vec<(usize, RawRule)>);

impl Rules {
    /// Reads one line of `[Rules]`: the verbose and symbolic forms start with
    /// `If` or with `(` and an `==` or `=>`; anything else is the indexed form.
    pub(super) fn line(&mut self, l: &str, ln: usize) -> Result<(), Error> {
        if self.0.len() >= MAX_RULES {
            return Err(Error::new(ln, format!("more than {MAX_RULES} rules")));
        }
        let first = l
            .split_whitespace()
            .next()
            .unwrap_or("")
            .to_ascii_lowercase();
        let r = if first == "if" || l.starts_with('(') && (l.contains("==") || l.contains("=>")) {
            named_rule(l, ln)?
        } else {
            indexed_rule(l, ln)?
        };
        self.0.push((ln, r));
        Ok(())
    }

    /// The rules against the variables: `NumRules` (with its line) must
    /// count them, there must be one (`rules_line` is blamed if not), and
    /// each index or name must find its input set and output constant.
    pub(super) fn resolve(
        self,
        num_rules: Option<(usize, usize)>,
        rules_line: usize,
        sets: &[(usize, Set)],
        consequents: &[Constant],
        in_name: &str,
        out_name: &str,
    ) -> Result<Vec<Rule>, Error> {
        let rules = self.0;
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
        let set_names: Vec<&str> = sets.iter().map(|(_, s)| s.label.as_str()).collect();
        let out_names: Vec<&str> = consequents.iter().map(|c| c.label.as_str()).collect();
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
                        set: text::named_once(&set_names, &set, ln, "input MF", '"')?,
                        consequent: text::named_once(
                            &out_names,
                            &consequent,
                            ln,
                            "output MF",
                            '"',
                        )?,
                        weight,
                    }
                }
            };
            out_rules.push(rule);
        }
        Ok(out_rules)
    }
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
