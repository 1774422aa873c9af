//! Spec §16 on the robot: a fuzzy controller of any shape the general engine
//! runs (Mamdani, Takagi–Sugeno, several inputs), written in a scenario as
//! FLL text and reading the signals the world computes.
//!
//! Only with the crate's `engine` feature. The page's lean first-frame
//! module leaves it off, so the general engine loads with the whole module;
//! the command line and the whole module turn it on.

use crate::signals::Signals;
use fuzzynav_engine::Engine;

/// The names an input may have, and the signal each binds it to: the short
/// names of spec §16 (`e`, `de`, `d`, `g`) and the signals' own.
pub const BINDINGS: [(&str, usize); 8] = [
    ("e", 0),
    ("de", 1),
    ("d", 2),
    ("g", 3),
    ("heading_error", 0),
    ("heading_error_rate", 1),
    ("obstacle_distance", 2),
    ("goal_distance", 3),
];

/// The signal an input of this name reads, as an index into
/// [`Signals::NAMES`].
pub fn binding(name: &str) -> Option<usize> {
    BINDINGS.iter().find(|(n, _)| *n == name).map(|(_, i)| *i)
}

/// A compiled general controller: the engine, which signal each input
/// reads, and which output is ω. It keeps the engine's state between steps
/// (an output's `lock-previous` sees the step before), so it lives in the
/// robot and is cloned with the world.
#[derive(Clone, Debug)]
pub struct GeneralLaw {
    engine: Engine,
    signal_of_input: Vec<usize>,
    output: usize,
    /// The FLL text it was compiled from: what makes two laws the same.
    text: String,
}

impl PartialEq for GeneralLaw {
    fn eq(&self, other: &Self) -> bool {
        self.text == other.text
    }
}

impl GeneralLaw {
    /// Reads FLL text and binds it: every input by its name to a signal,
    /// ω to the output named `omega` or `w`, else to the only output. The
    /// error is one line that reads after the field's path: the line the
    /// engine could not read and why, or what is unbound.
    pub fn compile(text: &str) -> Result<GeneralLaw, String> {
        let engine = fuzzynav_engine::fll::parse(text)
            .map_err(|e| format!("cannot be read at line {}: {}", e.line, e.message))?;
        Self::bind(engine, text.to_string())
    }

    /// Binds a parsed engine (see [`GeneralLaw::compile`]).
    pub fn bind(engine: Engine, text: String) -> Result<GeneralLaw, String> {
        let signal_of_input = engine
            .inputs
            .iter()
            .map(|v| {
                binding(&v.var.name).ok_or_else(|| {
                    format!(
                        "has input {}, which is bound to no signal: name it e, de, d or g (or heading_error, heading_error_rate, obstacle_distance, goal_distance)",
                        v.var.name
                    )
                })
            })
            .collect::<Result<Vec<usize>, String>>()?;
        if engine.inputs.is_empty() {
            return Err("has no input: a controller reads at least one signal".into());
        }
        let output = match engine
            .outputs
            .iter()
            .position(|o| o.var.name == "omega" || o.var.name == "w")
        {
            Some(o) => o,
            None if engine.outputs.len() == 1 => 0,
            None if engine.outputs.is_empty() => {
                return Err("has no output: one output is the robot's omega".into())
            }
            None => {
                let names: Vec<&str> = engine.outputs.iter().map(|o| &*o.var.name).collect();
                return Err(format!(
                    "has {} outputs ({}): name the one that steers omega or w",
                    names.len(),
                    names.join(", ")
                ));
            }
        };
        Ok(GeneralLaw {
            engine,
            signal_of_input,
            output,
            text,
        })
    }

    /// The FLL text it runs.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The engine it runs.
    pub fn engine(&self) -> &Engine {
        &self.engine
    }

    /// Which signal (index into [`Signals::NAMES`]) each input reads.
    pub fn signals_read(&self) -> &[usize] {
        &self.signal_of_input
    }

    /// The index of the output that is ω.
    pub fn omega_output(&self) -> usize {
        self.output
    }

    /// The engine's ω for these signals (not yet clamped; NaN if it gives
    /// NaN, for example when no rule fires and the output has no default).
    pub fn command(&mut self, s: &Signals) -> f64 {
        for (i, &k) in self.signal_of_input.iter().enumerate() {
            self.engine.set_input(i, s.at(k));
        }
        self.engine.process();
        self.engine.output(self.output)
    }
}
