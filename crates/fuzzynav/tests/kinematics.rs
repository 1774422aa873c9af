//! Kinematics values (spec §4), computed by hand.

use fuzzynav::angle::wrap;
use fuzzynav::kinematics::{body_velocity, wheel_speeds};
use fuzzynav::Pose;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_6, PI, TAU};

mod common;
use common::{close, close_angle};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

fn pose(x: f64, y: f64, heading: f64) -> Pose {
    Pose { x, y, heading }
}

fn at(p: Pose, x: f64, y: f64, heading: f64) {
    close(p.x, x, "x");
    close(p.y, y, "y");
    close_angle(p.heading, heading, "heading");
    assert!(p.heading > -PI && p.heading <= PI, "heading not wrapped");
}

/// A full circle: V = 0.5, ω = 0.25 → radius V/ω = 2, period T = 2π/ω = 8π.
/// After T the robot is back at its start with its start heading.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn full_circle_returns_to_start() {
    let start = pose(1.0, 2.0, 0.3);
    at(start.integrate(0.5, 0.25, TAU / 0.25), 1.0, 2.0, 0.3);
    // Clockwise too.
    at(start.integrate(0.5, -0.25, TAU / 0.25), 1.0, 2.0, 0.3);
}

/// A full circle in N equal steps also closes, and every intermediate pose is
/// on the circle: centre = start + (V/ω)(−sin α, cos α) = (1, 2) + 2(−sin 0.3, cos 0.3).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn stepped_circle_stays_on_circle() {
    let start = pose(1.0, 2.0, 0.3);
    let (cx, cy) = (1.0 - 2.0 * 0.3f64.sin(), 2.0 + 2.0 * 0.3f64.cos());
    let steps = 64;
    let tau = TAU / 0.25 / steps as f64;
    let mut p = start;
    for _ in 0..steps {
        p = p.integrate(0.5, 0.25, tau);
        close(
            ((p.x - cx).powi(2) + (p.y - cy).powi(2)).sqrt(),
            2.0,
            "radius",
        );
    }
    let tol = 1e-10;
    assert!((p.x - 1.0).abs() < tol && (p.y - 2.0).abs() < tol, "{p:?}");
    assert!(wrap(p.heading - 0.3).abs() < tol);
}

/// Quarter turns. V = 1, ω = 0.5 → radius 2; τ = (π/2)/ω = π.
/// From (0, 0) facing +x turning left (ω > 0): circle centre (0, 2), lands at
/// (2, 2) facing +y. Turning right (ω < 0): centre (0, −2), lands at (2, −2)
/// facing −y. From (3, 1) facing +y turning left: centre (1, 1), lands at
/// (1, 3) facing −x (heading π, the closed end of (−π, π]).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn quarter_turns_land_on_hand_points() {
    at(
        pose(0.0, 0.0, 0.0).integrate(1.0, 0.5, PI),
        2.0,
        2.0,
        FRAC_PI_2,
    );
    at(
        pose(0.0, 0.0, 0.0).integrate(1.0, -0.5, PI),
        2.0,
        -2.0,
        -FRAC_PI_2,
    );
    let p = pose(3.0, 1.0, FRAC_PI_2).integrate(1.0, 0.5, PI);
    at(p, 1.0, 3.0, PI);
    assert_eq!(p.heading, PI, "wrap(π) = π");
}

/// Straight line when ω = 0 (and when |ω| ≤ 1e-12): V = 2, τ = 0.5, α = π/6
/// from (1, 1): (1 + cos π/6, 1 + sin π/6) = (1 + √3/2, 1.5).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn straight_line_when_omega_is_zero() {
    let start = pose(1.0, 1.0, FRAC_PI_6);
    let want = (1.0 + 3f64.sqrt() / 2.0, 1.5);
    at(start.integrate(2.0, 0.0, 0.5), want.0, want.1, FRAC_PI_6);
    let tiny = start.integrate(2.0, 1e-12, 0.5);
    at(tiny, want.0, want.1, FRAC_PI_6);
    let tiny = start.integrate(2.0, -1e-13, 0.5);
    at(tiny, want.0, want.1, FRAC_PI_6);
    // Zero speed: no motion, only the heading turns: α + ωτ = π/6 + 0.1.
    at(start.integrate(0.0, 0.2, 0.5), 1.0, 1.0, FRAC_PI_6 + 0.1);
}

/// Just above the straight-line threshold the arc formula is used and agrees
/// with the straight line to within the arc's sagitta (V τ)²ω/2 ≈ 1e−12 m.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn small_omega_arc_is_continuous_with_line() {
    let start = pose(0.0, 0.0, 0.0);
    let arc = start.integrate(1.0, 1e-9, 1.0);
    assert!((arc.x - 1.0).abs() < 1e-6, "{arc:?}");
    assert!(arc.y.abs() < 1e-6, "{arc:?}");
}

/// Heading wraps: 3 + 0.5·1 = 3.5 → 3.5 − 2π.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn heading_wraps() {
    let p = pose(0.0, 0.0, 3.0).integrate(0.0, 0.5, 1.0);
    close(p.heading, 3.5 - TAU, "heading");
    let p = pose(0.0, 0.0, -3.0).integrate(0.0, -0.5, 1.0);
    close(p.heading, -3.5 + TAU, "heading");
}

/// Wheel speeds: V = 0.2, ω = 0.3, L = 0.3 → Lω/2 = 0.045,
/// V_R = 0.245, V_L = 0.155 (returned as (V_L, V_R)); and back by Eq. 1:
/// V = (V_R + V_L)/2 = 0.2, ω = (V_R − V_L)/L = 0.3.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn wheel_speeds_follow_spec_signs() {
    let (vl, vr) = wheel_speeds(0.2, 0.3, 0.3);
    close(vl, 0.155, "V_L");
    close(vr, 0.245, "V_R");
    let (v, w) = body_velocity(vl, vr, 0.3);
    close(v, 0.2, "V");
    close(w, 0.3, "ω");
    // Turning right: ω = −1, L = 0.5 → V_R = V − 0.25, V_L = V + 0.25.
    let (vl, vr) = wheel_speeds(1.0, -1.0, 0.5);
    close(vl, 1.25, "V_L");
    close(vr, 0.75, "V_R");
}

/// α̇ = ω, counter-clockwise positive: a robot facing +x with ω > 0 turns
/// left (heading up, y up); with ω < 0 it turns right. The faster right wheel
/// (V_R > V_L) is the one on the outside of a left turn.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn positive_omega_turns_counter_clockwise() {
    let start = pose(0.0, 0.0, 0.0);
    let left = start.integrate(0.2, 0.3, 0.1);
    close(left.heading, 0.03, "heading after ω τ = 0.03");
    assert!(left.y > 0.0);
    let right = start.integrate(0.2, -0.3, 0.1);
    close(right.heading, -0.03, "heading");
    assert!(right.y < 0.0);
    let (vl, vr) = wheel_speeds(0.2, 0.3, 0.3);
    assert!(vr > vl);
    // Chord of the arc: radius V/ω = 2/3, angle 0.03 → (r sin 0.03, r(1 − cos 0.03)).
    let r = 0.2 / 0.3;
    close(left.x, r * 0.03f64.sin(), "x");
    close(left.y, r * (1.0 - 0.03f64.cos()), "y");
}
