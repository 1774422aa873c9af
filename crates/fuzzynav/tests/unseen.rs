//! What the planner cannot see (spec §2): `Plan::unseen` lists every obstacle
//! whose inflated circle overlaps the sensing disc C but gives no blocked
//! interval, and says how it overlaps (two circles that overlap without
//! crossing are nested, so `inside_c` and `contains_c` are the kinds exact
//! arithmetic reaches; the other two name rounding at tangency); and `Obstacle::origin_at` inverts
//! `Obstacle::center_at`.

use fuzzynav::planner::{Overlap, PlannerConfig, PlannerMode, Unseen};
use fuzzynav::{DVec2, Obstacle};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// Robot at the origin heading +x, C of radius 2 centred at (2, 0), no
/// robot radius and no margin, so inflated radii are the obstacles' own.
fn plan_with(mode: PlannerMode, obstacles: &[(f64, f64, f64)]) -> Vec<Unseen> {
    let cfg = PlannerConfig {
        disc_radius: 2.0,
        safety_margin: 0.0,
        mode,
    };
    let plan = cfg.plan(
        DVec2::ZERO,
        0.0,
        DVec2::new(10.0, 0.0),
        0.0,
        obstacles.iter().map(|&(x, y, r)| (DVec2::new(x, y), r)),
    );
    // Nothing both blocks and is unseen.
    for u in &plan.unseen {
        assert!(!plan.blocked.iter().any(|b| b.obstacle == u.obstacle));
    }
    plan.unseen
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn each_kind_of_overlap_is_named_and_the_rest_are_not_listed() {
    let obstacles = [
        // 0: wholly inside C, boundaries apart: the paper's blind spot.
        (2.0, 0.0, 0.5),
        // 1: far away: not near C at all.
        (20.0, 20.0, 1.0),
        // 2: cuts C's boundary: blocked, so not unseen.
        (4.0, 0.0, 0.5),
        // 3: covers all of C (and the robot).
        (2.0, 0.0, 5.0),
    ];
    let got = plan_with(PlannerMode::Paper, &obstacles);
    assert_eq!(
        got,
        vec![
            Unseen {
                obstacle: 0,
                why: Overlap::InsideC
            },
            Unseen {
                obstacle: 3,
                why: Overlap::ContainsC
            },
        ]
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn an_obstacle_inside_c_is_seen_in_extent_mode() {
    // extent mode adds the tangent points from the robot, so the blind spot
    // of paper mode gives an interval there.
    let obstacles = [(2.0, 0.0, 0.5)];
    assert_eq!(plan_with(PlannerMode::Paper, &obstacles).len(), 1);
    assert!(plan_with(PlannerMode::Extent, &obstacles).is_empty());
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn origin_at_puts_the_obstacle_back_where_it_was_put() {
    for &(x, y, heading, speed, t) in &[
        (1.0, 2.0, 0.3, 0.15, 12.5),
        (-3.0, 0.5, -2.0, 0.0, 40.0),
        (0.0, 0.0, 3.1, 1.0, 0.0),
    ] {
        let at = DVec2::new(x, y);
        let o0 = Obstacle::origin_at(at, heading, speed, t);
        let o = Obstacle {
            x: o0.x,
            y: o0.y,
            radius: 1.0,
            heading,
            speed,
        };
        let back = o.center_at(t);
        assert!(back.distance(at) <= 1e-12, "{at} → {o0} → {back}");
        if speed == 0.0 || t == 0.0 {
            assert_eq!(o0, at, "a still obstacle's origin is where it is");
        }
    }
}
