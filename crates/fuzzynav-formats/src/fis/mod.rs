//! MATLAB's text FIS format (`readfis`/`writefis`, also written by fuzzylite's
//! `FisExporter`): `[System]`, `[Input1]`, `[Output1]`, `[Rules]`.
//!
//! Accepted as written, since they do not change the meaning: comments
//! (`%` lines; `%`, `#` and `//` after text), CRLF, keys in any case, values
//! quoted with `'…'`, `"…"` or not at all, `Version`, `DisableStructuralChecks`,
//! `AndMethod`/`OrMethod`/`ImpMethod`/`AggMethod` (they have nothing to act
//! on with one antecedent and constant consequents), fuzzylite's `Enabled=1`,
//! `LockRange`, `LockPrevious`/`LockValid` and `Default`, `NumMFs`/`NumRules`
//! (checked against the lists), rule indices written `1` or `1.000`, and
//! rules in the indexed form `1, 1 (1) : 1` or the verbose and symbolic
//! forms `If (e is NL) then (omega is NB) (1)`, `(e==NL) => (omega=NB) (1)`.
//! Everything else is refused with the line and the reason.
//!
//! [`parse`] is in `read.rs` (with the `[Rules]` section in `rules.rs`),
//! [`write`](fn@write) in `write.rs`; the shapes' names and parameter orders are the
//! crate's one shape table, shared with the FLL reader and writer.

mod read;
mod rules;
mod write;

pub use crate::shape::sigma_of;
pub use read::parse;
pub use write::write;
