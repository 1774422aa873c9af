//! The reduction of a batch: per-controller [`Summary`] and the path-length
//! [`Histogram`], summed in index order so any worker count gives the same bits.

use super::{route_length, EpisodeResult};
use crate::controller::ControllerKind;
use crate::scenario::Scenario;
use crate::stats::{mcnemar_exact_p, MeanAcc};
use serde::{Deserialize, Serialize};

/// Lower edge of the path-length histogram on a 12 m route (`paper-static`'s),
/// metres; on a route of length L it is `L · 10/12` ([`HistogramSpec::for_route`]).
/// A reached episode's path is rarely shorter than the route.
pub const HISTOGRAM_MIN: f64 = 10.0;
/// Width of one histogram bin on a 12 m route, metres (`L · 0.5/12` on a route
/// of length L).
pub const HISTOGRAM_BIN_WIDTH: f64 = 0.5;
/// Number of histogram bins: together they cover [10 m, 30 m) on a 12 m
/// route, [5L/6, 5L/2) on a route of length L.
pub const HISTOGRAM_BINS: usize = 40;

/// Length of the route the histogram defaults are written for (`paper-static`).
const REFERENCE_ROUTE: f64 = 12.0;

/// The bins of a path-length histogram.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HistogramSpec {
    /// Lower edge of the first bin, metres.
    pub min: f64,
    /// Width of every bin, metres (> 0).
    pub bin_width: f64,
    /// Number of bins.
    pub bins: usize,
}

impl HistogramSpec {
    /// Bins scaled to the base scenario's straight start → goal distance L:
    /// [`HISTOGRAM_BINS`] bins from `L·10/12` of width `L·0.5/12`, so a 12 m
    /// route (`paper-static`) gets exactly [10 m, 30 m) in 0.5 m bins. A route
    /// of length 0 (start on the goal) gets the 12 m route's bins.
    pub fn for_route(base: &Scenario) -> HistogramSpec {
        let length = route_length(base);
        let scale = if length > 0.0 && length.is_finite() {
            length / REFERENCE_ROUTE
        } else {
            1.0
        };
        HistogramSpec {
            min: HISTOGRAM_MIN * scale,
            bin_width: HISTOGRAM_BIN_WIDTH * scale,
            bins: HISTOGRAM_BINS,
        }
    }
}

/// Counts of reached episodes' path lengths in fixed bins.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Histogram {
    /// Lower edge of the first bin, metres ([`HistogramSpec::min`]).
    pub min: f64,
    /// Width of every bin, metres ([`HistogramSpec::bin_width`]).
    pub bin_width: f64,
    /// `counts[k]` counts paths in [min + k·bin_width, min + (k+1)·bin_width).
    pub counts: Vec<u64>,
    /// Paths shorter than `min`.
    pub below: u64,
    /// Paths at or beyond the last bin's upper edge.
    pub above: u64,
}

impl Histogram {
    pub(super) fn new(spec: HistogramSpec) -> Self {
        Histogram {
            min: spec.min,
            bin_width: spec.bin_width,
            counts: vec![0; spec.bins],
            below: 0,
            above: 0,
        }
    }

    pub(super) fn add(&mut self, v: f64) {
        let k = ((v - self.min) / self.bin_width).floor();
        if k.is_nan() || k < 0.0 {
            // Also catches NaN, which no finite run produces.
            self.below += 1;
        } else if k >= self.counts.len() as f64 {
            self.above += 1;
        } else {
            self.counts[k as usize] += 1;
        }
    }
}

/// One controller's results over a batch.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ControllerSummary {
    /// Which controller: its name (spec §12).
    pub controller: String,
    /// Its kind, given only where a controller is written as an object
    /// (as [`crate::Metrics`]'s `kind`).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub kind: Option<ControllerKind>,
    /// The kind, whether or not it is shown.
    #[serde(skip)]
    pub law: ControllerKind,
    /// Episodes it ran.
    pub episodes: u64,
    /// Episodes in which it reached the goal.
    pub reached: u64,
    /// `reached / episodes`.
    pub success_rate: f64,
    /// Episodes in which it collided at least once (whether or not it reached).
    pub collisions: u64,
    /// Episodes in which it did not reach the goal by t_max.
    pub timeouts: u64,
    /// Mean path length over the reached episodes, metres (`None` if none).
    pub mean_path_length: Option<f64>,
    /// Mean time to goal over the reached episodes, seconds (`None` if none).
    pub mean_time_to_goal: Option<f64>,
    /// Mean total variation of ω over all its episodes, rad/s: the chattering
    /// measure. Timed-out runs count too; they are where chattering piles up.
    pub mean_omega_total_variation: f64,
    /// Mean number of ω sign flips over all its episodes.
    pub mean_omega_sign_flips: f64,
    /// Path lengths of the reached episodes.
    pub path_length_histogram: Histogram,
}

/// The reduction of a batch.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Summary {
    /// Episodes summarised.
    pub episodes: u64,
    /// Mean obstacle count per episode.
    pub mean_obstacles: f64,
    /// One entry per controller, in order of first appearance.
    pub controllers: Vec<ControllerSummary>,
    /// Every two controllers a before b compared on the same episodes
    /// (spec §13); empty with one controller or no episode.
    pub pairs: Vec<Pair>,
}

