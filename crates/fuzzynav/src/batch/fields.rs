//! The user's own obstacle fields (spec §13): what `fuzzynav batch --fields
//! FILE.jsonl` and the page's batch panel read, with one set of rules and
//! one set of words for both.
//!
//! Each line is one JSON object `{"obstacles": [ … ]}`, optionally with
//! `start` and `goal`, laid onto the base scenario; episode i (from 0) is
//! line i + 1. Every line is checked before anything runs, and a bad one is
//! refused as `FILE:LINE: …` with the validator's field path. The reader is
//! fed line by line, so the CLI streams a file (hashing it as it goes) and
//! the page hands it the bytes the user picked; neither does I/O here.

use crate::kinematics::Pose;
use crate::scenario::{limits, Obstacle, Point, ScenarioError};
use crate::Scenario;
use serde::{Deserialize, Serialize};

use super::MAX_EPISODES;

/// One line of a fields file.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Field {
    /// Replaces the scenario's obstacles.
    pub obstacles: Vec<Obstacle>,
    /// Replaces the scenario's start pose, if given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<Pose>,
    /// Replaces the scenario's goal, if given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<Point>,
}

impl Field {
    /// The base scenario with this field laid onto it (its controllers kept).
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

    /// The base scenario with this field laid onto it, validated: the
    /// episode a batch runs for this field.
    pub fn scene(&self, base: &Scenario) -> Result<Scenario, ScenarioError> {
        let s = self.onto(base);
        s.validate()?;
        Ok(s)
    }
}

/// Parses one line's text and checks the scene it makes, with field paths as
/// the scenario validator writes them (`obstacles[2].radius must be > 0, got -1`).
pub fn parse_line(text: &str, base: &Scenario) -> Result<Field, String> {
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
    field.scene(base).map_err(|e| e.to_string())?;
    Ok(field)
}

/// Reads a fields file line by line: [`FieldsReader::line`] for each line
/// in order, then [`FieldsReader::finish`]. Errors are `FILE:LINE: reason`
/// (`FILE: reason` for a file without fields), `FILE` as the caller shows it.
pub struct FieldsReader<'a> {
    file: String,
    base: &'a Scenario,
    fields: Vec<Field>,
    /// The first blank line seen, refused only if a field follows it: a
    /// trailing empty line is a file's usual last newline, doubled.
    blank: Option<usize>,
}

impl<'a> FieldsReader<'a> {
    /// A reader of the file shown as `file`, laying its fields onto `base`.
    pub fn new(file: &str, base: &'a Scenario) -> FieldsReader<'a> {
        FieldsReader {
            file: file.to_string(),
            base,
            fields: Vec::new(),
            blank: None,
        }
    }

    /// Line `number` (from 1), without its newline. A line longer than
    /// [`limits::MAX_DOCUMENT_BYTES`] is refused (a streaming caller may hand
    /// over only that many bytes and one more).
    pub fn line(&mut self, number: usize, content: &[u8]) -> Result<(), String> {
        let file = &self.file;
        let max = limits::MAX_DOCUMENT_BYTES;
        if content.len() > max {
            return Err(format!(
                "{file}:{number}: a line must be at most {max} bytes"
            ));
        }
        let text = std::str::from_utf8(content)
            .map_err(|_| format!("{file}:{number}: is not UTF-8 text"))?
            .trim();
        if text.is_empty() {
            self.blank.get_or_insert(number);
            return Ok(());
        }
        if let Some(b) = self.blank {
            return Err(format!(
                "{file}:{b}: is empty (episode i is line i + 1, so every line up to the last must be a field)"
            ));
        }
        if self.fields.len() as u64 >= MAX_EPISODES {
            return Err(format!(
                "{file}:{number}: more than {MAX_EPISODES} fields (the most episodes a batch runs)"
            ));
        }
        let field = parse_line(text, self.base).map_err(|e| format!("{file}:{number}: {e}"))?;
        self.fields.push(field);
        Ok(())
    }

    /// The fields read, or why the file has none.
    pub fn finish(self) -> Result<Vec<Field>, String> {
        if self.fields.is_empty() {
            return Err(format!(
                "{}: holds no fields (one JSON object {{\"obstacles\": [ … ]}} per line)",
                self.file
            ));
        }
        Ok(self.fields)
    }
}

/// Every field of a whole file's bytes (lines split at `\n`), checked
/// against `base`.
pub fn read_fields(bytes: &[u8], file: &str, base: &Scenario) -> Result<Vec<Field>, String> {
    let mut r = FieldsReader::new(file, base);
    for (k, raw) in bytes.split_inclusive(|&b| b == b'\n').enumerate() {
        r.line(k + 1, raw.strip_suffix(b"\n").unwrap_or(raw))?;
    }
    r.finish()
}

#[cfg(test)]
mod tests {
    //! The reader's rules; tests/e2e/controllers.test.mjs compares a bad
    //! line's message on the page with the CLI's own.
    use super::*;

