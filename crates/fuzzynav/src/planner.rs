//! The planner of the paper's §3.B (Eqs. 5–7), as fixed by spec §2.
//!
//! A sensing disc C of radius R sits ahead of the robot, touching it. Every
//! obstacle, inflated by the robot's radius and a safety margin, that cuts
//! C's boundary blocks an interval of bearings. The merged intervals give the
//! sorted list of edges θ_T; the edge nearest the current heading and its
//! neighbour bound the free gap the robot aims for.

use crate::angle::{bearing, wrap};
use crate::math::{asin, atan2, unit};
use glam::DVec2;
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// How an obstacle's blocked interval is computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum PlannerMode {
    /// The paper's Eq. 5: only the two points where C's boundary meets the
    /// inflated obstacle. An obstacle wholly inside C is not seen (the paper's
    /// blind spot).
    #[default]
    Paper,
    /// The bearings of all of the obstacle that lies inside C: the boundary
    /// intersections plus the tangent points from the robot that fall inside C.
    Extent,
}

/// Planner parameters (the scenario's `planner` object).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct PlannerConfig {
    /// Radius R of the sensing disc, metres.
    pub disc_radius: f64,
    /// Extra clearance added to every obstacle's radius, metres.
    pub safety_margin: f64,
    /// How blocked intervals are computed.
    #[serde(default)]
    pub mode: PlannerMode,
}

/// One obstacle's blocked interval of bearings, before merging.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Blocked {
    /// Index of the obstacle in the scenario.
    pub obstacle: usize,
    /// Lowest bearing, relative to the heading.
    pub lo: f64,
    /// Highest bearing, relative to the heading.
    pub hi: f64,
}

/// Kind of a point the planner used.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum PointKind {
    /// Where C's boundary meets an inflated obstacle.
    Intersection,
    /// A tangent point from the robot to an inflated obstacle, inside C
    /// (`extent` mode only).
    Tangent,
}

/// A point the planner used, with the obstacle it belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PlanPoint {
    /// Index of the obstacle in the scenario.
    pub obstacle: usize,
    /// What the point is.
    pub kind: PointKind,
    /// World position.
    pub x: f64,
    /// World position.
    pub y: f64,
}

/// How an obstacle the planner cannot see overlaps the sensing disc C.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Overlap {
    /// The inflated obstacle lies wholly inside C: the paper's blind spot.
    InsideC,
    /// The inflated obstacle covers all of C, robot included.
    ContainsC,
    /// The robot is inside the inflated obstacle.
    ContainsRobot,
    /// Any other overlap that gave fewer than two points.
    Overlaps,
}

/// An obstacle whose inflated circle overlaps C but which gave no blocked
/// interval: the planner does not see it (spec §2's blind spot and its kin).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Unseen {
    /// Index of the obstacle in the scenario.
    pub obstacle: usize,
    /// How it overlaps C.
    pub why: Overlap,
}

/// The full explanation of one planning step (spec §2), for display and tests.
///
/// A `Plan` is reusable: [`PlannerConfig::plan_into`] clears and refills it,
/// so a running simulation does not allocate once its buffers have grown.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Plan {
    /// Centre Ω of the sensing disc.
    #[cfg_attr(feature = "ts", ts(type = "[number, number]"))]
    pub disc_center: DVec2,
    /// Radius R of the sensing disc.
    pub disc_radius: f64,
    /// Blocked interval of every obstacle that produced one, by obstacle index.
    pub blocked: Vec<Blocked>,
    /// Merged edges θ_T relative to the heading, ascending.
    pub theta: Vec<f64>,
    /// The same edges as absolute directions, `wrap(α + θ)`.
    pub theta_abs: Vec<f64>,
    /// 1-based index I of the edge nearest the heading, if anything was sensed.
    pub index: Option<usize>,
    /// 0 = nothing sensed (aim at the goal), 1–4 = the paper's cases.
    pub case: u8,
    /// The other end φ of the chosen gap, relative to the heading.
    pub phi: Option<f64>,
    /// Heading error e handed to the controllers.
    pub e: f64,
    /// Absolute new direction γ = wrap(α + e).
    pub gamma: f64,
    /// Intersection and tangent points used.
    pub points: Vec<PlanPoint>,
    /// Obstacles overlapping C that gave no blocked interval, by index (not
    /// written when there are none, so `fuzzynav plan` prints it only when
    /// something is unseen).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    #[cfg_attr(feature = "ts", ts(as = "Option<Vec<Unseen>>", optional))]
    pub unseen: Vec<Unseen>,
    #[serde(skip)]
    scratch: Scratch,
}

