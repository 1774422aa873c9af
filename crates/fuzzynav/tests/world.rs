//! World stepping and metrics (spec §1, §5) on hand-checkable runs.

use fuzzynav::controller::ControllerKind;
use fuzzynav::scenario::{preset, Point, RobotParams, SaturationParams};
use fuzzynav::world::Status;
use fuzzynav::{
    FuzzyController, FuzzySet, Obstacle, PlannerConfig, PlannerMode, Pose, Scenario, StepRecord,
    World,
};
use std::f64::consts::{FRAC_PI_2, PI};

mod common;
use common::{close, still, TOL};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

const ALL: [ControllerKind; 3] = [
    ControllerKind::Fuzzy,
    ControllerKind::Sign,
    ControllerKind::Saturation,
];

/// No obstacles, start (0, 0) facing +x, goal (1, 0) straight ahead,
/// V = 0.2, τ = 0.1, tolerance 0.05, t_max = 10 (n = 100), all controllers.
fn tiny() -> Scenario {
    Scenario {
        version: 1,
        name: "tiny".into(),
        dt: 0.1,
        t_max: 10.0,
        robot: RobotParams {
            speed: 0.2,
            omega_max: 0.3,
            wheel_base: 0.3,
            radius: 0.15,
        },
        start: Pose {
            x: 0.0,
            y: 0.0,
            heading: 0.0,
        },
        goal: Point { x: 1.0, y: 0.0 },
        goal_tolerance: 0.05,
        planner: PlannerConfig {
            disc_radius: 0.5,
            safety_margin: 0.1,
            mode: PlannerMode::Paper,
        },
        obstacles: Vec::new(),
        fuzzy: FuzzyController::default(),
        saturation: SaturationParams::default(),
        controllers: ALL.map(Into::into).to_vec(),
    }
}

fn run_with_trace(s: Scenario) -> (World, Vec<StepRecord>) {
    let mut w = World::new(s).expect("valid scenario");
    let mut trace = Vec::new();
    while w.step_with(|r| trace.push(*r)) {}
    (w, trace)
}

/// Each step moves Vτ = 0.02 m along +x (e = atan2(0, 1 − x) − 0 = 0, so
/// ω = 0 for sign and saturation, ≈ 0 for fuzzy by symmetry). Distance to the
/// goal at step k is 1 − 0.02k: 0.06 > 0.05 at k = 47, 0.04 ≤ 0.05 at k = 48.
/// So: arrival at t = 48·0.1, 48 commands, path 48·0.02 = 0.96 m, TV = 0,
/// no flips, no clearance (no obstacles).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn straight_run_to_goal_ahead() {
    let (w, trace) = run_with_trace(tiny());
    assert!(w.finished());
    for r in w.robots() {
        let m = &r.metrics;
        let who = &m.controller;
        assert_eq!(r.status, Status::Arrived, "{who}");
        assert!(m.reached, "{who}");
        // t = k as f64 * dt, never accumulated.
        assert_eq!(m.time_to_goal, Some(48.0 * 0.1), "{who}");
        assert_eq!(m.steps, 48, "{who}");
        close(m.path_length, 0.96, "path length");
        assert_eq!(m.min_clearance, None, "{who}");
        assert!(!m.collided, "{who}");
        assert_eq!(m.omega_sign_flips, 0, "{who}");
        if *who == "fuzzy" {
            assert!(m.omega_total_variation <= 1e-15, "{who}");
        } else {
            assert_eq!(m.omega_total_variation, 0.0, "{who}");
        }
        close(r.pose.x, 0.96, "final x");
        assert!(r.pose.y.abs() <= TOL, "final y");
    }
    // Trace: one record per robot per step, t = k·τ exactly, position of step k
    // is (0.02k, 0), case 0 (nothing sensed), e = 0.
    assert_eq!(trace.len(), 3 * 48);
    for (i, rec) in trace.iter().enumerate() {
        let k = i / 3;
        assert_eq!(rec.kind, ALL[i % 3]);
        assert_eq!(rec.t, k as f64 * 0.1);
        close(rec.x, 0.02 * k as f64, "trace x");
        assert_eq!(rec.case, 0);
        assert!(rec.e.abs() <= TOL);
        // Wheels: ω ≈ 0 → V_L = V_R = V.
        close(rec.v_left, 0.2, "V_L");
        close(rec.v_right, 0.2, "V_R");
    }
}

