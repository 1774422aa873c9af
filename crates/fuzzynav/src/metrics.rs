//! Per-robot metrics (spec §5), accumulated step by step.

use crate::controller::ControllerKind;
use serde::Serialize;

/// The metrics of one robot, as the CLI prints them in `robots`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Metrics {
    /// The name of the controller that drove this robot (spec §12; in a
    /// version-1 or -2 document, its kind's name).
    pub controller: String,
    /// Its kind, given only where a controller is written as an object
    /// ([`crate::controller::shows_kinds`]), so that version-1 and -2
    /// documents' outputs keep their bytes. [`Metrics::kind`] always knows it.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub kind: Option<ControllerKind>,
    /// The kind, whether or not it is shown.
    #[serde(skip)]
    pub law: ControllerKind,
    /// Whether the robot came within `goal_tolerance` of the goal.
    pub reached: bool,
    /// t at arrival, if it arrived.
    pub time_to_goal: Option<f64>,
    /// Σ |p_{k+1} − p_k| over the steps taken (chords of the arcs), metres.
    pub path_length: f64,
    /// Smallest clearance sample, metres; `None` when there are no obstacles.
    pub min_clearance: Option<f64>,
    /// Whether any clearance sample was negative.
    pub collided: bool,
    /// Σ |ω_k − ω_{k−1}| over the commands applied, rad/s.
    pub omega_total_variation: f64,
    /// Count of k ≥ 1 with ω_k · ω_{k−1} < 0.
    pub omega_sign_flips: u64,
    /// Commands applied.
    pub steps: u64,
}

impl Metrics {
    /// Fresh metrics for a robot that has not moved yet.
    pub fn new(name: impl Into<String>, kind: ControllerKind, show_kind: bool) -> Self {
        Metrics {
            controller: name.into(),
            kind: show_kind.then_some(kind),
            law: kind,
            reached: false,
            time_to_goal: None,
            path_length: 0.0,
            min_clearance: None,
            collided: false,
            omega_total_variation: 0.0,
            omega_sign_flips: 0,
            steps: 0,
        }
    }

    /// The kind of controller that drove this robot.
    pub fn kind(&self) -> ControllerKind {
        self.law
    }

    /// Records one clearance sample.
    #[inline]
    pub fn sample_clearance(&mut self, c: f64) {
        self.min_clearance = Some(match self.min_clearance {
            Some(m) => m.min(c),
            None => c,
        });
        if c < 0.0 {
            self.collided = true;
        }
    }

    /// Records one applied command and the distance it moved the robot.
    #[inline]
    pub fn command(&mut self, omega: f64, previous: Option<f64>, moved: f64) {
        if let Some(p) = previous {
            self.omega_total_variation += (omega - p).abs();
            if omega * p < 0.0 {
                self.omega_sign_flips += 1;
            }
        }
        self.path_length += moved;
        self.steps += 1;
    }
}
