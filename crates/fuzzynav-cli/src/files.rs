//! `fuzzynav import` and `fuzzynav export` (spec §10): controller files in
//! MATLAB's `.fis` and fuzzylite's `.fll` formats, via `fuzzynav-formats`,
//! the same code the page runs.

use crate::{load, stdout_error, Fail, Result};
use fuzzynav_formats::{import_into, text::MAX_FILE_BYTES, Format, GeneralImportError};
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

/// Reads a controller file whole (at most the formats' limit, one byte past
/// it so the reader can refuse it).
fn read(file: &Path) -> Result<Vec<u8>> {
    let shown = file.display();
    let f = File::open(file).map_err(|e| format!("cannot read {shown}: {e}"))?;
    let mut bytes = Vec::new();
    f.take(MAX_FILE_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read {shown}: {e}"))?;
    Ok(bytes)
}

/// Prints the `--into` scenario (default `paper-static`) with its fuzzy
/// controller replaced by FILE's; warnings go to stderr, one line each.
/// With `as_name`, FILE may be any engine and becomes the general fuzzy
/// controller of that name (`fuzzynav_formats::import_general`).
pub fn import(
    out: &mut impl Write,
    file: &Path,
    into: Option<&str>,
    as_name: Option<&str>,
) -> Result<()> {
    let bytes = read(file)?;
    let base = load(into.unwrap_or(crate::DEFAULT_SCENARIO))?;
    let name = file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    if let Some(as_name) = as_name {
        let s = fuzzynav_formats::import_general(&bytes, &name, &base, as_name).map_err(
            |e| match e {
                GeneralImportError::Name(m) => Fail::Input(format!("--as {m}")),
                GeneralImportError::File(m) => Fail::Input(m),
            },
        )?;
        return writeln!(out, "{}", s.to_json_pretty()).map_err(stdout_error);
    }
    let imported = import_into(&bytes, &name, &base).map_err(|e| Fail::Input(e.to_string()))?;
    let mut err = io::stderr().lock();
    for w in &imported.warnings {
        let _ = writeln!(err, "warning: {w}");
    }
    writeln!(out, "{}", imported.scenario.to_json_pretty()).map_err(stdout_error)
}

/// Prints the scenario's fuzzy controller as a FIS or FLL file: the
/// top-level one, or with `controller` that named one (a general one as the
/// FLL it runs).
pub fn export(
    out: &mut impl Write,
    scenario: &str,
    format: FileFormat,
    controller: Option<&str>,
) -> Result<()> {
    let mut s = load(scenario)?;
    if let Some(name) = controller {
        let i = crate::fuzzy_controller_named(&s, name)?;
        if let Some(fll) = s.controllers[i].own_fll() {
            return match format {
                FileFormat::Fll => out.write_all(fll.as_bytes()).map_err(stdout_error),
                FileFormat::Fis => Err(Fail::Input(format!(
                    "--format fis: {name} is a general fuzzy controller (fll), exported as the FLL it runs: use --format fll"
                ))),
            };
        }
        s.fuzzy = s.fuzzy_at(i).clone();
    }
    let format = match format {
        FileFormat::Fis => Format::Fis,
        FileFormat::Fll => Format::Fll,
    };
    out.write_all(fuzzynav_formats::export(&s, format).as_bytes())
        .map_err(stdout_error)
}