    fn base() -> Scenario {
        crate::scenario::preset("paper-static").unwrap()
    }

    const LINE: &str =
        r#"{"obstacles": [{"x": 3, "y": 0.3, "radius": 0.6, "heading": 0, "speed": 0}]}"#;

    #[test]
    fn one_field_per_line_and_trailing_blank_lines_are_a_files_last_newlines() {
        let text = format!("{LINE}\n{{\"obstacles\": [], \"goal\": {{\"x\": 8, \"y\": 1}}}}\n\n\n");
        let fields = read_fields(text.as_bytes(), "f.jsonl", &base()).unwrap();
        assert_eq!(fields.len(), 2);
        assert_eq!(fields[0].obstacles.len(), 1);
        let s = fields[1].onto(&base());
        assert_eq!((s.goal.x, s.goal.y), (8.0, 1.0));
        assert!(s.obstacles.is_empty());
        assert_eq!(s.controllers, base().controllers);
    }

    #[test]
    fn refusals_name_the_file_and_the_line() {
        let b = base();
        let msg = |text: &[u8]| read_fields(text, "f.jsonl", &b).unwrap_err();
        assert_eq!(
            msg(format!("{LINE}\n\n{LINE}\n").as_bytes()),
            "f.jsonl:2: is empty (episode i is line i + 1, so every line up to the last must be a field)"
        );
        assert_eq!(
            msg(b"\n\n"),
            "f.jsonl: holds no fields (one JSON object {\"obstacles\": [ … ]} per line)"
        );
        assert_eq!(
            msg(&[LINE.as_bytes(), b"\n\xff\n"].concat()),
            "f.jsonl:2: is not UTF-8 text"
        );
        assert!(
            msg(format!("{LINE}\n{}\n", LINE.replace("0.6", "-1")).as_bytes())
                .starts_with("f.jsonl:2: obstacles[0].radius")
        );
        // The CLI's words for these two, as it printed them.
        assert_eq!(
            msg(b"{\"obstacle\": []}\n"),
            "f.jsonl:1: obstacle is invalid: unknown field `obstacle`, expected one of `obstacles`, `start`, `goal` at line 1 column 11"
        );
        assert_eq!(
            msg(b"{\"obstacles\": []} x\n"),
            "f.jsonl:1: invalid JSON: trailing characters at line 1 column 19"
        );
        let long = " ".repeat(limits::MAX_DOCUMENT_BYTES + 1);
        assert_eq!(
            msg(long.as_bytes()),
            format!(
                "f.jsonl:1: a line must be at most {} bytes",
                limits::MAX_DOCUMENT_BYTES
            )
        );
        // A line of exactly the limit (plus its newline) is read.
        let mut exact = LINE.to_string();
        exact.push_str(&" ".repeat(limits::MAX_DOCUMENT_BYTES - LINE.len()));
        exact.push('\n');
        assert_eq!(
            read_fields(exact.as_bytes(), "f.jsonl", &b).unwrap().len(),
            1
        );
    }
}
