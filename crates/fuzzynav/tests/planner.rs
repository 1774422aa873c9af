//! Planner values (spec §2) on hand-built geometry.
//!
//! Construction used throughout: the robot is at p with heading α, the sensing
//! disc C has radius R and centre Ω = p + R(cos α, sin α). A point of C's
//! boundary at angle β around Ω (measured from the heading) is seen from p at
//! bearing β/2 (inscribed angle: p is on C, opposite the angle-0 point), so
//! bearings on C run over (−π/2, π/2).
//!
//! An obstacle whose inflated circle has its centre ON C's boundary at angle
//! 2m, with inflated radius r' = 2R·sin h, cuts C where the chord from its
//! centre has length r', i.e. at angles 2m ± 2h around Ω; its blocked
//! interval is therefore exactly [m − h, m + h] in bearing. It meets the
//! intersection condition |R − r'| < |c − Ω| = R < R + r' for 0 < h < π/2.

use fuzzynav::planner::{Plan, PlannerConfig, PlannerMode, PointKind};
use fuzzynav::DVec2;
use std::f64::consts::{FRAC_PI_2, PI};

mod common;
use common::{close, close_angle};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

fn deg(d: f64) -> f64 {
    d * PI / 180.0
}

fn close_all(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: {got:?} vs {want:?}");
    for (g, w) in got.iter().zip(want) {
        close(*g, *w, what);
    }
}

/// Robot radius and safety margin used for inflation in these tests: the
/// obstacle's own radius is r' − INFLATE − MARGIN, so every test also checks
/// that r'_i = radius_i + robot.radius + safety_margin.
const INFLATE: f64 = 0.15;
const MARGIN: f64 = 0.1;

struct Rig {
    p: DVec2,
    alpha: f64,
    r: f64,
    mode: PlannerMode,
}

impl Rig {
    fn new(p: DVec2, alpha: f64, r: f64) -> Rig {
        Rig {
            p,
            alpha,
            r,
            mode: PlannerMode::Paper,
        }
    }

    fn omega(&self) -> DVec2 {
        self.p + DVec2::from_angle(self.alpha) * self.r
    }

    /// An obstacle (centre, own radius) blocking exactly the bearings
    /// [lo, hi] (see the module comment): centre on C at angle lo + hi around
    /// Ω, inflated radius 2R·sin((hi − lo)/2).
    fn blocking(&self, lo: f64, hi: f64) -> (DVec2, f64) {
        let m = (lo + hi) / 2.0;
        let h = (hi - lo) / 2.0;
        let c = self.omega() + DVec2::from_angle(self.alpha + 2.0 * m) * self.r;
        let inflated = 2.0 * self.r * h.sin();
        (c, inflated - INFLATE - MARGIN)
    }

    fn plan(&self, goal: DVec2, obstacles: &[(DVec2, f64)]) -> Plan {
        let cfg = PlannerConfig {
            disc_radius: self.r,
            safety_margin: MARGIN,
            mode: self.mode,
        };
        cfg.plan(self.p, self.alpha, goal, INFLATE, obstacles.iter().copied())
    }
}

/// Checks theta, theta_abs, index, case, phi, e and gamma.
#[allow(clippy::too_many_arguments)]
fn check(
    plan: &Plan,
    alpha: f64,
    theta: &[f64],
    index: usize,
    case: u8,
    phi: f64,
    e: f64,
    gamma: f64,
) {
    close_all(&plan.theta, theta, "theta");
    assert_eq!(plan.theta_abs.len(), theta.len());
    for (a, t) in plan.theta_abs.iter().zip(theta) {
        close_angle(*a, alpha + t, "theta_abs");
        assert!(*a > -PI && *a <= PI, "theta_abs {a} not wrapped");
    }
    assert_eq!(plan.index, Some(index), "index");
    assert_eq!(plan.case, case, "case");
    close(plan.phi.expect("phi when something is sensed"), phi, "phi");
    close(plan.e, e, "e");
    close_angle(plan.gamma, gamma, "gamma");
    assert!(plan.gamma > -PI && plan.gamma <= PI, "gamma not wrapped");
}

