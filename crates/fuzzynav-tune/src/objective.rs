//! The objective: safety first, then smoothness (spec §9).
//!
//! A candidate's *excess* is how many more training episodes it collides in
//! than `sign` less a safety margin m, plus how many more it times out in
//! (each clipped at 0): `max(0, collisions − (sign − m)) + max(0, timeouts −
//! sign's)`. Excess grows with collisions, so with any margin a candidate
//! that collides more often than `sign` has more excess than one that does
//! not. The
//! objective orders candidates by excess first and mean ω total variation
//! second, so a candidate that collides or times out more often than `sign`
//! loses to one that does not, whatever its smoothness. As one number (what
//! the optimiser minimises and the report prints):
//!
//! `objective = excess · P + mean ω TV`, with `P = 2·ω_max·n + 1`
//!
//! where n is the scenario's step count: a mean total variation is at most
//! 2·ω_max per step, so it can never make up for one episode of excess, and
//! the number orders exactly as the pair does.

use crate::eval::Score;
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;

/// The safety reference: `sign`'s counts on the training episodes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Objective {
    /// Episodes in which `sign` collided.
    pub sign_collisions: u64,
    /// Episodes in which `sign` timed out.
    pub sign_timeouts: u64,
    /// Safety margin m, episodes.
    pub margin: u64,
    /// The weight P of one episode of excess.
    pub penalty: f64,
}

/// A score with its objective value.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Terms {
    /// `excess · penalty + mean_omega_total_variation` (smaller is better).
    pub objective: f64,
    /// Collisions beyond `sign`'s less the margin, plus timeouts beyond `sign`'s (≥ 0).
    pub excess: u64,
    /// The figures it was computed from.
    #[serde(flatten)]
    pub score: Score,
}

impl Objective {
    /// The objective for a scenario with `steps` steps and `omega_max`, with
    /// `sign`'s training score as the safety reference.
    /// The safety margin `margin` is in episodes.
    pub fn new(sign: &Score, omega_max: f64, steps: usize, margin: u64) -> Objective {
        Objective {
            sign_collisions: sign.collisions,
            sign_timeouts: sign.timeouts,
            margin,
            penalty: 2.0 * omega_max * steps as f64 + 1.0,
        }
    }

    /// Collisions beyond `sign`'s less the margin, plus timeouts beyond `sign`'s.
    pub fn excess(&self, s: &Score) -> u64 {
        (s.collisions + self.margin).saturating_sub(self.sign_collisions)
            + s.timeouts.saturating_sub(self.sign_timeouts)
    }

    /// The score with its objective value.
    pub fn terms(&self, s: &Score) -> Terms {
        let excess = self.excess(s);
        Terms {
            objective: excess as f64 * self.penalty + s.mean_omega_total_variation,
            excess,
            score: *s,
        }
    }

    /// The objective's order: excess first, then mean ω total variation, then
    /// collisions and timeouts (ties of the first two are rare).
    pub fn compare(&self, a: &Score, b: &Score) -> Ordering {
        self.excess(a)
            .cmp(&self.excess(b))
            .then(
                a.mean_omega_total_variation
                    .total_cmp(&b.mean_omega_total_variation),
            )
            .then(a.collisions.cmp(&b.collisions))
            .then(a.timeouts.cmp(&b.timeouts))
    }
}
