//! Angle helpers. Angles are radians, counter-clockwise from +x.

use std::f64::consts::{PI, TAU};

/// Maps an angle to (−π, π].
///
/// Uses `rem_euclid` so the result does not depend on how many turns the
/// input is away from the range; the upper end is closed so that `wrap(π)`
/// and `wrap(−π)` are both π, as the spec requires.
#[inline]
pub fn wrap(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    let r = (a + PI).rem_euclid(TAU) - PI;
    if r <= -PI {
        r + TAU
    } else {
        r
    }
}

/// Bearing of point `n` as seen from `p`, relative to `heading`, in (−π, π].
#[inline]
pub fn bearing(p: glam::DVec2, heading: f64, n: glam::DVec2) -> f64 {
    let d = n - p;
    wrap(crate::math::atan2(d.y, d.x) - heading)
}
