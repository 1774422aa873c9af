//! A run that can be shown again at any past step (spec §11).
//!
//! [`World::update`] overwrites the scenario, so a run with mid-run edits
//! cannot be reproduced from its final document alone. A [`Recording`] keeps
//! what it takes: the world that is being simulated (the *head*), every edit
//! keyed by the step k it was applied before, a checkpoint of the whole
//! [`World`] (which is `Clone`) every [`CHECKPOINT_EVERY`] steps, and the
//! trace rows of every robot, which are the run's one history (the page
//! draws trails and time plots from them). [`Recording::world_at`] rebuilds
//! the world at any step k ≤ the head's by cloning the checkpoint at or
//! before k and replaying the steps and edits in between; because a step is
//! a pure function of the world, the result is the world the run had at k,
//! bit for bit.

use crate::controller::ControllerKind;
use crate::kinematics::wheel_speeds;
use crate::scenario::{RobotParams, Scenario, ScenarioError};
use crate::world::{Status, StepRecord, World, TRACE_CSV_HEADER};

/// Steps between two checkpoints. Seeking costs at most this many world
/// steps (about 0.5 µs each with two robots), and a checkpoint costs one
/// `World` clone of memory, so 256 keeps both small even for the longest
/// runs the validator allows (10⁶ steps → ~4000 checkpoints).
pub const CHECKPOINT_EVERY: usize = 256;

/// One edit of the run: `scenario` came into force before step `k`.
#[derive(Clone, Debug)]
pub struct Edit {
    /// The step the edit was applied before (the head's k at the time).
    pub k: usize,
    /// The whole scenario in force from step `k` on.
    pub scenario: Scenario,
    /// Whether applying it revived a timed-out robot. Two edits at the same
    /// k can only be merged into the later one when the earlier changed no
    /// robot's status; otherwise replaying the later alone would differ.
    revived: bool,
}

/// The trace rows of one robot, as columns (the page views them in place).
#[derive(Clone, Debug)]
pub struct Track {
    /// Which robot: its controller's name (spec §12).
    pub name: String,
    /// Its controller's kind.
    pub kind: ControllerKind,
    /// Time of each row, t = k·τ.
    pub t: Vec<f64>,
    /// Position at t.
    pub x: Vec<f64>,
    /// Position at t.
    pub y: Vec<f64>,
    /// Heading at t.
    pub heading: Vec<f64>,
    /// Command ω applied over [t, t + τ).
    pub omega: Vec<f64>,
    /// Heading error e from the planner.
    pub e: Vec<f64>,
    /// Planner case (0–4).
    pub case: Vec<u8>,
}

impl Track {
    fn new(name: String, kind: ControllerKind) -> Track {
        Track {
            name,
            kind,
            t: Vec::new(),
            x: Vec::new(),
            y: Vec::new(),
            heading: Vec::new(),
            omega: Vec::new(),
            e: Vec::new(),
            case: Vec::new(),
        }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether the robot has taken no step yet.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    fn push(&mut self, r: &StepRecord) {
        self.t.push(r.t);
        self.x.push(r.x);
        self.y.push(r.y);
        self.heading.push(r.heading);
        self.omega.push(r.omega);
        self.e.push(r.e);
        self.case.push(r.case);
    }

    fn truncate(&mut self, n: usize) {
        self.t.truncate(n);
        self.x.truncate(n);
        self.y.truncate(n);
        self.heading.truncate(n);
        self.omega.truncate(n);
        self.e.truncate(n);
        self.case.truncate(n);
    }

    /// Number of rows with time < `t` (rows are in time order). Times are
    /// all `k as f64 * dt` with one dt, so the comparison is exact.
    pub fn rows_before(&self, t: f64) -> usize {
        self.t.partition_point(|&x| x < t)
    }

    /// Row `i` as a trace row of robot `robot` (this track's index in the
    /// recording), its wheel speeds worked out from its ω with `params`,
    /// the robot parameters in force at that step ([`Recording::row`] passes
    /// them), by the step's own arithmetic, so the row is the step's bit for
    /// bit (a track keeps no wheel speeds: the plots do not need them).
    pub fn row(&self, robot: usize, i: usize, params: &RobotParams) -> Option<TraceRow> {
        let omega = *self.omega.get(i)?;
        let (v_left, v_right) = wheel_speeds(params.speed, omega, params.wheel_base);
        Some(TraceRow {
            t: self.t[i],
            robot,
            kind: self.kind,
            x: self.x[i],
            y: self.y[i],
            heading: self.heading[i],
            omega,
            e: self.e[i],
            case: self.case[i],
            v_left,
            v_right,
        })
    }

    /// Row `i` of the trace CSV, without the line break, as
    /// [`StepRecord::csv_row`] spells it (the CSV has no wheel speeds, so
    /// this needs no robot parameters).
    fn csv_row(&self, i: usize) -> String {
        crate::world::csv_row(
            self.t[i],
            &self.name,
            self.x[i],
            self.y[i],
            self.heading[i],
            self.omega[i],
            self.e[i],
            self.case[i],
        )
    }
}

/// A row of the trace CSV (spec §7's `t,controller,x,y,heading,omega,e,case`)
/// is a step's record: one type, so a recorded row, a peeked one
/// ([`next_row`]) and the step's own are the same value.
pub type TraceRow = StepRecord;

/// A run with its edit log, checkpoints and trace: any past step can be
/// rebuilt exactly.
#[derive(Clone, Debug)]
pub struct Recording {
    head: World,
    /// The scenario in force at k = 0 (after the last reset).
    initial: Scenario,
    edits: Vec<Edit>,
    /// `checkpoints[j]` is the world at k = j·CHECKPOINT_EVERY, before the
    /// edits applied at that k.
    checkpoints: Vec<World>,
    tracks: Vec<Track>,
}

impl Recording {
    /// Validates `scenario` and starts a recorded run at t = 0.
    pub fn new(scenario: Scenario) -> Result<Recording, ScenarioError> {
        let head = World::new(scenario.clone())?;
        let mut r = Recording {
            tracks: Vec::new(),
            checkpoints: Vec::new(),
            edits: Vec::new(),
            initial: scenario,
            head,
        };
        r.restart();
        Ok(r)
    }

