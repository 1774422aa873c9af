//! # fuzzynav-bench — the workloads behind `scripts/bench.sh`
//!
//! One definition of every benchmarked workload, shared by the native
//! criterion benches (`benches/native.rs`, `benches/batch.rs`) and the wasm
//! exports (the `wasm` module, compiled only for wasm32), so that a
//! `ratio_*` figure compares the same scene doing the same work on both
//! targets. Scenes are seeded with the core's own [`SplitMix64`], whose output
//! is identical natively and in wasm.
//!
//! Each workload owns its inputs and buffers and exposes one `run`/`step`
//! method: the thing a figure times, once per call. Inputs go through
//! [`black_box`] so the optimiser cannot fold a call whose arguments it could
//! otherwise see, and results are returned so callers can `black_box` them.
//!
//! Benchmarks report figures only: nothing here asserts a timing.

use fuzzynav::batch::{self, BatchConfig, CountRange, SplitMix64};
use fuzzynav::controller::Controller;
use fuzzynav::scenario::preset;
use fuzzynav::{
    ControllerKind, DVec2, FuzzyController, Metrics, Plan, PlannerConfig, Scenario, World,
};
use std::f64::consts::{FRAC_PI_2, PI};
use std::hint::black_box;

pub mod timing;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

/// Seed of every random scene here (planner fields, the stepped world, batches).
pub const SEED: u64 = 0x5EED_F022;

/// Obstacle counts of the planner figures `plan_ns_5`, `plan_ns_50`, `plan_ns_500`.
pub const PLAN_SIZES: [usize; 3] = [5, 50, 500];

/// Episodes of the batch figures.
pub const BATCH_EPISODES: u64 = 1_000;

/// Half-side of the square around the robot in which planner obstacles are
/// placed, metres: "a few metres around the robot".
pub const PLAN_FIELD: f64 = 3.0;

/// One planner obstacle in this many is placed so that it cuts the sensing
/// disc's boundary; the others are uniform in the field.
pub const PLAN_CUT_EVERY: usize = 5;

/// Obstacles in the stepped world of `world_step_ns`.
pub const STEP_OBSTACLES: u32 = 10;

/// One fuzzy evaluation: the default 7-set controller's `Controller::omega`.
///
/// The heading error cycles through [`FuzzyWorkload::INPUTS`] values spread
/// over the input universe, so no single input (or branch pattern) is
/// measured in isolation.
pub struct FuzzyWorkload {
    controller: Controller,
    omega_max: f64,
    inputs: Vec<f64>,
    next: usize,
}

impl FuzzyWorkload {
    /// Number of distinct heading errors cycled through.
    pub const INPUTS: usize = 64;

    /// The default fuzzy controller (spec §3) with `paper-static`'s ω_max.
    pub fn new() -> Self {
        let inputs = (0..Self::INPUTS)
            // Slightly beyond ±π/2 at the ends, so the clamp is exercised too.
            .map(|i| -1.1 * FRAC_PI_2 + 2.2 * FRAC_PI_2 * i as f64 / (Self::INPUTS - 1) as f64)
            .collect();
        FuzzyWorkload {
            controller: Controller::fuzzy(&FuzzyController::default()),
            omega_max: 0.3,
            inputs,
            next: 0,
        }
    }

    /// One `Controller::omega` call; returns ω.
    #[inline]
    pub fn run(&mut self) -> f64 {
        let e = self.inputs[self.next];
        self.next = (self.next + 1) % Self::INPUTS;
        black_box(&self.controller).omega(black_box(e), black_box(self.omega_max))
    }
}

impl Default for FuzzyWorkload {
    fn default() -> Self {
        Self::new()
    }
}

