//! Differential-drive kinematics (paper §3.A, with spec §4's sign fix).

use crate::angle::wrap;
use crate::math::{cos, sin};
use serde::{Deserialize, Serialize};

/// A robot pose: position and heading.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading α, radians counter-clockwise from +x.
    pub heading: f64,
}

/// Wheel speeds (V_L, V_R) for forward speed `v` and angular velocity `omega`.
///
/// The paper's Eq. 4 has the signs swapped, which with its Eq. 1 would give
/// α̇ = −ω; spec §4 uses V_R = V + Lω/2, V_L = V − Lω/2 so that α̇ = ω.
#[inline]
pub fn wheel_speeds(v: f64, omega: f64, wheel_base: f64) -> (f64, f64) {
    (v - wheel_base * omega / 2.0, v + wheel_base * omega / 2.0)
}

/// Body velocities (V, ω) from wheel speeds: Eq. 1, `V = (V_R + V_L)/2`,
/// `ω = (V_R − V_L)/L`.
#[inline]
pub fn body_velocity(v_left: f64, v_right: f64, wheel_base: f64) -> (f64, f64) {
    ((v_right + v_left) / 2.0, (v_right - v_left) / wheel_base)
}

impl Pose {
    /// Integrates Eq. 1 exactly over `tau` with (V, ω) held (zero-order hold).
    ///
    /// The robot moves on a circular arc of radius V/ω, or a straight line when
    /// |ω| ≤ 1e-12 (where V/ω would lose all precision).
    #[inline]
    pub fn integrate(self, v: f64, omega: f64, tau: f64) -> Pose {
        let a = self.heading;
        let (x, y) = if omega.abs() > 1e-12 {
            let r = v / omega;
            let a1 = a + omega * tau;
            (
                self.x + r * (sin(a1) - sin(a)),
                self.y - r * (cos(a1) - cos(a)),
            )
        } else {
            (self.x + v * tau * cos(a), self.y + v * tau * sin(a))
        };
        Pose {
            x,
            y,
            heading: wrap(a + omega * tau),
        }
    }

    /// The position as a vector.
    #[inline]
    pub fn position(&self) -> glam::DVec2 {
        glam::DVec2::new(self.x, self.y)
    }
}
