//! Batch mode: a seeded, reproducible Monte Carlo over random obstacle fields.
//!
//! Each episode is a random scene built on a *base scenario* (spec §9): its
//! robot, start, goal, goal tolerance, dt, time limit, planner, fuzzy
//! controller and saturation boundary are kept, its obstacles are replaced by
//! a random set of circular obstacles placed in a corridor along the base's
//! own start → goal route. Every configured controller drives its own robot
//! through the scene, as in any run. The CLI's and the page's default base is
//! the `paper-static` preset ([`BASE_PRESET`]).
//!
//! **Route coordinates.** An obstacle centre is drawn as `(across, along)`:
//! `along` is the distance from the start towards the goal, `across` the
//! offset to the right of that direction (facing from start to goal). With
//! `u` the unit vector from start to goal and `n = (u.y, −u.x)` its right
//! normal, the centre is `start + along·u + across·n`. On `paper-static`
//! (start (0, 0), goal (0, 12)) `u = (0, 1)` and `n = (1, 0)`, so
//! `x = across` and `y = along` exactly (every product with 0 or 1 is exact):
//! its episodes are bit for bit those of the batch before it took a base.
//!
//! Reproducibility is the point, so:
//! - the random numbers come from a hand-written [`SplitMix64`], not a crate
//!   whose output could change between versions or differ between native and
//!   wasm builds; scenes are drawn with integer and `+ − ×` arithmetic only;
//! - episode `i` is seeded from `(seed, i)` alone ([`episode_seed`]), so
//!   episodes are independent and can run in any order, on any number of
//!   workers, and episode 17 is the same scene whether the batch has 20 or
//!   20 000 episodes;
//! - [`Summary::from_results`] reduces in index order whatever the order of
//!   its input, because floating-point sums are not associative: the summary
//!   is bit-identical for any worker count.
//!
//! This module is pure (no I/O, no threads) and builds for wasm32; the native
//! CLI parallelises it with rayon, the page can run it serially.

use crate::metrics::Metrics;
use crate::scenario::{preset, Obstacle, Scenario, ScenarioError};
use crate::world::World;
use glam::DVec2;
use serde::Serialize;
use std::f64::consts::PI;

/// The preset the CLI and the page use as the base scenario when none is given.
pub const BASE_PRESET: &str = "paper-static";

mod config;
pub mod fields;
mod rng;
mod summary;

pub use config::{limits, BatchConfig, CountRange, Range};
/// Most episodes in one batch and most obstacles per episode, at the paths
/// batch code has always found them ([`limits`] has every batch bound).
pub use limits::{MAX_BATCH_OBSTACLES, MAX_EPISODES};
pub use rng::{episode_seed, SplitMix64};
pub use summary::{
    ControllerSummary, Histogram, HistogramSpec, Summary, HISTOGRAM_BINS, HISTOGRAM_BIN_WIDTH,
    HISTOGRAM_MIN,
};

/// Draws per obstacle before giving up on it (see [`episode`]).
pub const MAX_ATTEMPTS: u32 = 100;

/// Along-route margin kept free of obstacle centres at each end of the route
/// by the default `field_y`, metres.
pub const FIELD_END_MARGIN: f64 = 1.5;

/// The straight-line distance from the base's start to its goal, metres.
pub fn route_length(base: &Scenario) -> f64 {
    base.start.position().distance(base.goal.into())
}

/// The unit vector from start to goal (the start heading's if they coincide)
/// and its right normal: the axes of the route coordinates.
fn route_axes(base: &Scenario) -> (DVec2, DVec2) {
    let start = base.start.position();
    let goal: DVec2 = base.goal.into();
    let d = goal - start;
    let length = d.length();
    let u = if length > 0.0 {
        d / length
    } else {
        crate::math::unit(base.start.heading)
    };
    (u, DVec2::new(u.y, -u.x))
}