    /// Forgets everything but the head, which must be at k = 0.
    fn restart(&mut self) {
        debug_assert_eq!(self.head.k(), 0);
        self.initial = self.head.scenario().clone();
        self.edits.clear();
        self.checkpoints.clear();
        self.checkpoints.push(self.head.clone());
        self.tracks = self
            .head
            .robots()
            .iter()
            .map(|r| Track::new(r.metrics.controller.clone(), r.metrics.kind()))
            .collect();
    }

    /// The world being simulated: the furthest step reached.
    pub fn head(&self) -> &World {
        &self.head
    }

    /// The scenario the run started with (at its last reset).
    pub fn initial(&self) -> &Scenario {
        &self.initial
    }

    /// The edits applied mid-run, in order.
    pub fn edits(&self) -> &[Edit] {
        &self.edits
    }

    /// Every robot's trace rows, in the scenario's controller order.
    pub fn tracks(&self) -> &[Track] {
        &self.tracks
    }

    /// The head's next step index: steps 0..k are recorded.
    pub fn k(&self) -> usize {
        self.head.k()
    }

    /// Performs the head's next step, recording its rows. Returns `false`
    /// once every robot is done (as [`World::step`]).
    pub fn step(&mut self) -> bool {
        let tracks = &mut self.tracks;
        let running = self.head.step_with(|rec| tracks[rec.robot].push(rec));
        let k = self.head.k();
        if k % CHECKPOINT_EVERY == 0 && k / CHECKPOINT_EVERY == self.checkpoints.len() {
            self.checkpoints.push(self.head.clone());
        }
        running
    }

    /// Applies an edited scenario to the head between two steps, as
    /// [`World::update`], and logs it. An edit that must reset the run (dt,
    /// start, the controllers) starts a new recording at t = 0. Returns
    /// whether it reset; an invalid scenario changes nothing.
    pub fn update(&mut self, scenario: Scenario) -> Result<bool, ScenarioError> {
        let before: Vec<Status> = self.head.robots().iter().map(|r| r.status).collect();
        let reset = self.head.update(scenario.clone())?;
        if reset {
            self.restart();
            return Ok(true);
        }
        let k = self.head.k();
        let revived = self
            .head
            .robots()
            .iter()
            .zip(&before)
            .any(|(r, b)| r.status != *b);
        if k == 0 {
            // Before the first step an edit is the start of the run.
            debug_assert!(!revived);
            self.initial = scenario;
            self.checkpoints[0] = self.head.clone();
            return Ok(false);
        }
        match self.edits.last_mut() {
            Some(last) if last.k == k && !last.revived => {
                last.scenario = scenario;
                last.revived = revived;
            }
            _ => self.edits.push(Edit {
                k,
                scenario,
                revived,
            }),
        }
        Ok(false)
    }

    /// Back to t = 0 with the parameters in force now; the recording starts over.
    pub fn reset(&mut self) {
        self.head.reset();
        self.restart();
    }

    /// The world as the run had it at step `k` (clamped to the head's k):
    /// the state before step k, with the edits applied at k in force. Costs
    /// one clone and fewer than [`CHECKPOINT_EVERY`] steps.
    pub fn world_at(&self, k: usize) -> World {
        let k = k.min(self.head.k());
        if k == self.head.k() {
            return self.head.clone();
        }
        let j = (k / CHECKPOINT_EVERY).min(self.checkpoints.len() - 1);
        let mut w = self.checkpoints[j].clone();
        let mut e = self.edits.partition_point(|x| x.k < w.k());
        loop {
            while let Some(edit) = self.edits.get(e).filter(|x| x.k == w.k()) {
                // Every logged edit was valid when it was applied, and it was
                // not a reset (that would have restarted the recording).
                let reset = w.update(edit.scenario.clone());
                debug_assert!(matches!(reset, Ok(false)));
                e += 1;
            }
            if w.k() >= k {
                return w;
            }
            let before = w.k();
            w.step();
            if w.k() == before {
                // Finished and not revived: the head cannot have gone on
                // from here either, so this never happens; no endless loop.
                debug_assert!(false, "replay stuck at k = {before}");
                return w;
            }
        }
    }

