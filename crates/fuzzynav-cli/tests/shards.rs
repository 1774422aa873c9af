//! `batch --shard K/N` and `fuzzynav merge` (spec §13): the merge prints the
//! unsharded batch's bytes whatever the shards' order, and refuses a missing,
//! duplicated, mismatched or unfinished shard naming the file.

use serde_json::Value;
use std::path::{Path, PathBuf};

mod common;
use common::{fuzzynav, input_error, ok, temp_dir};

/// Runs `batch ARGS --shard k/n` for every k into DIR/shard-k.json.
fn shards(dir: &Path, args: &[&str], n: u64) -> Vec<PathBuf> {
    (1..=n)
        .map(|k| {
            let mut a = args.to_vec();
            let id = format!("{k}/{n}");
            a.extend(["--shard", &id]);
            let path = dir.join(format!("shard-{k}.json"));
            std::fs::write(&path, ok(&a)).unwrap();
            path
        })
        .collect()
}

fn merge(files: &[&PathBuf], extra: &[&str]) -> String {
    let mut a: Vec<&str> = vec!["merge"];
    a.extend(files.iter().map(|p| p.to_str().unwrap()));
    a.extend(extra);
    ok(&a)
}

#[test]
fn merge_prints_the_unsharded_bytes_in_any_order() {
    let dir = temp_dir("bytes");
    let args = [
        "batch",
        "--seed",
        "4",
        "--episodes",
        "23",
        "--scenario",
        "paper-dynamic",
    ];
    let full_csv = dir.join("full.csv");
    let mut with_csv = args.to_vec();
    with_csv.extend(["--per-episode", full_csv.to_str().unwrap()]);
    let unsharded = ok(&with_csv);
    let files = shards(&dir, &args, 4);
    // Each shard holds its own episodes only.
    let s2: Value = serde_json::from_str(&std::fs::read_to_string(&files[1]).unwrap()).unwrap();
    let idx: Vec<u64> = s2["results"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e[0].as_u64().unwrap())
        .collect();
    assert_eq!(idx, [1, 5, 9, 13, 17, 21]);
    let merged_csv = dir.join("merged.csv");
    let csv_flag = ["--per-episode", merged_csv.to_str().unwrap()];
    for order in [[0, 1, 2, 3], [2, 0, 3, 1], [3, 2, 1, 0]] {
        let picked: Vec<&PathBuf> = order.iter().map(|&i| &files[i]).collect();
        assert_eq!(merge(&picked, &csv_flag), unsharded, "order {order:?}");
        assert_eq!(
            std::fs::read(&merged_csv).unwrap(),
            std::fs::read(&full_csv).unwrap()
        );
    }
    // More shards than episodes: some shards are empty, and still merge.
    let few = ["batch", "--seed", "4", "--episodes", "3"];
    let files = shards(&temp_dir("few"), &few, 5);
    let all: Vec<&PathBuf> = files.iter().collect();
    assert_eq!(merge(&all, &[]), ok(&few));
}

#[test]
fn shards_of_the_users_fields_merge_too() {
    let dir = temp_dir("fields");
    let file = dir.join("f.jsonl");
    let lines: String = (0..5)
        .map(|i| {
            format!(
                "{{\"obstacles\": [{{\"x\": {}, \"y\": 6, \"radius\": 0.5, \"heading\": 0, \"speed\": 0}}]}}\n",
                0.2 * i as f64 - 0.4
            )
        })
        .collect();
    std::fs::write(&file, lines).unwrap();
    let args = ["batch", "--fields", file.to_str().unwrap()];
    let files = shards(&dir, &args, 2);
    assert_eq!(merge(&[&files[1], &files[0]], &[]), ok(&args));
}

