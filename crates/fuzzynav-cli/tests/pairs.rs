//! The batch summary's `pairs` (spec §13), checked against the per-episode
//! CSV and against the McNemar p computed independently: by exact integer
//! sums here, and by a table of values that Python's `fractions` and
//! `math.comb` gave (run once, below).

use serde_json::Value;

mod common;
use common::{ok, temp_dir};

/// Exact two-sided McNemar p by direct summation in integers:
/// `min(1, 2 · Σ_{k ≤ min(a, b)} C(n, k) / 2^n)`, n = a + b ≤ 126, with the
/// only rounding the final division.
fn mcnemar_direct(a: u64, b: u64) -> f64 {
    let n = a + b;
    assert!(n <= 126, "u128 holds 2^n for n <= 127");
    if n == 0 {
        return 1.0;
    }
    let mut c: u128 = 1; // C(n, 0)
    let mut sum: u128 = 0;
    for k in 0..=a.min(b) {
        if k > 0 {
            c = c * (n - k + 1) as u128 / k as u128;
        }
        sum += c;
    }
    let p = 2.0 * (sum as f64) / (1u128 << n) as f64;
    p.min(1.0)
}

/// `python3 -c 'from fractions import Fraction; from math import comb; …'`:
/// `min(1, 2·Σ_{k≤m} comb(n,k) / 2**n)` as exact fractions, then `float`.
const KNOWN: [(u64, u64, f64); 9] = [
    (0, 0, 1.0),
    (5, 0, 0.0625),
    (12, 1, 0.00341796875),
    (1, 12, 0.00341796875),
    (3, 3, 1.0),
    (10, 20, 0.09873714670538902),
    (7, 30, 0.00019107642583549023),
    (50, 70, 0.08240747932752655),
    (200, 260, 0.005883922473103979),
];

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn the_direct_sum_and_the_core_agree_with_the_table() {
    for (a, b, p) in KNOWN {
        if a + b <= 126 {
            assert!(close(mcnemar_direct(a, b), p, 1e-15), "direct ({a}, {b})");
        }
        let core = fuzzynav::stats::mcnemar_exact_p(a, b);
        assert!(close(core, p, 1e-12), "core ({a}, {b}): {core} vs {p}");
    }
}

/// Per episode: collided and ω TV of each controller, from the CSV.
fn per_episode(text: &str, controllers: usize) -> Vec<Vec<(bool, f64)>> {
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    rows.chunks(controllers)
        .map(|ep| {
            ep.iter()
                .map(|r| (r[5] == "1", r[10].parse().unwrap()))
                .collect()
        })
        .collect()
}

#[test]
fn pairs_match_the_per_episode_rows_and_the_direct_mcnemar_p() {
    let dir = temp_dir("pairs");
    let csv = dir.join("e.csv");
    let v: Value = serde_json::from_str(&ok(&[
        "batch",
        "--seed",
        "2",
        "--episodes",
        "60",
        "--per-episode",
        csv.to_str().unwrap(),
    ]))
    .unwrap();
    let names = ["fuzzy", "sign", "saturation"];
    let episodes = per_episode(&std::fs::read_to_string(&csv).unwrap(), 3);
    assert_eq!(episodes.len(), 60);
    let pairs = v["summary"]["pairs"].as_array().unwrap();
    let order: Vec<(usize, usize)> = vec![(0, 1), (0, 2), (1, 2)];
    assert_eq!(pairs.len(), order.len());
    let mut discordant = 0;
    for (p, &(a, b)) in pairs.iter().zip(&order) {
        assert_eq!(p["a"], names[a]);
        assert_eq!(p["b"], names[b]);
        let only_a = episodes.iter().filter(|e| e[a].0 && !e[b].0).count() as u64;
        let only_b = episodes.iter().filter(|e| e[b].0 && !e[a].0).count() as u64;
        assert_eq!(p["collided_only_a"], only_a);
        assert_eq!(p["collided_only_b"], only_b);
        discordant += only_a + only_b;
        let got = p["mcnemar_p"].as_f64().unwrap();
        let want = mcnemar_direct(only_a, only_b);
        assert!(close(got, want, 1e-12), "{p}: p {got} vs {want}");
        // The mean difference and its interval, from the rows (two-pass).
        let d: Vec<f64> = episodes.iter().map(|e| e[a].1 - e[b].1).collect();
        let n = d.len() as f64;
        let mean = d.iter().sum::<f64>() / n;
        let s = (d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        let half = 1.96 * s / n.sqrt();
        assert!(
            close(p["tv_diff_mean"].as_f64().unwrap(), mean, 1e-12),
            "{p}"
        );
        let ci = p["tv_diff_ci95"].as_array().unwrap();
        assert!(close(ci[0].as_f64().unwrap(), mean - half, 1e-9), "{p}");
        assert!(close(ci[1].as_f64().unwrap(), mean + half, 1e-9), "{p}");
    }
    assert!(
        discordant > 0,
        "the seed gives some discordant episodes to test"
    );
}

#[test]
fn one_episode_has_no_interval_and_one_controller_no_pairs() {
    let v: Value = serde_json::from_str(&ok(&["batch", "--seed", "1", "--episodes", "1"])).unwrap();
    for p in v["summary"]["pairs"].as_array().unwrap() {
        assert!(p["tv_diff_ci95"].is_null(), "{p}");
        assert!(p["tv_diff_mean"].is_number());
    }
    let dir = temp_dir("single");
    let cfg = dir.join("cfg.json");
    std::fs::write(&cfg, r#"{"controllers": ["sign"]}"#).unwrap();
    let v: Value = serde_json::from_str(&ok(&[
        "batch",
        "--episodes",
        "2",
        "--config",
        cfg.to_str().unwrap(),
    ]))
    .unwrap();
    assert_eq!(v["summary"]["pairs"], serde_json::json!([]));
}
