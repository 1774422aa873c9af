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

    python3 scripts/engine-vs-fuzzylite.py [--fuzzynav BIN] [--random N] [FILE.fll|FILE.fis|DIR ...]
    python3 scripts/engine-vs-fuzzylite.py --report DIR   # tally, never fails

`--random N` adds N seeded random engines (1-3 inputs, Mamdani, Takagi-
Sugeno and Tsukamoto outputs, random terms, norms, activations, hedges,
parentheses and weights), written to a temporary directory.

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
            # A value far beyond its range (a Tsukamoto inverse or a Linear
            # term can give 1e9 on a range of 1) carries rounding of its own
            # size: the tolerance is then relative to the value.
            if math.isfinite(b):
                span = max(span, abs(b))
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
    if finite < cells // 2 and not report_mode and path.parent.resolve() == FIXTURES.resolve():
        # A fixture that is NaN almost everywhere would test nothing.
        return worst, f"only {finite} of {cells} values are numbers", None
    return worst, None, None


report_mode = False


# The random engines leave out the discontinuous norms (Drastic*, Nilpotent*):
# their thresholds (a + b > 1, max(a, b) = 1) flip on one ulp of exp, which
# the two engines' libms may round differently, and a flipped midpoint moves
# an integral defuzzifier by a whole step. The fixtures cover them (norms.fll).
# HamacherSum is left out too: (a + b - 2ab)/(1 - ab) is 0/0 as ab -> 1, and
# pyfuzzylite's value there is 1 or 2 depending on the last bit of a.
TNORMS = ["AlgebraicProduct", "BoundedDifference", "EinsteinProduct", "HamacherProduct", "Minimum"]
SNORMS = ["AlgebraicSum", "BoundedSum", "EinsteinSum", "Maximum", "NormalizedSum", "UnboundedSum"]
HEDGES = ["extremely", "not", "seldom", "somewhat", "very"]
# Piecewise-linear terms: where a maximum is a plateau, its points are the
# same in both engines (a smooth peak's two nearest midpoints can tie in one
# engine and not in the other by one ulp of exp, moving MeanOfMaximum by a step).
LINEAR_TERMS = ["Triangle", "Trapezoid", "Rectangle", "Discrete", "Binary"]
SMOOTH_TERMS = ["Gaussian", "GaussianProduct", "Bell", "PiShape", "SShape", "ZShape", "Sigmoid",
                "SigmoidDifference", "SigmoidProduct", "Ramp", "Cosine", "Concave", "Spike",
                "Arc", "SemiEllipse"]
# Tsukamoto outputs of the random engines use the inverses that are well
# conditioned: Sigmoid's log(h/y - 1) is infinite at y = h, and the square
# roots of SShape, ZShape and Arc turn one ulp of a degree near 0 or h into
# 1e-8 (or into NaN past h), so there the libms' last bits show. The
# fixtures cover those terms (tsukamoto.fll).
MONOTONIC = ["Ramp", "Concave"]


def random_term(rng: random.Random, cls: str, lo: float, hi: float) -> str:
    """A term of class `cls` with parameters spread over [lo, hi]."""
    w = hi - lo
    u = sorted(rng.uniform(lo, hi) for _ in range(4))
    c, s = rng.uniform(lo, hi), rng.uniform(0.05, 0.4) * w
    sl = rng.choice([-1, 1]) * rng.uniform(2, 20) / w
    p = {
        "Triangle": u[:3], "Trapezoid": u, "Rectangle": u[1:3], "Gaussian": [c, s],
        "GaussianProduct": [u[0], s, u[2], s * 0.7], "Bell": [c, s, rng.uniform(0.5, 4)],
        "PiShape": u, "SShape": u[:2], "ZShape": u[1:3], "Sigmoid": [c, sl],
        "SigmoidDifference": [u[0], abs(sl), abs(sl), u[3]], "SigmoidProduct": [u[0], abs(sl), -abs(sl), u[3]],
        "Ramp": rng.choice([u[:2], u[2::-2]]), "Cosine": [c, 2 * s], "Concave": rng.choice([u[:2], u[2::-2]]),
        "Spike": [c, s], "Binary": [c, rng.choice([hi + 1, lo - 1])], "Arc": rng.choice([u[:2], u[2::-2]]),
        "SemiEllipse": u[1:3], "Discrete": [v for x in u for v in (x, rng.uniform(0, 1))],
    }[cls]
    h = [] if rng.random() < 0.7 else [round(rng.uniform(0.3, 1), 3)]
    return f"{cls} " + " ".join(repr(float(v)) for v in p + h)


