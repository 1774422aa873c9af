#!/usr/bin/env python3
"""Compares `fuzzynav eval` (crates/fuzzynav-engine) with pyfuzzylite 8 on
controllers written for this project (crates/fuzzynav-engine/tests/fixtures/).

Every fixture is evaluated by both engines at the same points, in the same
order (so lock-previous sees the same history): a grid over each input's
range and 10 % beyond it on either side (lock-range clips there), plus a
row of NaN inputs. A `.fis` fixture is read by fuzzynav and compared with
pyfuzzylite on its `.fll` twin (same stem), since pyfuzzylite reads FLL only.
A difference larger than 1e-9 of the output's range fails, and so does NaN
on one side only. The largest difference is printed.

    python3 scripts/engine-vs-fuzzylite.py [--fuzzynav BIN] [FILE.fll|FILE.fis|DIR ...]
    python3 scripts/engine-vs-fuzzylite.py --report DIR   # tally, never fails

`--report` counts, for fuzzylite's own examples, how many files fuzzynav
imports, how many pyfuzzylite runs, and how many agree; it prints each
refusal, grouped by its feature.

Exits 0 with a SKIP line when pyfuzzylite is not installed (scripts/setup.sh
installs it), 1 on any disagreement.
"""
import argparse
import math
import random
import subprocess
import sys
from pathlib import Path

TOLERANCE = 1e-9
ROOT = Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "crates/fuzzynav-engine/tests/fixtures"


