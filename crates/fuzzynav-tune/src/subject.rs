//! The controller a tuner moves ([`Subject`]) and the space it searches
//! for it: the paper's sets and consequents, or a general controller's
//! term parameters and rule weights.

use crate::general::GeneralSpace;
use crate::params::Space;
use fuzzynav::FuzzyController;
use serde::Serialize;

/// The controller a tuner moves: the paper's (its sets and consequents,
/// the document's `fuzzy`) or a general one (spec §16: FLL text, a named
/// controller's `fll`). It serializes as the controller itself, so a
/// report of the paper's controller keeps its bytes.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum Subject {
    /// The paper's zero-order Sugeno controller.
    Paper(FuzzyController),
    /// A general controller, as FLL.
    General(String),
}

impl Subject {
    /// The paper's controller, if this is one.
    pub fn paper(&self) -> Option<&FuzzyController> {
        match self {
            Subject::Paper(f) => Some(f),
            Subject::General(_) => None,
        }
    }

    /// The FLL text, if this is a general controller.
    pub fn fll(&self) -> Option<&str> {
        match self {
            Subject::General(t) => Some(t),
            Subject::Paper(_) => None,
        }
    }
}

impl PartialEq<FuzzyController> for Subject {
    fn eq(&self, other: &FuzzyController) -> bool {
        self.paper() == Some(other)
    }
}

impl PartialEq<Subject> for FuzzyController {
    fn eq(&self, other: &Subject) -> bool {
        other == self
    }
}

/// The search space of either kind of [`Subject`].
pub(crate) enum SearchSpace {
    Paper(Space),
    General(GeneralSpace),
}

impl SearchSpace {
    pub(crate) fn dim(&self) -> usize {
        match self {
            SearchSpace::Paper(s) => s.dim(),
            SearchSpace::General(s) => s.dim(),
        }
    }

    pub(crate) fn start(&self) -> Subject {
        match self {
            SearchSpace::Paper(s) => Subject::Paper(s.start().clone()),
            SearchSpace::General(s) => Subject::General(s.start().to_string()),
        }
    }

    pub(crate) fn decode(&self, x: &[f64]) -> Subject {
        match self {
            SearchSpace::Paper(s) => Subject::Paper(s.decode(x)),
            SearchSpace::General(s) => Subject::General(s.decode(x)),
        }
    }
}