/// The scene of episode `index` (0-based; any index, not only those below
/// `config.episodes`) on the base scenario `base`.
///
/// The scene is `base` with its name, controllers (the configuration's) and
/// obstacles replaced; everything else — robot, start, goal, goal tolerance,
/// dt, t_max, planner, fuzzy controller (with its rules), saturation
/// boundary — is the base's.
///
/// Draws, from a generator seeded by [`episode_seed`]`(config.seed, index)`:
/// the obstacle count, then for each obstacle its across-route offset,
/// along-route distance (the module's route coordinates), radius, speed and
/// heading, in that order. An obstacle that would come closer than
/// `radius + robot.radius + config.clearance` to the start or the goal is
/// redrawn, deterministically from the same stream; after [`MAX_ATTEMPTS`]
/// failed draws (a field that leaves no room) it is left out, so the scene has
/// fewer obstacles rather than an impossible start. Static obstacles get
/// heading 0.
///
/// Fails only if `config` or `base` is invalid; the scene returned has passed
/// [`Scenario::validate`].
pub fn episode(
    base: &Scenario,
    config: &BatchConfig,
    index: u64,
) -> Result<Scenario, ScenarioError> {
    config.validate()?;
    let mut s = base.clone();
    s.name = format!("batch seed {} episode {index}", config.seed);
    s.controllers = config.controllers.clone();
    let mut rng = SplitMix64::new(episode_seed(config.seed, index));
    let count = rng.between(config.obstacle_count.min, config.obstacle_count.max);
    let start = s.start.position();
    let goal: DVec2 = s.goal.into();
    let (u, n) = route_axes(&s);
    let field_y = config.field_y_for(&s);
    let keep = s.robot.radius + config.clearance;
    s.obstacles = Vec::with_capacity(count as usize);
    for _ in 0..count {
        for _ in 0..MAX_ATTEMPTS {
            let across = rng.uniform(config.field_x.min, config.field_x.max);
            let along = rng.uniform(field_y.min, field_y.max);
            let radius = rng.uniform(config.radius.min, config.radius.max);
            let speed = rng.uniform(config.speed.min, config.speed.max);
            let heading = rng.uniform(-PI, PI);
            // Written out (not as vector sums) so the order of operations, and
            // with it paper-static's bit-for-bit equality, is fixed here.
            let x = start.x + along * u.x + across * n.x;
            let y = start.y + along * u.y + across * n.y;
            let c = DVec2::new(x, y);
            if c.distance(start) < radius + keep || c.distance(goal) < radius + keep {
                continue;
            }
            s.obstacles.push(Obstacle {
                x,
                y,
                radius,
                heading: if speed == 0.0 { 0.0 } else { heading },
                speed,
            });
            break;
        }
    }
    s.validate()?;
    Ok(s)
}

/// The outcome of one episode.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct EpisodeResult {
    /// Episode index.
    pub index: u64,
    /// Obstacles in its scene.
    pub obstacles: usize,
    /// One entry per controller, in the configuration's order.
    pub robots: Vec<Metrics>,
}

/// Builds episode `index` on `base` ([`episode`]) and runs it to the end.
pub fn run_episode(
    base: &Scenario,
    config: &BatchConfig,
    index: u64,
) -> Result<EpisodeResult, ScenarioError> {
    run_scene(index, episode(base, config, index)?)
}

/// Runs the scene of episode `index` to the end: what every episode of a
/// batch is, random ([`run_episode`]) or the user's own field ([`fields`]).
pub fn run_scene(index: u64, s: Scenario) -> Result<EpisodeResult, ScenarioError> {
    let obstacles = s.obstacles.len();
    let mut world = World::new(s)?;
    Ok(EpisodeResult {
        index,
        obstacles,
        robots: world.run(),
    })
}

/// Runs every episode of `config` on `base` in order, on this thread, and
/// summarises them with the route's histogram bins (what the page can call;
/// the CLI does the same with rayon).
pub fn run_batch(base: &Scenario, config: &BatchConfig) -> Result<Summary, ScenarioError> {
    config.validate()?;
    let results = (0..config.episodes)
        .map(|i| run_episode(base, config, i))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Summary::from_results(
        &results,
        HistogramSpec::for_route(base),
    ))
}

