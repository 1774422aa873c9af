//! The world: one robot per controller, stepped through the same obstacle
//! motion in exactly spec §1's order.

use crate::controller::{Controller, ControllerKind};
use crate::kinematics::{wheel_speeds, Pose};
use crate::metrics::Metrics;
use crate::planner::Plan;
use crate::scenario::{Scenario, ScenarioError};
use crate::signals::Signals;
use glam::DVec2;
use serde::Serialize;

/// Where a robot is in its run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Still moving.
    Running,
    /// Came within `goal_tolerance` of the goal, and stopped.
    Arrived,
    /// Reached k = n without arriving.
    TimedOut,
}

/// One row of the trace: the state at time t and the command applied from
/// it. A recording's rows are this type too
/// ([`crate::recording::TraceRow`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StepRecord {
    /// Time t = k·τ.
    pub t: f64,
    /// Which robot: its index in the scenario's `controllers` (its name is
    /// that entry's, [`crate::ControllerEntry::name`]).
    pub robot: usize,
    /// The kind of controller that drove it.
    pub kind: ControllerKind,
    /// Position at t.
    pub x: f64,
    /// Position at t.
    pub y: f64,
    /// Heading at t.
    pub heading: f64,
    /// Command ω applied over [t, t + τ).
    pub omega: f64,
    /// Heading error e from the planner.
    pub e: f64,
    /// Planner case (0–4).
    pub case: u8,
    /// Left wheel speed V_L for that command.
    pub v_left: f64,
    /// Right wheel speed V_R for that command.
    pub v_right: f64,
}

/// One robot: its controller, pose, status, metrics and latest plan.
#[derive(Clone, Debug)]
pub struct Robot {
    /// The controller driving it.
    pub controller: Controller,
    /// Current pose.
    pub pose: Pose,
    /// Where it is in its run.
    pub status: Status,
    /// Metrics so far.
    pub metrics: Metrics,
    /// The plan of its latest step (empty before the first).
    pub plan: Plan,
    /// Its latest step record, if it has taken one.
    pub last: Option<StepRecord>,
    /// The signals of its latest step (spec §16; all 0 before the first).
    pub signals: Signals,
}

/// A running simulation.
///
/// Create it from a validated [`Scenario`], then call [`World::step`] until it
/// returns `false`. Parameters can be changed between steps with
/// [`World::update`].
#[derive(Clone, Debug)]
pub struct World {
    scenario: Scenario,
    n: usize,
    k: usize,
    robots: Vec<Robot>,
    centers: Vec<DVec2>,
    /// Each obstacle's `(cos heading, sin heading)`, computed once per
    /// scenario rather than once per step (the cos and sin dominated a step).
    directions: Vec<DVec2>,
}

impl World {
    /// Validates `scenario` and builds a world at t = 0.
    pub fn new(scenario: Scenario) -> Result<World, ScenarioError> {
        scenario.validate()?;
        let robots = Self::fresh_robots(&scenario);
        Ok(World {
            n: scenario.steps(),
            k: 0,
            robots,
            centers: Vec::with_capacity(scenario.obstacles.len()),
            directions: Self::directions(&scenario),
            scenario,
        })
    }

    fn directions(s: &Scenario) -> Vec<DVec2> {
        s.obstacles
            .iter()
            .map(|o| crate::math::unit(o.heading))
            .collect()
    }

    fn fresh_robots(s: &Scenario) -> Vec<Robot> {
        s.controllers
            .iter()
            .map(|entry| Robot {
                controller: s.entry_controller(entry),
                // Headings live in (−π, π] everywhere else; the document may say −3.8.
                pose: Pose {
                    heading: crate::angle::wrap(s.start.heading),
                    ..s.start
                },
                status: Status::Running,
                metrics: Metrics::new(entry.name(), entry.kind(), s.shows_kinds()),
                plan: Plan::default(),
                last: None,
                signals: Signals::default(),
            })
            .collect()
    }

    /// Back to t = 0 with the current parameters.
    pub fn reset(&mut self) {
        self.k = 0;
        self.robots = Self::fresh_robots(&self.scenario);
    }

