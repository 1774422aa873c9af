//! Property tests over random valid scenarios (native only).
//!
//! Scenarios are generated inside the validator's limits with a modest number
//! of obstacles and steps, so the whole file runs in a few seconds.
#![cfg(not(target_family = "wasm"))]

use fuzzynav::controller::{clamp_error, ControllerKind};
use fuzzynav::recording::Recording;
use fuzzynav::scenario::{Point, RobotParams, SaturationParams};
use fuzzynav::world::{trace_csv, StepRecord, TRACE_CSV_HEADER};
use fuzzynav::{
    Controller, DVec2, FuzzyController, FuzzySet, Obstacle, PlannerConfig, PlannerMode, Pose,
    Scenario, World,
};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// Cases per property that runs whole worlds.
const WORLD_CASES: u32 = 192;
/// Cases per property that evaluates one function.
const FN_CASES: u32 = 2000;

fn mode() -> impl Strategy<Value = PlannerMode> {
    prop_oneof![Just(PlannerMode::Paper), Just(PlannerMode::Extent)]
}

fn obstacle() -> impl Strategy<Value = Obstacle> {
    (
        -8.0..8.0f64,
        -8.0..12.0f64,
        0.05..1.5f64,
        -PI..PI,
        prop_oneof![Just(0.0), 0.0..0.5f64],
    )
        .prop_map(|(x, y, radius, heading, speed)| Obstacle {
            x,
            y,
            radius,
            heading,
            speed,
        })
}

fn fuzzy() -> impl Strategy<Value = FuzzyController> {
    prop_oneof![
        Just(FuzzyController::default()),
        prop::collection::vec((-2.0..2.0f64, 0.01..2.0f64, -1.0..1.0f64), 1..10).prop_map(|sets| {
            FuzzyController {
                sets: sets
                    .iter()
                    .enumerate()
                    .map(|(i, &(center, width, _))| {
                        FuzzySet::gaussian(format!("S{i}"), center, width)
                    })
                    .collect(),
                consequents: sets.iter().map(|&(_, _, y)| y).collect(),
                rules: None,
            }
        }),
    ]
}

fn controllers() -> impl Strategy<Value = Vec<ControllerKind>> {
    prop::sample::subsequence(ControllerKind::ALL.to_vec(), 1..=3).prop_shuffle()
}

prop_compose! {
    /// A random valid scenario: up to 6 obstacles, up to 300 steps.
    fn scenario()(
        dt in 0.02..0.5f64,
        n in 1usize..300,
        speed in prop_oneof![Just(0.0), 0.05..1.0f64],
        omega_max in 0.01..2.0f64,
        wheel_base in 0.05..1.0f64,
        radius in 0.0..0.4f64,
        start in (-3.0..3.0f64, -3.0..3.0f64, -7.0..7.0f64),
        goal in (-8.0..8.0f64, -8.0..12.0f64),
        goal_tolerance in 0.01..1.0f64,
        disc_radius in 0.05..3.0f64,
        safety_margin in 0.0..0.5f64,
        mode in mode(),
        obstacles in prop::collection::vec(obstacle(), 0..6),
        fuzzy in fuzzy(),
        boundary in 0.01..PI,
        controllers in controllers(),
    ) -> Scenario {
        Scenario {
            version: 1,
            name: "prop".into(),
            dt,
            t_max: n as f64 * dt,
            robot: RobotParams { speed, omega_max, wheel_base, radius },
            start: Pose { x: start.0, y: start.1, heading: start.2 },
            goal: Point { x: goal.0, y: goal.1 },
            goal_tolerance,
            planner: PlannerConfig { disc_radius, safety_margin, mode },
            obstacles,
            fuzzy,
            saturation: SaturationParams { boundary },
            controllers: controllers.into_iter().map(Into::into).collect(),
        }
    }
}

