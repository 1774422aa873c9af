//! Printing a model as a FIS file.

use crate::model::Model;
use crate::shape;
use crate::text;
use crate::Format;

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
        let (t, p) = shape::written(Format::Fis, &set.shape);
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
