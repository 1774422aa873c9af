//! The batch's random numbers: SplitMix64 and the per-episode seed (see the
//! parent module for why a hand-written generator).

/// SplitMix64 (Steele, Lea and Flood 2014; Vigna's reference constants).
///
/// Tiny, fast, statistically fine for Monte Carlo (not cryptographic), and its
/// output is fixed by these few lines, so a seed means the same scenes on
/// every platform and in every future build.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

/// SplitMix64's output function: a bijective 64-bit mixer.
#[inline]
pub(crate) fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl SplitMix64 {
    /// A generator whose state is `seed`.
    pub const fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix64(self.state)
    }

    /// Uniform in [0, 1): the top 53 bits scaled exactly, so every value is a
    /// multiple of 2⁻⁵³ and the conversion cannot round up to 1.
    #[inline]
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [lo, hi) (just `lo` when `lo == hi`).
    #[inline]
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// Uniform integer in [lo, hi] (requires lo ≤ hi), by Lemire's
    /// multiply-shift; the bias is below 2⁻³² for the small ranges used here.
    #[inline]
    pub fn between(&mut self, lo: u32, hi: u32) -> u32 {
        let span = u64::from(hi - lo) + 1;
        lo + ((u128::from(self.next_u64()) * u128::from(span)) >> 64) as u32
    }
}

/// The seed of episode `index` of a batch seeded with `seed`.
///
/// A hash of the pair, so neighbouring indices (and neighbouring seeds) give
/// unrelated streams; for a fixed `seed`, distinct indices give distinct
/// seeds because SplitMix64's output function is a bijection.
pub fn episode_seed(seed: u64, index: u64) -> u64 {
    mix64(mix64(seed) ^ index)
}
