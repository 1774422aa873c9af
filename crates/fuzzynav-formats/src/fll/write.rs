//! Printing a model as an FLL file.

use crate::model::Model;
use crate::shape;
use crate::text;
use crate::Format;

/// Prints a model as an FLL file (fuzzylite 6 dialect, which fuzzylite 6, 7
/// and pyfuzzylite 8 read). Both `lock-range`s are on, so fuzzylite clamps
/// e to the input range and ω to the output range exactly as the playground
/// does; `aggregation: none` makes its grouping of rules that share a
/// consequent a plain sum, our Σ.
pub fn write(m: &Model) -> String {
    use std::fmt::Write as _;
    let set_names = text::safe_names(m.sets.iter().map(|s| s.label.as_str()), text::SET_PREFIX);
    let out_names = text::safe_names(m.consequents.iter().map(|c| c.label.as_str()), "y");
    let in_name = text::safe_names([m.input.name.as_str()], "in").remove(0);
    let mut out_name = text::safe_names([m.output.name.as_str()], "out").remove(0);
    if out_name == in_name {
        out_name.push_str("_out");
    }
    let mut s = String::new();
    let _ = writeln!(s, "Engine: {}", text::safe_title(&m.name));
    let _ = writeln!(s, "InputVariable: {in_name}");
    let _ = writeln!(s, "  enabled: true");
    let _ = writeln!(s, "  range: {} {}", m.input.range.0, m.input.range.1);
    let _ = writeln!(s, "  lock-range: true");
    for (set, name) in m.sets.iter().zip(&set_names) {
        let (class, p) = shape::written(Format::Fll, &set.shape);
        let p: Vec<String> = p.iter().map(|v| format!("{v}")).collect();
        let _ = writeln!(s, "  term: {name} {class} {}", p.join(" "));
    }
    let _ = writeln!(s, "OutputVariable: {out_name}");
    let _ = writeln!(s, "  enabled: true");
    let _ = writeln!(s, "  range: {} {}", m.output.range.0, m.output.range.1);
    let _ = writeln!(s, "  lock-range: true");
    let _ = writeln!(s, "  aggregation: none");
    let _ = writeln!(s, "  defuzzifier: WeightedAverage TakagiSugeno");
    let _ = writeln!(s, "  default: nan");
    let _ = writeln!(s, "  lock-previous: false");
    for (c, name) in m.consequents.iter().zip(&out_names) {
        let _ = writeln!(s, "  term: {name} Constant {}", c.value);
    }
    let _ = writeln!(s, "RuleBlock: rules");
    let _ = writeln!(s, "  enabled: true");
    let _ = writeln!(s, "  conjunction: none");
    let _ = writeln!(s, "  disjunction: none");
    let _ = writeln!(s, "  implication: none");
    let _ = writeln!(s, "  activation: General");
    for r in &m.rules {
        let w = if r.weight == 1.0 {
            String::new()
        } else {
            format!(" with {}", r.weight)
        };
        let _ = writeln!(
            s,
            "  rule: if {in_name} is {} then {out_name} is {}{w}",
            set_names[r.set], out_names[r.consequent]
        );
    }
    s
}
