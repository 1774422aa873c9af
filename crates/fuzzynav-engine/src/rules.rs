//! fuzzylite's rule language, parsed as pyfuzzylite 8.0.6 parses it:
//! `if ANTECEDENT then CONSEQUENT [with WEIGHT]`, the antecedent turned to
//! postfix (`and` binds tighter than `or`, both left-associative,
//! parentheses group) and read by the same state machine, so the same
//! words mean the same thing (a hedge name wins over a term of that name).

use crate::engine::{Conclusion, Engine, Expr, Rule, VarRef};
use crate::ops::Hedge;

/// Parses one rule against the engine's variables, or says what is wrong.
pub fn parse(text: &str, engine: &Engine) -> Result<Rule, String> {
    let rule = text.split('#').next().unwrap_or("");
    let mut antecedent: Vec<&str> = Vec::new();
    let mut consequent: Vec<&str> = Vec::new();
    let mut weight = 1.0;
    #[derive(PartialEq)]
    enum S {
        Begin,
        If,
        Then,
        With,
        End,
    }
    let mut state = S::Begin;
    for tok in rule.split_whitespace() {
        match state {
            S::Begin => {
                if tok == "if" {
                    state = S::If;
                } else {
                    return Err(format!(
                        "expected `if`, found \"{}\"",
                        crate::text::clip(tok)
                    ));
                }
            }
            S::If => {
                if tok == "then" {
                    state = S::Then;
                } else {
                    antecedent.push(tok);
                }
            }
            S::Then => {
                if tok == "with" {
                    state = S::With;
                } else {
                    consequent.push(tok);
                }
            }
            S::With => {
                weight = tok.parse::<f64>().map_err(|_| {
                    format!(
                        "the rule weight \"{}\" is not a number",
                        crate::text::clip(tok)
                    )
                })?;
                state = S::End;
            }
            S::End => {
                return Err(format!(
                    "unexpected \"{}\" after the weight",
                    crate::text::clip(tok)
                ))
            }
        }
    }
    match state {
        S::Begin => return Err("expected an if-then rule, found nothing".into()),
        S::If => return Err("expected `then`".into()),
        S::With => return Err("expected the rule weight after `with`".into()),
        _ => {}
    }
    if antecedent.is_empty() {
        return Err("the rule has no antecedent".into());
    }
    if consequent.is_empty() {
        return Err("the rule has no consequent".into());
    }
    Ok(Rule {
        antecedent: parse_antecedent(&antecedent.join(" "), engine)?,
        consequent: parse_consequent(&consequent, engine)?,
        weight,
        text: text.trim().to_string(),
    })
}

/// The antecedent's tokens in postfix order (shunting-yard over `and`/`or`).
fn postfix(text: &str) -> Result<Vec<String>, String> {
    let spaced = text.replace('(', " ( ").replace(')', " ) ");
    let mut queue: Vec<String> = Vec::new();
    let mut stack: Vec<&str> = Vec::new();
    let prec = |t: &str| match t {
        "and" => 60,
        "or" => 50,
        _ => 0,
    };
    for tok in spaced.split_whitespace() {
        match tok {
            "and" | "or" => {
                while let Some(&top) = stack.last() {
                    if top != "(" && prec(tok) <= prec(top) {
                        queue.push(stack.pop().unwrap_or_default().to_string());
                    } else {
                        break;
                    }
                }
                stack.push(tok);
            }
            "(" => stack.push(tok),
            ")" => {
                while let Some(&top) = stack.last() {
                    if top == "(" {
                        break;
                    }
                    queue.push(stack.pop().unwrap_or_default().to_string());
                }
                if stack.pop() != Some("(") {
                    return Err("mismatched parentheses".into());
                }
            }
            _ => queue.push(tok.to_string()),
        }
    }
    while let Some(top) = stack.pop() {
        if top == "(" {
            return Err("mismatched parentheses".into());
        }
        queue.push(top.to_string());
    }
    Ok(queue)
}

/// A variable of the engine by name, as pyfuzzylite's dictionary of inputs
/// then outputs finds it: the last of that name, an output before an input.
fn variable(engine: &Engine, name: &str) -> Option<VarRef> {
    if let Some(o) = engine.outputs.iter().rposition(|v| v.var.name == name) {
        return Some(VarRef::Output(o));
    }
    engine
        .inputs
        .iter()
        .rposition(|v| v.var.name == name)
        .map(VarRef::Input)
}

