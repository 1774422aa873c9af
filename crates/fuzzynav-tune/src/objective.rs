//! The objective: safety first, then smoothness (spec §9).
//!
//! Every candidate is run on the same training episodes as `sign`, so its
//! collisions can be compared episode by episode: `worse` counts the episodes
//! it collides in and `sign` does not, `better` those where `sign` collides
//! and it does not (the discordant pairs of McNemar's test). Its collision
//! excess over `sign` is `worse − better` (= its collisions − `sign`'s); the
//! objective uses an upper confidence bound on it,
//!
//! `u = worse − better + m + z·√(worse + better) − a`
//!
//! where m is a fixed safety margin in episodes, z the bound's normal
//! quantile and a the allowance: a share of `sign`'s collisions by which
//! the candidate may exceed them (the tuner's bar on unseen fields is 5 %). A candidate that behaves like `sign` on most fields has few
//! discordant pairs and a tight bound; one that collides in different fields
//! than `sign` (even as often) has a wide one, and must be clearly safer
//! before it counts as safe. With z = 0 this is the point estimate plus the
//! margin. The candidate's *excess* is `max(0, u) + max(0, timeouts −
//! sign's)`, and candidates are ordered by excess, then by mean ω total
//! variation. So a candidate whose bound says it may collide more often than
//! `sign` loses to one whose bound does not, whatever its smoothness, and
//! among unsafe ones the less unsafe wins (a slope the search can follow).
//! As one number (what the optimiser minimises and the report prints):
//!
//! `objective = excess · P + mean ω TV`, with `P = 2·ω_max·n + 1`
//!
//! where n is the scenario's step count: a mean total variation is at most
//! 2·ω_max per step, so it can never make up for one episode of excess, and
//! the number orders exactly as the pair does.

use crate::eval::Score;
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;

/// The safety reference: `sign`'s counts on the episodes scored, and the
/// bound's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Objective {
    /// Episodes in which `sign` collided.
    pub sign_collisions: u64,
    /// Episodes in which `sign` timed out.
    pub sign_timeouts: u64,
    /// Safety margin m, episodes.
    pub margin: u64,
    /// The normal quantile z of the upper confidence bound (0: the point
    /// estimate).
    pub z: f64,
    /// The allowance a, episodes: collisions beyond `sign`'s that still count
    /// as safe.
    pub allowance: f64,
    /// The weight P of one episode of excess.
    pub penalty: f64,
}

/// A controller's collisions against `sign`'s on the same episodes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Pairs {
    /// Episodes in which it collided and `sign` did not.
    pub worse: u64,
    /// Episodes in which `sign` collided and it did not.
    pub better: u64,
}

impl Pairs {
    /// The discordant pairs of `collided` against `reference`, episode by
    /// episode (both in episode order, of the same length).
    pub fn of(collided: &[bool], reference: &[bool]) -> Pairs {
        let mut p = Pairs::default();
        for (&a, &b) in collided.iter().zip(reference) {
            p.worse += u64::from(a && !b);
            p.better += u64::from(b && !a);
        }
        p
    }
}

/// A score with its objective value.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Terms {
    /// `excess · penalty + mean_omega_total_variation` (smaller is better).
    pub objective: f64,
    /// The upper bound on collisions beyond `sign`'s (with the margin),
    /// clipped at 0, plus timeouts beyond `sign`'s.
    pub excess: f64,
    /// Episodes in which it collided and `sign` did not.
    pub worse: u64,
    /// Episodes in which `sign` collided and it did not.
    pub better: u64,
    /// The figures it was computed from.
    #[serde(flatten)]
    pub score: Score,
}

impl Objective {
    /// The objective for a scenario with `steps` steps and `omega_max`, with
    /// `sign`'s score on the same episodes as the safety reference. The
    /// safety margin `margin` is in episodes; `z` is the bound's quantile;
    /// `tolerance` the share of `sign`'s collisions allowed beyond them.
    pub fn new(
        sign: &Score,
        omega_max: f64,
        steps: usize,
        margin: u64,
        z: f64,
        tolerance: f64,
    ) -> Objective {
        Objective {
            sign_collisions: sign.collisions,
            sign_timeouts: sign.timeouts,
            margin,
            z,
            allowance: tolerance * sign.collisions as f64,
            penalty: 2.0 * omega_max * steps as f64 + 1.0,
        }
    }

    /// The upper confidence bound on the collision excess, clipped at 0, plus
    /// timeouts beyond `sign`'s.
    pub fn excess(&self, s: &Score, p: Pairs) -> f64 {
        let spread = ((p.worse + p.better) as f64).sqrt();
        let bound = p.worse as f64 - p.better as f64 + self.margin as f64 + self.z * spread
            - self.allowance;
        bound.max(0.0) + s.timeouts.saturating_sub(self.sign_timeouts) as f64
    }

    /// The score with its objective value.
    pub fn terms(&self, s: &Score, p: Pairs) -> Terms {
        let excess = self.excess(s, p);
        Terms {
            objective: excess * self.penalty + s.mean_omega_total_variation,
            excess,
            worse: p.worse,
            better: p.better,
            score: *s,
        }
    }

    /// The objective's order: excess first, then mean ω total variation, then
    /// collisions and timeouts (ties of the first two are rare).
    pub fn compare(&self, a: &Terms, b: &Terms) -> Ordering {
        a.excess
            .total_cmp(&b.excess)
            .then(
                a.score
                    .mean_omega_total_variation
                    .total_cmp(&b.score.mean_omega_total_variation),
            )
            .then(a.score.collisions.cmp(&b.score.collisions))
            .then(a.score.timeouts.cmp(&b.score.timeouts))
    }
}
