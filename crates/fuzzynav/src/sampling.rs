//! The one sampling grid: evenly spaced points over an interval, which the
//! CLI's `surface` and the page's control curves and membership plots all
//! sample, so both sample the same e.

/// Most points of a sampled curve (`fuzzynav surface --samples`, the
/// page's control curves and membership plots).
pub const MAX_SAMPLES: usize = 1_000_000;

/// Most points of one curve the page's wasm plots (`curves`,
/// `memberships`); a request for more gets this many, since a plot never
/// needs more and each point crosses the JS boundary.
pub const MAX_PLOT_SAMPLES: usize = 10_000;

/// The `i`-th of `n` ≥ 2 points evenly spaced from `from` to `to`, both
/// endpoints exact: the one sampling grid of the CLI's `surface` and the
/// page's curves and membership plots, so both sample the same e.
///
/// Interior points are `from + (to − from)·i/(n − 1)`; if `to − from`
/// overflows (both near ±f64::MAX) the weighted form
/// `from·(1 − s) + to·s` is used instead, which cannot.
pub fn grid_point(from: f64, to: f64, i: usize, n: usize) -> f64 {
    if i == 0 {
        return from;
    }
    if i + 1 >= n {
        return to;
    }
    let d = to - from;
    if d.is_finite() {
        from + d * i as f64 / (n - 1) as f64
    } else {
        let s = i as f64 / (n - 1) as f64;
        from * (1.0 - s) + to * s
    }
}

/// The whole grid of [`grid_point`]: `n` points from `from` to `to` (`n` < 2
/// gives just `from`, `n` = 0 nothing).
pub fn grid(from: f64, to: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..n).map(move |i| grid_point(from, to, i, n))
}
