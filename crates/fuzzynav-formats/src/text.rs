//! What both parsers share: the checks on the raw text, line splitting,
//! numbers and counts, and the names the writers print.

use crate::Error;

/// Largest file accepted, in bytes (the scenario document's own limit).
pub const MAX_FILE_BYTES: usize = 1 << 20;
/// Longest line accepted, in characters. Real files' longest lines are a
/// few dozen characters; this only stops a pasted blob from being scanned.
pub const MAX_LINE_CHARS: usize = 4096;
/// Most terms on either variable (the core's limit on sets).
pub const MAX_TERMS: usize = fuzzynav::fuzzy::limits::MAX_SETS;
/// Most rules: every set to every consequent.
pub const MAX_RULES: usize = MAX_TERMS * MAX_TERMS;

/// The refusal of a file over [`MAX_FILE_BYTES`]. It names no line (the
/// line where the limit happens to fall means nothing) and no size (a reader
/// that stops one byte past the limit does not know it).
pub fn too_large() -> Error {
    Error::new(
        0,
        format!("the file is larger than 1 MiB ({MAX_FILE_BYTES} bytes): not a controller file"),
    )
}

/// Bytes to text: UTF-8 (a leading byte-order mark is dropped), or an error
/// naming the line of the first byte that is not.
pub fn decode(bytes: &[u8]) -> Result<&str, Error> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    std::str::from_utf8(bytes).map_err(|e| {
        let ok = &bytes[..e.valid_up_to()];
        let line = 1 + ok.iter().filter(|&&b| b == b'\n').count();
        Error::new(
            line,
            format!(
                "not UTF-8 text (byte 0x{:02X}): this is not a .fis or .fll text file",
                bytes[e.valid_up_to()]
            ),
        )
    })
}

/// Splits the text into numbered lines (1-based), after checking its size,
/// its line lengths and that it holds no control characters (binary data).
/// CRLF, LF and lone CR all end a line; a leading byte-order mark is dropped.
pub fn lines(text: &str) -> Result<Vec<(usize, &str)>, Error> {
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
    let mut out = Vec::new();
    let mut start = 0;
    let mut line = 1;
    let mut chars_in_line = 0usize;
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        if i >= MAX_FILE_BYTES {
            return Err(too_large());
        }
        if b == b'\n' || b == b'\r' {
            out.push((line, &text[start..i]));
            if b == b'\r' && bytes.get(i + 1) == Some(&b'\n') {
                i += 1;
            }
            i += 1;
            start = i;
            line += 1;
            chars_in_line = 0;
            continue;
        }
        if (b < 0x20 && b != b'\t') || b == 0x7F {
            return Err(Error::new(
                line,
                format!("binary data (control byte 0x{b:02X}): not a text file"),
            ));
        }
        // Count characters, not bytes: continuation bytes do not start one.
        if b & 0xC0 != 0x80 {
            chars_in_line += 1;
            if chars_in_line > MAX_LINE_CHARS {
                let len = text[start..]
                    .split(['\n', '\r'])
                    .next()
                    .map_or(0, |l| l.chars().count());
                return Err(Error::new(
                    line,
                    format!("line of {len} characters, at most {MAX_LINE_CHARS} accepted"),
                ));
            }
        }
        i += 1;
    }
    if start < text.len() {
        out.push((line, &text[start..]));
    }
    Ok(out)
}

/// The line number just past the end, for "missing …" errors.
pub fn end_line(lines: &[(usize, &str)]) -> usize {
    lines.last().map_or(1, |(n, _)| *n)
}

/// A finite number.
pub fn number(tok: &str, line: usize, what: &str) -> Result<f64, Error> {
    let v: f64 = tok.parse().map_err(|_| {
        Error::new(
            line,
            format!("{what}: expected a number, got \"{}\"", clip(tok)),
        )
    })?;
    if v.is_nan() {
        return Err(Error::new(
            line,
            format!("{what} is NaN: every number must be finite"),
        ));
    }
    if v.is_infinite() {
        return Err(Error::new(
            line,
            format!("{what} is {tok}: every number must be finite (use a finite value beyond the input range)"),
        ));
    }
    Ok(v)
}

