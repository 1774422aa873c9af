//! Helpers shared by the formats' integration tests (`mod common;` in each).

#![allow(dead_code)] // each test file uses its own subset

use fuzzynav::scenario::preset;
use fuzzynav::Scenario;
use fuzzynav_formats::import_into;
use std::path::PathBuf;

/// A file of `tests/data`.
pub fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

/// The bytes of a file of `tests/data`.
pub fn read(name: &str) -> Vec<u8> {
    std::fs::read(data(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The scenario files are imported into.
pub fn base() -> Scenario {
    preset("paper-static").expect("preset")
}

/// `bytes`, named `name`, imported into [`base`]; a refusal as its message.
pub fn import(bytes: &[u8], name: &str) -> Result<fuzzynav_formats::Imported, String> {
    import_into(bytes, name, &base()).map_err(|e| e.to_string())
}

/// Pseudo-random numbers in [0, 1) (a fixed LCG, so failures reproduce).
pub struct Lcg(pub u64);
impl Lcg {
    /// The next number.
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Every refusal is one line `LINE: reason`: `src`, imported as `name`, is
/// refused at `line` with `needle` in the reason. `case` names the case in
/// a failure.
pub fn refused(case: &str, src: &[u8], name: &str, line: usize, needle: &str) {
    let e = match import(src, name) {
        Ok(_) => panic!("{case}: accepted, expected `{line}: …{needle}…`"),
        Err(e) => e,
    };
    assert!(!e.contains('\n'), "{case}: {e}");
    assert!(
        e.starts_with(&format!("{line}: ")),
        "{case}: `{e}` should start with line {line}"
    );
    assert!(e.contains(needle), "{case}: `{e}` should say `{needle}`");
}
