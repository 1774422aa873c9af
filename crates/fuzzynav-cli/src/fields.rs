//! `batch --fields FILE.jsonl` (spec §13): the user's own obstacle fields
//! instead of random ones.
//!
//! Each line is one JSON object `{"obstacles": [ … ]}`, optionally with
//! `start` and `goal`, laid onto the base scenario; episode i (from 0) is
//! line i + 1. Every line is read and checked before anything runs, and a bad
//! one is refused as `FILE:LINE: …` with the validator's field path.

use crate::{Fail, Result};
use fuzzynav::batch::MAX_EPISODES;
use fuzzynav::kinematics::Pose;
use fuzzynav::scenario::{limits, Obstacle, Point};
use fuzzynav::Scenario;
use serde::Deserialize;
use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

/// One line of a fields file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Field {
    /// Replaces the scenario's obstacles.
    pub obstacles: Vec<Obstacle>,
    /// Replaces the scenario's start pose, if given.
    #[serde(default)]
    pub start: Option<Pose>,
    /// Replaces the scenario's goal, if given.
    #[serde(default)]
    pub goal: Option<Point>,
}

impl Field {
    /// The base scenario with this field laid onto it.
    pub fn onto(&self, base: &Scenario) -> Scenario {
        let mut s = base.clone();
        s.obstacles.clone_from(&self.obstacles);
        if let Some(p) = self.start {
            s.start = p;
        }
        if let Some(g) = self.goal {
            s.goal = g;
        }
        s
    }
}

/// The fields of a file, each checked on the base scenario, and the file's
/// SHA-256 (so an output names exactly which fields it ran).
pub(crate) struct Fields {
    pub fields: Vec<Field>,
    pub sha256: String,
}

/// Reads and checks every line of `path` against `base`.
pub(crate) fn read(path: &Path, base: &Scenario) -> Result<Fields> {
    let shown = path.display();
    let file = File::open(path).map_err(|e| format!("--fields: cannot read {shown}: {e}"))?;
    let mut reader = BufReader::new(file);
    let mut hasher = crate::provenance::Hasher::default();
    let mut fields = Vec::new();
    // A blank line is refused only if a field follows it: a trailing empty
    // line is a file's usual last newline, doubled.
    let mut blank: Option<usize> = None;
    let mut buf = Vec::new();
    let max = limits::MAX_DOCUMENT_BYTES;
    for number in 1.. {
        buf.clear();
        let n = (&mut reader)
            .take(max as u64 + 1)
            .read_until(b'\n', &mut buf)
            .map_err(|e| format!("{shown}:{number}: cannot read: {e}"))?;
        if n == 0 {
            break;
        }
        if buf.len() > max && buf.last() != Some(&b'\n') {
            return Err(Fail::Input(format!(
                "{shown}:{number}: a line must be at most {max} bytes"
            )));
        }
        hasher.update(&buf);
        let text = std::str::from_utf8(&buf)
            .map_err(|_| Fail::Input(format!("{shown}:{number}: is not UTF-8 text")))?;
        let text = text.trim();
        if text.is_empty() {
            blank.get_or_insert(number);
            continue;
        }
        if let Some(b) = blank {
            return Err(Fail::Input(format!(
                "{shown}:{b}: is empty (episode i is line i + 1, so every line up to the last must be a field)"
            )));
        }
        if fields.len() as u64 >= MAX_EPISODES {
            return Err(Fail::Input(format!(
                "{shown}:{number}: more than {MAX_EPISODES} fields (the most episodes a batch runs)"
            )));
        }
        let field =
            parse_line(text, base).map_err(|e| Fail::Input(format!("{shown}:{number}: {e}")))?;
        fields.push(field);
    }
    if fields.is_empty() {
        return Err(Fail::Input(format!(
            "{shown}: holds no fields (one JSON object {{\"obstacles\": [ … ]}} per line)"
        )));
    }
    Ok(Fields {
        fields,
        sha256: hasher.finish(),
    })
}

/// Parses one line and checks the scene it makes, with field paths as the
/// scenario validator writes them (`obstacles[2].radius must be > 0, got -1`).
fn parse_line(text: &str, base: &Scenario) -> std::result::Result<Field, String> {
    let mut de = serde_json::Deserializer::from_str(text);
    let field: Field = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if path == "." || path == "?" {
            format!("is invalid: {inner}")
        } else {
            format!("{path} is invalid: {inner}")
        }
    })?;
    de.end().map_err(|e| format!("invalid JSON: {e}"))?;
    field.onto(base).validate().map_err(|e| e.to_string())?;
    Ok(field)
}