fn parse_antecedent(text: &str, engine: &Engine) -> Result<Expr, String> {
    const VAR: u8 = 1;
    const IS: u8 = 2;
    const HEDGE: u8 = 4;
    const TERM: u8 = 8;
    const AND_OR: u8 = 16;
    let mut state = VAR;
    let mut stack: Vec<Expr> = Vec::new();
    // The proposition being read: its variable and hedges.
    let mut current: Option<(VarRef, Vec<Hedge>)> = None;
    let vars = |r: VarRef| match r {
        VarRef::Input(i) => &engine.inputs[i].var,
        VarRef::Output(o) => &engine.outputs[o].var,
    };
    for tok in postfix(text)? {
        let tok = tok.as_str();
        if state & VAR != 0 {
            if let Some(v) = variable(engine, tok) {
                current = Some((v, Vec::new()));
                state = IS;
                continue;
            }
        }
        if state & IS != 0 && tok == "is" {
            state = HEDGE | TERM;
            continue;
        }
        if state & HEDGE != 0 {
            if let Some(h) = Hedge::from_name(tok) {
                let (v, hs) = current.as_mut().ok_or("a hedge without a variable")?;
                hs.push(h);
                if h == Hedge::Any {
                    stack.push(Expr::Prop {
                        var: *v,
                        hedges: hs.clone(),
                        term: None,
                    });
                    state = VAR | AND_OR;
                } else {
                    state = HEDGE | TERM;
                }
                continue;
            }
        }
        if state & TERM != 0 {
            let (v, hs) = current.as_ref().ok_or("a term without a variable")?;
            if let Some(t) = vars(*v).term_index(tok) {
                stack.push(Expr::Prop {
                    var: *v,
                    hedges: hs.clone(),
                    term: Some(t),
                });
                state = VAR | AND_OR;
                continue;
            }
        }
        if state & AND_OR != 0 && (tok == "and" || tok == "or") {
            let (Some(r), Some(l)) = (stack.pop(), stack.pop()) else {
                return Err(format!("`{tok}` needs two propositions"));
            };
            let (l, r) = (Box::new(l), Box::new(r));
            stack.push(if tok == "and" {
                Expr::And(l, r)
            } else {
                Expr::Or(l, r)
            });
            state = VAR | AND_OR;
            continue;
        }
        let tok = crate::text::clip(tok);
        if state & (VAR | AND_OR) != 0 {
            return Err(format!("expected an input or output variable, `and` or `or`, found \"{tok}\" (no such variable)"));
        }
        if state & IS != 0 {
            return Err(format!("expected `is`, found \"{tok}\""));
        }
        let v = current
            .as_ref()
            .map(|(v, _)| vars(*v).name.as_str())
            .unwrap_or("");
        return Err(format!(
            "expected a hedge or a term of {v}, found \"{tok}\" (no such term)"
        ));
    }
    if state & (VAR | AND_OR) == 0 {
        return Err("the antecedent ends before its term".into());
    }
    match (stack.pop(), stack.is_empty()) {
        (Some(e), true) => Ok(e),
        _ => Err("the antecedent is not one expression (missing `and`/`or`?)".into()),
    }
}

fn parse_consequent(tokens: &[&str], engine: &Engine) -> Result<Vec<Conclusion>, String> {
    const VAR: u8 = 1;
    const IS: u8 = 2;
    const HEDGE: u8 = 4;
    const TERM: u8 = 8;
    const AND: u8 = 16;
    let mut state = VAR;
    let mut out: Vec<Conclusion> = Vec::new();
    let mut current: Option<(usize, Vec<Hedge>)> = None;
    for &tok in tokens {
        if state & VAR != 0 {
            if let Some(o) = engine.outputs.iter().rposition(|v| v.var.name == tok) {
                current = Some((o, Vec::new()));
                state = IS;
                continue;
            }
        }
        if state & IS != 0 && tok == "is" {
            state = HEDGE | TERM;
            continue;
        }
        if state & HEDGE != 0 {
            if let Some(h) = Hedge::from_name(tok) {
                if let Some((_, hs)) = current.as_mut() {
                    hs.push(h);
                }
                state = HEDGE | TERM;
                continue;
            }
        }
        if state & TERM != 0 {
            if let Some((o, hs)) = current.as_ref() {
                if let Some(t) = engine.outputs[*o].var.term_index(tok) {
                    out.push(Conclusion {
                        output: *o,
                        hedges: hs.clone(),
                        term: t,
                    });
                    state = AND;
                    continue;
                }
            }
        }
        if state & AND != 0 && tok == "and" {
            state = VAR;
            continue;
        }
        let tok = crate::text::clip(tok);
        if state & VAR != 0 {
            return Err(format!(
                "the consequent expected an output variable, found \"{tok}\" (no such output)"
            ));
        }
        if state & IS != 0 {
            return Err(format!("the consequent expected `is`, found \"{tok}\""));
        }
        if state & (HEDGE | TERM) != 0 {
            let v = current
                .as_ref()
                .map(|(o, _)| engine.outputs[*o].var.name.as_str())
                .unwrap_or("");
            return Err(format!(
                "the consequent expected a hedge or a term of {v}, found \"{tok}\" (no such term)"
            ));
        }
        return Err(format!("unexpected \"{tok}\" in the consequent"));
    }
    if state & AND == 0 {
        return Err("the consequent ends before its term".into());
    }
    Ok(out)
}
