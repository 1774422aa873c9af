//! Evaluation of one controller on a set of batch episodes, splittable by
//! episode ranges.
//!
//! A [`Job`] is self-contained (the scenario with the controller to test, the
//! batch configuration with the seed and episode count), so it can be sent to
//! a worker as it is. [`evaluate`] runs any range of its episodes and returns
//! one [`Outcome`] per episode; [`Score::from_outcomes`] reduces the
//! concatenated outcomes of all ranges, in any order, in index order. So a
//! job's score is bit-identical however its episodes were split across
//! workers, and equals a serial run.

use fuzzynav::batch::{self, BatchConfig};
use fuzzynav::{ControllerKind, Scenario, ScenarioError};
use serde::{Deserialize, Serialize};

/// One controller to run on one seed's episodes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Job {
    /// Identifies the job in [`crate::Tuner::tell`].
    pub id: u64,
    /// What the job is for: `"candidate"`, `"sign"`, `"saturation"`, `"start"`
    /// or `"best"` (display only).
    pub role: String,
    /// The base scenario, with the controller under test in `fuzzy` when
    /// `config.controllers` is `["fuzzy"]`.
    pub scenario: Scenario,
    /// Seed, episode count and the one controller run (`config.controllers`).
    pub config: BatchConfig,
}

impl Job {
    /// The controller this job runs.
    pub fn controller(&self) -> ControllerKind {
        self.config.controllers[0].kind()
    }
}

/// What one episode says about the one controller a job runs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Outcome {
    /// Episode index.
    pub index: u64,
    /// Whether it reached the goal before t_max.
    pub reached: bool,
    /// Whether it collided at least once.
    pub collided: bool,
    /// Total variation of ω over the run, rad/s.
    pub omega_total_variation: f64,
    /// Path length, metres.
    pub path_length: f64,
}

/// Runs episodes `start..end` of `job` (clipped to its episode count) and
/// returns their outcomes in index order.
pub fn evaluate(job: &Job, start: u64, end: u64) -> Result<Vec<Outcome>, ScenarioError> {
    let end = end.min(job.config.episodes);
    (start..end)
        .map(|i| {
            let r = batch::run_episode(&job.scenario, &job.config, i)?;
            let m = &r.robots[0];
            Ok(Outcome {
                index: i,
                reached: m.reached,
                collided: m.collided,
                omega_total_variation: m.omega_total_variation,
                path_length: m.path_length,
            })
        })
        .collect()
}

/// A controller's figures over one seed's episodes: the objective's terms.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Score {
    /// Episodes run.
    pub episodes: u64,
    /// Episodes with at least one collision.
    pub collisions: u64,
    /// Episodes that did not reach the goal by t_max.
    pub timeouts: u64,
    /// `collisions / episodes`.
    pub collision_rate: f64,
    /// Mean total variation of ω over all episodes, rad/s (the chattering
    /// measure the tuner minimises).
    pub mean_omega_total_variation: f64,
    /// Mean path length over the reached episodes, metres (`None` if none).
    pub mean_path_length: Option<f64>,
}

impl Score {
    /// Reduces the outcomes of a job of `episodes` episodes, given in any
    /// order, in index order. Fails unless every index `0..episodes` appears
    /// exactly once.
    pub fn from_outcomes(outcomes: &[Outcome], episodes: u64) -> Result<Score, String> {
        let mut ordered: Vec<&Outcome> = outcomes.iter().collect();
        ordered.sort_by_key(|o| o.index);
        if ordered.len() as u64 != episodes
            || ordered.iter().enumerate().any(|(k, o)| o.index != k as u64)
        {
            return Err(format!(
                "outcomes must cover episodes 0..{episodes} once each, got {} outcomes",
                outcomes.len()
            ));
        }
        let mut collisions = 0;
        let mut timeouts = 0;
        let mut tv = 0.0;
        let mut path = 0.0;
        let mut reached = 0u64;
        for o in ordered {
            collisions += u64::from(o.collided);
            if o.reached {
                reached += 1;
                path += o.path_length;
            } else {
                timeouts += 1;
            }
            tv += o.omega_total_variation;
        }
        let n = episodes.max(1) as f64;
        Ok(Score {
            episodes,
            collisions,
            timeouts,
            collision_rate: collisions as f64 / n,
            mean_omega_total_variation: tv / n,
            mean_path_length: (reached > 0).then(|| path / reached as f64),
        })
    }
}
