//! Controllers: the map from heading error e to angular velocity ω (spec §3).
//!
//! Every controller sees the same planner output; they differ only here.

use crate::fuzzy::{FuzzyController, FuzzyEngine};
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// The controllers a scenario can run, one robot each.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ControllerKind {
    /// The paper's zero-order Sugeno controller (§3.C, Eqs. 8–9).
    Fuzzy,
    /// Savkin & Wang's bang-bang law, `ω = ω_max · sign(e)` (the paper's Eq. 10).
    Sign,
    /// The classical boundary-layer fix for chattering,
    /// `ω = ω_max · clamp(e / b, −1, 1)`.
    Saturation,
}

impl ControllerKind {
    /// Every kind, in display order.
    pub const ALL: [ControllerKind; 3] = [Self::Fuzzy, Self::Sign, Self::Saturation];

    /// The name used in JSON, the CLI and the page.
    pub fn name(self) -> &'static str {
        match self {
            Self::Fuzzy => "fuzzy",
            Self::Sign => "sign",
            Self::Saturation => "saturation",
        }
    }
}

impl std::fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A controller ready to evaluate: its kind and the parameters it needs.
#[derive(Clone, Debug, PartialEq)]
pub enum Controller {
    /// Sugeno fuzzy controller, compiled ([`Controller::fuzzy`]).
    Fuzzy(FuzzyEngine),
    /// Bang-bang sign law.
    Sign,
    /// Linear inside the boundary layer `|e| < boundary`, saturated outside.
    Saturation {
        /// Boundary-layer half-width b, radians (> 0).
        boundary: f64,
    },
}

/// Clamps a heading error to the fuzzy input universe [−π/2, π/2].
#[inline]
pub fn clamp_error(e: f64) -> f64 {
    e.clamp(-FRAC_PI_2, FRAC_PI_2)
}

impl Controller {
    /// The fuzzy controller of a document, compiled for evaluation.
    pub fn fuzzy(f: &FuzzyController) -> Controller {
        Controller::Fuzzy(f.compile())
    }

    /// The kind of this controller.
    pub fn kind(&self) -> ControllerKind {
        match self {
            Controller::Fuzzy(_) => ControllerKind::Fuzzy,
            Controller::Sign => ControllerKind::Sign,
            Controller::Saturation { .. } => ControllerKind::Saturation,
        }
    }

    /// ω for heading error `e`: e is clamped to [−π/2, π/2], ω to ±`omega_max`.
    #[inline]
    pub fn omega(&self, e: f64, omega_max: f64) -> f64 {
        let e = clamp_error(e);
        let w = match self {
            Controller::Fuzzy(f) => f.output(e),
            Controller::Sign => {
                if e > 0.0 {
                    omega_max
                } else if e < 0.0 {
                    -omega_max
                } else {
                    0.0
                }
            }
            Controller::Saturation { boundary } => omega_max * (e / boundary).clamp(-1.0, 1.0),
        };
        w.clamp(-omega_max, omega_max)
    }
}
