//! The presets (spec §6). Their names are part of the interface.
//!
//! The paper gives no obstacle layout, only the start, the goal and (for the
//! dynamic case) the obstacles' initial motion, so layouts and radii here are
//! reconstructions, chosen so that on both paper presets both controllers
//! reach the goal without collision.

use super::{Point, RobotParams, SaturationParams, Scenario};
use crate::controller::ControllerKind;
use crate::fuzzy::FuzzyController;
use crate::kinematics::Pose;
use crate::planner::{PlannerConfig, PlannerMode};
use crate::scenario::Obstacle;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// Preset names with a one-line description each, in display order.
pub const PRESETS: &[(&str, &str)] = &[
    (
        "paper-static",
        "Paper §4.A: five static obstacles across the straight route from (0, 0) to (0, 12).",
    ),
    (
        "paper-dynamic",
        "Paper §4.B: the three moving obstacles of Table 2, from (0, 0) to (8, 10).",
    ),
    (
        "blind-spot",
        "A small obstacle wholly inside the sensing disc: the paper's mode does not see it, extent mode does.",
    ),
    (
        "gap",
        "Two obstacles with a narrow gap straight ahead: case 2/4 steering into the middle of the gap.",
    ),
    (
        "crossing",
        "Obstacles crossing the route from both sides at different speeds.",
    ),
];

fn base(name: &str) -> Scenario {
    Scenario {
        version: 1,
        name: name.to_string(),
        dt: 0.1,
        t_max: 300.0,
        robot: RobotParams {
            speed: 0.2,
            omega_max: 0.3,
            wheel_base: 0.3,
            radius: 0.15,
        },
        start: Pose {
            x: 0.0,
            y: 0.0,
            heading: FRAC_PI_2,
        },
        goal: Point { x: 0.0, y: 12.0 },
        goal_tolerance: 0.2,
        planner: PlannerConfig {
            disc_radius: 0.5,
            safety_margin: 0.1,
            mode: PlannerMode::Paper,
        },
        obstacles: Vec::new(),
        fuzzy: FuzzyController::default(),
        saturation: SaturationParams::default(),
        controllers: vec![
            ControllerKind::Fuzzy.into(),
            ControllerKind::Sign.into(),
            ControllerKind::Saturation.into(),
        ],
    }
}

fn still(x: f64, y: f64, radius: f64) -> Obstacle {
    Obstacle {
        x,
        y,
        radius,
        heading: 0.0,
        speed: 0.0,
    }
}

fn moving(x: f64, y: f64, radius: f64, heading: f64, speed: f64) -> Obstacle {
    Obstacle {
        x,
        y,
        radius,
        heading,
        speed,
    }
}

/// The presets that need the general fuzzy engine (spec §16), listed after
/// [`PRESETS`] where it is built in (the command line, the page's whole
/// module); the page's lean first-frame module does not offer them.
#[cfg(feature = "engine")]
pub const ENGINE_PRESETS: &[(&str, &str)] = &[(
    "mamdani",
    "Paper §4.A's field with a fourth robot: a two-input Mamdani controller over e and its rate (spec §16).",
)];

/// Every preset this build can run: [`PRESETS`], then the general
/// engine's when it is built in.
pub fn all_presets() -> impl Iterator<Item = &'static (&'static str, &'static str)> {
    #[cfg(feature = "engine")]
    let more = ENGINE_PRESETS.iter();
    #[cfg(not(feature = "engine"))]
    let more = [].iter();
    PRESETS.iter().chain(more)
}

/// The two-input Mamdani controller of the `mamdani` preset, as FLL.
#[cfg(feature = "engine")]
pub const MAMDANI_PD_FLL: &str = include_str!("mamdani-pd.fll");

/// The preset called `name`, or `None`.
pub fn preset(name: &str) -> Option<Scenario> {
    let mut s = base(name);
    match name {
        #[cfg(feature = "engine")]
        "mamdani" => {
            s = preset("paper-static")?;
            s.name = name.to_string();
            s.version = 3;
            s.controllers
                .push(crate::controller::ControllerEntry::Named(
                    crate::controller::NamedController {
                        name: "mamdani".into(),
                        kind: ControllerKind::Fuzzy,
                        fuzzy: None,
                        boundary: None,
                        fll: Some(MAMDANI_PD_FLL.to_string()),
                    },
                ));
        }
        "paper-static" => {
            s.obstacles = vec![
                still(0.3, 2.5, 0.6),
                still(-0.8, 5.0, 0.5),
                still(0.9, 6.0, 0.45),
                still(-0.2, 8.0, 0.7),
                still(0.6, 10.2, 0.4),
            ];
        }
        "paper-dynamic" => {
            s.start.heading = FRAC_PI_4;
            s.goal = Point { x: 8.0, y: 10.0 };
            s.obstacles = vec![
                moving(2.0, 4.0, 0.5, -FRAC_PI_4, 0.05),
                moving(13.0, 6.0, 0.6, -PI, 0.05),
                moving(4.0, 8.0, 0.5, -FRAC_PI_4, 0.1),
            ];
        }
        "blind-spot" => {
            s.goal = Point { x: 0.0, y: 8.0 };
            s.planner.disc_radius = 2.0;
            s.obstacles = vec![still(0.05, 2.0, 0.25)];
        }
        "gap" => {
            s.goal = Point { x: 0.0, y: 10.0 };
            s.obstacles = vec![still(-0.9, 4.0, 0.5), still(0.9, 4.2, 0.5)];
        }
        "crossing" => {
            s.goal = Point { x: 0.0, y: 14.0 };
            s.obstacles = vec![
                moving(-4.0, 4.0, 0.5, 0.0, 0.15),
                moving(5.0, 7.0, 0.6, PI, 0.2),
                moving(-6.0, 10.0, 0.4, 0.0, 0.3),
            ];
        }
        _ => return None,
    }
    Some(s)
}