/// The default base scenario, the [`BASE_PRESET`] preset.
pub fn default_base() -> Scenario {
    preset(BASE_PRESET).expect("the base preset exists")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::ControllerKind;

    fn small(seed: u64, episodes: u64) -> BatchConfig {
        BatchConfig {
            seed,
            episodes,
            ..BatchConfig::default()
        }
    }

    #[test]
    fn splitmix_matches_reference_vector() {
        // First outputs for seed 1234567 of Vigna's splitmix64.c.
        let mut g = SplitMix64::new(1_234_567);
        let got: Vec<u64> = (0..5).map(|_| g.next_u64()).collect();
        assert_eq!(
            got,
            [
                6_457_827_717_110_365_317,
                3_203_168_211_198_807_973,
                9_817_491_932_198_370_423,
                4_593_380_528_125_082_431,
                16_408_922_859_458_223_821,
            ]
        );
    }

    #[test]
    fn draws_stay_in_range() {
        let mut g = SplitMix64::new(7);
        for _ in 0..10_000 {
            let u = g.next_f64();
            assert!((0.0..1.0).contains(&u));
            let k = g.between(3, 12);
            assert!((3..=12).contains(&k));
        }
        assert_eq!(g.between(5, 5), 5);
        assert_eq!(g.uniform(0.25, 0.25), 0.25);
        let mut seen = [false; 10];
        for _ in 0..1000 {
            seen[(g.between(3, 12) - 3) as usize] = true;
        }
        assert!(seen.iter().all(|&s| s), "every count is drawn");
    }

    /// That the same (seed, index) gives the same episode in another process
    /// or thread is the CLI's `batch_is_reproducible_for_any_thread_count`
    /// and the page's batch e2e test; here, what else it must not depend on.
    #[test]
    fn episodes_are_independent() {
        let c = small(42, 10);
        // Episode i does not depend on how many episodes the batch has.
        let bigger = small(42, 5000);
        let a = episode(&default_base(), &c, 3).unwrap();
        let b = episode(&default_base(), &bigger, 3).unwrap();
        assert_eq!(a.obstacles, b.obstacles);
        // Neighbouring indices and seeds give different scenes.
        assert_ne!(
            a.obstacles,
            episode(&default_base(), &c, 4).unwrap().obstacles
        );
        assert_ne!(
            a.obstacles,
            episode(&default_base(), &small(43, 10), 3)
                .unwrap()
                .obstacles
        );
        // A far index draws from its own stream like any other: its obstacle
        // count is that stream's first draw.
        let far = episode(&default_base(), &c, 1_000_000).unwrap();
        assert_eq!(
            far.obstacles.len() as u32,
            SplitMix64::new(episode_seed(42, 1_000_000))
                .between(c.obstacle_count.min, c.obstacle_count.max)
        );
    }

    #[test]
    fn generated_scenes_are_valid_and_keep_start_and_goal_clear() {
        let c = small(9, 500);
        let mut counts = std::collections::BTreeSet::new();
        for i in 0..c.episodes {
            let s = episode(&default_base(), &c, i).unwrap();
            s.validate().unwrap();
            assert!(s.warnings().is_empty(), "episode {i}: {:?}", s.warnings());
            let n = s.obstacles.len() as u32;
            assert!((c.obstacle_count.min..=c.obstacle_count.max).contains(&n));
            counts.insert(n);
            let start = s.start.position();
            let goal: DVec2 = s.goal.into();
            for o in &s.obstacles {
                let keep = o.radius + s.robot.radius + c.clearance;
                let p = DVec2::new(o.x, o.y);
                assert!(p.distance(start) >= keep && p.distance(goal) >= keep);
                assert!((c.field_x.min..c.field_x.max).contains(&o.x));
                let fy = c.field_y_for(&s);
                assert!((fy.min..fy.max).contains(&o.y));
                assert!((c.radius.min..c.radius.max).contains(&o.radius));
                assert!((c.speed.min..c.speed.max).contains(&o.speed));
            }
            assert_eq!(s.controllers, c.controllers);
        }
        assert_eq!(counts.len(), 10, "all counts 3..=12 occur");
    }

    #[test]
    fn obstacles_near_the_start_or_goal_are_redrawn() {
        // A field that reaches over the start and the goal, so many draws are
        // rejected; each is redrawn, so the count drawn first is kept.
        let c = BatchConfig {
            field_y: Some(Range {
                min: -3.0,
                max: 15.0,
            }),
            ..small(11, 200)
        };
        for i in 0..c.episodes {
            let s = episode(&default_base(), &c, i).unwrap();
            let drawn = SplitMix64::new(episode_seed(c.seed, i))
                .between(c.obstacle_count.min, c.obstacle_count.max);
            assert_eq!(s.obstacles.len() as u32, drawn, "episode {i}");
            assert!(s.warnings().is_empty(), "episode {i}: {:?}", s.warnings());
        }
    }

    #[test]
    fn a_field_with_no_room_drops_obstacles_instead_of_looping() {
        // The field is the start itself: every draw is rejected.
        let c = BatchConfig {
            field_x: Range { min: 0.0, max: 0.0 },
            field_y: Some(Range { min: 0.0, max: 0.0 }),
            ..BatchConfig::default()
        };
        let s = episode(&default_base(), &c, 0).unwrap();
        assert!(s.obstacles.is_empty());
    }

    #[test]
    fn invalid_configs_name_the_field() {
        let d = BatchConfig::default;
        let cases = [
            (
                "no episodes",
                BatchConfig { episodes: 0, ..d() },
                "episodes must be between 1 and 1000000, got 0",
            ),
            (
                "a zero radius",
                BatchConfig {
                    radius: Range { min: 0.0, max: 1.0 },
                    ..d()
                },
                "radius.min must be > 0, got 0",
            ),
            (
                "a speed range upside down",
                BatchConfig {
                    speed: Range { min: 0.2, max: 0.1 },
                    ..d()
                },
                "speed.max must be >= min (0.2), got 0.1",
            ),
            (
                "a NaN field edge",
                BatchConfig {
                    field_x: Range {
                        min: f64::NAN,
                        max: 1.0,
                    },
                    ..d()
                },
                "field_x.min must be a finite number, got NaN",
            ),
            (
                "sign twice",
                BatchConfig {
                    controllers: vec![ControllerKind::Sign.into(), ControllerKind::Sign.into()],
                    ..d()
                },
                "controllers[1] names \"sign\" twice",
            ),
            (
                "a count range upside down",
                BatchConfig {
                    obstacle_count: CountRange { min: 5, max: 4 },
                    ..d()
                },
                "obstacle_count.max must be >= min (5), got 4",
            ),
        ];
        for (what, config, want) in cases {
            let got = config.validate().expect_err(what).to_string();
            assert_eq!(got, want, "{what}");
        }
        assert!(episode(
            &default_base(),
            &BatchConfig {
                clearance: -1.0,
                ..d()
            },
            0
        )
        .is_err());
    }

    #[test]
    fn config_json_defaults_and_unknown_fields() {
        let c: BatchConfig = serde_json::from_str(r#"{"seed": 5}"#).unwrap();
        assert_eq!(c, small(5, 100));
        let text = serde_json::to_string(&BatchConfig::default()).unwrap();
        let back: BatchConfig = serde_json::from_str(&text).unwrap();
        assert_eq!(back, BatchConfig::default());
        assert!(serde_json::from_str::<BatchConfig>(r#"{"sead": 5}"#).is_err());
        let e = BatchConfig::from_json(r#"{"radius": {"min": 0, "max": 1}}"#).unwrap_err();
        assert_eq!(e.to_string(), "radius.min must be > 0, got 0");
        let e = BatchConfig::from_json(r#"{"speed": {"min": 0, "max": 1, "mux": 2}}"#).unwrap_err();
        assert_eq!(e.path, "speed.mux");
        let e = BatchConfig::from_json(r#"{"seed": 1"#).unwrap_err();
        assert_eq!(e.path, "");
        assert_eq!(
            BatchConfig::from_json("{}").unwrap(),
            BatchConfig::default()
        );
        assert!(
            serde_json::from_str::<BatchConfig>(r#"{"radius": {"min": 1, "max": 2, "x": 0}}"#)
                .is_err()
        );
    }

    #[test]
    fn summary_is_independent_of_result_order() {
        let c = small(3, 24);
        let results: Vec<EpisodeResult> = (0..c.episodes)
            .map(|i| run_episode(&default_base(), &c, i).unwrap())
            .collect();
        let forward = Summary::from_results(&results, HistogramSpec::for_route(&default_base()));
        let mut shuffled = results.clone();
        shuffled.reverse();
        shuffled.swap(2, 17);
        let back = Summary::from_results(&shuffled, HistogramSpec::for_route(&default_base()));
        assert_eq!(
            serde_json::to_string(&forward).unwrap(),
            serde_json::to_string(&back).unwrap()
        );
        assert_eq!(forward, run_batch(&default_base(), &c).unwrap());
        assert_eq!(forward.episodes, 24);
        assert_eq!(forward.controllers.len(), 3);
        for cs in &forward.controllers {
            assert_eq!(cs.episodes, 24);
            assert_eq!(cs.reached + cs.timeouts, 24);
            let binned: u64 = cs.path_length_histogram.counts.iter().sum::<u64>()
                + cs.path_length_histogram.below
                + cs.path_length_histogram.above;
            assert_eq!(binned, cs.reached);
            assert_eq!(cs.success_rate, cs.reached as f64 / 24.0);
        }
    }

    #[test]
    fn histogram_bins_edges() {
        let mut h = Histogram::new(HistogramSpec::for_route(&default_base()));
        for v in [9.99, 10.0, 10.49, 10.5, 29.99, 30.0, f64::NAN] {
            h.add(v);
        }
        assert_eq!(h.below, 2);
        assert_eq!(h.above, 1);
        assert_eq!(h.counts[0], 2);
        assert_eq!(h.counts[1], 1);
        assert_eq!(h.counts[39], 1);
    }

    #[test]
    fn empty_summary() {
        let s = Summary::from_results(&[], HistogramSpec::for_route(&default_base()));
        assert_eq!(s.episodes, 0);
        assert!(s.controllers.is_empty());
        assert_eq!(s.mean_obstacles, 0.0);
    }
}

#[cfg(test)]
mod route_tests {
    use super::*;
    use crate::scenario::Point;

    #[test]
    fn fields_follow_a_rotated_route() {
        // paper-static's route turned by 90° clockwise about the start: the
        // goal at (12, 0), heading 0. Route coordinates turn with it, so each
        // obstacle is paper-static's turned the same way: (x, y) → (y, −x).
        let c = BatchConfig {
            seed: 6,
            ..BatchConfig::default()
        };
        let mut turned = default_base();
        turned.goal = Point { x: 12.0, y: 0.0 };
        turned.start.heading = 0.0;
        for i in 0..20 {
            let a = episode(&default_base(), &c, i).unwrap();
            let b = episode(&turned, &c, i).unwrap();
            assert_eq!(a.obstacles.len(), b.obstacles.len());
            for (p, q) in a.obstacles.iter().zip(&b.obstacles) {
                assert!((q.x - p.y).abs() < 1e-12 && (q.y + p.x).abs() < 1e-12);
                assert_eq!(p.radius, q.radius);
            }
        }
    }

    #[test]
    fn the_base_scenario_is_kept_but_its_obstacles() {
        let mut base = crate::scenario::preset("paper-dynamic").unwrap();
        base.fuzzy.consequents[0] = -0.25;
        base.planner.disc_radius = 1.5;
        base.saturation.boundary = 0.4;
        let s = episode(&base, &BatchConfig::default(), 3).unwrap();
        assert_eq!(s.fuzzy, base.fuzzy);
        assert_eq!(s.planner, base.planner);
        assert_eq!(s.saturation, base.saturation);
        assert_eq!(
            (s.start, s.goal, s.robot),
            (base.start, base.goal, base.robot)
        );
        assert_ne!(s.obstacles, base.obstacles);
        // Default along-route field: 1.5 m from each end of the √164 m route.
        let f = BatchConfig::default().field_y_for(&base);
        assert_eq!(f.min, 1.5);
        assert_eq!(f.max, 164f64.sqrt() - 1.5);
    }
}
