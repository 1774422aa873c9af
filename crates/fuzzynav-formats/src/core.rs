//! The one place that knows the core's controller type: a [`Model`] to and
//! from `fuzzynav::FuzzyController`, and the import/export entry points the
//! CLI and the page share.

use crate::model::{Constant, Model, Rule, Set, Shape, Variable};
use crate::{text, Error, Format, Warning};
use fuzzynav::{FuzzyController, FuzzySet, Scenario};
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
/// playground's universe: files written with 4 decimals (±1.5708) do.
const RANGE_TOLERANCE: f64 = 1e-4;

/// Reads a `.fis` or `.fll` file (format from `file_name`'s extension, else
/// from its first line) and puts its controller into a copy of `into`.
pub fn import_into(bytes: &[u8], file_name: &str, into: &Scenario) -> Result<Imported, Error> {
    if bytes.len() > text::MAX_FILE_BYTES {
        let line = 1 + bytes[..text::MAX_FILE_BYTES]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        return Err(Error::new(
            line,
            format!(
                "the file is longer than {} bytes: not a controller file",
                text::MAX_FILE_BYTES
            ),
        ));
    }
    let src = text::decode(bytes)?;
    let format = Format::detect(file_name, src)?;
    let (model, mut warnings) = format.parse(src)?;
    let fuzzy = to_core(&model)?;
    let mut scenario = into.clone();
    scenario.fuzzy = fuzzy;
    if let Err(e) = scenario.validate() {
        // The parsers check every bound they know of; this only catches a
        // core limit they do not, and says which set it is about.
        let line = model.set_lines.first().copied().unwrap_or(1);
        return Err(Error::new(
            line,
            format!("the core refuses this controller: {e}"),
        ));
    }
    let (lo, hi) = model.input.range;
    if (lo + FRAC_PI_2).abs() > RANGE_TOLERANCE || (hi - FRAC_PI_2).abs() > RANGE_TOLERANCE {
        warnings.push(Warning::new(
            0,
            format!(
                "the input range [{lo}, {hi}] is not [−π/2, π/2]: the parameters are imported unscaled, as radians of heading error"
            ),
        ));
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
/// on ±omega_max, and the rules explicit (set i → consequent i when the
/// document has none).
pub fn model_of(scenario: &Scenario) -> Model {
    let f = &scenario.fuzzy;
    let w = scenario.robot.omega_max;
    Model {
        name: scenario.name.clone(),
        input: Variable {
            name: "e".into(),
            range: (-FRAC_PI_2, FRAC_PI_2),
        },
        output: Variable {
            name: "omega".into(),
            range: (-w, w),
        },
        sets: f
            .sets
            .iter()
            .map(|s| Set {
                label: s.label.clone(),
                shape: Shape::Gaussian {
                    center: s.center,
                    width: s.width,
                },
            })
            .collect(),
        // Without explicit rules the consequents are one per set: name them
        // after their sets, as the rule viewer does.
        consequents: f
            .consequents
            .iter()
            .zip(&f.sets)
            .map(|(y, s)| Constant {
                label: s.label.clone(),
                value: *y,
            })
            .collect(),
        rules: (0..f.sets.len().min(f.consequents.len()))
            .map(|i| Rule {
                set: i,
                consequent: i,
                weight: 1.0,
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

/// A model as the core's controller, or why the core cannot hold it.
fn to_core(m: &Model) -> Result<FuzzyController, Error> {
    let mut sets = Vec::with_capacity(m.sets.len());
    for (i, s) in m.sets.iter().enumerate() {
        let line = m.set_lines.get(i).copied().unwrap_or(1);
        match s.shape {
            Shape::Gaussian { center, width } => sets.push(FuzzySet {
                label: s.label.clone(),
                center,
                width,
            }),
            other => {
                return Err(Error::new(
                    line,
                    format!(
                        "{} sets are not supported by this build's core (only Gaussian)",
                        other.name()
                    ),
                ))
            }
        }
    }
    if !m.rules_are_identity() {
        let line = m.set_lines.first().copied().unwrap_or(1);
        return Err(Error::new(
            line,
            "rules other than set i → consequent i with weight 1 are not supported by this build's core".into(),
        ));
    }
    Ok(FuzzyController {
        sets,
        consequents: m.consequents.iter().map(|c| c.value).collect(),
    })
}
