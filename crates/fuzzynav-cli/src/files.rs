//! `fuzzynav import` and `fuzzynav export` (spec §10): controller files in
//! MATLAB's `.fis` and fuzzylite's `.fll` formats, via `fuzzynav-formats`,
//! the same code the page runs.

use crate::{load, stdout_error, Fail, Result};
use fuzzynav::{ControllerEntry, ControllerKind, NamedController, Scenario};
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
/// controller of that name ([`import_general`]).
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
        let s = import_general(&bytes, &name, base, as_name)?;
        return writeln!(out, "{}", s.to_json_pretty()).map_err(stdout_error);
    }
    let imported = import_into(&bytes, &name, &base).map_err(|e| Fail::Input(e.to_string()))?;
    let mut err = io::stderr().lock();
    for w in &imported.warnings {
        let _ = writeln!(err, "warning: {w}");
    }
    writeln!(out, "{}", imported.scenario.to_json_pretty()).map_err(stdout_error)
}

/// `base` with FILE as its general fuzzy controller `as_name` (spec §16):
/// read by the general engine; an FLL file is kept as written (comments
/// too), a FIS file is stored as the FLL the engine reads from it. The
/// controller replaces a fuzzy controller of that name or is added; the
/// document becomes version 3 and passes the validator, which binds every
/// input by name or refuses naming the unbound one.
fn import_general(
    bytes: &[u8],
    file_name: &str,
    mut base: Scenario,
    as_name: &str,
) -> Result<Scenario> {
    if bytes.len() > MAX_FILE_BYTES {
        return Err(Fail::Input(format!(
            "{file_name} is longer than {MAX_FILE_BYTES} bytes: not a controller file"
        )));
    }
    let text = std::str::from_utf8(bytes)
        .map_err(|_| Fail::Input(format!("{file_name} is not UTF-8 text")))?;
    let engine = fuzzynav_engine::parse(file_name, text).map_err(|e| Fail::Input(e.to_string()))?;
    let fll =
        if file_name.to_ascii_lowercase().ends_with(".fis") || text.trim_start().starts_with('[') {
            fuzzynav_engine::write::fll(&engine)
                .map_err(|m| Fail::Input(format!("{file_name}: {m}")))?
        } else {
            text.to_string()
        };
    let entry = ControllerEntry::Named(NamedController {
        name: as_name.to_string(),
        kind: ControllerKind::Fuzzy,
        fuzzy: None,
        boundary: None,
        fll: Some(fll),
    });
    match base.controller_index(as_name) {
        Some(i) if base.controllers[i].kind() == ControllerKind::Fuzzy => {
            base.controllers[i] = entry
        }
        Some(i) => {
            return Err(Fail::Input(format!(
                "--as {as_name:?} names the scenario's {} controller: choose another name",
                base.controllers[i].kind()
            )))
        }
        None => base.controllers.push(entry),
    }
    base.version = base.version.max(3);
    // The validator's one line, with the document's field (`controllers[3].fll …`).
    let json = serde_json::to_string(&base).map_err(|e| format!("cannot serialize: {e}"))?;
    Scenario::from_json(&json).map_err(|e| Fail::Input(e.to_string()))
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