    /// Makes step `k` the head: the steps from k on, their edits after k and
    /// their checkpoints are dropped, so that a change made while a past step
    /// is shown continues the run from there.
    pub fn truncate(&mut self, k: usize) {
        if k >= self.head.k() {
            return;
        }
        self.head = self.world_at(k);
        let t = self.head.time();
        for tr in &mut self.tracks {
            let n = tr.rows_before(t);
            tr.truncate(n);
        }
        self.edits.retain(|e| e.k <= k);
        self.checkpoints.truncate(k / CHECKPOINT_EVERY + 1);
    }

    /// The trace row of robot `robot` at step `k`, if it took that step.
    pub fn row(&self, robot: usize, k: usize) -> Option<TraceRow> {
        let tr = self.tracks.get(robot)?;
        let t = k as f64 * self.head.scenario().dt;
        let i = tr.rows_before(t);
        tr.row(robot, i, &self.scenario_at(k).robot)
            .filter(|r| r.t == t)
    }

    /// The scenario in force at step `k` (k ≤ the head's): the last edit
    /// applied at or before k, else the one the run started with.
    pub fn scenario_at(&self, k: usize) -> &Scenario {
        let applied = self.edits.partition_point(|e| e.k <= k);
        self.edits[..applied]
            .last()
            .map_or(&self.initial, |e| &e.scenario)
    }

    /// The recorded trace as CSV, header first, rows in step order and, within
    /// a step, in controller order: the bytes `fuzzynav run --trace` writes
    /// for the same steps.
    pub fn trace_csv(&self) -> String {
        let mut out = String::from(TRACE_CSV_HEADER);
        out.push('\n');
        self.write_rows(&mut out);
        out
    }

    fn write_rows(&self, out: &mut String) {
        let mut next = vec![0usize; self.tracks.len()];
        loop {
            // The earliest pending row; ties go to the first robot.
            let pick = (0..self.tracks.len())
                .filter(|&i| next[i] < self.tracks[i].len())
                .min_by(|&a, &b| self.tracks[a].t[next[a]].total_cmp(&self.tracks[b].t[next[b]]));
            let Some(i) = pick else { return };
            let t = self.tracks[i].t[next[i]];
            for (j, tr) in self.tracks.iter().enumerate() {
                if next[j] < tr.len() && tr.t[next[j]] == t {
                    out.push_str(&tr.csv_row(next[j]));
                    out.push('\n');
                    next[j] += 1;
                }
            }
        }
    }

    /// The whole run's trace: the recorded steps, then, if the run has not
    /// finished, the rest simulated from the head with the parameters in force
    /// now (on a copy; the recording is unchanged). For a run without mid-run
    /// edits this is byte for byte `fuzzynav run --trace` of its scenario.
    pub fn full_trace_csv(&self) -> String {
        let mut out = self.trace_csv();
        let mut w = self.head.clone();
        let tracks = &self.tracks;
        while w.step_with(|r| {
            out.push_str(&r.csv_row(&tracks[r.robot].name));
            out.push('\n');
        }) {}
        out
    }
}

/// The trace row robot `i` of `world` will write with its next step, or
/// `None` if it will not step (arrived, timed out, or about to be either):
/// [`World::peek`], the step's own arithmetic, so it is that row bit for bit.
pub fn next_row(world: &World, i: usize) -> Option<TraceRow> {
    world.peek(i)
}

impl Recording {
    /// The trace row of robot `i` at the step `world` is at, where `world`
    /// is this recording's head or a world from [`Recording::world_at`]: the
    /// recorded row if that step was taken, else the row its next step will
    /// write (at the head), else `None` (the robot had stopped).
    pub fn row_at(&self, world: &World, i: usize) -> Option<TraceRow> {
        if world.k() < self.head.k() {
            self.row(i, world.k())
        } else {
            next_row(world, i)
        }
    }

    /// Steps `world` (this recording's head or a world from
    /// [`Recording::world_at`]) `n` steps on through the recorded run,
    /// applying the logged edits at their steps, but not past the head.
    /// This is how a past step is played on: the same run, bit for bit.
    pub fn advance(&self, world: &mut World, n: usize) {
        let target = (world.k() + n).min(self.head.k());
        if target >= self.head.k() {
            *world = self.head.clone();
            return;
        }
        let mut e = self.edits.partition_point(|x| x.k <= world.k());
        while world.k() < target {
            let before = world.k();
            world.step();
            if world.k() == before {
                // Finished: k does not advance (nor did the head's).
                break;
            }
            while let Some(edit) = self.edits.get(e).filter(|x| x.k == world.k()) {
                let reset = world.update(edit.scenario.clone());
                debug_assert!(matches!(reset, Ok(false)));
                e += 1;
            }
        }
    }
}
