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
    // libm's constants, by their bits (as its source comments give them);
    // `let`, since f64::from_bits is const only from Rust 1.83.
    let ln2hi = f64::from_bits(0x3fe6_2e42_fee0_0000);
    let ln2lo = f64::from_bits(0x3dea_39ef_3579_3c76);
    let invln2 = f64::from_bits(0x3ff7_1547_652b_82fe);
    let p1 = f64::from_bits(0x3fc5_5555_5555_553e);
    let p2 = f64::from_bits(0xbf66_c16c_16be_bd93);
    let p3 = f64::from_bits(0x3f11_566a_af25_de2c);
    let p4 = f64::from_bits(0xbebb_bd41_c5d2_6bf1);
    let p5 = f64::from_bits(0x3e66_3769_72be_a4d0);
    let x = -d;
    // The high word of |x|, as libm tests it.
    let hx = ((x.to_bits() >> 32) as u32) & 0x7fff_ffff;
    let (hi, lo, k) = if hx > 0x3fd6_2e42 {
        // |x| > 0.5 ln 2; x is negative, so libm adds −0.5 before truncating.
        let k = if hx >= 0x3ff0_a2b2 {
            (invln2 * x - 0.5) as i32
        } else {
            -1
        };
        (x - k as f64 * ln2hi, k as f64 * ln2lo, k)
    } else if hx > 0x3e30_0000 {
        (x, 0.0, 0)
    } else {
        return 1.0 + x;
    };
    let x = hi - lo;
    let xx = x * x;
    let c = x - xx * (p1 + xx * (p2 + xx * (p3 + xx * (p4 + xx * p5))));
    let y = 1.0 + (x * c / (2.0 - c) - lo + hi);
    if k == 0 {
        y
    } else {
        // 2ᵏ, exact: k is in [−61, −1], a normal power of two.
        y * f64::from_bits(((0x3ff + k) as u64) << 52)
    }
}