/// Case 1: one interval [10°, 40°]. |θ| = 10°, 40° → I = 1 (odd, = 1),
/// φ = −90°, e = (10° − 90°)/2 = −40°. α = 30° → γ = −10°.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn case_1_nearest_edge_is_first() {
    let rig = Rig::new(DVec2::new(1.0, -2.0), deg(30.0), 0.5);
    let obs = [rig.blocking(deg(10.0), deg(40.0))];
    let plan = rig.plan(DVec2::new(100.0, 0.0), &obs);
    check(
        &plan,
        rig.alpha,
        &[deg(10.0), deg(40.0)],
        1,
        1,
        -FRAC_PI_2,
        deg(-40.0),
        deg(-10.0),
    );
    assert_eq!(plan.blocked.len(), 1);
}

/// Case 2: intervals [−60°, −30°] and [5°, 35°]: θ = [−60, −30, 5, 35],
/// |θ| = 60, 30, 5, 35 → I = 3 (odd ≠ 1), φ = θ_2 = −30°,
/// e = (5° − 30°)/2 = −12.5°. α = −100° → γ = −112.5°.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn case_2_nearest_edge_is_odd_not_first() {
    let rig = Rig::new(DVec2::new(-3.0, 4.0), deg(-100.0), 1.0);
    let obs = [
        rig.blocking(deg(5.0), deg(35.0)),
        rig.blocking(deg(-60.0), deg(-30.0)),
    ];
    let plan = rig.plan(DVec2::new(0.0, 0.0), &obs);
    check(
        &plan,
        rig.alpha,
        &[deg(-60.0), deg(-30.0), deg(5.0), deg(35.0)],
        3,
        2,
        deg(-30.0),
        deg(-12.5),
        deg(-112.5),
    );
}

/// Case 3: one interval [−40°, −10°]: I = 2 = n2 (even, last), φ = +90°,
/// e = (−10° + 90°)/2 = 40°. α = 170° → γ = 210° = −150° after wrapping.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn case_3_nearest_edge_is_last() {
    let rig = Rig::new(DVec2::new(0.0, 0.0), deg(170.0), 0.5);
    let obs = [rig.blocking(deg(-40.0), deg(-10.0))];
    let plan = rig.plan(DVec2::new(-10.0, 0.0), &obs);
    check(
        &plan,
        rig.alpha,
        &[deg(-40.0), deg(-10.0)],
        2,
        3,
        FRAC_PI_2,
        deg(40.0),
        deg(-150.0),
    );
}

/// Case 4: intervals [−35°, −5°] and [30°, 60°]: θ = [−35, −5, 30, 60],
/// I = 2 (even ≠ n2 = 4), φ = θ_3 = 30°, e = (−5° + 30°)/2 = 12.5°.
/// α = 0 → γ = 12.5°.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn case_4_nearest_edge_is_even_not_last() {
    let rig = Rig::new(DVec2::new(2.0, 2.0), 0.0, 2.0);
    let obs = [
        rig.blocking(deg(30.0), deg(60.0)),
        rig.blocking(deg(-35.0), deg(-5.0)),
    ];
    let plan = rig.plan(DVec2::new(20.0, 2.0), &obs);
    check(
        &plan,
        rig.alpha,
        &[deg(-35.0), deg(-5.0), deg(30.0), deg(60.0)],
        2,
        4,
        deg(30.0),
        deg(12.5),
        deg(12.5),
    );
}

