#!/usr/bin/env python3
"""Checks a tuned controller on random fields drawn by code that is not the project's.

The tuner trains and validates on fields drawn by the core's own generator
(crates/fuzzynav/src/batch.rs, SplitMix64). A tuner can overfit a generator as
well as a seed, so this script draws its fields with Python's Mersenne Twister
and its own placement rule, writes each field as an ordinary scenario document
and runs it with the release CLI (`fuzzynav run`), once with the tuned
controller (next to `sign` and `saturation`) and once with the default fuzzy
controller. It prints one JSON line per controller: collisions, timeouts and
mean ω total variation.

    python3 scripts/independent-fields.py TUNED.json [--fields 300] [--seed 2026]

TUNED.json is a scenario written by `fuzzynav tune … --out`; only its `fuzzy`
object is used, on the `paper-static` route (start (0, 0), goal (0, 12)).
"""

import argparse
import copy
import json
import math
import os
import random
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLI = os.path.join(ROOT, "target", "release", "fuzzynav")


def cli(*args):
    out = subprocess.run([CLI, *args], check=True, capture_output=True, text=True)
    return out.stdout


def draw_field(rng, base):
    """Obstacles placed by rejection in a corridor around the straight route.

    The ranges are those the README states for the batch (3–12 obstacles,
    radius 0.2–0.8 m, speed below 0.15 m/s), but the draw is this file's own:
    a different generator, a different order of draws, and polar headings.
    """
    start, goal = base["start"], base["goal"]
    robot_r = base["robot"]["radius"]
    obstacles = []
    count = rng.randint(3, 12)
    for _ in range(count):
        for _attempt in range(200):
            radius = rng.uniform(0.2, 0.8)
            x = rng.uniform(-2.5, 2.5)
            y = rng.uniform(1.5, 10.5)
            keep = radius + robot_r + 0.5
            if math.hypot(x - start["x"], y - start["y"]) < keep:
                continue
            if math.hypot(x - goal["x"], y - goal["y"]) < keep:
                continue
            moving = rng.random() < 0.5
            obstacles.append({
                "x": x,
                "y": y,
                "radius": radius,
                "heading": rng.uniform(-math.pi, math.pi) if moving else 0.0,
                "speed": rng.uniform(0.0, 0.15) if moving else 0.0,
            })
            break
    return obstacles


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("tuned", help="scenario JSON written by fuzzynav tune --out")
    ap.add_argument("--fields", type=int, default=300)
    ap.add_argument("--seed", type=int, default=2026)
    a = ap.parse_args()
    if not os.path.exists(CLI):
        sys.exit(f"error: {CLI} is missing: run cargo build --release -p fuzzynav-cli")
    if not 1 <= a.fields <= 100000:
        sys.exit("error: --fields must be 1 to 100000")
    with open(a.tuned) as f:
        tuned_fuzzy = json.load(f)["fuzzy"]
    base = json.loads(cli("show", "paper-static"))
    rng = random.Random(a.seed)
    totals = {}
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.fields):
            obstacles = draw_field(rng, base)
            runs = []
            doc = copy.deepcopy(base)
            doc.update(name=f"independent-{i}", obstacles=obstacles, fuzzy=tuned_fuzzy,
                       controllers=["fuzzy", "sign", "saturation"])
            runs.append((doc, {"fuzzy": "fuzzy (tuned)"}))
            default = copy.deepcopy(base)
            default.update(name=f"independent-{i}-default", obstacles=obstacles, controllers=["fuzzy"])
            runs.append((default, {"fuzzy": "fuzzy (default)"}))
            for d, names in runs:
                path = os.path.join(tmp, "field.json")
                with open(path, "w") as f:
                    json.dump(d, f)
                for r in json.loads(cli("run", path))["robots"]:
                    name = names.get(r["controller"], r["controller"])
                    t = totals.setdefault(name, {"fields": 0, "collided": 0, "timed_out": 0, "tv": 0.0})
                    t["fields"] += 1
                    t["collided"] += int(r["collided"])
                    t["timed_out"] += int(not r["reached"])
                    t["tv"] += r["omega_total_variation"]
    for name, t in totals.items():
        print(json.dumps({
            "controller": name,
            "fields": t["fields"],
            "collided": t["collided"],
            "timed_out": t["timed_out"],
            "mean_omega_total_variation": round(t["tv"] / t["fields"], 3),
            "generator": f"python random.Random({a.seed})",
        }))


if __name__ == "__main__":
    main()