def grid(engine, rng: random.Random) -> list[list[float]]:
    """The points: a grid (dense for one input, coarser for two, random
    beyond), each range widened by 10 % on both sides, and one NaN row."""
    spans = []
    for v in engine.input_variables:
        lo, hi = float(v.minimum), float(v.maximum)
        if not (math.isfinite(lo) and math.isfinite(hi)) or hi <= lo:
            lo, hi = -10.0, 10.0
        m = 0.1 * (hi - lo)
        spans.append((lo - m, hi + m))
    n = len(spans)

    def axis(lo: float, hi: float, k: int) -> list[float]:
        return [lo + (hi - lo) * i / (k - 1) for i in range(k)]

    if n == 1:
        pts = [[x] for x in axis(*spans[0], 241)]
    elif n == 2:
        pts = [[x, y] for x in axis(*spans[0], 23) for y in axis(*spans[1], 23)]
    else:
        pts = [[rng.uniform(lo, hi) for lo, hi in spans] for _ in range(300)]
    pts.append([math.nan] * n)
    # Back to a point after NaN, so lock-previous is seen recovering.
    pts.append(list(pts[len(pts) // 2]))
    return pts


def fuzzylite_values(fl, engine, pts):
    out = []
    for p in pts:
        for v, x in zip(engine.input_variables, p):
            v.value = x
        engine.process()
        out.append([float(fl.scalar(o.value).reshape(-1)[-1]) for o in engine.output_variables])
    return out


def fuzzynav_values(exe: str, path: Path, names, pts):
    text = ",".join(names) + "\n" + "".join(",".join(repr(x) for x in p) + "\n" for p in pts)
    r = subprocess.run([exe, "eval", str(path)], input=text, capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip().splitlines()[-1] if r.stderr.strip() else f"exit {r.returncode}"
    rows = r.stdout.strip().splitlines()
    return [[float(x) for x in row.split(",")] for row in rows[1:]], None


def compare(fl, exe: str, path: Path, twin: Path, rng: random.Random):
    """(largest relative difference, failure message or None, import error of fuzzynav or None)."""
    try:
        engine = fl.FllImporter().from_file(str(twin))
    except Exception as e:  # noqa: BLE001 - pyfuzzylite raises many kinds
        return None, None, f"pyfuzzylite cannot import: {type(e).__name__}: {e}".splitlines()[0]
    if path.suffix == ".fis":
        # A FIS carries no resolution: fuzzylite's importer (and fuzzynav)
        # sample the default 1000 midpoints, whatever the twin says.
        for o in engine.output_variables:
            if isinstance(o.defuzzifier, fl.IntegralDefuzzifier):
                o.defuzzifier.resolution = 1000
    names = [v.name for v in engine.input_variables]
    pts = grid(engine, rng)
    try:
        ref = fuzzylite_values(fl, engine, pts)
    except Exception as e:  # noqa: BLE001
        return None, None, f"pyfuzzylite cannot evaluate: {type(e).__name__}: {e}".splitlines()[0]
    got, err = fuzzynav_values(exe, path, names, pts)
    if err is not None:
        return None, f"fuzzynav refuses: {err}", None
    if len(got) != len(ref):
        return None, f"fuzzynav printed {len(got)} rows for {len(ref)} points", None
    worst = 0.0
    finite = 0
    for p, a_row, b_row in zip(pts, got, ref):
        for o, a, b in zip(engine.output_variables, a_row, b_row):
            span = float(o.maximum) - float(o.minimum)
            span = span if math.isfinite(span) and span > 0 else 1.0
            if math.isnan(a) and math.isnan(b):
                continue
            if math.isnan(a) != math.isnan(b):
                return worst, f"{o.name} at {p}: fuzzynav {a!r}, pyfuzzylite {b!r}", None
            finite += 1
            if a == b:
                continue
            d = abs(a - b) / span if math.isfinite(a - b) else math.inf
            worst = max(worst, d)
            if d > TOLERANCE:
                return worst, f"{o.name} at {p}: fuzzynav {a!r}, pyfuzzylite {b!r} ({d:.3g} of the range)", None
    cells = len(pts) * len(engine.output_variables)
    if finite < cells // 2 and not report_mode:
        # A fixture that is NaN almost everywhere would test nothing.
        return worst, f"only {finite} of {cells} values are numbers", None
    return worst, None, None


report_mode = False


def files(args: list[str]) -> list[Path]:
    out: list[Path] = []
    for a in args or [str(FIXTURES)]:
        p = Path(a)
        if p.is_dir():
            out += sorted(q for q in p.rglob("*") if q.suffix in (".fll", ".fis"))
        else:
            out.append(p)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fuzzynav", default=str(ROOT / "target/release/fuzzynav"))
    ap.add_argument("--report", action="store_true", help="tally fuzzylite's examples; never fails")
    ap.add_argument("paths", nargs="*")
    a = ap.parse_args()
    global report_mode
    report_mode = a.report
    try:
        import fuzzylite as fl  # noqa: PLC0415
    except ImportError:
        print("SKIP engine comparison: pyfuzzylite is not installed (pip install pyfuzzylite)")
        return 0
    rng = random.Random(20261217)
    worst_all, worst_file = 0.0, ""
    failures: list[str] = []
    counts = {"files": 0, "fuzzynav imports": 0, "pyfuzzylite runs": 0, "both run": 0, "agree": 0}
    refusals: list[str] = []
    fl_fails: list[str] = []
    for path in files(a.paths):
        twin = path.with_suffix(".fll")
        if not twin.exists():
            failures.append(f"{path}: no .fll twin for pyfuzzylite")
            continue
        counts["files"] += 1
        worst, fail, fl_err = compare(fl, a.fuzzynav, path, twin, rng)
        # Whether fuzzynav imports it at all (also when pyfuzzylite cannot).
        probe = subprocess.run([a.fuzzynav, "eval", str(path)], input="", capture_output=True, text=True)
        imported = "stdin is empty" in probe.stderr
        counts["fuzzynav imports"] += imported
        if not imported:
            refusals.append(f"{path}: {probe.stderr.strip()}")
        if fl_err is not None:
            fl_fails.append(f"{path}: {fl_err}")
            if not a.report:
                failures.append(f"{path}: {fl_err}")
            continue
        counts["pyfuzzylite runs"] += 1
        if imported:
            counts["both run"] += 1
        if fail is None and worst is not None:
            counts["agree"] += 1
            print(f"ok   {path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}: largest difference {worst:.3g} of the output range")
            if worst >= worst_all:
                worst_all, worst_file = worst, str(path)
        elif imported or not a.report:
            failures.append(f"{path}: {fail}")
    if a.report:
        print("\n".join(f"{k}: {v}" for k, v in counts.items()))
        print("fuzzynav refuses:")
        print("\n".join("  " + r for r in refusals) or "  none")
        print("pyfuzzylite fails:")
        print("\n".join("  " + r for r in fl_fails) or "  none")
    print(f"largest difference: {worst_all:.3g} of the output range ({worst_file})")
    if failures:
        print(("DISAGREE" if not a.report else "differences") + f" ({len(failures)}):")
        print("\n".join("  " + f for f in failures))
        return 0 if a.report else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
