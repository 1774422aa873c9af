//! # fuzzynav-formats — controller files in and out (spec §10)
//!
//! MATLAB's text `.fis` ([`fis`]) and fuzzylite's `.fll` ([`fll`]): parsers
//! and writers on `&str`, hand-written, with no I/O and no dependency beyond
//! the core, so the CLI and the page (wasm32) run the same code and print the
//! same bytes.
//!
//! Accepted: a zero-order Sugeno controller with one input, one output,
//! constant consequents, weighted-average defuzzification and one antecedent
//! per rule (any set → any consequent, with a weight). Everything else is
//! refused with an [`Error`] that names the line: `LINE: what is wrong`.
//! Nothing is guessed: a file is taken as written or not at all.
//!
//! **Gaussians.** MATLAB's `gaussmf` and fuzzylite's `Gaussian` are
//! `exp(−(x − c)²/(2σ²))`; the playground's (the paper's Eq. 8) is
//! `exp(−((e − c)/width)²)`. So reading gives `width = σ·√2`, and writing
//! gives `σ = width/√2`.
//!
//! Both parsers produce a [`model::Model`]; `core.rs` alone maps a model to
//! and from the core's controller.
//! Each format is a reader (`read.rs`) and a writer (`write.rs`); the
//! shapes' names, parameter counts and orders in both are one table
//! (`shape.rs`), so the two formats cannot disagree on a shape.

mod core;
pub mod fis;
pub mod fll;
mod general;
pub mod model;
mod shape;
pub mod text;

pub use crate::core::{export, import_into, model_of, Imported};
pub use general::{import_general, GeneralImportError};
pub use model::Model;

/// A refusal: the 1-based line it concerns and what is wrong there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    /// 1-based line number, or 0 for the file as a whole (too large, say),
    /// which has no line to blame.
    pub line: usize,
    /// What is unsupported or wrong, in one line.
    pub message: String,
}

impl Error {
    /// An error at `line`.
    pub fn new(line: usize, message: String) -> Error {
        Error { line, message }
    }
}

impl std::fmt::Display for Error {
    /// `LINE: message`, or just the message for the whole file; always one
    /// line.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let message = self.message.replace(['\r', '\n'], " ");
        if self.line == 0 {
            f.write_str(&message)
        } else {
            write!(f, "{}: {message}", self.line)
        }
    }
}

impl std::error::Error for Error {}

/// Something accepted that the user should know about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// 1-based line it concerns, or 0 for the file as a whole.
    pub line: usize,
    /// What to know, in one line.
    pub message: String,
}

impl Warning {
    /// A warning about `line` (0: the whole file).
    pub fn new(line: usize, message: String) -> Warning {
        Warning { line, message }
    }
}

impl std::fmt::Display for Warning {
    /// `LINE: message`, or just the message for the whole file.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line == 0 {
            f.write_str(&self.message)
        } else {
            write!(f, "{}: {}", self.line, self.message)
        }
    }
}

/// The two file formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// MATLAB's text FIS.
    Fis,
    /// fuzzylite's FLL.
    Fll,
}

impl Format {
    /// `"fis"` or `"fll"` (any case).
    pub fn from_name(name: &str) -> Option<Format> {
        match name.to_ascii_lowercase().as_str() {
            "fis" => Some(Format::Fis),
            "fll" => Some(Format::Fll),
            _ => None,
        }
    }

    /// The file extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Fis => "fis",
            Format::Fll => "fll",
        }
    }

    /// The format of a file: by its extension (`.fis`, `.fll`, any case);
    /// failing that, by its first line that is not blank or a comment
    /// (`[System]` → FIS, `Engine:`/`InputVariable:` → FLL). Anything else is
    /// refused rather than tried both ways.
    pub fn detect(file_name: &str, text: &str) -> Result<Format, Error> {
        if let Some((_, ext)) = file_name.rsplit_once('.') {
            if let Some(f) = Format::from_name(ext) {
                return Ok(f);
            }
        }
        for (ln, l) in text::lines(text)? {
            let l = l.trim();
            if l.is_empty() || l.starts_with(['%', '#']) {
                continue;
            }
            if l.starts_with('[') {
                return Ok(Format::Fis);
            }
            if l.starts_with("Engine:") || l.starts_with("InputVariable:") {
                return Ok(Format::Fll);
            }
            return Err(Error::new(
                ln,
                "neither a FIS file ([System] …) nor an FLL file (Engine: …); name it .fis or .fll"
                    .into(),
            ));
        }
        Err(Error::new(1, "the file is empty".into()))
    }

    /// Parses text of this format into a model and its warnings.
    pub fn parse(self, text: &str) -> Result<(Model, Vec<Warning>), Error> {
        match self {
            Format::Fis => fis::parse(text),
            Format::Fll => fll::parse(text),
        }
    }

    /// Prints a model in this format.
    pub fn write(self, model: &Model) -> String {
        match self {
            Format::Fis => fis::write(model),
            Format::Fll => fll::write(model),
        }
    }
}
