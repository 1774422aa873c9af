//! fuzzylite's FLL format (`Engine:`, `InputVariable:`, `OutputVariable:`,
//! `RuleBlock:`), both dialects: fuzzylite 5's `accumulation:` and
//! `activation: <TNorm>` read exactly like fuzzylite 6's `aggregation:` and
//! `implication:`; `WeightedAverage` reads alike with `TakagiSugeno`,
//! `Automatic` or no type (all mean Takagi–Sugeno for constant terms).
//!
//! Accepted as written: `#` comments, CRLF, `description:`, `enabled: true`,
//! `lock-range:` (either value: the playground clamps e to [−π/2, π/2] and ω
//! to ±omega_max anyway), `lock-previous:`/`lock-valid:` and `default:`
//! (with a warning, since the playground's no-set-fires fallback replaces
//! them), any `conjunction:`/`disjunction:`/`implication:` (nothing to act
//! on with one antecedent), `activation: General` or none, terms with an
//! explicit height of 1, and parenthesised antecedents. Refused with the line
//! and the reason: anything else, in particular hedges, `not`, `and`/`or`,
//! several variables or rule blocks, `Linear`/`Function` outputs, other
//! defuzzifiers and activations, and an aggregation other than a sum when two
//! rules share a consequent (recent fuzzylite and pyfuzzylite 8 group those with the aggregation
//! operator, fuzzylite 6 does not: the file means different things to them).
//!
//! [`parse`] is in `read.rs`, [`write`](fn@write) in `write.rs`; the shapes'
//! class names and parameter orders are the crate's one shape table, shared
//! with the FIS reader and writer.

mod read;
mod write;

pub use read::parse;
pub use write::write;