/// One planning step with `n` obstacles, through `PlannerConfig::plan_into`.
///
/// The robot sits at the origin heading +y toward a goal 12 m ahead, with
/// `paper-static`'s planner (disc 0.5 m, margin 0.1 m, `paper` mode) and
/// robot radius. Obstacles have `batch`'s default radii (0.2–0.8 m). One in
/// [`PLAN_CUT_EVERY`] (the first, then every fifth) is placed where its
/// inflated circle crosses the sensing disc's boundary; the others are
/// uniform in a square of half-side [`PLAN_FIELD`] about the robot, and a few
/// of those cut the disc too ([`PlanWorkload::sensed_share`] says how many).
/// So even 5 obstacles give an interval, and the sort and merge do more work
/// as `n` grows. An obstacle whose inflated circle would contain the robot is
/// redrawn: a robot inside an obstacle is not a scene worth timing.
pub struct PlanWorkload {
    config: PlannerConfig,
    position: DVec2,
    heading: f64,
    goal: DVec2,
    inflate: f64,
    obstacles: Vec<(DVec2, f64)>,
    plan: Plan,
}

impl PlanWorkload {
    /// A seeded field of `n` obstacles.
    pub fn new(n: usize) -> Self {
        let s = preset("paper-static").expect("the paper-static preset exists");
        let position = s.start.position();
        let inflate = s.robot.radius;
        let mut rng = SplitMix64::new(batch::episode_seed(SEED, n as u64));
        let disc = s.planner.disc_radius;
        let center = position + DVec2::from_angle(s.start.heading) * disc;
        let margin = inflate + s.planner.safety_margin;
        let mut obstacles = Vec::with_capacity(n);
        while obstacles.len() < n {
            let r = rng.uniform(0.2, 0.8);
            let c = if obstacles.len() % PLAN_CUT_EVERY == 0 {
                // Centre at a distance from the disc's centre Ω at which the
                // inflated circle crosses the disc's boundary.
                let r_in = r + margin;
                let d = rng.uniform((disc - r_in).abs(), disc + r_in);
                center + DVec2::from_angle(rng.uniform(-PI, PI)) * d
            } else {
                position
                    + DVec2::new(
                        rng.uniform(-PLAN_FIELD, PLAN_FIELD),
                        rng.uniform(-PLAN_FIELD, PLAN_FIELD),
                    )
            };
            if c.distance(position) > r + margin {
                obstacles.push((c, r));
            }
        }
        PlanWorkload {
            config: s.planner,
            position,
            heading: s.start.heading,
            goal: s.goal.into(),
            inflate,
            obstacles,
            plan: Plan::default(),
        }
    }

    /// Obstacles in the field.
    pub fn len(&self) -> usize {
        self.obstacles.len()
    }

    /// Whether the field is empty.
    pub fn is_empty(&self) -> bool {
        self.obstacles.is_empty()
    }

    /// One `plan_into` call, reusing the plan's buffers; returns e.
    #[inline]
    pub fn run(&mut self) -> f64 {
        self.config.plan_into(
            black_box(self.position),
            black_box(self.heading),
            self.goal,
            self.inflate,
            black_box(&self.obstacles).iter().copied(),
            &mut self.plan,
        );
        self.plan.e
    }

    /// Share of the obstacles that produce a blocked interval, and the number
    /// of merged edges in θ_T.
    pub fn sensed_share(&mut self) -> (f64, usize) {
        self.run();
        (
            self.plan.blocked.len() as f64 / self.obstacles.len().max(1) as f64,
            self.plan.theta.len(),
        )
    }
}

/// The scene of `world_step_ns`: batch episode 0 for [`SEED`] with exactly
/// [`STEP_OBSTACLES`] obstacles (some moving) on `paper-static`'s route, and
/// three robots (fuzzy, sign, saturation).
pub fn step_scenario() -> Scenario {
    let config = BatchConfig {
        seed: SEED,
        episodes: 1,
        controllers: ControllerKind::ALL.map(Into::into).to_vec(),
        obstacle_count: CountRange {
            min: STEP_OBSTACLES,
            max: STEP_OBSTACLES,
        },
        ..BatchConfig::default()
    };
    batch::episode(&batch::default_base(), &config, 0)
        .expect("the default batch configuration is valid")
}

/// One `World::step` of [`step_scenario`]'s world.
///
/// When every robot is done the world is reset in the same call; the reset is
/// amortised over the whole run (hundreds of steps), so the figure is the
/// mean cost of a step over a full run, including the cheaper steps after
/// the first robots have arrived.
pub struct StepWorkload {
    world: World,
}

impl StepWorkload {
    /// A world at t = 0.
    pub fn new() -> Self {
        StepWorkload {
            world: World::new(step_scenario()).expect("a batch episode is valid"),
        }
    }

