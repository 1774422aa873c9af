//! Degenerate but valid scenarios: each runs to a clean end with
//! finite numbers, and behaves as the geometry says it must.

use fuzzynav::scenario::preset;
use fuzzynav::world::Status;
use fuzzynav::{DVec2, PlannerMode, Scenario, World};
use std::f64::consts::FRAC_PI_2;

mod common;
use common::still;

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// paper-static with one obstacle straight ahead at (0, 3), radius 0.5, and
/// the goal at (0, 6): start (0, 0) facing +y.
fn ahead() -> Scenario {
    let mut s = preset("paper-static").expect("preset");
    s.goal.y = 6.0;
    s.t_max = 120.0;
    s.obstacles = vec![still(0.0, 3.0, 0.5)];
    s
}

/// Runs to the end, checking every recorded number is finite and every |ω| ≤ ω_max.
fn run_checked(s: Scenario) -> World {
    let omega_max = s.robot.omega_max;
    let mut w = World::new(s).expect("valid");
    while w.step_with(|r| {
        assert!(r.x.is_finite() && r.y.is_finite() && r.heading.is_finite());
        assert!(r.omega.is_finite() && r.omega.abs() <= omega_max);
        assert!(r.e.is_finite());
    }) {}
    assert!(w.finished());
    for r in w.robots() {
        assert_ne!(r.status, Status::Running);
        assert!(r.metrics.path_length.is_finite());
    }
    w
}

/// A 1 µm disc senses an obstacle only once the robot's inflated circle is
/// about to touch it: the disc reaches 2 µm ahead, so with r' = 0.5 + 0.15 +
/// 0.1 = 0.75 the planner first sees the obstacle at (0, 3) from y ≈ 2.25 −
/// 2 µm. At (0, 2.2499995) facing +y, C spans y ∈ [2.2499995, 2.2500015] and
/// meets the inflated circle (whose bottom is y = 2.25): case 1–4. At y = 2.2
/// it sees nothing (case 0) and aims at the goal. The run still ends cleanly.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn tiny_disc_sees_only_at_contact() {
    let mut s = ahead();
    s.planner.disc_radius = 1e-6;
    let far = s.plan_at(DVec2::new(0.0, 2.2), FRAC_PI_2, 0.0);
    assert_eq!(far.case, 0);
    let near = s.plan_at(DVec2::new(0.0, 2.2499995), FRAC_PI_2, 0.0);
    assert!((1..=4).contains(&near.case), "case {}", near.case);
    let w = run_checked(s);
    // Sensing at contact is too late to turn (turn radius V/ω_max = 0.67 m):
    // the straight-ahead obstacle is hit.
    assert!(w.robots().iter().all(|r| r.metrics.collided));
}

/// A 100 m disc (the validator's maximum): the obstacle at (0, 3), 3 m ahead,
/// lies wholly inside C (|c − Ω| = 97 < R − r' = 99.25), so `paper` mode
/// sees nothing while `extent` mode sees it through the tangent points, which
/// from (0, 0) are at bearings ±asin(0.75/3) = ±0.2527 rad.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn huge_disc_is_blind_in_paper_mode_and_sees_in_extent_mode() {
    let mut s = ahead();
    s.planner.disc_radius = 100.0;
    let paper = s.plan_at(DVec2::ZERO, FRAC_PI_2, 0.0);
    assert_eq!(paper.case, 0);
    assert!(paper.theta.is_empty());
    run_checked(s.clone());

    s.planner.mode = PlannerMode::Extent;
    let extent = s.plan_at(DVec2::ZERO, FRAC_PI_2, 0.0);
    let b = (0.75f64 / 3.0).asin();
    assert_eq!(extent.theta.len(), 2);
    assert!((extent.theta[0] + b).abs() < 1e-12, "{:?}", extent.theta);
    assert!((extent.theta[1] - b).abs() < 1e-12, "{:?}", extent.theta);
    let w = run_checked(s);
    assert!(w.robots().iter().all(|r| !r.metrics.collided));
}

/// Two overlapping obstacles across the route act as one wall: their blocked
/// intervals merge, so θ_T has two edges, not four, and every robot gets
/// round without a collision.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn overlapping_obstacles_merge_and_are_avoided() {
    let mut s = ahead();
    s.obstacles = vec![still(-0.3, 3.0, 0.5), still(0.3, 3.0, 0.5)];
    // From (0, 2.3) facing +y both inflated circles cut C: their intervals overlap.
    let plan = s.plan_at(DVec2::new(0.0, 2.3), FRAC_PI_2, 0.0);
    assert_eq!(plan.blocked.len(), 2, "both obstacles sensed");
    assert_eq!(
        plan.theta.len(),
        2,
        "merged into one interval: {:?}",
        plan.theta
    );
    let w = run_checked(s);
    for r in w.robots() {
        assert!(r.metrics.reached, "{} reached", r.metrics.controller);
        assert!(!r.metrics.collided, "{} collided", r.metrics.controller);
    }
}

/// A goal inside a static obstacle is valid but warned about; the run ends
/// cleanly, and a robot that does get within tolerance must have collided.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn goal_inside_an_obstacle_warns_and_ends_cleanly() {
    let mut s = ahead();
    s.obstacles = vec![still(0.0, 6.0, 0.6)];
    let w = s.warnings();
    assert_eq!(w.len(), 1);
    assert!(w[0].contains("goal lies inside obstacles[0]"), "{w:?}");
    let world = run_checked(s);
    for r in world.robots() {
        if r.metrics.reached {
            assert!(r.metrics.collided);
        }
    }
}

/// Far from every set no rule fires (every μ underflows to 0): ω is the
/// consequent of the nearest centre, never NaN. One set at 0 of width 1e-3:
/// at e = 1.0, z² = 10⁶ and exp(−10⁶) = 0, so ω = that set's 0.25.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn e_far_from_every_set_uses_the_fallback_in_a_run() {
    let mut s = ahead();
    s.fuzzy.sets.truncate(1);
    s.fuzzy.sets[0].membership = fuzzynav::Membership::Gaussian {
        center: 0.0,
        width: 1e-3,
    };
    s.fuzzy.consequents = vec![0.25];
    s.controllers = vec![fuzzynav::ControllerKind::Fuzzy.into()];
    let c = s.controller(fuzzynav::ControllerKind::Fuzzy);
    assert_eq!(c.omega(1.0, s.robot.omega_max), 0.25);
    run_checked(s);
}