#[test]
fn missing_duplicated_mismatched_and_unfinished_shards_are_refused() {
    let dir = temp_dir("refuse");
    let args = ["batch", "--seed", "9", "--episodes", "8"];
    let files = shards(&dir, &args, 3);
    let name = |p: &PathBuf| p.to_str().unwrap().to_string();
    let refuse = |picked: &[&PathBuf]| {
        let mut a: Vec<String> = vec!["merge".into()];
        a.extend(picked.iter().map(|p| name(p)));
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        input_error(&a)
    };

    let e = refuse(&[&files[0], &files[2]]);
    assert!(
        e.starts_with("error: missing shard 2/3 of the batch of"),
        "{e}"
    );
    let e = refuse(&[&files[0], &files[1], &files[1], &files[2]]);
    assert_eq!(
        e,
        format!(
            "error: {}: shard 2/3 again (also {})",
            name(&files[1]),
            name(&files[1])
        )
    );

    // Another seed, another episode count, another scenario, another split.
    let other = |extra: &[&str], file: &str| {
        let mut a = extra.to_vec();
        a.extend(["--shard", "2/3"]);
        let p = dir.join(file);
        std::fs::write(&p, ok(&a)).unwrap();
        p
    };
    for (extra, file, what) in [
        (
            vec!["batch", "--seed", "10", "--episodes", "8"],
            "seed.json",
            "another seed",
        ),
        (
            vec!["batch", "--seed", "9", "--episodes", "9"],
            "count.json",
            "another episode count",
        ),
        (
            vec![
                "batch",
                "--seed",
                "9",
                "--episodes",
                "8",
                "--scenario",
                "crossing",
            ],
            "scenario.json",
            "another scenario",
        ),
    ] {
        let p = other(&extra, file);
        let e = refuse(&[&files[0], &p, &files[2]]);
        assert_eq!(
            e,
            format!(
                "error: {}: {what} than {} (shards of one batch only)",
                name(&p),
                name(&files[0])
            )
        );
    }
    let mut a = args.to_vec();
    a.extend(["--shard", "2/4"]);
    let four = dir.join("four.json");
    std::fs::write(&four, ok(&a)).unwrap();
    let e = refuse(&[&files[0], &four]);
    assert!(e.contains("another shard count"), "{e}");

    // Not a shard; a stopped shard; a shard with an episode taken out.
    let e = input_error(&["merge", "Cargo.toml"]);
    assert!(
        e.starts_with("error: Cargo.toml: cannot read") || e.contains("is not a shard file"),
        "{e}"
    );
    let summary = dir.join("summary.json");
    std::fs::write(&summary, ok(&args)).unwrap();
    let e = refuse(&[&summary]);
    assert!(
        e.starts_with(&format!("error: {}: is not a shard file", name(&summary))),
        "{e}"
    );
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&files[1]).unwrap()).unwrap();
    v["stopped"] = Value::Bool(true);
    let stopped = dir.join("stopped.json");
    std::fs::write(&stopped, v.to_string()).unwrap();
    let e = refuse(&[&files[0], &stopped, &files[2]]);
    assert!(e.contains("was stopped before it finished"), "{e}");
    v["stopped"] = Value::Bool(false);
    v["results"].as_array_mut().unwrap().pop();
    let short = dir.join("short.json");
    std::fs::write(&short, v.to_string()).unwrap();
    let e = refuse(&[&files[0], &short, &files[2]]);
    assert_eq!(
        e,
        format!(
            "error: {}: shard 2/3 lacks episode 7 and any after it",
            name(&short)
        )
    );
    assert_eq!(
        fuzzynav(&["merge"]).status.code(),
        Some(2),
        "no shard is a usage error"
    );
}

#[test]
fn a_bad_shard_flag_is_one_line_naming_it() {
    for bad in ["0/4", "5/4", "a/b", "3", "1/0", "-1/2", "2/2000000"] {
        let e = input_error(&["batch", "--episodes", "4", "--shard", bad]);
        assert_eq!(
            e,
            format!(
                "error: --shard must be K/N with whole numbers 1 <= K <= N <= 1000000, got {bad}"
            )
        );
    }
}
