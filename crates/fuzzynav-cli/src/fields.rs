//! `batch --fields FILE.jsonl` (spec §13): the user's own obstacle fields
//! instead of random ones.
//!
//! Each line is one JSON object `{"obstacles": [ … ]}`, optionally with
//! `start` and `goal`, laid onto the base scenario; episode i (from 0) is
//! line i + 1. Every line is read and checked before anything runs, and a bad
//! one is refused as `FILE:LINE: …` with the validator's field path.

use crate::{Fail, Result};
pub(crate) use fuzzynav::batch::fields::Field;
use fuzzynav::batch::fields::FieldsReader;
use fuzzynav::scenario::limits;
use fuzzynav::Scenario;
use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

/// The fields of a file, each checked on the base scenario, and the file's
/// SHA-256 (so an output names exactly which fields it ran).
pub(crate) struct Fields {
    pub fields: Vec<Field>,
    pub sha256: String,
}

/// Reads and checks every line of `path` against `base`, with the core's
/// rules and words (`fuzzynav::batch::fields`, which the page reads with too).
pub(crate) fn read(path: &Path, base: &Scenario) -> Result<Fields> {
    let shown = path.display();
    let file = File::open(path).map_err(|e| format!("--fields: cannot read {shown}: {e}"))?;
    let mut reader = BufReader::new(file);
    let mut hasher = crate::provenance::Hasher::default();
    let mut fields = FieldsReader::new(&shown.to_string(), base);
    let mut buf = Vec::new();
    let max = limits::MAX_DOCUMENT_BYTES;
    for number in 1.. {
        buf.clear();
        // At most one byte past the limit is read, so an overlong line is
        // refused without holding it.
        let n = (&mut reader)
            .take(max as u64 + 1)
            .read_until(b'\n', &mut buf)
            .map_err(|e| format!("{shown}:{number}: cannot read: {e}"))?;
        if n == 0 {
            break;
        }
        hasher.update(&buf);
        let content = buf.strip_suffix(b"\n").unwrap_or(&buf);
        fields.line(number, content).map_err(Fail::Input)?;
    }
    Ok(Fields {
        fields: fields.finish().map_err(Fail::Input)?,
        sha256: hasher.finish(),
    })
}