/// The end of the run at k = n: arrival is checked before the time-out.
/// t_max = 4.8 → n = round(4.8/0.1) = 48: the robot arrives at k = 48 = n and
/// counts as arrived. t_max = 4.7 → n = 47: it is still 0.06 m away at k = 47,
/// times out after 47 commands.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn arrival_at_last_step_counts() {
    let mut s = tiny();
    s.t_max = 4.8;
    assert_eq!(s.steps(), 48);
    let (w, _) = run_with_trace(s.clone());
    for r in w.robots() {
        assert_eq!(r.status, Status::Arrived);
        assert_eq!(r.metrics.steps, 48);
    }
    s.t_max = 4.7;
    assert_eq!(s.steps(), 47);
    let (w, _) = run_with_trace(s);
    for r in w.robots() {
        assert_eq!(r.status, Status::TimedOut);
        assert!(!r.metrics.reached);
        assert_eq!(r.metrics.time_to_goal, None);
        assert_eq!(r.metrics.steps, 47);
    }
}

/// One far obstacle at (0.5, 5), radius 0.5; robot radius 0.15. It is never
/// sensed (|c − Ω| ≥ 5 > R + r' = 0.5 + 0.75), so the path is the straight
/// run above; the closest sample is at k = 25, p = (0.5, 0):
/// clearance = 5 − 0.5 − 0.15 = 4.35.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn min_clearance_with_one_far_obstacle() {
    let mut s = tiny();
    s.obstacles = vec![still(0.5, 5.0, 0.5)];
    let (w, _) = run_with_trace(s);
    for r in w.robots() {
        let c = r.metrics.min_clearance.expect("one obstacle");
        close(c, 4.35, "min clearance");
        assert!(!r.metrics.collided);
        assert_eq!(r.metrics.steps, 48);
    }
}

/// Start inside an obstacle: obstacle (−0.1, 0), radius 0.3, robot radius
/// 0.15 at (0, 0): the t = 0 sample is 0.1 − 0.3 − 0.15 = −0.35, a collision;
/// the run goes on.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn start_inside_obstacle_collides_and_goes_on() {
    let mut s = tiny();
    s.obstacles = vec![still(-0.1, 0.0, 0.3)];
    assert!(s.validate().is_ok());
    assert!(s.warnings().iter().any(|w| w.contains("obstacles[0]")));
    let mut w = World::new(s).expect("valid");
    assert!(w.step());
    for r in w.robots() {
        close(
            r.metrics.min_clearance.expect("sampled at t = 0"),
            -0.35,
            "clearance at t = 0",
        );
        assert!(r.metrics.collided);
        assert_eq!(r.status, Status::Running);
        assert_eq!(r.metrics.steps, 1);
    }
    for _ in 0..10 {
        w.step();
    }
    for r in w.robots() {
        assert!(r.metrics.collided);
        assert_eq!(r.metrics.steps, 11, "the run goes on after a collision");
        assert!(r.metrics.min_clearance.unwrap() <= -0.35 + TOL);
    }
}

