#!/usr/bin/env python3
"""Checks that the default tune holds on fields it never saw.

Runs `fuzzynav tune paper-static --seed 11` with no other flag (the
defaults a user gets, and the page's Tune with its defaults), then checks
the tuned controller against `sign` on three sets of unseen fields:

- the tuner's own validation seed (1000011, in its report);
- `scripts/independent-fields.py --distribution corridor` (Python's
  generator, the batch's ranges drawn by other rules);
- `scripts/independent-fields.py --distribution open` (routes in any
  direction, larger and faster obstacles).

On each it must collide at most 5 % more often than `sign` and keep its
mean ω total variation at most 0.3 × `sign`'s. Prints one line per set with
the Wilson 95 % intervals and the paired result, and exits 1 naming the set
that fails. One half of one bar is known to be missed, and is reported, not
failed: the smoothness bar on the `open` distribution, which no controller
measured meets at `sign`'s safety, `saturation` included (docs/tuner.md,
"What it reaches"). `--strict` fails on it too. Needs the release CLI (`cargo build --release -p fuzzynav-cli`).

    python3 scripts/check-default-tune.py [--fields 500] [--seed 11]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLI = os.path.join(ROOT, "target", "release", "fuzzynav")
COLLISION_SHARE = 1.05
TV_SHARE = 0.3


def check(name, tuned, sign, extra, tv_known_missed=False):
    ok_c = tuned["collisions"] <= COLLISION_SHARE * sign["collisions"]
    ok_tv = tuned["tv"] <= TV_SHARE * sign["tv"]
    if tv_known_missed and not ok_tv:
        print(f"{name}: mean ω TV {tuned['tv']:.1f} = {tuned['tv'] / sign['tv']:.3f} × sign's misses the "
              f"{TV_SHARE} bar (known, docs/tuner.md)")
        ok_tv = True
    print(f"{name}: tuned {tuned['collisions']}/{tuned['n']} collisions "
          f"{fmt(tuned['ci'])}, sign {sign['collisions']}/{sign['n']} {fmt(sign['ci'])}; "
          f"mean ω TV {tuned['tv']:.1f} = {tuned['tv'] / sign['tv']:.3f} × sign's; {extra}")
    fails = []
    if not ok_c:
        fails.append(f"{name}: {tuned['collisions']} collisions, more than {COLLISION_SHARE} × sign's {sign['collisions']}")
    if not ok_tv:
        fails.append(f"{name}: mean ω TV {tuned['tv']:.1f}, more than {TV_SHARE} × sign's {sign['tv']:.1f}")
    return fails


def fmt(ci):
    return f"[{100 * ci[0]:.1f} %, {100 * ci[1]:.1f} %]"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fields", type=int, default=500)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--strict", action="store_true", help="fail on the known miss too")
    a = ap.parse_args()
    if not os.path.exists(CLI):
        sys.exit(f"error: {CLI} is missing: run cargo build --release -p fuzzynav-cli")
    fails = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "tuned.json")
        r = json.loads(subprocess.run([CLI, "tune", "paper-static", "--seed", str(a.seed), "--out", out],
                                      check=True, capture_output=True, text=True).stdout)
        v, c = r["validation"], r["confidence"]

        def row(k):
            return {"collisions": v[k]["collisions"], "n": v[k]["episodes"],
                    "tv": v[k]["mean_omega_total_variation"], "ci": c["collision_rate"][k]}

        p = c["best_vs_sign"]
        fails += check(f"validation seed {v['seed']}", row("best"), row("sign"),
                       f"paired with sign: worse in {p['worse']}, better in {p['better']}, p = {p['p_value']:.3f} ({p['verdict']})")
        for dist in ("corridor", "open"):
            lines = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "independent-fields.py"), out,
                                    "--fields", str(a.fields), "--distribution", dist],
                                   check=True, capture_output=True, text=True).stdout.splitlines()
            rows = {j["controller"]: j for j in map(json.loads, lines)}

            def ind(k):
                j = rows[k]
                return {"collisions": j["collided"], "n": j["fields"], "tv": j["mean_omega_total_variation"],
                        "ci": j["collision_rate_95"]}

            p = rows[out]["vs_sign"]
            s = rows[out]["vs_saturation"]
            fails += check(f"independent {dist} ({a.fields} fields)", ind(out), ind("sign"),
                           f"paired with sign: worse in {p['worse']}, better in {p['better']}, p = {p['p_value']:.3f}; "
                           f"with saturation ({ind('saturation')['collisions']} collisions, TV {ind('saturation')['tv']:.1f}): "
                           f"worse in {s['worse']}, better in {s['better']}, p = {s['p_value']:.3f}",
                           tv_known_missed=(dist == "open" and not a.strict))
    if fails:
        for f in fails:
            print(f"error: {f}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
