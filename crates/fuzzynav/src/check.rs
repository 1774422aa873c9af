//! The validators' shared machinery: the error type that names a field path,
//! and a checker that keeps the first failure, so every validator in the
//! crate (scenario, fuzzy controller, batch configuration) words its
//! messages the same way. It sits below every module that validates, so a
//! type's limits and checks can live with the type.

/// A parse or validation error that names the field path and the bad value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    /// Path of the offending field, e.g. `obstacles[2].radius`; empty for the
    /// document as a whole.
    pub path: String,
    /// What is wrong, e.g. `must be > 0, got -1`.
    pub message: String,
}

impl std::fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.path.is_empty() {
            f.write_str(&self.message)
        } else {
            write!(f, "{} {}", self.path, self.message)
        }
    }
}

impl std::error::Error for ScenarioError {}

impl ScenarioError {
    pub(crate) fn new(path: impl Into<String>, message: impl Into<String>) -> Self {
        ScenarioError {
            path: path.into(),
            message: message.into(),
        }
    }
}

/// Formats a number for a message: the shortest digits that read back as
/// the same `f64`, in plain decimals from 1e-6 up to 1e15 (`36000`,
/// `1000000`, `0.000001`) and outside that in the exponent notation of the
/// page's clamp notes and of JavaScript (`1e+308`, `-2.5e-7`). A width of
/// 1e308 is so written in 6 characters, not 309; the value is never
/// rounded, since a refusal must show what was given. Non-finite values
/// read as JavaScript spells them.
pub fn num(v: f64) -> String {
    if v.is_finite() {
        let a = v.abs();
        if a == 0.0 || (1e-6..1e15).contains(&a) {
            format!("{v}")
        } else {
            // `{:e}` is shortest round-trip too ("1e308", "-2.5e-7"); the
            // explicit `+` is JavaScript's and the clamp notes' spelling.
            let s = format!("{v:e}");
            if s.contains("e-") {
                s
            } else {
                s.replacen('e', "e+", 1)
            }
        }
    } else if v.is_nan() {
        "NaN".into()
    } else if v > 0.0 {
        "Infinity".into()
    } else {
        "-Infinity".into()
    }
}

/// Runs a document's checks in order and keeps the first failure.
#[derive(Default)]
pub(crate) struct Checker {
    first: Option<ScenarioError>,
}

impl Checker {
    /// The first failure, if any.
    pub(crate) fn finish(self) -> Result<(), ScenarioError> {
        match self.first {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }
    /// Whether a check has failed already.
    pub(crate) fn failed(&self) -> bool {
        self.first.is_some()
    }
    pub(crate) fn fail(&mut self, path: &str, msg: String) {
        if self.first.is_none() {
            self.first = Some(ScenarioError::new(path, msg));
        }
    }
    pub(crate) fn finite(&mut self, path: &str, v: f64) -> bool {
        if v.is_finite() {
            true
        } else {
            self.fail(path, format!("must be a finite number, got {}", num(v)));
            false
        }
    }
    /// `lo < v` (or `lo <= v` when `lo_incl`), and `v <= hi`.
    pub(crate) fn range(&mut self, path: &str, v: f64, lo: f64, lo_incl: bool, hi: f64) {
        if !self.finite(path, v) {
            return;
        }
        if lo_incl && v < lo {
            self.fail(path, format!("must be >= {}, got {}", num(lo), num(v)));
        } else if !lo_incl && v <= lo {
            self.fail(path, format!("must be > {}, got {}", num(lo), num(v)));
        } else if v > hi {
            self.fail(path, format!("must be <= {}, got {}", num(hi), num(v)));
        }
    }
    /// Finite and `|v| <= bound`.
    pub(crate) fn within(&mut self, path: &str, v: f64, bound: f64) {
        if self.finite(path, v) && v.abs() > bound {
            self.fail(
                path,
                format!("must be within ±{}, got {}", num(bound), num(v)),
            );
        }
    }
    /// At most `max` characters.
    pub(crate) fn text(&mut self, path: &str, s: &str, max: usize) {
        let n = s.chars().count();
        if n > max {
            self.fail(path, format!("must be at most {max} characters, got {n}"));
        }
    }
}