    /// Replaces the parameters between two steps, keeping the robots where
    /// they are.
    ///
    /// Fuzzy sets, consequents, obstacles, goal, planner and robot parameters
    /// (a controller object's own `fuzzy` or `boundary` too) take effect on
    /// the next step, as when tuning a real controller. A change that cannot
    /// apply mid-run — `dt`, the start pose, or the robots themselves (the
    /// controllers' names, kinds and order, or whether outputs show kinds,
    /// spec §12) — resets the world to t = 0 instead. Returns whether it reset.
    pub fn update(&mut self, scenario: Scenario) -> Result<bool, ScenarioError> {
        scenario.validate()?;
        // A controller's own parameters change mid-run like the top-level
        // ones; its name or kind (or the list) does not.
        let same_robots = scenario.controllers.len() == self.scenario.controllers.len()
            && scenario
                .controllers
                .iter()
                .zip(&self.scenario.controllers)
                .all(|(a, b)| a.name() == b.name() && a.kind() == b.kind());
        let must_reset = scenario.dt != self.scenario.dt
            || scenario.start != self.scenario.start
            || scenario.shows_kinds() != self.scenario.shows_kinds()
            || !same_robots;
        self.n = scenario.steps();
        self.directions = Self::directions(&scenario);
        self.scenario = scenario;
        if must_reset {
            self.reset();
        } else {
            for (i, r) in self.robots.iter_mut().enumerate() {
                r.controller = self.scenario.controller_at(i);
                // A longer t_max lets a timed-out robot go on.
                if r.status == Status::TimedOut && self.k < self.n {
                    r.status = Status::Running;
                }
            }
        }
        Ok(must_reset)
    }

    /// The scenario in force.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The next step index k.
    pub fn k(&self) -> usize {
        self.k
    }

    /// Total steps n of the run.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Current time t = k·τ.
    pub fn time(&self) -> f64 {
        self.k as f64 * self.scenario.dt
    }

    /// The robots, in the scenario's controller order.
    pub fn robots(&self) -> &[Robot] {
        &self.robots
    }

    /// Every robot's metrics.
    pub fn metrics(&self) -> Vec<Metrics> {
        self.robots.iter().map(|r| r.metrics.clone()).collect()
    }

    /// Whether every robot has arrived or timed out.
    pub fn finished(&self) -> bool {
        self.robots.iter().all(|r| r.status != Status::Running)
    }

    /// Obstacle centres at time `t`.
    pub fn obstacle_centers(&self, t: f64) -> Vec<DVec2> {
        self.scenario
            .obstacles
            .iter()
            .map(|o| o.center_at(t))
            .collect()
    }

    /// Performs step k for every running robot (spec §1, items 1–6) and
    /// advances k. Returns `false` once every robot is done.
    pub fn step(&mut self) -> bool {
        self.step_with(|_| {})
    }

    /// Like [`World::step`], calling `record` with each command applied.
    pub fn step_with(&mut self, mut record: impl FnMut(&StepRecord)) -> bool {
        if self.finished() {
            return false;
        }
        let t = self.time();
        // 1. Obstacle positions at t (computed from t, never accumulated).
        centers_into(&self.scenario, &self.directions, t, &mut self.centers);
        let at = StepAt {
            scenario: &self.scenario,
            k: self.k,
            n: self.n,
            centers: &self.centers,
        };
        for (i, r) in self.robots.iter_mut().enumerate() {
            if r.status != Status::Running {
                continue;
            }
            // The step refills the robot's plan in place (no allocation) and
            // steps its controller, whose state (a general controller's)
            // moves on; it only reads the rest of the robot.
            let outcome = at.next(
                i,
                r.pose,
                r.last.map(|l| l.e),
                r.metrics.kind(),
                &mut r.plan,
                |signals, omega_max| r.controller.command(signals, omega_max),
            );
            if let Some(c) = outcome.clearance {
                r.metrics.sample_clearance(c);
            }
            match outcome.next {
                Next::Arrives => {
                    r.status = Status::Arrived;
                    r.metrics.reached = true;
                    r.metrics.time_to_goal = Some(t);
                }
                Next::TimesOut => r.status = Status::TimedOut,
                Next::Moves { row, pose, signals } => {
                    let moved = pose.position().distance(r.pose.position());
                    r.metrics.command(row.omega, r.last.map(|l| l.omega), moved);
                    r.signals = signals;
                    r.pose = pose;
                    r.last = Some(row);
                    record(&row);
                }
            }
        }
        self.k += 1;
        !self.finished()
    }

