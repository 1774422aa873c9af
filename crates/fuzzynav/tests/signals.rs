//! Spec §16: the signals the world computes for every robot at every step,
//! checked against their definitions on the paper's scenes.

use fuzzynav::scenario::preset;
use fuzzynav::{DVec2, Signals, World};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[cfg_attr(target_family = "wasm", wasm_bindgen_test::wasm_bindgen_test)]
#[test]
fn signals_follow_their_definitions_at_every_step() {
    for name in ["paper-static", "paper-dynamic"] {
        let s = preset(name).unwrap();
        let mut w = World::new(s.clone()).unwrap();
        let mut previous: Vec<Option<f64>> = vec![None; s.controllers.len()];
        let (mut near, mut clear) = (0, 0);
        let goal: DVec2 = s.goal.into();
        while w.k() < 3000 {
            let t = w.time();
            let centers = w.obstacle_centers(t);
            let before: Vec<_> = w.robots().iter().map(|r| (r.pose, r.status)).collect();
            if !w.step() {
                break;
            }
            for (i, r) in w.robots().iter().enumerate() {
                let Some(last) = r.last.filter(|l| l.t == t) else {
                    continue; // this robot is done
                };
                let (pose, _) = before[i];
                let p = pose.position();
                let g = r.signals;
                assert_eq!(g.heading_error, last.e, "{name} t={t}");
                let rate = previous[i].map_or(0.0, |pe| (last.e - pe) / s.dt);
                assert_eq!(g.heading_error_rate, rate, "{name} t={t}");
                previous[i] = Some(last.e);
                assert_eq!(g.goal_distance, p.distance(goal));
                // The nearest obstacle edge among those overlapping the disc.
                let disc =
                    p + DVec2::new(pose.heading.cos(), pose.heading.sin()) * s.planner.disc_radius;
                let mut want = s.planner.disc_radius;
                for (c, o) in centers.iter().zip(&s.obstacles) {
                    if c.distance(disc) < s.planner.disc_radius + o.radius {
                        want = want.min((p.distance(*c) - o.radius - s.robot.radius).max(0.0));
                    }
                }
                assert!(
                    (g.obstacle_distance - want).abs() < 1e-12,
                    "{name} t={t}: {} vs {want}",
                    g.obstacle_distance
                );
                assert!((0.0..=s.planner.disc_radius).contains(&g.obstacle_distance));
                if g.obstacle_distance < s.planner.disc_radius {
                    near += 1;
                } else {
                    clear += 1;
                }
            }
        }
        // Both cases occur on the paper's scenes, so both were checked.
        assert!(near > 0 && clear > 0, "{name}: near {near}, clear {clear}");
    }
}

#[cfg_attr(target_family = "wasm", wasm_bindgen_test::wasm_bindgen_test)]
#[test]
fn signals_are_named_as_documents_name_them() {
    let g = Signals {
        heading_error: 1.0,
        heading_error_rate: 2.0,
        obstacle_distance: 3.0,
        goal_distance: 4.0,
    };
    let got: Vec<f64> = Signals::NAMES.iter().map(|n| g.get(n).unwrap()).collect();
    assert_eq!(got, vec![1.0, 2.0, 3.0, 4.0]);
    assert_eq!(g.get("e"), None);
}
