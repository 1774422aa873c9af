#!/usr/bin/env bash
# Every performance figure of fuzzynav in one command:
#
#   bash scripts/bench.sh
#
# 1. native, criterion (crates/fuzzynav-bench/benches/native.rs): fuzzy
#    evaluation, planning with 5/50/500 obstacles, one world step, a full
#    paper-static run;
# 2. native, hand-timed (benches/batch.rs): 1,000 batch episodes on every core
#    with rayon, and the speed-up over one thread; and `tune_default_s`, the
#    wall time of the release binary's `fuzzynav tune paper-static --seed 11`
#    with every default (episodes, budget, fields, selection) on every core;
# 3. the same workloads compiled to wasm32 and timed inside wasm in headless
#    Chromium (crates/fuzzynav-bench/src/wasm.rs), and their wasm/native ratios;
# 4. the page's size: `trunk build --release` into target/bench/dist, every
#    file gzipped at level 9;
# 5. the page in headless Chromium at 1280x800 with 100 obstacles and all
#    controllers: first frame, and script time per animation frame; and
#    seek_ms_p95, playground.seek(t) anywhere in a 300 s run of that scene
#    (driver.mjs --only seek measures that figure alone); and the same page
#    playing 1,000 moving obstacles: fps_1000 (median animation frames per
#    second) and frame_ms_median_1000 / frame_ms_p95_1000 (script time per
#    frame); driver.mjs --only frames measures the frame figures alone.
#
# Prints one `name: value unit` line per figure on stdout (progress goes to
# stderr) and writes them to target/bench/report.json as
# {"name": {"value": v, "unit": "u"}}; a figure that could not be measured is
# printed as `name: missing (why)` and has value null. Context (thread count,
# scene details, per-file sizes, load average) goes to target/bench/context.json
# and the tools' logs to target/bench/*.log. Figures only: no step compares
# them with a target (docs/performance.md does that, by hand).
#
#   bash scripts/bench.sh ratios
#
# runs only the wasm figures and the wasm ÷ native ratios (paired rounds,
# ~40 s once built) into target/bench/ratios.json, e.g. to check that two
# back-to-back runs agree.
#
#   bash scripts/bench.sh per-episode
#
# runs only ratio_batch_per_episode (below) into target/bench/native_per_episode.json.
#
# ratio_batch_per_episode: the CPU time of the release binary's `fuzzynav
# batch --seed 1 --episodes 2000 --per-episode FILE.csv` divided by the same
# batch without --per-episode (spec §13's cost; target <= 1.15). The two are
# run alternately, PER_EPISODE_ROUNDS times each, and the medians divided, so
# a change in the machine's load hits both alike.
#
# On a shared machine the figures move with the load (context.json records
# the load average). BENCH_NICE=-10 runs the measuring steps at that priority
# (negative values need root), which steadies them somewhat.
set -uo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

OUT=target/bench
MODE=${1:-all}
case "$MODE" in
  all | ratios | per-episode) ;;
  *) echo "usage: bash scripts/bench.sh [ratios | per-episode]" >&2; exit 2 ;;
esac
BENCH_CRATE=crates/fuzzynav-bench
started=$(date +%s)
say() { printf '\033[1m[bench]\033[0m %s\n' "$*" >&2; }
# Runs a step with its output in a log; on failure says so and shows the tail.
logged() {
  local log=$1
  shift
  if "$@" >"$log" 2>&1; then
    return 0
  fi
  say "failed: $* (last lines of $log follow; its figures will be missing)"
  tail -n 15 "$log" >&2
  return 1
}

# Runs a measuring command at BENCH_NICE's priority, if given.
measure() {
  if [ -n "${BENCH_NICE:-}" ]; then
    nice -n "$BENCH_NICE" "$@"
  else
    "$@"
  fi
}

mkdir -p "$OUT"

# The native half of the paired ratio rounds (crates/fuzzynav-bench/src/bin/rounds.rs).
build_wasm_bench() {
  say "native: the round server for the paired wasm ÷ native ratios"
  logged "$OUT/rounds-build.log" cargo build --release -p fuzzynav-bench --bin rounds
  say "wasm: build and bind the benchmark module"
  rm -rf "$OUT/pkg"
  logged "$OUT/wasm-build.log" cargo build --release --target wasm32-unknown-unknown -p fuzzynav-bench --lib &&
    logged "$OUT/wasm-bindgen.log" wasm-bindgen --target web --out-dir "$OUT/pkg" \
      target/wasm32-unknown-unknown/release/fuzzynav_bench.wasm
}

ensure_driver() {
  # The driver launches Chromium through the e2e helpers (tests/e2e/helpers.mjs),
  # so it uses the tests' playwright-core; no browser download, Debian's
  # /usr/bin/chromium.
  if [ ! -d tests/node_modules/playwright-core ]; then
    say "installing the e2e tests' npm packages (playwright-core)"
    (cd tests && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error) >&2 ||
      say "npm ci failed: wasm and page figures will be missing"
  fi
}