/// Runs a scenario to the end; returns the trace and, after every step, the
/// θ_T lists of the robots that planned in it.
fn run(s: &Scenario) -> (Vec<StepRecord>, Vec<Vec<f64>>, World) {
    let mut w = World::new(s.clone()).expect("generated scenarios are valid");
    let mut trace = Vec::new();
    let mut thetas = Vec::new();
    loop {
        let before = trace.len();
        let more = w.step_with(|r| trace.push(*r));
        let planned: Vec<usize> = trace[before..].iter().map(|r| r.robot).collect();
        for (i, r) in w.robots().iter().enumerate() {
            if planned.contains(&i) {
                thetas.push(r.plan.theta.clone());
            }
        }
        if !more {
            break;
        }
    }
    (trace, thetas, w)
}

fn finite_pose(p: &Pose) -> bool {
    p.x.is_finite() && p.y.is_finite() && p.heading.is_finite()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(WORLD_CASES))]

    /// |ω| ≤ omega_max; every pose finite; e ∈ [−π/2, π/2] in cases 1–4;
    /// θ_T ascending with even length; the run ends within n + 1 steps.
    #[test]
    fn world_invariants(s in scenario()) {
        prop_assert!(s.validate().is_ok(), "{:?}", s.validate());
        let (trace, thetas, w) = run(&s);
        let om = s.robot.omega_max;
        for r in &trace {
            prop_assert!(r.omega.abs() <= om, "|ω| = {} > {om}", r.omega);
            prop_assert!(r.x.is_finite() && r.y.is_finite() && r.heading.is_finite(), "{r:?}");
            // Headings after the first integration are wrapped (the start
            // heading is the document's, as given).
            if r.t > 0.0 {
                prop_assert!(r.heading > -PI && r.heading <= PI, "{r:?}");
            }
            prop_assert!(r.e.is_finite(), "{r:?}");
            prop_assert!(r.case <= 4);
            if r.case >= 1 {
                prop_assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&r.e), "case {} e {}", r.case, r.e);
            }
        }
        for th in &thetas {
            prop_assert!(th.len() % 2 == 0, "odd θ_T {th:?}");
            prop_assert!(th.windows(2).all(|w| w[0] <= w[1]), "θ_T not ascending {th:?}");
        }
        prop_assert!(w.finished());
        for r in w.robots() {
            prop_assert!(finite_pose(&r.pose), "{:?}", r.pose);
            prop_assert!(r.metrics.steps as usize <= s.steps());
            prop_assert_eq!(r.metrics.reached, r.metrics.time_to_goal.is_some());
        }
    }

    /// A run is the same, bit for bit, whichever way it is made: the CLI's
    /// trace of the document exported and imported through JSON is the step
    /// records of the original, and so is the recording the page keeps (rows
    /// stored per robot, checkpoints); a world the recording rebuilds at a
    /// past step plays on to the same metrics.
    #[test]
    fn every_way_of_running_gives_the_same_run(s in scenario()) {
        let (trace, _, w) = run(&s);
        let mut rows = format!("{TRACE_CSV_HEADER}\n");
        for r in &trace {
            rows.push_str(&r.csv_row(r.kind.name()));
            rows.push('\n');
        }
        let back = Scenario::from_json(&s.to_json_pretty()).expect("export imports");
        prop_assert_eq!(&back, &s);
        prop_assert_eq!(&trace_csv(&back).unwrap(), &rows);
        let mut rec = Recording::new(back).expect("valid");
        while rec.step() {}
        prop_assert_eq!(&rec.trace_csv(), &rows);
        prop_assert_eq!(rec.head().metrics(), w.metrics());
        let mut past = rec.world_at(rec.k() / 2);
        prop_assert_eq!(past.run(), w.metrics());
    }

    /// The fuzzy robot's commands lie within [min y_i, max y_i] clamped to
    /// ±omega_max (Eq. 9 is a convex combination).
    #[test]
    fn fuzzy_commands_within_consequents(mut s in scenario()) {
        s.controllers = vec![ControllerKind::Fuzzy.into()];
        let (trace, _, _) = run(&s);
        let om = s.robot.omega_max;
        let lo = s.fuzzy.consequents.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = s.fuzzy.consequents.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let slack = 1e-12;
        for r in &trace {
            prop_assert!(r.omega >= lo.clamp(-om, om) - slack, "ω {} < {lo}", r.omega);
            prop_assert!(r.omega <= hi.clamp(-om, om) + slack, "ω {} > {hi}", r.omega);
        }
    }
}