/// Nothing sensed: e = wrap(atan2(goal − p) − α).
/// p = (1, 1), α = 0, goal = (0, 2): goal − p = (−1, 1), behind-left;
/// atan2(1, −1) = 3π/4, so e = 3π/4, γ = 3π/4. The paper's arctan(1/−1) = −π/4
/// would send the robot the wrong way.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn nothing_sensed_aims_at_goal_behind_left() {
    let rig = Rig::new(DVec2::new(1.0, 1.0), 0.0, 0.5);
    let plan = rig.plan(DVec2::new(0.0, 2.0), &[]);
    assert!(plan.theta.is_empty());
    assert!(plan.theta_abs.is_empty());
    assert_eq!(plan.index, None);
    assert_eq!(plan.case, 0);
    assert_eq!(plan.phi, None);
    close(plan.e, 3.0 * PI / 4.0, "e");
    assert!((plan.e - (-PI / 4.0)).abs() > 1.0, "arctan's quadrant");
    close(plan.gamma, 3.0 * PI / 4.0, "gamma");
}

/// Nothing sensed, with wrapping: p = (0, 0), α = π/2, goal = (−3, −1).
/// atan2(−1, −3) = −π + atan(1/3); minus π/2 gives −3π/2 + atan(1/3), which
/// wraps to π/2 + atan(1/3) ≈ 1.8925 (goal behind-left of a robot facing +y).
/// γ = wrap(π/2 + π/2 + atan(1/3)) = −π + atan(1/3).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn nothing_sensed_wraps_the_error() {
    let rig = Rig::new(DVec2::ZERO, FRAC_PI_2, 0.5);
    // A far obstacle is not sensed either.
    let plan = rig.plan(DVec2::new(-3.0, -1.0), &[(DVec2::new(50.0, 50.0), 1.0)]);
    assert_eq!(plan.case, 0);
    assert!(plan.blocked.is_empty());
    close(plan.e, FRAC_PI_2 + (1.0f64 / 3.0).atan(), "e");
    close(plan.gamma, -PI + (1.0f64 / 3.0).atan(), "gamma");
}

/// The blind spot. p = (0, 0), α = 0, R = 1 → Ω = (1, 0). Obstacle inflated
/// radius r' = 0.3, centre c = Ω + 0.2(cos 60°, sin 60°) = (1.1, 0.1√3):
/// |c − Ω| = 0.2 < |R − r'| = 0.7, so C's boundary never meets it (it is
/// wholly inside C) and `paper` mode sees nothing: e aims at the goal
/// (10, 0) → e = 0.
///
/// In `extent` mode: |c − Ω| = 0.2 < R + r' and |c − p| = √1.24 > r', so the
/// two tangent points from p count; the obstacle lies wholly inside C, so both
/// are inside C. Their bearings are ψ ± asin(r'/d), ψ = atan2(0.1√3, 1.1),
/// d = √(1.1² + 0.03) = √1.24. |ψ − β| < |ψ + β| (ψ > 0), so I = 1, case 1,
/// φ = −π/2, e = (ψ − β − π/2)/2.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn blind_spot_paper_misses_extent_sees_tangents() {
    let mut rig = Rig::new(DVec2::ZERO, 0.0, 1.0);
    let c = DVec2::new(1.1, 0.1 * 3f64.sqrt());
    let r_inflated = 0.3;
    let obs = [(c, r_inflated - INFLATE - MARGIN)];
    let goal = DVec2::new(10.0, 0.0);

    let paper = rig.plan(goal, &obs);
    assert!(paper.blocked.is_empty(), "paper mode must not see it");
    assert!(paper.theta.is_empty());
    assert!(paper.points.is_empty());
    assert_eq!(paper.case, 0);
    close(paper.e, 0.0, "paper e");

    rig.mode = PlannerMode::Extent;
    let extent = rig.plan(goal, &obs);
    let d = 1.24f64.sqrt();
    let psi = (0.1 * 3f64.sqrt()).atan2(1.1);
    let beta = (r_inflated / d).asin();
    check(
        &extent,
        0.0,
        &[psi - beta, psi + beta],
        1,
        1,
        -FRAC_PI_2,
        (psi - beta - FRAC_PI_2) / 2.0,
        (psi - beta - FRAC_PI_2) / 2.0,
    );
    // The points used are the two tangent points: on the obstacle's circle,
    // at distance √(d² − r'²) from p, perpendicular to the radius, inside C.
    assert_eq!(extent.points.len(), 2);
    for pt in &extent.points {
        assert_eq!(pt.kind, PointKind::Tangent);
        assert_eq!(pt.obstacle, 0);
        let t = DVec2::new(pt.x, pt.y);
        close(t.distance(c), r_inflated, "tangent point on obstacle");
        close(
            t.length(),
            (d * d - r_inflated * r_inflated).sqrt(),
            "tangent length",
        );
        close((t - c).dot(t), 0.0, "radius ⟂ tangent");
        assert!(t.distance(rig.omega()) <= 1.0, "tangent point inside C");
    }
}

