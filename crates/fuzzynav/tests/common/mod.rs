//! Helpers shared by the core's integration tests (`mod common;` in each).
//!
//! Every test binary compiles this module on its own, natively and for
//! wasm32 (the same tests run in headless Chromium through wasm-pack), so
//! nothing here may touch files, processes or clocks.

#![allow(dead_code)] // each test file uses its own subset

use fuzzynav::angle::wrap;
use fuzzynav::scenario::preset;
use fuzzynav::Obstacle;

/// The tolerance of [`close`] and [`close_angle`]: values computed by hand
/// agree with the core's to a few ulps of numbers near 1.
pub const TOL: f64 = 1e-12;

/// Asserts |a − b| ≤ `tol`, naming `what` and both values if not.
pub fn close_within(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol,
        "{what}: got {a}, expected {b} (diff {})",
        a - b
    );
}

/// Asserts |a − b| ≤ [`TOL`].
pub fn close(a: f64, b: f64, what: &str) {
    close_within(a, b, TOL, what);
}

/// Asserts a and b are the same angle to [`TOL`] (their difference wrapped
/// to (−π, π]).
pub fn close_angle(a: f64, b: f64, what: &str) {
    assert!(
        wrap(a - b).abs() <= TOL,
        "{what}: got {a}, expected {b} (as angles)"
    );
}

/// A static obstacle: heading and speed 0.
pub fn still(x: f64, y: f64, radius: f64) -> Obstacle {
    Obstacle {
        x,
        y,
        radius,
        heading: 0.0,
        speed: 0.0,
    }
}

/// `paper-static`'s document as JSON, with `fuzzy` replaced by this JSON
/// object (which may use any field the schema has, or a bad one).
pub fn paper_static_with_fuzzy(fuzzy: &str) -> serde_json::Value {
    let mut v: serde_json::Value =
        serde_json::from_str(&preset("paper-static").unwrap().to_json_pretty()).unwrap();
    v["fuzzy"] = serde_json::from_str(fuzzy).expect("test JSON");
    v
}