    /// The row robot `i` will write with its next step, worked out exactly
    /// as [`World::step`] will (so it is that row bit for bit) but leaving
    /// the world alone: a general controller answers on a copy of its state
    /// ([`Controller::peek`]). `None` if the robot will not step (arrived,
    /// timed out, or about to be either, or no such robot).
    pub fn peek(&self, i: usize) -> Option<StepRecord> {
        let r = self.robots.get(i)?;
        if r.status != Status::Running {
            return None;
        }
        let mut centers = Vec::with_capacity(self.scenario.obstacles.len());
        centers_into(&self.scenario, &self.directions, self.time(), &mut centers);
        let at = StepAt {
            scenario: &self.scenario,
            k: self.k,
            n: self.n,
            centers: &centers,
        };
        let outcome = at.next(
            i,
            r.pose,
            r.last.map(|l| l.e),
            r.metrics.kind(),
            &mut Plan::default(),
            |signals, omega_max| r.controller.peek(signals, omega_max),
        );
        match outcome.next {
            Next::Moves { row, .. } => Some(row),
            Next::Arrives | Next::TimesOut => None,
        }
    }

    /// Runs to the end and returns the metrics.
    pub fn run(&mut self) -> Vec<Metrics> {
        while self.step() {}
        self.metrics()
    }
}

/// Obstacle centres at `t`, into `out`: `directions` are the obstacles'
/// `(cos heading, sin heading)`, so this is the arithmetic of
/// [`crate::Obstacle::center_at`] (the same bits) without a cos and a sin per
/// obstacle and step.
fn centers_into(s: &Scenario, directions: &[DVec2], t: f64, out: &mut Vec<DVec2>) {
    out.clear();
    out.extend(
        s.obstacles
            .iter()
            .zip(directions)
            .map(|(o, u)| DVec2::new(o.x, o.y) + *u * (o.speed * t)),
    );
}

/// The world as every robot's step k reads it: the scenario in force, k,
/// the run's length and the obstacles' centres at t = k·τ. It borrows the
/// world's parts rather than the world, so that a step can read it while
/// the robot it moves is borrowed mutably.
struct StepAt<'a> {
    scenario: &'a Scenario,
    k: usize,
    n: usize,
    centers: &'a [DVec2],
}

/// What a robot's step does, as [`StepAt::next`] works it out.
struct Outcome {
    /// Item 2's clearance sample, if there are obstacles.
    clearance: Option<f64>,
    /// What happens next.
    next: Next,
}

/// The three ways a robot's step ends (spec §1, items 3–6).
enum Next {
    /// It is within the goal tolerance: it stops, arrived.
    Arrives,
    /// The run's last step is past: it stops, timed out.
    TimesOut,
    /// It applies `row`'s command and ends the step at `pose`, having read
    /// `signals`.
    Moves {
        row: StepRecord,
        pose: Pose,
        signals: Signals,
    },
}

