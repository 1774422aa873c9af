//! The one sampling grid (`scenario::grid`), shared by the CLI's `surface`
//! and the page's curves and membership plots.

use fuzzynav::scenario::{grid, grid_point, limits};

#[test]
fn endpoints_are_exact_and_interior_points_evenly_spaced() {
    // 0.1 → 0.7 in 7 points: from + (to − from)·6/6 would give
    // 0.7000000000000001, the grid gives 0.7 itself.
    let v: Vec<f64> = grid(0.1, 0.7, 7).collect();
    assert_eq!(v.len(), 7);
    assert_eq!(v[0], 0.1);
    assert_eq!(v[6], 0.7);
    assert_ne!(
        0.1 + (0.7 - 0.1) * 6.0 / 6.0,
        0.7,
        "the case the exact endpoint is for"
    );
    for (i, &x) in v.iter().enumerate().skip(1).take(5) {
        assert_eq!(x, 0.1 + (0.7 - 0.1) * i as f64 / 6.0);
    }
}

#[test]
fn a_range_whose_width_overflows_stays_finite_and_ordered() {
    let v: Vec<f64> = grid(-f64::MAX, f64::MAX, 5).collect();
    assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
    assert!(v.windows(2).all(|w| w[0] < w[1]), "{v:?}");
    assert_eq!(v[2], 0.0);
}

#[test]
fn degenerate_counts() {
    assert_eq!(grid(1.0, 2.0, 0).count(), 0);
    assert_eq!(grid(1.0, 2.0, 1).collect::<Vec<_>>(), vec![1.0]);
    assert_eq!(grid_point(1.0, 2.0, 1, 2), 2.0);
    assert!(limits::MAX_PLOT_SAMPLES <= limits::MAX_SAMPLES);
}
