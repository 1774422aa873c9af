//! Spec §16: the signals a fuzzy controller may read, which the world
//! computes for every robot at every step, natively and in wasm alike.
//!
//! Today's controllers read only `heading_error`; the others are computed
//! beside it and change nothing a robot does, so every trace keeps its bits.

use glam::DVec2;
use serde::Serialize;

/// The signals of one robot at one step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Signals {
    /// e, rad: the planner's heading error (spec §2).
    pub heading_error: f64,
    /// (e_k − e_{k−1})/dt, rad/s; 0 at a robot's first step.
    pub heading_error_rate: f64,
    /// m: from the robot's edge to the nearest edge of an obstacle that
    /// overlaps the sensing disc, clamped to [0, R]; R (the disc radius) when
    /// none does. The clamp at R keeps the signal from jumping when an
    /// obstacle enters the disc at its far rim, up to 2R away.
    pub obstacle_distance: f64,
    /// m: from the robot's centre to the goal.
    pub goal_distance: f64,
}

impl Signals {
    /// The signal names, as documents and files name them.
    pub const NAMES: [&'static str; 4] = [
        "heading_error",
        "heading_error_rate",
        "obstacle_distance",
        "goal_distance",
    ];

    /// The signal of that name.
    pub fn get(&self, name: &str) -> Option<f64> {
        Self::NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| self.at(i))
    }

    /// Signal `i` of [`Signals::NAMES`] (the last for any larger `i`).
    pub fn at(&self, i: usize) -> f64 {
        match i {
            0 => self.heading_error,
            1 => self.heading_error_rate,
            2 => self.obstacle_distance,
            _ => self.goal_distance,
        }
    }

    /// Sets signal `i` of [`Signals::NAMES`] (the last for any larger `i`),
    /// as an evaluation at chosen points (`eval`, the page's surface) does.
    pub fn set_at(&mut self, i: usize, v: f64) {
        match i {
            0 => self.heading_error = v,
            1 => self.heading_error_rate = v,
            2 => self.obstacle_distance = v,
            _ => self.goal_distance = v,
        }
    }

    /// The signals of a robot at `p` (radius `robot_radius`) whose plan gave
    /// `e` with sensing disc (`disc_center`, `disc_radius`), after a step
    /// whose error was `previous_e` (`None` at its first step), among
    /// obstacles given as (centre, radius).
    #[allow(clippy::too_many_arguments)]
    pub fn compute(
        p: DVec2,
        robot_radius: f64,
        e: f64,
        previous_e: Option<f64>,
        dt: f64,
        disc_center: DVec2,
        disc_radius: f64,
        goal: DVec2,
        obstacles: impl Iterator<Item = (DVec2, f64)>,
    ) -> Signals {
        let mut nearest = disc_radius;
        for (c, r) in obstacles {
            if c.distance(disc_center) < disc_radius + r {
                let d = (p.distance(c) - r - robot_radius).max(0.0);
                if d < nearest {
                    nearest = d;
                }
            }
        }
        Signals {
            heading_error: e,
            heading_error_rate: previous_e.map_or(0.0, |pe| (e - pe) / dt),
            obstacle_distance: nearest,
            goal_distance: p.distance(goal),
        }
    }
}