fn planner() -> impl Strategy<Value = PlannerConfig> {
    (0.05..3.0f64, 0.0..0.3f64, mode()).prop_map(|(disc_radius, safety_margin, mode)| {
        PlannerConfig {
            disc_radius,
            safety_margin,
            mode,
        }
    })
}

/// The planner properties shared by the two planner tests.
fn check_plan(
    cfg: &PlannerConfig,
    p: DVec2,
    heading: f64,
    inflate: f64,
    obstacles: &[(DVec2, f64)],
) -> Result<(), TestCaseError> {
    let plan = cfg.plan(
        p,
        heading,
        DVec2::new(7.0, -3.0),
        inflate,
        obstacles.iter().copied(),
    );
    let th = &plan.theta;
    prop_assert!(th.len() % 2 == 0);
    prop_assert!(th.windows(2).all(|w| w[0] <= w[1]), "{th:?}");
    let pairs: Vec<&[f64]> = th.chunks(2).collect();
    prop_assert!(pairs.windows(2).all(|w| w[0][1] < w[1][0]), "{th:?}");
    let slack = 1e-9;
    prop_assert!(
        th.iter().all(|t| t.abs() <= FRAC_PI_2 + slack),
        "edge beyond ±π/2: {th:?}"
    );
    prop_assert!(plan.e.is_finite());
    if plan.case >= 1 {
        prop_assert!(
            plan.e.abs() <= FRAC_PI_2 + slack,
            "case {} e {} θ {th:?}",
            plan.case,
            plan.e
        );
        prop_assert!(plan.index.is_some() && plan.phi.is_some());
    } else {
        prop_assert!(th.is_empty());
    }
    let g = fuzzynav::angle::wrap(heading + plan.e);
    prop_assert!(fuzzynav::angle::wrap(plan.gamma - g).abs() < 1e-12);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(FN_CASES))]

    /// θ_T from the planner alone: ascending, even length, distinct merged
    /// intervals (hi_k < lo_{k+1}), every edge within [−π/2, π/2] (every
    /// point of C is within ±π/2 of the heading), e ∈ [−π/2, π/2] when
    /// something is sensed, γ = wrap(α + e).
    #[test]
    fn planner_theta_sorted_and_e_in_range(
        p in (-5.0..5.0f64, -5.0..5.0f64),
        heading in -4.0..4.0f64,
        cfg in planner(),
        inflate in 0.0..0.3f64,
        obstacles in prop::collection::vec(((-3.0..3.0f64, -3.0..3.0f64), 0.01..2.0f64), 0..8),
    ) {
        let p = DVec2::new(p.0, p.1);
        let obstacles: Vec<(DVec2, f64)> = obstacles
            .iter()
            .map(|&((dx, dy), r)| (p + DVec2::new(dx, dy), r))
            .collect();
        check_plan(&cfg, p, heading, inflate, &obstacles)?;
    }

    /// The same with obstacles whose inflated circle passes exactly through
    /// the robot (|c − p| = r'), as a hand-made scenario with round numbers
    /// easily has (regression: see tests/planner.rs
    /// `obstacle_boundary_through_robot`).
    #[test]
    fn planner_with_obstacles_touching_the_robot(
        p in (-5.0..5.0f64, -5.0..5.0f64),
        heading in -4.0..4.0f64,
        cfg in planner(),
        inflate in 0.0..0.3f64,
        obstacles in prop::collection::vec((0.5..3.0f64, -PI..PI), 1..4),
    ) {
        let p = DVec2::new(p.0, p.1);
        let obstacles: Vec<(DVec2, f64)> = obstacles
            .iter()
            .map(|&(d, a)| (p + DVec2::from_angle(a) * d, d - inflate - cfg.safety_margin))
            .filter(|&(_, r)| r > 0.0)
            .collect();
        check_plan(&cfg, p, heading, inflate, &obstacles)?;
    }

    /// Fuzzy ω is within [min y, max y] ∩ [−ω_max, ω_max] for any e.
    #[test]
    fn fuzzy_output_within_consequents(
        f in fuzzy(),
        e in prop_oneof![-10.0..10.0f64, Just(f64::MAX), Just(-f64::MAX)],
        om in 0.01..3.0f64,
    ) {
        let lo = f.consequents.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = f.consequents.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let w = Controller::fuzzy(&f.clone()).omega(e, om);
        prop_assert!(w >= lo.clamp(-om, om) - 1e-12 && w <= hi.clamp(-om, om) + 1e-12, "ω {w} not in [{lo}, {hi}]");
        // Clamping e first: ω(e) = ω(clamp(e)).
        prop_assert_eq!(w, Controller::fuzzy(&f).omega(clamp_error(e), om));
    }

    /// Every controller keeps |ω| ≤ omega_max for any e, infinite ones too.
    #[test]
    fn every_controller_is_bounded(
        f in fuzzy(),
        e in prop_oneof![any::<f64>().prop_filter("not NaN", |e| !e.is_nan()), -4.0..4.0f64],
        om in 0.001..10.0f64,
        b in 0.001..PI,
    ) {
        for c in [Controller::fuzzy(&f.clone()), Controller::Sign, Controller::Saturation { boundary: b }] {
            let w = c.omega(e, om);
            prop_assert!(w.abs() <= om, "{c:?} e {e}: ω {w}");
        }
    }
}