/// A whole number in `lo..=hi` (written `3` or `3.000`).
pub fn count(tok: &str, line: usize, what: &str, lo: usize, hi: usize) -> Result<usize, Error> {
    let v: f64 = tok.parse().map_err(|_| {
        Error::new(
            line,
            format!("{what}: expected a whole number, got \"{}\"", clip(tok)),
        )
    })?;
    if !(v.is_finite() && v.fract() == 0.0) {
        return Err(Error::new(
            line,
            format!("{what}: expected a whole number, got {}", clip(tok)),
        ));
    }
    if v < lo as f64 || v > hi as f64 {
        return Err(Error::new(
            line,
            format!(
                "{what} {} is out of range (accepted: {lo} to {hi})",
                clip(tok)
            ),
        ));
    }
    Ok(v as usize)
}

/// A rule weight in [0, 1].
pub fn weight(tok: &str, line: usize) -> Result<f64, Error> {
    let w = number(tok, line, "rule weight")?;
    if !(0.0..=1.0).contains(&w) {
        return Err(Error::new(
            line,
            format!("rule weight {w} is outside [0, 1]"),
        ));
    }
    Ok(w)
}

/// A term or variable name: at most the core's label length.
pub fn label(name: &str, line: usize) -> Result<String, Error> {
    let max = fuzzynav::fuzzy::limits::MAX_LABEL_CHARS;
    let n = name.chars().count();
    if n > max {
        return Err(Error::new(
            line,
            format!("name of {n} characters, at most {max} accepted"),
        ));
    }
    Ok(name.to_string())
}

/// At most 60 characters of user text, for messages.
pub fn clip(s: &str) -> String {
    let mut out: String = s.chars().take(60).collect();
    if s.chars().count() > 60 {
        out.push('…');
    }
    out
}

/// The index of the one name in `names` that is `want`, for a rule naming
/// a term: a name not defined, or defined more than once, is refused at
/// `line` (the rule would mean nothing, or be ambiguous). `what` says which
/// kind of term; `quote` is the format's way of quoting a name in messages.
pub fn named_once(
    names: &[&str],
    want: &str,
    line: usize,
    what: &str,
    quote: char,
) -> Result<usize, Error> {
    let hits: Vec<usize> = (0..names.len()).filter(|&i| names[i] == want).collect();
    let q = quote;
    match hits.as_slice() {
        [i] => Ok(*i),
        [] => Err(Error::new(
            line,
            format!(
                "rule names {what} {q}{}{q}, which is not defined",
                clip(want)
            ),
        )),
        _ => Err(Error::new(
            line,
            format!(
                "rule names {what} {q}{}{q}, which is defined more than once",
                clip(want)
            ),
        )),
    }
}

/// What a set name that is not safe as it is gets made of (`mf1`, `mf_2x`).
pub const SET_PREFIX: &str = "mf";

/// Words a rule parser reads as syntax (fuzzylite's keywords and hedges), so
/// a term must not be named after one.
const KEYWORDS: &[&str] = &[
    "if",
    "is",
    "then",
    "and",
    "or",
    "with",
    "not",
    "very",
    "somewhat",
    "extremely",
    "seldom",
    "any",
];

/// Names both fuzzylite and MATLAB read back unchanged: letters, digits, `_`
/// and `.` only (fuzzylite's `Op::validName` drops anything else), starting
/// with a letter or `_`, not a keyword, and unique within the list. A label
/// that already qualifies is kept as it is.
pub fn safe_names<'a>(labels: impl IntoIterator<Item = &'a str>, prefix: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for (i, l) in labels.into_iter().enumerate() {
        let mut s: String = l
            .chars()
            .filter(|c| c.is_ascii_alphanumeric() || *c == '_' || *c == '.')
            .collect();
        if s.is_empty() {
            s = format!("{prefix}{}", i + 1);
        }
        if !s.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
            s = format!("{prefix}{s}");
        }
        if KEYWORDS.contains(&s.as_str()) {
            s.push('_');
        }
        let base = s.clone();
        let mut k = 2;
        while out.contains(&s) {
            s = format!("{base}_{k}");
            k += 1;
        }
        out.push(s);
    }
    out
}

/// An engine or system name both files read back: printable ASCII without
/// quotes, `#` or `%` (comment starters), spaces turned to `_`.
pub fn safe_title(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "_-.+()".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() {
        "fuzzynav".into()
    } else {
        s
    }
}