/// Intersections of two circles, if their boundaries cross at two points.
///
/// The strict inequalities follow the spec: tangent circles (one common point)
/// and nested circles give nothing.
#[inline]
fn circle_intersections(c0: DVec2, r0: f64, c1: DVec2, r1: f64) -> Option<(DVec2, DVec2)> {
    let d_vec = c1 - c0;
    let d = d_vec.length();
    if !((r0 - r1).abs() < d && d < r0 + r1) {
        return None;
    }
    let a = (r0 * r0 - r1 * r1 + d * d) / (2.0 * d);
    let h = (r0 * r0 - a * a).max(0.0).sqrt();
    let u = d_vec / d;
    let mid = c0 + u * a;
    let perp = DVec2::new(-u.y, u.x) * h;
    Some((mid + perp, mid - perp))
}

/// z-component of the 2-D cross product: > 0 when `b` is left of `a`.
#[inline]
fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Tangent points from `p` to the circle (`c`, `r`); requires |c − p| > r.
#[inline]
fn tangent_points(p: DVec2, c: DVec2, r: f64) -> (DVec2, DVec2) {
    let d_vec = c - p;
    let d = d_vec.length();
    let len = (d * d - r * r).max(0.0).sqrt();
    let base = atan2(d_vec.y, d_vec.x);
    let beta = asin(r / d);
    let t1 = p + unit(base + beta) * len;
    let t2 = p + unit(base - beta) * len;
    (t1, t2)
}

impl PlannerConfig {
    /// Plans one step and returns a fresh [`Plan`]. See [`Self::plan_into`].
    pub fn plan(
        &self,
        p: DVec2,
        heading: f64,
        goal: DVec2,
        inflate: f64,
        obstacles: impl IntoIterator<Item = (DVec2, f64)>,
    ) -> Plan {
        let mut out = Plan::default();
        self.plan_into(p, heading, goal, inflate, obstacles, &mut out);
        out
    }