/// The `blind-spot` preset itself: an obstacle of radius 0.25 at (0.05, 2)
/// ahead of a robot at the origin facing +y, R = 2: Ω = (0, 2), inflated
/// r' = 0.25 + 0.15 + 0.1 = 0.5, |c − Ω| = 0.05 < R − r' = 1.5: wholly inside.
/// Paper mode: case 0, e = wrap(atan2(8, 0) − π/2) = 0. Extent mode: tangent
/// bearings around ψ = atan2(2, 0.05) − π/2 = −atan(0.05/2), β = asin(0.5/d),
/// d = √(0.05² + 4). |ψ + β| < |ψ − β| since ψ < 0: I = 2 = n2, case 3,
/// φ = π/2, e = (ψ + β + π/2)/2.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn blind_spot_preset_geometry() {
    let mut s = fuzzynav::scenario::preset("blind-spot").expect("preset exists");
    let obs: Vec<(DVec2, f64)> = s
        .obstacles
        .iter()
        .map(|o| (DVec2::new(o.x, o.y), o.radius))
        .collect();
    assert_eq!(obs, vec![(DVec2::new(0.05, 2.0), 0.25)]);
    let goal = DVec2::new(s.goal.x, s.goal.y);
    let paper = s.planner.plan(
        s.start.position(),
        s.start.heading,
        goal,
        s.robot.radius,
        obs.clone(),
    );
    assert_eq!(paper.case, 0);
    close(paper.e, 0.0, "paper e");

    s.planner.mode = PlannerMode::Extent;
    let extent = s.planner.plan(
        s.start.position(),
        s.start.heading,
        goal,
        s.robot.radius,
        obs,
    );
    let d = (0.05f64 * 0.05 + 4.0).sqrt();
    let psi = -(0.05f64 / 2.0).atan();
    let beta = (0.5 / d).asin();
    close_all(&extent.theta, &[psi - beta, psi + beta], "theta");
    assert_eq!(extent.index, Some(2));
    assert_eq!(extent.case, 3);
    close(extent.e, (psi + beta + FRAC_PI_2) / 2.0, "e");
}

/// Merge: intervals A = [−30°, 10°], B = [0°, 40°] overlap, D = [−20°, −10°]
/// lies inside A, C = [60°, 80°] is apart; given in the order C, B, D, A.
/// Sorted by lower end: A, D, B, C → A∪D∪B = [−30°, 40°], then C.
/// θ = [−30, 40, 60, 80]; |θ| smallest is 30 at k = 1 → case 1,
/// φ = −90°, e = (−30° − 90°)/2 = −60°.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn overlapping_intervals_merge() {
    let rig = Rig::new(DVec2::new(0.5, 0.5), deg(45.0), 1.5);
    let obs = [
        rig.blocking(deg(60.0), deg(80.0)),
        rig.blocking(deg(0.0), deg(40.0)),
        rig.blocking(deg(-20.0), deg(-10.0)),
        rig.blocking(deg(-30.0), deg(10.0)),
    ];
    let plan = rig.plan(DVec2::new(10.0, 10.0), &obs);
    // Every obstacle produced its own interval, by obstacle index.
    assert_eq!(plan.blocked.len(), 4);
    let want = [(60.0, 80.0), (0.0, 40.0), (-20.0, -10.0), (-30.0, 10.0)];
    for (i, (b, (lo, hi))) in plan.blocked.iter().zip(want).enumerate() {
        assert_eq!(b.obstacle, i);
        close(b.lo, deg(lo), "blocked lo");
        close(b.hi, deg(hi), "blocked hi");
    }
    check(
        &plan,
        rig.alpha,
        &[deg(-30.0), deg(40.0), deg(60.0), deg(80.0)],
        1,
        1,
        -FRAC_PI_2,
        deg(-60.0),
        deg(-15.0),
    );
}

