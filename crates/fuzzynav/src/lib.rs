//! # fuzzynav — the simulation core
//!
//! A differential-drive robot at constant speed crosses a field of static and
//! moving circular obstacles to a goal. A [`planner`] intersects a sensing disc
//! ahead of the robot with the obstacles and aims at the middle of a free gap;
//! a [`controller`] turns that heading error into an angular velocity ω; the
//! [`kinematics`] integrate the pose exactly over one sampling period; the
//! [`world`] steps one robot per controller through the same obstacle motion and
//! keeps the [`metrics`]. The [`scenario`] module holds the JSON document that
//! makes a run reproducible, its validator, and the presets.
//!
//! The contract is `the spec.md` (shared with the project). This crate knows
//! nothing of wasm-bindgen, the DOM or files: it is plain, deterministic `f64`
//! arithmetic, so the same document gives the same trace natively and in wasm.

pub mod angle;
pub mod batch;
mod check;
pub mod controller;
pub mod fuzzy;
#[cfg(feature = "engine")]
pub mod general;
pub mod kinematics;
pub mod math;
pub mod metrics;
pub mod planner;
pub mod recording;
pub mod sampling;
pub mod scenario;
pub mod signals;
pub mod stats;
pub mod world;

pub use check::num as format_number;
pub use controller::{Controller, ControllerEntry, ControllerKind, NamedController};
pub use fuzzy::{FuzzyController, FuzzyEngine, FuzzySet, Membership, Rule, Shape};
pub use kinematics::Pose;
pub use metrics::Metrics;
pub use planner::{Overlap, Plan, PlannerConfig, PlannerMode, Unseen};
pub use recording::{Recording, TraceRow};
pub use scenario::{Obstacle, Scenario, ScenarioError};
pub use signals::Signals;
pub use world::{StepRecord, World};

/// Re-export of the 2-D vector type used across the API, so callers need not
/// depend on glam themselves.
pub use glam::DVec2;