# Times the release binary's batch with and without --per-episode, in
# alternation, and writes $OUT/native_per_episode.json. The figure divides
# CPU times (user + system, from bash's `time`): on a shared machine the wall
# time of a 5 s batch moves by ±30 % with the others' load, its CPU time
# much less, and the cost asked about is the work --per-episode adds. The
# wall-time ratio is kept in the context.
PER_EPISODE_ROUNDS=7
PER_EPISODE_ARGS=(batch --seed 1 --episodes 2000)
per_episode_ratio() {
  local exe=target/release/fuzzynav csv="$OUT/per_episode.csv" times="$OUT/per_episode_times.txt"
  : >"$times"
  local TIMEFORMAT='%R %U %S'
  for round in $(seq 1 "$PER_EPISODE_ROUNDS"); do
    for mode in without with; do
      local extra=()
      [ "$mode" = with ] && extra=(--per-episode "$csv")
      printf '%s ' "$mode" >>"$times"
      { time measure "$exe" "${PER_EPISODE_ARGS[@]}" "${extra[@]}" >"$OUT/per_episode_$mode.json" 2>/dev/null; } 2>>"$times" ||
        return 1
    done
  done
  cmp -s "$OUT/per_episode_without.json" "$OUT/per_episode_with.json" ||
    { say "the summary differs with --per-episode"; return 1; }
  awk -v l="$(cut -d' ' -f1-3 /proc/loadavg)" -v n="$(nproc)" -v cmd="fuzzynav ${PER_EPISODE_ARGS[*]}" \
    -v rows="$(($(wc -l <"$csv") - 1))" -v bytes="$(wc -c <"$csv")" '
    function median(a, k,   i, j, t) {
      for (i = 1; i <= k; i++) for (j = i + 1; j <= k; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
      return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2
    }
    { if ($1 == "with") { ww[++nw] = $2; cw[nw] = $3 + $4 } else { wo[++no] = $2; co[no] = $3 + $4 } }
    END {
      mcw = median(cw, nw); mco = median(co, no); mww = median(ww, nw); mwo = median(wo, no)
      printf "{\"figures\": {\"ratio_batch_per_episode\": {\"value\": %.4f, \"unit\": \"x\"}}, ", mcw / mco
      printf "\"context\": {\"command\": \"%s [--per-episode FILE.csv]\", \"rounds\": %d, ", cmd, nw
      printf "\"median_cpu_s_with\": %.3f, \"median_cpu_s_without\": %.3f, ", mcw, mco
      printf "\"median_wall_s_with\": %.3f, \"median_wall_s_without\": %.3f, \"wall_ratio\": %.4f, ", mww, mwo, mww / mwo
      printf "\"csv_rows\": %d, \"csv_bytes\": %d, \"threads\": %d, \"loadavg_after\": \"%s\"}}\n", rows, bytes, n, l
    }' "$times" >"$OUT/native_per_episode.json"
}

if [ "$MODE" = per-episode ]; then
  rm -f "$OUT/native_per_episode.json"
  say "native: ratio_batch_per_episode (fuzzynav ${PER_EPISODE_ARGS[*]} with and without --per-episode)"
  logged "$OUT/tune-build.log" cargo build --release -p fuzzynav-cli || exit 1
  per_episode_ratio || exit 1
  cat "$OUT/native_per_episode.json"
  exit 0
fi

if [ "$MODE" = ratios ]; then
  rm -f "$OUT/ratios.json" "$OUT/ratios-context.json"
  build_wasm_bench
  ensure_driver
  say "wasm figures and paired wasm ÷ native rounds in headless Chromium"
  measure node "$BENCH_CRATE/web/driver.mjs" --root . --only ratios --pkg "$OUT/pkg" --out "$OUT/ratios.json"
  status=$?
  say "wrote $OUT/ratios.json and $OUT/ratios-context.json in $(($(date +%s) - started)) s"
  exit $status
fi

# Stale results must not pass for this run's.
rm -rf "$OUT/report.json" "$OUT/context.json" "$OUT/native_batch.json" "$OUT/native_tune.json" "$OUT/native_per_episode.json" "$OUT/pkg" "$OUT/dist"
for id in fuzzy_eval plan_5 plan_50 plan_500 world_step paper_static_run; do
  rm -rf "target/criterion/$id/new"
done

say "native: criterion (6 figures, ~1 min once built)"
logged "$OUT/criterion.log" measure cargo bench -p fuzzynav-bench --bench native -- \
  --warm-up-time 1 --measurement-time 3

say "native: batch throughput, all cores and one thread"
FUZZYNAV_BENCH_OUT="$PWD/$OUT/native_batch.json" \
  logged "$OUT/batch.log" measure cargo bench -p fuzzynav-bench --bench batch

say "native: tune_default_s (fuzzynav tune paper-static --seed 11)"
if logged "$OUT/tune-build.log" cargo build --release -p fuzzynav-cli; then
  t0=$(date +%s.%N)
  if logged "$OUT/tune.log" measure target/release/fuzzynav tune paper-static \
    --seed 11 --out "$OUT/tune_out.json"; then
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" -v l="$(cut -d' ' -f1-3 /proc/loadavg)" -v n="$(nproc)" 'BEGIN {
      printf "{\"figures\": {\"tune_default_s\": {\"value\": %.3f, \"unit\": \"s\"}}, ", b - a
      printf "\"context\": {\"command\": \"fuzzynav tune paper-static --seed 11\", \"threads\": %d, \"loadavg_after\": \"%s\"}}\n", n, l
    }' >"$OUT/native_tune.json"
  fi
  say "native: ratio_batch_per_episode (fuzzynav ${PER_EPISODE_ARGS[*]} with and without --per-episode)"
  per_episode_ratio || say "ratio_batch_per_episode failed: it will be missing"
fi

build_wasm_bench

say "page: trunk build --release into $OUT/dist"
if command -v trunk >/dev/null; then
  logged "$OUT/trunk.log" trunk build --release --dist "$OUT/dist" || rm -rf "$OUT/dist"
else
  say "trunk is not installed (scripts/setup.sh installs it): size and page figures will be missing"
fi

ensure_driver

say "wasm and page figures in headless Chromium, then the report"
measure node "$BENCH_CRATE/web/driver.mjs" --root . --pkg "$OUT/pkg" --dist "$OUT/dist" --out "$OUT/report.json"
status=$?
say "wrote $OUT/report.json and $OUT/context.json in $(($(date +%s) - started)) s"
exit $status
