//! `math::exp_neg_small` is `libm::exp(−d)` bit for bit on its whole range
//! (the fuzzy engine's weights use it, and traces must not move by one ulp).

use fuzzynav::math::{exp_neg_small, EXP_NEG_SMALL_MAX};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

fn check(d: f64) {
    let want = libm::exp(-d);
    let got = exp_neg_small(d);
    assert_eq!(
        got.to_bits(),
        want.to_bits(),
        "d = {d:e} ({:#x}): {got:e} vs libm {want:e}",
        d.to_bits()
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn equals_libm_on_a_dense_grid_and_at_every_branch_edge() {
    // Uniform over the range, and log-uniform towards 0 (the branches at
    // |x| = 2⁻²⁸, 0.5 ln 2 and 1.5 ln 2 split it by magnitude).
    let n = 400_000;
    for i in 1..=n {
        check(EXP_NEG_SMALL_MAX * i as f64 / n as f64);
        check(f64::powf(2.0, -60.0 + 65.3 * i as f64 / n as f64).min(EXP_NEG_SMALL_MAX));
    }
    // Either side of every threshold libm tests, ulp by ulp.
    let edges = [
        f64::from_bits(0x3e30_0000_0000_0000),
        f64::from_bits(0x3fd6_2e42_0000_0000),
        f64::from_bits(0x3fd6_2e43_0000_0000),
        f64::from_bits(0x3ff0_a2b2_0000_0000),
        std::f64::consts::LN_2 * 0.5,
        std::f64::consts::LN_2 * 1.5,
        EXP_NEG_SMALL_MAX,
    ];
    for e in edges {
        let mut d = e;
        for _ in 0..64 {
            d = f64::from_bits(d.to_bits() - 1);
        }
        for _ in 0..128 {
            if d > 0.0 && d <= EXP_NEG_SMALL_MAX {
                check(d);
            }
            d = f64::from_bits(d.to_bits() + 1);
        }
    }
    // Near each k·ln 2, where the reduction's k changes.
    for k in 1..=60 {
        let c = k as f64 * std::f64::consts::LN_2;
        for j in -200i64..=200 {
            let d = f64::from_bits((c.to_bits() as i64 + j) as u64);
            if d > 0.0 && d <= EXP_NEG_SMALL_MAX {
                check(d);
            }
        }
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn equals_libm_on_random_bits_in_range() {
    // SplitMix64, so the same inputs natively and in wasm.
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = || {
        s = s.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    };
    let mut checked = 0;
    while checked < 300_000 {
        // Random exponent and mantissa bits, kept if in range.
        let d = f64::from_bits(next() & 0x404f_ffff_ffff_ffff);
        if d > 0.0 && d <= EXP_NEG_SMALL_MAX {
            check(d);
            checked += 1;
        }
    }
}
