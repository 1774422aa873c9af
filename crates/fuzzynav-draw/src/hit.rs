//! What can be grabbed on the scene and where: the selection, the handles'
//! geometry and the hit test. The page asks these instead of keeping a copy.

use crate::scene::ARROW_SECONDS;
use crate::view::View;
use fuzzynav::Scenario;
use std::f64::consts::FRAC_1_SQRT_2;

/// What the page has selected (drawn with its handles).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Selection {
    /// The start pose.
    Start,
    /// The goal.
    Goal,
    /// Obstacle i.
    Obstacle(usize),
}

/// What is under a pointer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hit {
    /// The start's heading handle.
    Heading,
    /// The selected obstacle's radius handle.
    Radius(usize),
    /// An obstacle's velocity handle (arrow tip).
    Velocity(usize),
    /// The goal.
    Goal,
    /// The start.
    Start,
    /// An obstacle's body.
    Obstacle(usize),
}

/// The start's heading handle, in pixels.
pub fn heading_handle(s: &Scenario, v: &View) -> (f64, f64) {
    let (x, y) = v.to_px(s.start.x, s.start.y);
    let len = (s.robot.radius * v.scale + 24.0).max(34.0);
    (
        x + libm::cos(s.start.heading) * len,
        y - libm::sin(s.start.heading) * len,
    )
}

/// Obstacle i's handles at time t, in world coordinates: the radius handle
/// (on its rim, up-right) and the velocity handle (the arrow tip, or beside
/// a static obstacle, where dragging gives it a velocity).
pub fn obstacle_handles(s: &Scenario, i: usize, t: f64, scale: f64) -> Option<[(f64, f64); 2]> {
    let o = s.obstacles.get(i)?;
    let c = o.center_at(t);
    let k = FRAC_1_SQRT_2;
    let radius = (c.x + o.radius * k, c.y + o.radius * k);
    let velocity = if o.speed > 0.0 {
        let a = o.center_at(t + ARROW_SECONDS);
        (a.x, a.y)
    } else {
        let off = o.radius + 22.0 / scale;
        (c.x + off * k, c.y - off * k)
    };
    Some([radius, velocity])
}

/// What is under pixel (sx, sy) at time t: the selected obstacle's
/// handles, the heading handle, a velocity arrow's tip, the goal, the
/// start, an obstacle (the topmost, i.e. the last), in that order. `touch`
/// widens the tolerance for a finger.
pub fn hit(
    s: &Scenario,
    v: &View,
    t: f64,
    selection: Option<Selection>,
    sx: f64,
    sy: f64,
    touch: bool,
) -> Option<Hit> {
    let tol = if touch { 16.0 } else { 9.0 };
    let near = |x: f64, y: f64, r: f64| {
        let (px, py) = v.to_px(x, y);
        libm::hypot(px - sx, py - sy) <= r
    };
    if let Some(Selection::Obstacle(i)) = selection {
        if let Some([r, vel]) = obstacle_handles(s, i, t, v.scale) {
            if near(r.0, r.1, tol + 2.0) {
                return Some(Hit::Radius(i));
            }
            if near(vel.0, vel.1, tol + 2.0) {
                return Some(Hit::Velocity(i));
            }
        }
    }
    let (hx, hy) = heading_handle(s, v);
    if libm::hypot(hx - sx, hy - sy) <= tol + 2.0 {
        return Some(Hit::Heading);
    }
    for (i, o) in s.obstacles.iter().enumerate().rev() {
        if o.speed > 0.0 {
            let a = o.center_at(t + ARROW_SECONDS);
            if near(a.x, a.y, tol) {
                return Some(Hit::Velocity(i));
            }
        }
    }
    if near(s.goal.x, s.goal.y, tol.max(s.goal_tolerance * v.scale)) {
        return Some(Hit::Goal);
    }
    if near(s.start.x, s.start.y, tol.max(s.robot.radius * v.scale)) {
        return Some(Hit::Start);
    }
    for (i, o) in s.obstacles.iter().enumerate().rev() {
        let c = o.center_at(t);
        if near(
            c.x,
            c.y,
            (o.radius * v.scale).max(6.0) + if touch { 6.0 } else { 2.0 },
        ) {
            return Some(Hit::Obstacle(i));
        }
    }
    None
}