impl StepAt<'_> {
    /// Robot `robot`'s step (spec §1, items 2–6) from `pose`, after a step
    /// whose error was `previous_e`: the one place the step's order and
    /// arithmetic live, for [`World::step_with`], which applies the outcome,
    /// and [`World::peek`], which only reads it. It changes nothing but
    /// `plan`, which it refills, and whatever `steer` changes: `steer` turns
    /// the signals and ω_max into ω (the robot's controller stepped or
    /// peeked).
    fn next(
        &self,
        robot: usize,
        pose: Pose,
        previous_e: Option<f64>,
        kind: ControllerKind,
        plan: &mut Plan,
        steer: impl FnOnce(&Signals, f64) -> f64,
    ) -> Outcome {
        let s = self.scenario;
        let t = self.k as f64 * s.dt;
        let goal: DVec2 = s.goal.into();
        let p = pose.position();
        let obstacles = || {
            self.centers
                .iter()
                .zip(&s.obstacles)
                .map(|(c, o)| (*c, o.radius))
        };
        // 2. Clearance sample.
        let clearance = (!s.obstacles.is_empty()).then(|| {
            obstacles()
                .map(|(c, radius)| p.distance(c) - radius - s.robot.radius)
                .fold(f64::INFINITY, f64::min)
        });
        // 3. Arrival, or the end of the run.
        let stop = if p.distance(goal) <= s.goal_tolerance {
            Some(Next::Arrives)
        } else if self.k >= self.n {
            Some(Next::TimesOut)
        } else {
            None
        };
        if let Some(next) = stop {
            return Outcome { clearance, next };
        }
        // 4. Plan.
        s.planner
            .plan_into(p, pose.heading, goal, s.robot.radius, obstacles(), plan);
        // The signals a controller may read (spec §16), beside e.
        let signals = Signals::compute(
            p,
            s.robot.radius,
            plan.e,
            previous_e,
            s.dt,
            plan.disc_center,
            plan.disc_radius,
            goal,
            obstacles(),
        );
        // 5. Control.
        let omega = steer(&signals, s.robot.omega_max);
        // 6. Integrate with (V, ω) held over τ.
        let next = pose.integrate(s.robot.speed, omega, s.dt);
        let (v_left, v_right) = wheel_speeds(s.robot.speed, omega, s.robot.wheel_base);
        let row = StepRecord {
            t,
            robot,
            kind,
            x: pose.x,
            y: pose.y,
            heading: pose.heading,
            omega,
            e: plan.e,
            case: plan.case,
            v_left,
            v_right,
        };
        Outcome {
            clearance,
            next: Next::Moves {
                row,
                pose: next,
                signals,
            },
        }
    }
}

/// Header of the trace CSV (spec §7's `--trace`).
pub const TRACE_CSV_HEADER: &str = "t,controller,x,y,heading,omega,e,case";

/// A number as the CSV outputs spell it (the trace, `fuzzynav surface`):
/// ryu's shortest round-trip digits, so two traces are equal as text exactly
/// when they are equal bit for bit (this is how the tests compare native and
/// wasm runs), with an exponent when that is shorter: `-5.75871610161316e-20`,
/// not thirty-five digits of zeros. Whole numbers keep a `.0` (`0.0`,
/// `12.0`), as ryu writes them; CSV readers and spreadsheets read every form.
///
/// ryu rather than `{}`: Rust's `Display` never uses an exponent, and `{:e}`
/// always does (`1e-1`); ryu picks the shorter, in a small dependency-free
/// crate that builds for wasm32 like the rest of the core.
pub fn csv_number(v: f64) -> String {
    ryu::Buffer::new().format(v).to_string()
}

/// One trace CSV row, without the line break: the one place that spells the
/// trace's rows ([`csv_number`]), for a step's record
/// ([`StepRecord::csv_row`]) and a recording's tracks alike.
#[allow(clippy::too_many_arguments)]
pub(crate) fn csv_row(
    t: f64,
    controller: &str,
    x: f64,
    y: f64,
    heading: f64,
    omega: f64,
    e: f64,
    case: u8,
) -> String {
    let mut buf = ryu::Buffer::new();
    let mut out = String::with_capacity(128);
    out.push_str(buf.format(t));
    out.push(',');
    out.push_str(controller);
    for v in [x, y, heading, omega, e] {
        out.push(',');
        out.push_str(buf.format(v));
    }
    out.push(',');
    out.push_str(&case.to_string());
    out
}

impl StepRecord {
    /// One trace CSV row, without the line break ([`csv_row`]); `name` is
    /// the robot's controller's name (the `controller` column).
    pub fn csv_row(&self, name: &str) -> String {
        csv_row(
            self.t,
            name,
            self.x,
            self.y,
            self.heading,
            self.omega,
            self.e,
            self.case,
        )
    }
}

/// Runs `scenario` to the end and returns its whole trace as CSV, header first.
pub fn trace_csv(scenario: &Scenario) -> Result<String, ScenarioError> {
    let mut world = World::new(scenario.clone())?;
    let mut out = String::from(TRACE_CSV_HEADER);
    out.push('\n');
    let names: Vec<String> = scenario
        .controllers
        .iter()
        .map(|e| e.name().to_string())
        .collect();
    while world.step_with(|r| {
        out.push_str(&r.csv_row(&names[r.robot]));
        out.push('\n');
    }) {}
    Ok(out)
}