/// Any f64, NaN and infinities included.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>(),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(f64::MIN_POSITIVE),
        Just(1e6),
        Just(1e300),
        -10.0..10.0f64,
    ]
}

prop_compose! {
    fn wild_scenario()(
        base in scenario(),
        nums in prop::collection::vec(any_f64(), 20),
        obstacles in prop::collection::vec(
            (any_f64(), any_f64(), any_f64(), any_f64(), any_f64()), 0..4),
        sets in prop::collection::vec((any_f64(), any_f64(), any_f64()), 0..4),
        extra_consequent in any::<bool>(),
        dup in any::<bool>(),
    ) -> Scenario {
        let mut s = base;
        s.dt = nums[0];
        s.t_max = nums[1];
        s.robot = RobotParams { speed: nums[2], omega_max: nums[3], wheel_base: nums[4], radius: nums[5] };
        s.start = Pose { x: nums[6], y: nums[7], heading: nums[8] };
        s.goal = Point { x: nums[9], y: nums[10] };
        s.goal_tolerance = nums[11];
        s.planner.disc_radius = nums[12];
        s.planner.safety_margin = nums[13];
        s.saturation.boundary = nums[14];
        s.obstacles = obstacles
            .into_iter()
            .map(|(x, y, radius, heading, speed)| Obstacle { x, y, radius, heading, speed })
            .collect();
        s.fuzzy = FuzzyController {
            sets: sets
                .iter()
                .map(|&(center, width, _)| FuzzySet::gaussian("W", center, width))
                .collect(),
            consequents: sets.iter().map(|&(_, _, y)| y).collect(),
            rules: None,
        };
        if extra_consequent {
            s.fuzzy.consequents.push(nums[15]);
        }
        if dup {
            let k = s.controllers[0].clone();
            s.controllers.push(k);
        }
        s
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(FN_CASES))]

    /// validate() never panics on arbitrary numbers; an error names a path;
    /// a scenario it accepts runs (a bounded number of steps) without panic,
    /// with finite poses.
    #[test]
    fn validate_never_panics(s in wild_scenario()) {
        match s.validate() {
            Err(e) => {
                prop_assert!(!e.path.is_empty(), "{e}");
                prop_assert!(!e.message.is_empty());
                prop_assert!(World::new(s).is_err());
            }
            Ok(()) => {
                let mut w = World::new(s).expect("validated");
                for _ in 0..50 {
                    if !w.step() {
                        break;
                    }
                }
                for r in w.robots() {
                    prop_assert!(finite_pose(&r.pose), "{:?}", r.pose);
                }
            }
        }
    }
}
