//! # fuzzynav-engine — a fuzzy engine as general as fuzzylite's (spec §16)
//!
//! Mamdani, Takagi–Sugeno (zero and first order), Tsukamoto and fuzzylite's
//! hybrid engines (outputs of different kinds in one engine); any number of
//! inputs and outputs; rules with `and`, `or`, parentheses, hedges and
//! weights; every T-norm, S-norm, activation method and defuzzifier of
//! fuzzylite, and every term but `Function`.
//!
//! **Numbers as pyfuzzylite 8.0.6 computes them.** Each formula is written
//! in pyfuzzylite's order of operations, NaN is handled where numpy handles
//! it (`minimum`/`maximum` propagate it, an activated degree of NaN counts
//! as 0), the integral defuzzifiers sample the same midpoints and sum them
//! pairwise as numpy does, and `lock-range`, `lock-previous` and `default`
//! apply in the same order. The test command compares it with pyfuzzylite
//! on the fixtures in `tests/fixtures/` (scripts/engine-vs-fuzzylite.py).
//!
//! Readers: [`fll::parse`] (fuzzylite's language) and [`fis::parse`]
//! (MATLAB's text format, read as fuzzylite's `FisImporter` reads it).
//! Everything they cannot run is refused with an [`Error`] naming the line
//! and the feature.
//!
//! The crate does no I/O and depends only on `libm`, so it builds for
//! wasm32; the core does not depend on it (the paper's controller keeps its
//! own fast path, bit for bit).

pub mod edit;
mod engine;
pub mod fis;
pub mod fll;
mod math;
pub mod ops;
mod output;
mod rules;
pub mod term;
mod text;
pub mod write;

pub use engine::{
    Activation, Comparator, Conclusion, Defuzzifier, Engine, Expr, Firing, InputVariable, Integral,
    OutputVariable, Rule, RuleBlock, VarRef, Variable, WeightedType,
};
pub use ops::{Hedge, SNorm, TNorm};
pub use term::{Shape, Term};

/// A refusal: the 1-based line it concerns and what is wrong there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    /// 1-based line number (the first line for the file as a whole).
    pub line: usize,
    /// What is unsupported or wrong, in one line.
    pub message: String,
}

impl Error {
    /// An error at `line`.
    pub fn new(line: usize, message: impl Into<String>) -> Error {
        Error {
            line,
            message: message.into(),
        }
    }
}

impl std::fmt::Display for Error {
    /// `LINE: message`, always one line.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: {}",
            self.line,
            self.message.replace(['\r', '\n'], " ")
        )
    }
}

impl std::error::Error for Error {}

/// Whether [`parse`] reads the file as FIS: if `file_name` ends in `.fis`
/// (any case); not if it ends in `.fll`; else by its first significant line
/// (`[System]` → FIS, anything else → FLL).
pub fn is_fis(file_name: &str, text: &str) -> bool {
    let lower = file_name.to_ascii_lowercase();
    if lower.ends_with(".fis") || lower.ends_with(".fll") {
        return lower.ends_with(".fis");
    }
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with(['%', '#']))
        .is_some_and(|l| l.starts_with('['))
}

/// Reads an engine from a file's text, as FIS or FLL by [`is_fis`].
pub fn parse(file_name: &str, text: &str) -> Result<Engine, Error> {
    if is_fis(file_name, text) {
        fis::parse(text)
    } else {
        fll::parse(text)
    }
}
