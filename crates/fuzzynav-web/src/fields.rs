//! The user's own obstacle fields for the page's batch (spec §13): what
//! `fuzzynav batch --fields FILE.jsonl` reads, read from a file the user
//! picked on the page.
//!
//! Each line is one JSON object `{"obstacles": [ … ]}`, optionally with
//! `start` and `goal`, laid onto the base scenario; episode i (from 0) is line
//! i + 1. Every line is checked before anything runs and a bad one is refused
//! as `FILE:LINE: …`, with the words of the CLI's `crates/fuzzynav-cli/src/
//! fields.rs` (the page's e2e test `tests/e2e/controllers.test.mjs` compares
//! the two). The CLI's reader is not shared because it lives in the binary
//! crate and reads a `File`; this one reads the bytes the page hands it.
//!
//! Like the rest of this crate it owns no physics: episodes run through the
//! core's `World`, summaries through the batch module's `summarize`.

use super::{js_error, to_js};
use fuzzynav::batch::{EpisodeResult, MAX_EPISODES};
use fuzzynav::kinematics::Pose;
use fuzzynav::scenario::{limits, Obstacle, Point};
use fuzzynav::world::World;
use fuzzynav::Scenario;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

/// One line of a fields file, as the CLI reads it.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct Field {
    /// Replaces the scenario's obstacles.
    obstacles: Vec<Obstacle>,
    /// Replaces the scenario's start pose, if given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    start: Option<Pose>,
    /// Replaces the scenario's goal, if given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    goal: Option<Point>,
}

impl Field {
    /// The base scenario with this field laid onto it (its controllers kept).
    fn onto(&self, base: &Scenario) -> Scenario {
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

/// Parses one line and checks the scene it makes, with the validator's field
/// paths (`obstacles[2].radius must be > 0, got -1`).
fn parse_line(text: &str, base: &Scenario) -> Result<Field, String> {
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

/// Reads every line of a fields file's bytes against `base`; errors are
/// `FILE:LINE: reason` (or `FILE: reason` for an empty file), as the CLI's.
fn read(bytes: &[u8], file: &str, base: &Scenario) -> Result<Vec<Field>, String> {
    let max = limits::MAX_DOCUMENT_BYTES;
    let mut fields = Vec::new();
    // A blank line is refused only if a field follows it: a trailing empty
    // line is a file's usual last newline, doubled.
    let mut blank: Option<usize> = None;
    // `split_inclusive` keeps each line's newline, as the CLI's read_until
    // does, so a line of exactly `max` bytes plus its newline passes.
    for (k, raw) in bytes.split_inclusive(|&b| b == b'\n').enumerate() {
        let number = k + 1;
        let content = raw.strip_suffix(b"\n").unwrap_or(raw);
        if content.len() > max {
            return Err(format!(
                "{file}:{number}: a line must be at most {max} bytes"
            ));
        }
        let text = std::str::from_utf8(content)
            .map_err(|_| format!("{file}:{number}: is not UTF-8 text"))?
            .trim();
        if text.is_empty() {
            blank.get_or_insert(number);
            continue;
        }
        if let Some(b) = blank {
            return Err(format!(
                "{file}:{b}: is empty (episode i is line i + 1, so every line up to the last must be a field)"
            ));
        }
        if fields.len() as u64 >= MAX_EPISODES {
            return Err(format!(
                "{file}:{number}: more than {MAX_EPISODES} fields (the most episodes a batch runs)"
            ));
        }
        fields.push(parse_line(text, base).map_err(|e| format!("{file}:{number}: {e}"))?);
    }
    if fields.is_empty() {
        return Err(format!(
            "{file}: holds no fields (one JSON object {{\"obstacles\": [ … ]}} per line)"
        ));
    }
    Ok(fields)
}

/// The fields of a `.jsonl` file's bytes, each checked on the base
/// `scenario`: `[{obstacles, start?, goal?}]`, one per line (episode i is
/// line i + 1). Throws `FILE:LINE: reason` naming the file as `file`, with
/// the CLI's words, for the first bad line.
#[wasm_bindgen(js_name = parseFields)]
pub fn parse_fields(bytes: &[u8], file: &str, scenario: JsValue) -> Result<JsValue, JsError> {
    let base = crate::scenario_from_js(scenario)?;
    to_js(&read(bytes, file, &base).map_err(js_error)?)
}

/// Fields as they come back from JS (from `parseFields`); each is checked
/// again on the base, since a worker cannot know where they came from.
fn fields_from_js(fields: JsValue, base: &Scenario) -> Result<Vec<Field>, JsError> {
    let fields: Vec<Field> =
        serde_wasm_bindgen::from_value(fields).map_err(|e| js_error(format!("fields: {e}")))?;
    for (i, f) in fields.iter().enumerate() {
        f.onto(base)
            .validate()
            .map_err(|e| js_error(format!("fields[{i}]: {e}")))?;
    }
    Ok(fields)
}

/// Runs the user's `fields` (a contiguous slice of `parseFields`' answer,
/// whose first is episode `start`) on the base `scenario`, which keeps its
/// own controllers, and returns their results in index order, in
/// `runEpisodes`' shape `{index, obstacles, robots}`: what `fuzzynav batch
/// --scenario FILE --fields FILE.jsonl` runs for those lines.
#[wasm_bindgen(js_name = runFieldEpisodes)]
pub fn run_field_episodes(
    fields: JsValue,
    start: f64,
    scenario: JsValue,
) -> Result<JsValue, JsError> {
    let base = crate::scenario_from_js(scenario)?;
    let fields = fields_from_js(fields, &base)?;
    let start = crate::batch::index_arg("start", start)?;
    let results = fields
        .iter()
        .enumerate()
        .map(|(j, f)| {
            let s = f.onto(&base);
            let obstacles = s.obstacles.len();
            Ok(EpisodeResult {
                index: start + j as u64,
                obstacles,
                robots: World::new(s).map_err(js_error)?.run(),
            })
        })
        .collect::<Result<Vec<_>, JsError>>()?;
    to_js(&results)
}

/// The scenario of one field (from `parseFields`) laid onto the base
/// `scenario`: the episode the batch ran for that line, validated, so the
/// page can open it.
#[wasm_bindgen(js_name = fieldEpisode)]
pub fn field_episode(field: JsValue, scenario: JsValue) -> Result<JsValue, JsError> {
    let base = crate::scenario_from_js(scenario)?;
    let field: Field =
        serde_wasm_bindgen::from_value(field).map_err(|e| js_error(format!("field: {e}")))?;
    let s = field.onto(&base);
    s.validate().map_err(js_error)?;
    to_js(&s)
}

#[cfg(test)]
mod tests {
    //! `read`'s rules, natively: the words are the CLI's
    //! (crates/fuzzynav-cli/src/fields.rs); tests/e2e/controllers.test.mjs
    //! compares a bad line's message with the CLI's own.
    use super::*;

    fn base() -> Scenario {
        fuzzynav::scenario::preset("paper-static").unwrap()
    }

    const LINE: &str =
        r#"{"obstacles": [{"x": 3, "y": 0.3, "radius": 0.6, "heading": 0, "speed": 0}]}"#;

    #[test]
    fn one_field_per_line_and_trailing_blank_lines_are_a_files_last_newlines() {
        let text = format!("{LINE}\n{{\"obstacles\": [], \"goal\": {{\"x\": 8, \"y\": 1}}}}\n\n\n");
        let fields = read(text.as_bytes(), "f.jsonl", &base()).unwrap();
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
        let msg = |text: &[u8]| read(text, "f.jsonl", &b).unwrap_err();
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
    }
}
