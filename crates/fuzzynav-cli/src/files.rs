//! `fuzzynav import` and `fuzzynav export` (spec §10): controller files in
//! MATLAB's `.fis` and fuzzylite's `.fll` formats, via `fuzzynav-formats`,
//! the same code the page runs.

use crate::{load, stdout_error, Fail, Result};
use fuzzynav_formats::{import_into, text::MAX_FILE_BYTES, Format};
use std::fs::File;
use std::io::{self, Read, Write};
use std::path::Path;

/// The `--format` of `export`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum FileFormat {
    /// MATLAB's text FIS (readfis).
    Fis,
    /// fuzzylite's FLL.
    Fll,
}

/// Prints the `--into` scenario (default `paper-static`) with its fuzzy
/// controller replaced by FILE's; warnings go to stderr, one line each.
pub fn import(out: &mut impl Write, file: &Path, into: Option<&str>) -> Result<()> {
    let shown = file.display();
    let f = File::open(file).map_err(|e| format!("cannot read {shown}: {e}"))?;
    let mut bytes = Vec::new();
    // One byte past the limit is enough for the parser to refuse it.
    f.take(MAX_FILE_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read {shown}: {e}"))?;
    let base = load(into.unwrap_or(crate::DEFAULT_SCENARIO))?;
    let name = file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let imported = import_into(&bytes, &name, &base).map_err(|e| Fail::Input(e.to_string()))?;
    let mut err = io::stderr().lock();
    for w in &imported.warnings {
        let _ = writeln!(err, "warning: {w}");
    }
    writeln!(out, "{}", imported.scenario.to_json_pretty()).map_err(stdout_error)
}

/// Prints the scenario's fuzzy controller as a FIS or FLL file.
pub fn export(out: &mut impl Write, scenario: &str, format: FileFormat) -> Result<()> {
    let s = load(scenario)?;
    let format = match format {
        FileFormat::Fis => Format::Fis,
        FileFormat::Fll => Format::Fll,
    };
    out.write_all(fuzzynav_formats::export(&s, format).as_bytes())
        .map_err(stdout_error)
}