/// Tie in argmin: an obstacle straight ahead, symmetric about the heading,
/// blocking [−20°, 20°]: |θ_1| = |θ_2|. Ties go to the lowest index → I = 1,
/// case 1, φ = −90°, e = (−20° − 90°)/2 = −55° (I = 2 would give case 3 and
/// e = +55°). The geometry is exactly symmetric (heading 0 along +x, centre on
/// the x-axis), so the two bearings are exact negatives.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn argmin_tie_goes_to_lowest_index() {
    let rig = Rig::new(DVec2::ZERO, 0.0, 1.0);
    // Centre on C at angle 0 around Ω: (2, 0); inflated radius 2 sin 20°.
    let obs = [(
        DVec2::new(2.0, 0.0),
        2.0 * deg(20.0).sin() - INFLATE - MARGIN,
    )];
    let plan = rig.plan(DVec2::new(10.0, 0.0), &obs);
    assert_eq!(plan.theta.len(), 2);
    assert_eq!(plan.theta[0], -plan.theta[1], "geometry is symmetric");
    check(
        &plan,
        0.0,
        &[deg(-20.0), deg(20.0)],
        1,
        1,
        -FRAC_PI_2,
        deg(-55.0),
        deg(-55.0),
    );
}

/// Intersection points lie on both circles: |N − Ω| = R and |N − c| = r', and
/// their bearings are the interval's ends.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn intersection_points_lie_on_both_circles() {
    let rig = Rig::new(DVec2::new(-1.0, 3.0), deg(200.0), 0.8);
    let obs = [
        rig.blocking(deg(-70.0), deg(-50.0)),
        rig.blocking(deg(15.0), deg(45.0)),
        // A general obstacle not centred on C: centre 0.3 beyond Ω along the
        // heading, own radius 0.4 → r' = 0.65; |R − r'| = 0.15 < 0.3 < 1.45.
        (rig.omega() + DVec2::from_angle(rig.alpha) * 0.3, 0.4),
    ];
    for mode in [PlannerMode::Paper, PlannerMode::Extent] {
        let mut rig = Rig::new(rig.p, rig.alpha, rig.r);
        rig.mode = mode;
        let plan = rig.plan(DVec2::ZERO, &obs);
        let intersections: Vec<_> = plan
            .points
            .iter()
            .filter(|p| p.kind == PointKind::Intersection)
            .collect();
        assert_eq!(intersections.len(), 6, "two per obstacle");
        for pt in intersections {
            let n = DVec2::new(pt.x, pt.y);
            let (c, radius) = obs[pt.obstacle];
            close(n.distance(rig.omega()), rig.r, "on C");
            close(n.distance(c), radius + INFLATE + MARGIN, "on obstacle");
        }
        close(plan.disc_radius, rig.r, "disc radius");
        close(plan.disc_center.x, rig.omega().x, "disc centre x");
        close(plan.disc_center.y, rig.omega().y, "disc centre y");
    }
}