def random_engine(rng: random.Random, k: int) -> str:
    """A random engine of every kind, written in FLL."""
    n_in = rng.randint(1, 3)
    ins = []
    out = [f"Engine: random{k}"]
    for i in range(n_in):
        lo = rng.uniform(-5, 0)
        hi = lo + rng.uniform(0.5, 6)
        terms = [f"t{j}" for j in range(rng.randint(2, 4))]
        ins.append((f"x{i}", terms))
        out += [f"InputVariable: x{i}", f"  range: {lo!r} {hi!r}", f"  lock-range: {rng.choice(['true', 'false'])}"]
        out += [f"  term: {t} {random_term(rng, rng.choice(LINEAR_TERMS + SMOOTH_TERMS), lo, hi)}" for t in terms]
    outs = []
    for o in range(rng.randint(1, 2)):
        kind = rng.choice(["mamdani", "ts", "tsukamoto"])
        terms = [f"o{j}" for j in range(rng.randint(2, 4))]
        outs.append((f"y{o}", terms, kind))
        lo = rng.uniform(-3, 0)
        hi = lo + rng.uniform(0.5, 4)
        out += [f"OutputVariable: y{o}", f"  range: {lo!r} {hi!r}",
                f"  lock-range: {rng.choice(['true', 'false'])}",
                f"  lock-previous: {rng.choice(['true', 'false'])}",
                f"  default: {rng.choice(['nan', repr(rng.uniform(lo, hi))])}"]
        if kind == "mamdani":
            d = rng.choice(["Centroid", "Bisector", "MeanOfMaximum", "SmallestOfMaximum", "LargestOfMaximum"])
            pool = LINEAR_TERMS if d != "Centroid" and d != "Bisector" else LINEAR_TERMS + SMOOTH_TERMS
            out += [f"  aggregation: {rng.choice(SNORMS)}", f"  defuzzifier: {d} {rng.randint(50, 300)}"]
            out += [f"  term: {t} {random_term(rng, rng.choice(pool), lo, hi)}" for t in terms]
        elif kind == "ts":
            out += [f"  aggregation: {rng.choice(['none'] + SNORMS)}",
                    f"  defuzzifier: {rng.choice(['WeightedAverage', 'WeightedSum'])} {rng.choice(['', 'TakagiSugeno'])}"]
            for t in terms:
                if rng.random() < 0.5:
                    out.append(f"  term: {t} Constant {rng.uniform(lo, hi)!r}")
                else:
                    cs = [rng.uniform(-1, 1) for _ in range(n_in + rng.randint(0, 1))]
                    out.append(f"  term: {t} Linear " + " ".join(repr(c) for c in cs))
        else:
            out += [f"  aggregation: {rng.choice(['none'] + SNORMS)}",
                    f"  defuzzifier: {rng.choice(['WeightedAverage', 'WeightedSum'])} {rng.choice(['', 'Tsukamoto'])}"]
            out += [f"  term: {t} {random_term(rng, rng.choice(MONOTONIC), lo, hi)}" for t in terms]
    for b in range(rng.randint(1, 2)):
        act = rng.choice(["General", "General", "First 2 0.1", "Last 1 0.0", "Highest 2", "Lowest 1",
                          "Proportional", "Threshold > 0.2", "Threshold != 0.5"])
        out += [f"RuleBlock: b{b}", f"  conjunction: {rng.choice(TNORMS)}", f"  disjunction: {rng.choice(SNORMS)}",
                f"  implication: {rng.choice(TNORMS)}", f"  activation: {act}"]

        def prop() -> str:
            v, terms = rng.choice(ins)
            hs = " ".join(rng.sample(HEDGES, rng.choice([0, 0, 1, 2])))
            if rng.random() < 0.05:
                return f"{v} is any"
            return f"{v} is {hs + ' ' if hs else ''}{rng.choice(terms)}"

        def expr(depth: int) -> str:
            if depth == 0 or rng.random() < 0.4:
                return prop()
            a, b_ = expr(depth - 1), expr(depth - 1)
            e = f"{a} {rng.choice(['and', 'or'])} {b_}"
            return f"({e})" if rng.random() < 0.5 else e

        for _ in range(rng.randint(2, 8)):
            cons = []
            for name, terms, _kind in rng.sample(outs, rng.randint(1, len(outs))):
                h = rng.choice(["", "", "very ", "somewhat "])
                cons.append(f"{name} is {h}{rng.choice(terms)}")
            w = "" if rng.random() < 0.6 else f" with {rng.uniform(0, 1):.3f}"
            out.append(f"  rule: if {expr(2)} then {' and '.join(cons)}{w}")
    return "\n".join(out) + "\n"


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
    ap.add_argument("--random", type=int, default=0, metavar="N",
                    help="also compare N seeded random engines of every kind")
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
    paths = files(a.paths)
    if a.random:
        import tempfile  # noqa: PLC0415

        tmp = Path(tempfile.mkdtemp(prefix="fuzzynav-engine-"))
        gen = random.Random(20261217)
        for k in range(a.random):
            p = tmp / f"random{k}.fll"
            p.write_text(random_engine(gen, k))
            paths.append(p)
    for path in paths:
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
