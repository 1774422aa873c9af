//! The transcendental functions the core uses, from the `libm` crate on every
//! target.
//!
//! `f64::exp`, `sin`, `cos`, `atan2` and `asin` call the platform's C library
//! natively (glibc here) but a Rust port of musl's libm on wasm32, and the two
//! disagree in the last bit for a few percent of inputs (measured: 9.6 % of
//! `exp`, 17.8 % of `atan2` over 10⁶ samples). A one-ulp difference in ω grows
//! into a different trajectory, so the page and the CLI would disagree on the
//! same document. Calling `libm` everywhere makes the same document give the
//! same trace bit for bit natively and in wasm. Everything else the core does
//! (`+ − × ÷`, `sqrt`, `%`) is exactly rounded by IEEE 754 on both.

use glam::DVec2;

/// eˣ.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// sin x.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos x.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// The angle of (x, y), in (−π, π].
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// arcsin x.
#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// The unit vector at angle `a` (glam's `DVec2::from_angle` would use the
/// platform's `sin_cos`).
#[inline]
pub fn unit(a: f64) -> DVec2 {
    DVec2::new(cos(a), sin(a))
}

/// xʸ (the bell set's `|z|^(2·slope)`).
#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// ln x (the bell's slope handle inverts a power).
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}