/// Tangent circles (one common point) give no interval: the intersection
/// condition is strict. R = 1, Ω = (1, 0); obstacle centre (3, 0) with
/// r' = 0.25 + 0.25 + 0.5 = 1 (all exact in binary): |c − Ω| = 2 = R + r'.
/// Internally tangent too: centre (1.5, 0), r' = 0.5: |c − Ω| = 0.5 = R − r'.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn tangent_circles_give_no_interval() {
    let cfg = PlannerConfig {
        disc_radius: 1.0,
        safety_margin: 0.5,
        mode: PlannerMode::Paper,
    };
    let goal = DVec2::new(10.0, 0.0);
    let plan = cfg.plan(DVec2::ZERO, 0.0, goal, 0.25, [(DVec2::new(3.0, 0.0), 0.25)]);
    assert!(plan.blocked.is_empty());
    assert_eq!(plan.case, 0);
    let cfg = PlannerConfig {
        safety_margin: 0.0,
        ..cfg
    };
    let plan = cfg.plan(DVec2::ZERO, 0.0, goal, 0.25, [(DVec2::new(1.5, 0.0), 0.25)]);
    assert!(plan.blocked.is_empty());
    assert_eq!(plan.case, 0);
}

/// Regression (core bug found by this test, fixed in 6b69eb7): an obstacle
/// whose inflated circle passes exactly through the robot. p = (0, 0), α = 0, R = 1 → C: (x − 1)² + y² = 1;
/// obstacle centre (0, 0.5), r' = 0.25 + 0.15 + 0.1 = 0.5 (exact in binary):
/// x² + (y − 0.5)² = 0.25. Subtracting: y = 2x, so x(5x − 2) = 0: the
/// intersections are p itself and (0.4, 0.8). The blocked arc of C runs from
/// (0.4, 0.8), bearing atan 2, to p, whose bearing along C tends to +π/2 (the
/// obstacle is on the left). θ = [atan 2, π/2], I = 1, case 1, φ = −π/2,
/// e = (atan 2 − π/2)/2 ≈ −0.232: turn right, away. Mirrored (centre
/// (0, −0.5)): θ = [−π/2, −atan 2], I = 2, case 3, e ≈ +0.232.
///
/// The planner took the bearing of the intersection point at p as
/// atan2(N − p) of a rounding-noise vector, so it got an arbitrary value
/// (here 0 or ±2.x): e.g. robot at (0.3, 1.1), obstacle (0.3, 1.6), r' 0.5
/// gave θ = [−1.326, 1.107], case 3, e = +1.339 — steering INTO the obstacle.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn obstacle_boundary_through_robot() {
    let rig = Rig::new(DVec2::ZERO, 0.0, 1.0);
    let goal = DVec2::new(10.0, 0.0);
    let at2 = 2f64.atan();
    let left = rig.plan(goal, &[(DVec2::new(0.0, 0.5), 0.25)]);
    close_all(&left.theta, &[at2, FRAC_PI_2], "theta (left)");
    assert_eq!(left.case, 1);
    close(left.e, (at2 - FRAC_PI_2) / 2.0, "e (left)");
    let right = rig.plan(goal, &[(DVec2::new(0.0, -0.5), 0.25)]);
    close_all(&right.theta, &[-FRAC_PI_2, -at2], "theta (right)");
    assert_eq!(right.case, 3);
    close(right.e, (FRAC_PI_2 - at2) / 2.0, "e (right)");
    // Off the origin: robot (0.3, 1.1), obstacle (0.3, 1.6): the other point
    // is p + (0.4, 0.8) as above, so the same θ and e.
    let rig = Rig::new(DVec2::new(0.3, 1.1), 0.0, 1.0);
    let off = rig.plan(goal, &[(DVec2::new(0.3, 1.6), 0.25)]);
    close_all(&off.theta, &[at2, FRAC_PI_2], "theta (off origin)");
    close(off.e, (at2 - FRAC_PI_2) / 2.0, "e (off origin)");
}
