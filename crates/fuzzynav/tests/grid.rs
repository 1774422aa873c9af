//! The one sampling grid (`scenario::grid`), shared by the CLI's `surface`
//! and the page's curves and membership plots.

use fuzzynav::scenario::{grid, grid_point};

#[test]
fn endpoints_are_exact_and_interior_points_evenly_spaced() {
    // 0.2 → 0.9 in 8 points: from + (to − from)·7/7 gives
    // 0.8999999999999999, the grid gives 0.9 itself.
    let (from, to, n) = (0.2, 0.9, 8);
    let v: Vec<f64> = grid(from, to, n).collect();
    assert_eq!(v.len(), n);
    assert_eq!(v[0], from);
    assert_eq!(v[n - 1], to);
    let last = (n - 1) as f64;
    assert_ne!(
        from + (to - from) * last / last,
        to,
        "the case the exact endpoint is for"
    );
    for (i, &x) in v.iter().enumerate().take(n - 1).skip(1) {
        assert_eq!(x, from + (to - from) * i as f64 / last);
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
}
