//! Which build made a number, and from which scenario (spec §14): every JSON
//! output carries `"fuzzynav": {"version", "commit"}` and `"scenario_sha256"`.

use fuzzynav::Scenario;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// The crate version and the git commit this binary was built from (null
/// when it was not built in a git checkout; see build.rs).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Provenance {
    pub version: String,
    pub commit: Option<String>,
}

/// This binary's version and commit.
pub(crate) fn this_build() -> Provenance {
    Provenance {
        version: env!("CARGO_PKG_VERSION").to_string(),
        commit: option_env!("FUZZYNAV_COMMIT").map(str::to_string),
    }
}

/// What `fuzzynav --version` prints after the program's name.
pub(crate) fn version_line() -> String {
    let p = this_build();
    match p.commit {
        Some(c) => format!("{} (commit {c})", p.version),
        None => format!(
            "{} (commit unknown: not built from a git checkout)",
            p.version
        ),
    }
}

/// Lower-case hexadecimal SHA-256 of some bytes.
pub(crate) fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// The SHA-256 of the scenario exactly as `fuzzynav show` prints it (its
/// pretty JSON and a newline), so two documents that differ only in
/// spacing or key order have the same hash, and `fuzzynav show P | sha256sum`
/// checks a preset's.
pub(crate) fn scenario_sha256(s: &Scenario) -> String {
    sha256_hex(format!("{}\n", s.to_json_pretty()).as_bytes())
}

/// A JSON output with the provenance keys in front of its own.
#[derive(Serialize)]
pub(crate) struct Stamped<'a, T: Serialize> {
    pub fuzzynav: Provenance,
    pub scenario_sha256: String,
    #[serde(flatten)]
    pub body: &'a T,
}

/// A SHA-256 fed piece by piece (a fields file, line by line).
#[derive(Default)]
pub(crate) struct Hasher(Sha256);

impl Hasher {
    /// Adds bytes.
    pub fn update(&mut self, bytes: &[u8]) {
        self.0.update(bytes);
    }

    /// The hash of everything added, in lower-case hexadecimal.
    pub fn finish(self) -> String {
        self.0
            .finalize()
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect()
    }
}