/// Two controllers compared on the same episodes (spec §13).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Pair {
    /// The first controller's name.
    pub a: String,
    /// The second controller's name.
    pub b: String,
    /// Episodes in which a collided and b did not.
    pub collided_only_a: u64,
    /// Episodes in which b collided and a did not.
    pub collided_only_b: u64,
    /// The exact two-sided McNemar p of those two counts.
    pub mcnemar_p: f64,
    /// Mean over the episodes of a's ω total variation minus b's, rad/s.
    pub tv_diff_mean: f64,
    /// Its normal 95 % interval; `None` below two episodes.
    pub tv_diff_ci95: Option<[f64; 2]>,
}

/// Every pair a before b in the episodes' robot order, over `ordered` (in
/// index order, so the sums, and the bits, are the same for any worker or
/// shard count).
fn pairs(ordered: &[&EpisodeResult]) -> Vec<Pair> {
    let Some(first) = ordered.first() else {
        return Vec::new();
    };
    let n = first.robots.len();
    let mut out = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            let (mut only_a, mut only_b) = (0u64, 0u64);
            let mut diff = MeanAcc::new();
            for r in ordered {
                let (x, y) = (&r.robots[a], &r.robots[b]);
                only_a += u64::from(x.collided && !y.collided);
                only_b += u64::from(y.collided && !x.collided);
                diff.push(x.omega_total_variation - y.omega_total_variation);
            }
            out.push(Pair {
                a: first.robots[a].controller.clone(),
                b: first.robots[b].controller.clone(),
                collided_only_a: only_a,
                collided_only_b: only_b,
                mcnemar_p: mcnemar_exact_p(only_a, only_b),
                tv_diff_mean: diff.mean(),
                tv_diff_ci95: diff.ci95(),
            });
        }
    }
    out
}

/// Running sums for one controller, turned into means at the end.
struct Acc {
    name: String,
    kind: Option<ControllerKind>,
    law: ControllerKind,
    episodes: u64,
    reached: u64,
    collisions: u64,
    path_sum: f64,
    time_sum: f64,
    tv_sum: f64,
    flips_sum: u64,
    histogram: Histogram,
}

impl Summary {
    /// Reduces episode results in index order, whatever the order of the slice
    /// (a parallel run may deliver them in any order), so the floating-point
    /// sums — and the summary — are bit-identical for any worker count.
    /// Path lengths are binned by `histogram` (usually
    /// [`HistogramSpec::for_route`] of the batch's base).
    pub fn from_results(results: &[EpisodeResult], histogram: HistogramSpec) -> Summary {
        let mut ordered: Vec<&EpisodeResult> = results.iter().collect();
        ordered.sort_by_key(|r| r.index);
        let mut accs: Vec<Acc> = Vec::new();
        let mut obstacles_sum: u64 = 0;
        for r in &ordered {
            obstacles_sum += r.obstacles as u64;
            for m in &r.robots {
                let pos = match accs.iter().position(|a| a.name == m.controller) {
                    Some(p) => p,
                    None => {
                        accs.push(Acc {
                            name: m.controller.clone(),
                            kind: m.kind,
                            law: m.kind(),
                            episodes: 0,
                            reached: 0,
                            collisions: 0,
                            path_sum: 0.0,
                            time_sum: 0.0,
                            tv_sum: 0.0,
                            flips_sum: 0,
                            histogram: Histogram::new(histogram),
                        });
                        accs.len() - 1
                    }
                };
                let a = &mut accs[pos];
                a.episodes += 1;
                if m.reached {
                    a.reached += 1;
                    a.path_sum += m.path_length;
                    a.time_sum += m.time_to_goal.unwrap_or(0.0);
                    a.histogram.add(m.path_length);
                }
                if m.collided {
                    a.collisions += 1;
                }
                a.tv_sum += m.omega_total_variation;
                a.flips_sum += m.omega_sign_flips;
            }
        }
        let n = ordered.len() as u64;
        let mean = |sum: f64, count: u64| (count > 0).then(|| sum / count as f64);
        Summary {
            episodes: n,
            mean_obstacles: mean(obstacles_sum as f64, n).unwrap_or(0.0),
            controllers: accs
                .into_iter()
                .map(|a| ControllerSummary {
                    controller: a.name,
                    kind: a.kind,
                    law: a.law,
                    episodes: a.episodes,
                    reached: a.reached,
                    success_rate: a.reached as f64 / a.episodes as f64,
                    collisions: a.collisions,
                    timeouts: a.episodes - a.reached,
                    mean_path_length: mean(a.path_sum, a.reached),
                    mean_time_to_goal: mean(a.time_sum, a.reached),
                    mean_omega_total_variation: a.tv_sum / a.episodes as f64,
                    mean_omega_sign_flips: a.flips_sum as f64 / a.episodes as f64,
                    path_length_histogram: a.histogram,
                })
                .collect(),
            pairs: pairs(&ordered),
        }
    }
}