/// Zero speed: the robot never moves; t_max = 1, τ = 0.1 → n = 10 commands
/// (k = 0..9), then at k = n it times out. Path 0, not reached.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn zero_speed_times_out_cleanly() {
    let mut s = tiny();
    s.robot.speed = 0.0;
    s.t_max = 1.0;
    assert_eq!(s.steps(), 10);
    let (w, trace) = run_with_trace(s);
    assert!(w.finished());
    assert_eq!(trace.len(), 3 * 10);
    for r in w.robots() {
        let m = &r.metrics;
        assert_eq!(r.status, Status::TimedOut);
        assert!(!m.reached);
        assert_eq!(m.time_to_goal, None);
        assert_eq!(m.steps, 10);
        assert_eq!(m.path_length, 0.0);
        assert_eq!((r.pose.x, r.pose.y), (0.0, 0.0));
    }
}

/// Step order (spec §1): clearance is sampled, then arrival is checked, before
/// planning. A robot starting 0.03 m from the goal (tolerance 0.05) arrives at
/// t = 0 with 0 commands, yet its clearance sample at t = 0 is recorded:
/// obstacle (1, 0) radius 0.5 → 1 − 0.5 − 0.15 = 0.35.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn arrival_is_checked_before_planning() {
    let mut s = tiny();
    s.goal = Point { x: 0.03, y: 0.0 };
    s.obstacles = vec![still(1.0, 0.0, 0.5)];
    let (w, trace) = run_with_trace(s.clone());
    assert!(trace.is_empty(), "no command applied");
    for r in w.robots() {
        let m = &r.metrics;
        assert_eq!(r.status, Status::Arrived);
        assert!(m.reached);
        assert_eq!(m.time_to_goal, Some(0.0));
        assert_eq!(m.steps, 0);
        assert_eq!(m.path_length, 0.0);
        close(m.min_clearance.expect("sampled"), 0.35, "clearance");
        assert!(r.last.is_none());
    }
    let csv = fuzzynav::world::trace_csv(&s).expect("valid");
    assert_eq!(csv, "t,controller,x,y,heading,omega,e,case\n");
}

/// Moving obstacles: c(t) = c(0) + speed·t·(cos h, sin h). Obstacle (5, 0)
/// moving at 1 m/s heading π (towards −x), radius 0.5; a robot standing still
/// at the origin (V = 0), radius 0.15; t_max = 2, τ = 0.1 → n = 20. The last
/// sample is at k = n = 20, t = 2: centre (3, 0), clearance 3 − 0.65 = 2.35
/// (the k = n sample counts: spec §1 samples before the time-out check).
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn moving_obstacle_positions_and_clearance() {
    let mut s = tiny();
    s.robot.speed = 0.0;
    s.t_max = 2.0;
    s.obstacles = vec![Obstacle {
        x: 5.0,
        y: 0.0,
        radius: 0.5,
        heading: PI,
        speed: 1.0,
    }];
    let o = s.obstacles[0];
    let c = o.center_at(2.0);
    close(c.x, 3.0, "c(2).x");
    close(c.y, 0.0, "c(2).y");
    let mut w = World::new(s).expect("valid");
    let c = w.obstacle_centers(1.5);
    close(c[0].x, 3.5, "c(1.5).x");
    w.run();
    for r in w.robots() {
        close(r.metrics.min_clearance.unwrap(), 2.35, "clearance at t = 2");
        assert_eq!(r.metrics.steps, 20);
    }
}

/// Hand value of the default fuzzy controller at e = π/2 (see
/// tests/controller.rs): z = 12, 10, 8, 6, 4, 2, 0 for NL..PL.
fn fuzzy_at_half_pi() -> f64 {
    let ex = |k: f64| (-k).exp();
    let num =
        -0.3 * ex(144.0) - 0.2 * ex(100.0) - 0.1 * ex(64.0) + 0.1 * ex(16.0) + 0.2 * ex(4.0) + 0.3;
    let den = ex(144.0) + ex(100.0) + ex(64.0) + ex(36.0) + ex(16.0) + ex(4.0) + 1.0;
    num / den
}

