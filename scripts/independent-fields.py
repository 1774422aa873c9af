#!/usr/bin/env python3
"""Checks tuned controllers on random fields drawn by code that is not the project's.

The tuner trains and validates on fields drawn by the core's own generator
(crates/fuzzynav/src/batch.rs, SplitMix64). A tuner can overfit a generator as
well as a seed, so this script draws its fields with Python's Mersenne Twister
and its own placement rules, writes each field as an ordinary scenario document
and runs it with the release CLI (`fuzzynav run`): once with `sign`,
`saturation` and the scenario's default fuzzy controller, and once per tuned
controller given. It prints one JSON line per controller: collisions with a
Wilson 95 % interval, timeouts, mean ω total variation with a 95 % interval,
and, for every fuzzy controller, its collisions against `sign`'s and
`saturation`'s field by field (discordant pairs and the exact McNemar p).

    python3 scripts/independent-fields.py TUNED.json [MORE.json …]
        [--fields 500] [--seed 2026] [--distribution corridor|open]

TUNED.json is a scenario written by `fuzzynav tune … --out`; only its `fuzzy`
object is used, on `paper-static`'s robot, planner and time limit; or, when it
has general controllers (spec §16: controller objects with `fll`), those,
each named `TUNED.json:NAME`.

Two distributions, neither of them the tuner's training generators:
- `corridor` (the default): the straight `paper-static` route, start (0, 0),
  goal (0, 12); 3–12 obstacles of radius 0.2–0.8 m placed by rejection in a
  corridor ±2.5 m about it, half of them moving at up to 0.15 m/s with polar
  headings. The batch's ranges, drawn differently.
- `open`: a route of 9–14 m in a direction drawn uniformly (not straight up);
  3–10 obstacles of radius 0.4–1.3 m placed along it (uniform share of the
  route, ±3 m across, normally distributed), four in five moving at
  0.05–0.25 m/s (some faster than the robot's 0.2 m/s), headed mostly across
  the route.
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


def clear_of(x, y, radius, points, robot_r, free=0.5):
    return all(math.hypot(x - px, y - py) >= radius + robot_r + free for px, py in points)


def draw_corridor(rng, base):
    """Obstacles placed by rejection in a corridor around the straight route.

    The ranges are those the README states for the batch (3–12 obstacles,
    radius 0.2–0.8 m, speed below 0.15 m/s), but the draw is this file's own:
    a different generator, a different order of draws, and polar headings.
    """
    start, goal = base["start"], base["goal"]
    ends = [(start["x"], start["y"]), (goal["x"], goal["y"])]
    robot_r = base["robot"]["radius"]
    obstacles = []
    for _ in range(rng.randint(3, 12)):
        for _attempt in range(200):
            radius = rng.uniform(0.2, 0.8)
            x = rng.uniform(-2.5, 2.5)
            y = rng.uniform(1.5, 10.5)
            if not clear_of(x, y, radius, ends, robot_r):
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
    return start, goal, obstacles


def draw_open(rng, base):
    """A route in any direction, with larger and faster obstacles about it."""
    robot_r = base["robot"]["radius"]
    angle = rng.uniform(-math.pi, math.pi)
    length = rng.uniform(9.0, 14.0)
    sx, sy = rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0)
    ux, uy = math.cos(angle), math.sin(angle)
    gx, gy = sx + length * ux, sy + length * uy
    ends = [(sx, sy), (gx, gy)]
    obstacles = []
    for _ in range(rng.randint(3, 10)):
        for _attempt in range(200):
            radius = rng.uniform(0.4, 1.3)
            along = rng.uniform(0.15, 0.85) * length
            across = max(-3.0, min(3.0, rng.gauss(0.0, 1.5)))
            x = sx + along * ux - across * uy
            y = sy + along * uy + across * ux
            if not clear_of(x, y, radius, ends, robot_r):
                continue
            moving = rng.random() < 0.8
            # Mostly across the route: the route's normal, ±45°, either way.
            side = 1.0 if rng.random() < 0.5 else -1.0
            heading = angle + side * math.pi / 2 + rng.uniform(-math.pi / 4, math.pi / 4)
            heading = math.atan2(math.sin(heading), math.cos(heading))
            obstacles.append({
                "x": x,
                "y": y,
                "radius": radius,
                "heading": heading if moving else 0.0,
                "speed": rng.uniform(0.05, 0.25) if moving else 0.0,
            })
            break
    heading = angle
    return ({"x": sx, "y": sy, "heading": heading}, {"x": gx, "y": gy}, obstacles)


DRAW = {"corridor": draw_corridor, "open": draw_open}


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def mcnemar(b, c):
    """Exact two-sided McNemar p-value: binomial(b + c, ½) tail, doubled."""
    n = b + c
    if n == 0:
        return 1.0
    k = min(b, c)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n
    return min(1.0, 2 * tail)


def mean_interval(xs, z=1.959963984540054):
    n = len(xs)
    m = sum(xs) / n
    if n < 2:
        return (m, m, m)
    var = sum((x - m) ** 2 for x in xs) / (n - 1)
    h = z * math.sqrt(var / n)
    return (m, m - h, m + h)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("tuned", nargs="+", help="scenario JSON written by fuzzynav tune --out")
    ap.add_argument("--fields", type=int, default=500)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--distribution", choices=sorted(DRAW), default="corridor")
    a = ap.parse_args()
    if not os.path.exists(CLI):
        sys.exit(f"error: {CLI} is missing: run cargo build --release -p fuzzynav-cli")
    if not 1 <= a.fields <= 100000:
        sys.exit("error: --fields must be 1 to 100000")
    tuned = []
    for path in a.tuned:
        with open(path) as f:
            doc = json.load(f)
        # A general controller (spec §16: a controller object with `fll`)
        # runs as itself; otherwise the document's `fuzzy` is the tuned one.
        general = [c for c in doc.get("controllers", []) if isinstance(c, dict) and c.get("fll")]
        tuned.append((path, doc["fuzzy"], general))
    base = json.loads(cli("show", "paper-static"))
    rng = random.Random(a.seed)
    # Per controller name: a list of (collided, reached, tv) per field.
    runs = {}
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.fields):
            start, goal, obstacles = DRAW[a.distribution](rng, base)
            field = copy.deepcopy(base)
            field.update(name=f"independent-{a.distribution}-{i}", obstacles=obstacles,
                         start={**base["start"], **start}, goal={**base["goal"], **goal})
            docs = []
            ref = copy.deepcopy(field)
            ref.update(controllers=["sign", "saturation", "fuzzy"])
            docs.append((ref, {"fuzzy": "fuzzy (default)"}))
            for path, fuzzy, general in tuned:
                d = copy.deepcopy(field)
                if general:
                    d.update(version=3, controllers=general)
                    docs.append((d, {c["name"]: f"{path}:{c['name']}" for c in general}))
                else:
                    d.update(fuzzy=fuzzy, controllers=["fuzzy"])
                    docs.append((d, {"fuzzy": path}))
            for d, names in docs:
                p = os.path.join(tmp, "field.json")
                with open(p, "w") as f:
                    json.dump(d, f)
                for r in json.loads(cli("run", p))["robots"]:
                    name = names.get(r["controller"], r["controller"])
                    runs.setdefault(name, []).append(
                        (bool(r["collided"]), bool(r["reached"]), r["omega_total_variation"]))
    sign = [c for c, _, _ in runs["sign"]]
    sat = [c for c, _, _ in runs["saturation"]]
    for name, rows in runs.items():
        n = len(rows)
        k = sum(c for c, _, _ in rows)
        lo, hi = wilson(k, n)
        m, mlo, mhi = mean_interval([tv for _, _, tv in rows])
        out = {
            "controller": name,
            "distribution": a.distribution,
            "generator": f"python random.Random({a.seed})",
            "fields": n,
            "collided": k,
            "collision_rate_95": [round(lo, 4), round(hi, 4)],
            "timed_out": sum(not r for _, r, _ in rows),
            "mean_omega_total_variation": round(m, 3),
            "mean_omega_total_variation_95": [round(mlo, 3), round(mhi, 3)],
        }
        if name not in ("sign", "saturation"):
            mine = [c for c, _, _ in rows]
            for ref_name, ref in (("sign", sign), ("saturation", sat)):
                worse = sum(x and not y for x, y in zip(mine, ref))
                better = sum(y and not x for x, y in zip(mine, ref))
                out[f"vs_{ref_name}"] = {"worse": worse, "better": better,
                                         "p_value": round(mcnemar(worse, better), 4)}
            out["tv_share_of_sign"] = round(m / mean_interval([tv for _, _, tv in runs["sign"]])[0], 3)
        print(json.dumps(out))


if __name__ == "__main__":
    main()
