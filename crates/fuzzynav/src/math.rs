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

/// The largest `d` for which [`exp_neg_small`] is defined: ln 2⁶⁰, so its
/// result is at least 2⁻⁶⁰, far inside the normal range.
pub const EXP_NEG_SMALL_MAX: f64 = 41.588_830_833_596_72;

/// e⁻ᵈ for `d` in (0, [`EXP_NEG_SMALL_MAX`]]: bit for bit `libm::exp(-d)`.
///
/// The fuzzy engine's weights are such exps (two or three per evaluation)
/// and dominate its cost. This is libm's FreeBSD algorithm step for step (the
/// same reduction, constants and rational approximation, so the same IEEE
/// operations on the same values) without what that range never needs: the
/// overflow, underflow and NaN branches, and `scalbn`'s handling of
/// subnormal results, since here y·2ᵏ is normal (k ≥ −61) and the scaling is
/// one exact multiplication. `tests/exp.rs` checks it against `libm::exp`
/// bit for bit over the whole range, natively and in wasm.
#[inline]
pub fn exp_neg_small(d: f64) -> f64 {
    const LN2HI: f64 = 6.931_471_803_691_238_164_90e-1;
    const LN2LO: f64 = 1.908_214_929_270_587_700_02e-10;
    const INVLN2: f64 = 1.442_695_040_888_963_387_00;
    const P1: f64 = 1.666_666_666_666_660_190_37e-1;
    const P2: f64 = -2.777_777_777_701_559_338_42e-3;
    const P3: f64 = 6.613_756_321_437_934_361_17e-5;
    const P4: f64 = -1.653_390_220_546_525_153_90e-6;
    const P5: f64 = 4.138_136_797_057_238_460_39e-8;
    let x = -d;
    // The high word of |x|, as libm tests it.
    let hx = ((x.to_bits() >> 32) as u32) & 0x7fff_ffff;
    let (hi, lo, k) = if hx > 0x3fd6_2e42 {
        // |x| > 0.5 ln 2; x is negative, so libm adds −0.5 before truncating.
        let k = if hx >= 0x3ff0_a2b2 {
            (INVLN2 * x - 0.5) as i32
        } else {
            -1
        };
        (x - k as f64 * LN2HI, k as f64 * LN2LO, k)
    } else if hx > 0x3e30_0000 {
        (x, 0.0, 0)
    } else {
        return 1.0 + x;
    };
    let x = hi - lo;
    let xx = x * x;
    let c = x - xx * (P1 + xx * (P2 + xx * (P3 + xx * (P4 + xx * P5))));
    let y = 1.0 + (x * c / (2.0 - c) - lo + hi);
    if k == 0 {
        y
    } else {
        // 2ᵏ, exact: k is in [−61, −1], a normal power of two.
        y * f64::from_bits(((0x3ff + k) as u64) << 52)
    }
}