/// `World::update` mid-run. A fuzzy robot at (0, 0) facing +x with the goal
/// at (0, 5): the first e is π/2 (goal to the left), ω(π/2) by hand. After 10
/// steps new fuzzy parameters (one wide set, consequent 0.123: Σμy/Σμ = 0.123
/// for any e) apply from the next step without a reset: k, pose and metrics
/// are kept and the next ω is 0.123. A new dt resets to t = 0.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn update_applies_params_mid_run_and_resets_on_dt() {
    let mut s = tiny();
    s.goal = Point { x: 0.0, y: 5.0 };
    s.controllers = vec![ControllerKind::Fuzzy.into()];
    let mut w = World::new(s.clone()).expect("valid");
    let mut trace = Vec::new();
    for _ in 0..10 {
        assert!(w.step_with(|r| trace.push(*r)));
    }
    assert_eq!(trace[0].t, 0.0);
    close(trace[0].e, FRAC_PI_2, "first e");
    close(trace[0].omega, fuzzy_at_half_pi(), "first ω");
    let before = w.robots()[0].pose;
    assert_eq!(w.k(), 10);

    let mut tuned = s.clone();
    tuned.fuzzy = FuzzyController {
        sets: vec![FuzzySet::gaussian("ALL", 0.0, 100.0)],
        consequents: vec![0.123],
        rules: None,
    };
    tuned.robot.omega_max = 0.5;
    assert_eq!(w.update(tuned.clone()), Ok(false), "no reset");
    assert_eq!(w.k(), 10);
    assert_eq!(w.robots()[0].pose, before);
    assert_eq!(w.robots()[0].metrics.steps, 10);
    assert!(w.step_with(|r| trace.push(*r)));
    let rec = trace.last().unwrap();
    assert_eq!(rec.t, 10.0 * 0.1);
    assert_eq!(
        (rec.x, rec.y, rec.heading),
        (before.x, before.y, before.heading)
    );
    assert!((rec.omega - 0.123).abs() < 1e-15, "new ω {}", rec.omega);
    assert_eq!(w.robots()[0].metrics.steps, 11);

    // An invalid update is refused and changes nothing.
    let mut bad = tuned.clone();
    bad.dt = -1.0;
    assert!(w.update(bad).is_err());
    assert_eq!(w.k(), 11);
    assert_eq!(w.scenario(), &tuned);

    // A new dt resets to t = 0.
    let mut faster = tuned;
    faster.dt = 0.05;
    assert_eq!(w.update(faster), Ok(true), "dt change resets");
    assert_eq!(w.k(), 0);
    assert_eq!(w.time(), 0.0);
    assert_eq!(w.n(), 200);
    let r = &w.robots()[0];
    assert_eq!(r.pose, s.start);
    assert_eq!(r.metrics.steps, 0);
    assert_eq!(r.status, Status::Running);
    assert!(r.last.is_none());
}

/// On both paper presets every controller reaches the goal without collision,
/// and the fuzzy controller's ω total variation is at most a fifth of sign's.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn paper_presets_reach_without_collision_and_fuzzy_is_smooth() {
    for name in ["paper-static", "paper-dynamic"] {
        let s = preset(name).expect("preset exists");
        let mut w = World::new(s.clone()).expect("preset valid");
        let metrics = w.run();
        assert_eq!(metrics.len(), s.controllers.len());
        for m in &metrics {
            assert!(m.reached, "{name}: {} did not reach: {m:?}", m.controller);
            assert!(!m.collided, "{name}: {} collided: {m:?}", m.controller);
            assert!(m.min_clearance.unwrap() >= 0.0);
            assert!(m.path_length > 0.0);
        }
        let tv = |k: ControllerKind| {
            metrics
                .iter()
                .find(|m| m.kind() == k)
                .expect("controller present")
                .omega_total_variation
        };
        let (fuzzy, sign) = (tv(ControllerKind::Fuzzy), tv(ControllerKind::Sign));
        assert!(
            fuzzy <= sign / 5.0,
            "{name}: fuzzy TV {fuzzy} > sign TV {sign} / 5"
        );
    }
}
