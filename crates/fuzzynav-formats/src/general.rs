//! Any fuzzylite engine brought into a scenario as a general fuzzy
//! controller (spec §16), the way the command line's `import --as NAME` and
//! the page's import of a file that is not the paper's shape do it.

use crate::text::MAX_FILE_BYTES;
use fuzzynav::{ControllerEntry, ControllerKind, NamedController, Scenario};

/// Why a file could not be brought in as a general controller.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GeneralImportError {
    /// The name asked for cannot be used (its message reads after the
    /// name's field: `name "sign" is …`).
    Name(String),
    /// The file, or the scenario it would make: one line (`LINE: …`, or
    /// the validator's `controllers[3].fll has input speed, …`).
    File(String),
}

impl std::fmt::Display for GeneralImportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GeneralImportError::Name(m) | GeneralImportError::File(m) => f.write_str(m),
        }
    }
}

/// `base` with the file as its general fuzzy controller `as_name`: read by
/// the general engine; an FLL file is kept as written (comments too), a FIS
/// file is stored as the FLL the engine reads from it. The controller
/// replaces a fuzzy controller of that name or is added; the document
/// becomes version 3 and passes the validator, which binds every input by
/// name or refuses naming the unbound one.
pub fn import_general(
    bytes: &[u8],
    file_name: &str,
    base: &Scenario,
    as_name: &str,
) -> Result<Scenario, GeneralImportError> {
    use GeneralImportError::{File, Name};
    if bytes.len() > MAX_FILE_BYTES {
        return Err(File(format!(
            "{file_name} is longer than {MAX_FILE_BYTES} bytes: not a controller file"
        )));
    }
    let text =
        std::str::from_utf8(bytes).map_err(|_| File(format!("{file_name} is not UTF-8 text")))?;
    let engine = fuzzynav_engine::parse(file_name, text).map_err(|e| File(e.to_string()))?;
    // The same choice of reader as the engine's, so a FIS is never stored
    // as if it were FLL text.
    let fll = if fuzzynav_engine::is_fis(file_name, text) {
        fuzzynav_engine::write::fll(&engine).map_err(|m| File(format!("{file_name}: {m}")))?
    } else {
        text.to_string()
    };
    let mut s = base.clone();
    let entry = ControllerEntry::Named(NamedController {
        name: as_name.to_string(),
        kind: ControllerKind::Fuzzy,
        fuzzy: None,
        boundary: None,
        fll: Some(fll),
    });
    match s.controller_index(as_name) {
        Some(i) if s.controllers[i].kind() == ControllerKind::Fuzzy => s.controllers[i] = entry,
        Some(i) => {
            return Err(Name(format!(
                "{as_name:?} names the scenario's {} controller: choose another name",
                s.controllers[i].kind()
            )))
        }
        None => s.controllers.push(entry),
    }
    s.version = s.version.max(3);
    // The validator's one line, with the document's field.
    s.validate().map_err(|e| File(e.to_string()))?;
    Ok(s)
}
