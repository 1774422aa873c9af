//! The one place that knows the core's controller type: a [`Model`] to and
//! from `fuzzynav::FuzzyController`, and the import/export entry points the
//! CLI and the page share.

use crate::model::{Constant, Model, Rule, Set, Variable};
use crate::{text, Error, Format, Warning};
use fuzzynav::{format_number as num, FuzzyController, FuzzySet, Scenario};
use std::f64::consts::FRAC_PI_2;

/// A scenario with an imported controller, and what the user should know.
#[derive(Clone, Debug)]
pub struct Imported {
    /// The `--into` scenario with its `fuzzy` replaced; validated.
    pub scenario: Scenario,
    /// Warnings, one line each.
    pub warnings: Vec<Warning>,
}

/// How far a file's input range may be from ±π/2 and still count as the
/// playground's universe (the core's, which the editor's flag uses too).
const RANGE_TOLERANCE: f64 = fuzzynav::fuzzy::limits::UNIVERSE_TOLERANCE;

/// Reads a `.fis` or `.fll` file (format from `file_name`'s extension, else
/// from its first line) and puts its controller into a copy of `into`.
pub fn import_into(bytes: &[u8], file_name: &str, into: &Scenario) -> Result<Imported, Error> {
    if bytes.len() > text::MAX_FILE_BYTES {
        return Err(text::too_large());
    }
    let src = text::decode(bytes)?;
    let format = Format::detect(file_name, src)?;
    let (model, mut warnings) = format.parse(src)?;
    let mut scenario = into.clone();
    scenario.fuzzy = to_core(&model);
    scenario.raise_version();
    if let Err(e) = scenario.validate() {
        // The parsers check the bounds the files' formats imply; this catches
        // the core's own limits (e.g. a bell's slope), on the set's line.
        return Err(Error::new(
            error_line(&model, &e.path),
            format!("the playground refuses this controller: {e}"),
        ));
    }
    let (lo, hi) = model.input.range;
    if (lo + FRAC_PI_2).abs() > RANGE_TOLERANCE || (hi - FRAC_PI_2).abs() > RANGE_TOLERANCE {
        warnings.push(Warning::new(
            0,
            format!(
                "the input range [{}, {}] is not [−π/2, π/2]: the parameters are imported unscaled, as radians of heading error",
                num(lo),
                num(hi)
            ),
        ));
    }
    if let Some(ln) = model.input.lock {
        if lo > -FRAC_PI_2 + RANGE_TOLERANCE || hi < FRAC_PI_2 - RANGE_TOLERANCE {
            warnings.push(Warning::new(
                ln,
                format!(
                    "the file clamps e to its range [{}, {}]; the playground clamps e to [−π/2, π/2] instead",
                    num(lo),
                    num(hi)
                ),
            ));
        }
    }
    if let Some(ln) = model.output.lock {
        let (olo, ohi) = model.output.range;
        if model
            .consequents
            .iter()
            .any(|c| c.value < olo || c.value > ohi)
        {
            warnings.push(Warning::new(
                ln,
                format!(
                    "the file clamps ω to its range [{}, {}], which some consequents exceed; the playground clamps ω to ±omega_max instead",
                    num(olo),
                    num(ohi)
                ),
            ));
        }
    }
    let omega_max = scenario.robot.omega_max;
    for c in &model.consequents {
        if c.value.abs() > omega_max {
            warnings.push(Warning::new(
                0,
                format!(
                    "consequent {} = {} exceeds omega_max = {omega_max}: ω is clamped to ±omega_max",
                    c.label, c.value
                ),
            ));
        }
    }
    Ok(Imported { scenario, warnings })
}

/// The scenario's controller as a model: input e on [−π/2, π/2], output ω
/// on ±omega_max, and the rules explicit (set i → consequent i, weight 1
/// when the document has none).
pub fn model_of(scenario: &Scenario) -> Model {
    let f = &scenario.fuzzy;
    let w = scenario.robot.omega_max;
    let implicit = f.rules.is_none();
    let set_names = text::safe_names(f.sets.iter().map(|s| s.label.as_str()), text::SET_PREFIX);
    Model {
        name: scenario.name.clone(),
        input: Variable {
            name: "e".into(),
            range: (-FRAC_PI_2, FRAC_PI_2),
            lock: None,
        },
        output: Variable {
            name: "omega".into(),
            range: (-w, w),
            lock: None,
        },
        sets: f
            .sets
            .iter()
            .map(|s| Set {
                label: s.label.clone(),
                shape: s.membership,
            })
            .collect(),
        // Consequents have no labels in the document. With implicit rules
        // there is one per set: name it as its set is written in the file
        // (the label made safe, so the name is the same on every export);
        // otherwise y1, y2, …
        consequents: f
            .consequents
            .iter()
            .enumerate()
            .map(|(j, y)| Constant {
                label: match (implicit, set_names.get(j)) {
                    (true, Some(s)) => s.clone(),
                    _ => format!("y{}", j + 1),
                },
                value: *y,
            })
            .collect(),
        rules: f
            .effective_rules()
            .into_iter()
            .map(|r| Rule {
                set: r.set,
                consequent: r.consequent,
                weight: r.weight,
            })
            .collect(),
        set_lines: vec![0; f.sets.len()],
    }
}

/// The scenario's controller printed in `format` (what `fuzzynav export`
/// prints and the page's Export buttons download).
pub fn export(scenario: &Scenario, format: Format) -> String {
    format.write(&model_of(scenario))
}

/// A model as the core's controller. Rules that are exactly "set i →
/// consequent i, weight 1" for every set become the implicit rules (no
/// `rules` field): the same controller, on the core's fast path, and the
/// document the playground's own export came from.
fn to_core(m: &Model) -> FuzzyController {
    let sets = m
        .sets
        .iter()
        .map(|s| FuzzySet {
            label: s.label.clone(),
            membership: s.shape,
        })
        .collect();
    let rules = if m.rules_are_identity() {
        None
    } else {
        Some(
            m.rules
                .iter()
                .map(|r| fuzzynav::Rule {
                    set: r.set,
                    consequent: r.consequent,
                    weight: r.weight,
                })
                .collect(),
        )
    };
    FuzzyController {
        sets,
        consequents: m.consequents.iter().map(|c| c.value).collect(),
        rules,
    }
}

/// The line a core validation error is about: the set's, when the error
/// names `sets[i]`; else the first set's.
fn error_line(m: &Model, path: &str) -> usize {
    let first = m.set_lines.first().copied().unwrap_or(1).max(1);
    path.split_once("sets[")
        .and_then(|(_, r)| r.split(']').next())
        .and_then(|i| i.parse::<usize>().ok())
        .and_then(|i| m.set_lines.get(i).copied())
        .filter(|&l| l > 0)
        .unwrap_or(first)
}