    /// Steps per full run (every robot arrived or timed out), to judge how far
    /// the reset is amortised.
    pub fn steps_per_run() -> usize {
        let mut w = World::new(step_scenario()).expect("a batch episode is valid");
        let mut k = 1;
        while w.step() {
            k += 1;
        }
        k
    }

    /// One step (plus a reset when the run has just finished); returns the
    /// step index reached.
    #[inline]
    pub fn step(&mut self) -> usize {
        if !self.world.step() {
            self.world.reset();
        }
        self.world.k()
    }
}

impl Default for StepWorkload {
    fn default() -> Self {
        Self::new()
    }
}

/// The `paper-static` preset with its three controllers.
pub fn paper_static() -> Scenario {
    preset("paper-static").expect("the paper-static preset exists")
}

/// A full run of `scenario`: build the world (clone and validate) and step it
/// to the end. World construction is microseconds against a run's
/// milliseconds, and counting it keeps this one plain function on both
/// targets.
pub fn full_run(scenario: &Scenario) -> Vec<Metrics> {
    World::new(black_box(scenario).clone())
        .expect("a preset is valid")
        .run()
}

/// The batch of the batch figures: [`BATCH_EPISODES`] episodes of the default
/// configuration (3–12 obstacles, all three controllers) seeded with [`SEED`].
pub fn batch_config() -> BatchConfig {
    BatchConfig {
        seed: SEED,
        episodes: BATCH_EPISODES,
        ..BatchConfig::default()
    }
}

/// Obstacles in the page's frame-time scene.
pub const PAGE_OBSTACLES: usize = 100;

/// The page's frame-time scene: `paper-static`'s robot and planner with all
/// three controllers, a goal 40 m ahead so that every robot is still driving
/// after 120 s (the plot history the figures ask for; the straight route
/// alone takes 200 s at 0.2 m/s), and [`PAGE_OBSTACLES`] seeded obstacles
/// (0.2–0.8 m, half of them moving at up to 0.15 m/s) in a 12 m × 37 m field
/// along the route — about batch mode's default density. An obstacle that
/// would come within 0.5 m of the start or the goal is redrawn.
pub fn page_scenario() -> Scenario {
    page_scene(PAGE_OBSTACLES, 6.0, false)
}

/// Obstacles in the page's large frame-time scene (the validator's limit).
pub const PAGE_OBSTACLES_LARGE: usize = 1000;

/// The page's large frame-time scene (`fps_1000`): as [`page_scenario`], but
/// [`PAGE_OBSTACLES_LARGE`] obstacles, all moving, in a 40 m × 37 m field
/// (about three times the density of the 100-obstacle scene).
pub fn page_scenario_large() -> Scenario {
    page_scene(PAGE_OBSTACLES_LARGE, 20.0, true)
}

fn page_scene(n: usize, half_width: f64, all_moving: bool) -> Scenario {
    let mut s = paper_static();
    s.name = format!("bench: {n} obstacles, all controllers");
    s.goal.y = 40.0;
    s.t_max = 300.0;
    s.controllers = ControllerKind::ALL.map(Into::into).to_vec();
    let start = s.start.position();
    let goal: DVec2 = s.goal.into();
    let keep = s.robot.radius + 0.5;
    let mut rng = SplitMix64::new(batch::episode_seed(SEED, n as u64));
    s.obstacles = Vec::with_capacity(n);
    while s.obstacles.len() < n {
        let x = rng.uniform(-half_width, half_width);
        let y = rng.uniform(1.5, 38.5);
        let radius = rng.uniform(0.2, 0.8);
        let moving = all_moving || s.obstacles.len() % 2 == 1;
        let speed = if moving { rng.uniform(0.02, 0.15) } else { 0.0 };
        let heading = if moving { rng.uniform(-PI, PI) } else { 0.0 };
        let c = DVec2::new(x, y);
        if c.distance(start) < radius + keep || c.distance(goal) < radius + keep {
            continue;
        }
        s.obstacles.push(fuzzynav::Obstacle {
            x,
            y,
            radius,
            heading,
            speed,
        });
    }
    s.validate().expect("the page scene is valid");
    s
}