    /// Plans one step for a robot at `p` with heading `heading`.
    ///
    /// `obstacles` yields each obstacle's centre at the current time and its
    /// radius; `inflate` is the robot's radius (the safety margin is added
    /// here). The result is written to `out`, reusing its buffers.
    pub fn plan_into(
        &self,
        p: DVec2,
        heading: f64,
        goal: DVec2,
        inflate: f64,
        obstacles: impl IntoIterator<Item = (DVec2, f64)>,
        out: &mut Plan,
    ) {
        let r_disc = self.disc_radius;
        let ahead = unit(heading);
        let omega = p + ahead * r_disc;
        out.disc_center = omega;
        out.disc_radius = r_disc;
        out.blocked.clear();
        out.theta.clear();
        out.theta_abs.clear();
        out.points.clear();
        out.unseen.clear();

        for (i, (c, radius)) in obstacles.into_iter().enumerate() {
            let r = radius + inflate + self.safety_margin;
            let mut lo = f64::INFINITY;
            let mut hi = f64::NEG_INFINITY;
            let mut count = 0usize;
            // Which side of the heading the obstacle lies on, for a point at p itself.
            let side = if cross(ahead, c - p) >= 0.0 {
                FRAC_PI_2
            } else {
                -FRAC_PI_2
            };
            let near = 1e-9 * r_disc.max(1.0);
            let mut take = |n: DVec2, kind: PointKind, out: &mut Plan| {
                // An obstacle whose boundary passes through the robot meets C at
                // p itself, where atan2 of a rounding-noise vector is arbitrary.
                // Along C the bearing tends to ±π/2 there (C's tangent at p is
                // square to the heading), on the obstacle's side.
                let b = if n.distance(p) <= near {
                    side
                } else {
                    bearing(p, heading, n)
                };
                lo = lo.min(b);
                hi = hi.max(b);
                count += 1;
                out.points.push(PlanPoint {
                    obstacle: i,
                    kind,
                    x: n.x,
                    y: n.y,
                });
            };
            if let Some((n1, n2)) = circle_intersections(omega, r_disc, c, r) {
                take(n1, PointKind::Intersection, out);
                take(n2, PointKind::Intersection, out);
            }
            // |c − Ω|, and whether the inflated obstacle overlaps C at all:
            // the extent test and the unseen list below both need it.
            let d = c.distance(omega);
            let overlaps_c = d < r_disc + r;
            if self.mode == PlannerMode::Extent && overlaps_c && c.distance(p) > r {
                let (t1, t2) = tangent_points(p, c, r);
                for t in [t1, t2] {
                    if t.distance(omega) <= r_disc {
                        take(t, PointKind::Tangent, out);
                    }
                }
            }
            if count >= 2 {
                out.blocked.push(Blocked {
                    obstacle: i,
                    lo,
                    hi,
                });
            } else if overlaps_c {
                let why = if d + r <= r_disc {
                    Overlap::InsideC
                } else if d + r_disc <= r {
                    Overlap::ContainsC
                } else if c.distance(p) < r {
                    Overlap::ContainsRobot
                } else {
                    Overlap::Overlaps
                };
                out.unseen.push(Unseen { obstacle: i, why });
            }
        }

        // Merge overlapping intervals so θ_T alternates lower/upper edges; this is
        // what makes the paper's odd/even cases meaningful with overlapping obstacles.
        let mut sorted = std::mem::take(&mut out.scratch.0);
        sorted.clear();
        sorted.extend(out.blocked.iter().map(|b| (b.lo, b.hi)));
        sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut current: Option<(f64, f64)> = None;
        for (lo, hi) in sorted.iter().copied() {
            current = match current {
                Some((clo, chi)) if lo <= chi => Some((clo, chi.max(hi))),
                Some((clo, chi)) => {
                    out.theta.push(clo);
                    out.theta.push(chi);
                    Some((lo, hi))
                }
                None => Some((lo, hi)),
            };
        }
        if let Some((clo, chi)) = current {
            out.theta.push(clo);
            out.theta.push(chi);
        }
        out.scratch.0 = sorted;
        out.theta_abs
            .extend(out.theta.iter().map(|t| wrap(heading + t)));

        if out.theta.is_empty() {
            let g = goal - p;
            out.index = None;
            out.case = 0;
            out.phi = None;
            out.e = wrap(atan2(g.y, g.x) - heading);
        } else {
            let n2 = out.theta.len();
            // argmin |θ_T[k]|, ties to the lowest k (strict < keeps the first).
            let mut best = 0usize;
            for k in 1..n2 {
                if out.theta[k].abs() < out.theta[best].abs() {
                    best = k;
                }
            }
            let idx = best + 1; // 1-based, as in the paper
            let (case, phi) = if idx % 2 == 1 {
                if idx == 1 {
                    (1, -FRAC_PI_2)
                } else {
                    (2, out.theta[idx - 2])
                }
            } else if idx == n2 {
                (3, FRAC_PI_2)
            } else {
                (4, out.theta[idx])
            };
            out.index = Some(idx);
            out.case = case;
            out.phi = Some(phi);
            out.e = (out.theta[best] + phi) / 2.0;
        }
        out.gamma = wrap(heading + out.e);
    }
}

/// Sorting buffer kept inside [`Plan`] so planning allocates nothing in
/// steady state. It is not part of the explanation: it never compares unequal
/// and is never serialized.
#[derive(Clone, Debug, Default)]
pub struct Scratch(Vec<(f64, f64)>);

impl PartialEq for Scratch {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}
