#!/usr/bin/env python3
"""Checks that fuzzynav's exported controllers give the same control surface
in an engine nobody here wrote: pyfuzzylite (fuzzylite's Python port, PyPI).

For every controller below, `fuzzynav export --format fll` is loaded with
pyfuzzylite's own FllImporter and evaluated at the heading errors of
`fuzzynav surface` (on [-pi/2, pi/2] and beyond it, where both clamp e);
the largest |difference| must be <= 1e-9 rad/s.

Controllers: every preset, 200 seeded random controllers (half Gaussian with
implicit rules, half of every shape with explicit weighted rules), and every
file in crates/fuzzynav-formats/tests/data/ the core imports (the golden
files per shape included, once the core has those shapes).

    python3 scripts/third-party-surface.py [path/to/fuzzynav]

Exits 0 with a SKIP line when pyfuzzylite is not installed (scripts/setup.sh
installs it), 1 on any difference above the tolerance.
"""
import json
import math
import random
import subprocess
import sys
import tempfile
from pathlib import Path

TOLERANCE = 1e-9
ROOT = Path(__file__).resolve().parent.parent


def main() -> int:
    try:
        import fuzzylite as fl  # noqa: PLC0415
        import numpy as np  # noqa: PLC0415  (a dependency of pyfuzzylite)
    except ImportError:
        print("SKIP third-party surface check: pyfuzzylite is not installed (pip install pyfuzzylite)")
        return 0
    exe = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "target/release/fuzzynav")

    def run(*args: str) -> str:
        return subprocess.run([exe, *args], check=True, capture_output=True, text=True).stdout

    tmp = Path(tempfile.mkdtemp(prefix="fuzzynav-3p-"))
    cases: list[tuple[str, Path]] = []
    for name in run("presets").split():
        p = tmp / f"{name}.json"
        p.write_text(run("show", name))
        cases.append((name, p))
    base = json.loads(run("show", "paper-static"))
    rng = random.Random(20261214)
    for k in range(200):
        n = rng.randint(1, 32)
        doc = dict(base)
        if k % 2 == 0:
            doc["fuzzy"] = {
                "sets": [
                    {"label": f"s{i}", "center": rng.uniform(-2, 2), "width": rng.uniform(0.02, 1.5)}
                    for i in range(n)
                ],
                "consequents": [rng.uniform(-0.3, 0.3) for _ in range(n)],
            }
        else:
            # Every shape, explicit weighted rules, several rules per consequent.
            sets = []
            for i in range(n):
                c = rng.uniform(-2, 2)
                v = sorted([c, c + rng.uniform(0, 1), c + rng.uniform(0, 2), c + rng.uniform(0, 3)])
                kind = rng.randrange(4)
                if kind == 0:
                    sets.append({"label": f"s{i}", "center": c, "width": rng.uniform(0.02, 1.5)})
                elif kind == 1:
                    sets.append({"label": f"s{i}", "shape": "triangle", "a": v[0], "b": v[1], "c": v[3]})
                elif kind == 2:
                    sets.append({"label": f"s{i}", "shape": "trapezoid", "a": v[0], "b": v[1], "c": v[2], "d": v[3]})
                else:
                    sets.append({"label": f"s{i}", "shape": "bell", "center": c,
                                 "width": rng.uniform(0.02, 1.5), "slope": rng.uniform(0.1, 10)})
            m = rng.randint(1, 32)
            doc["version"] = 2
            doc["fuzzy"] = {
                "sets": sets,
                "consequents": [rng.uniform(-0.3, 0.3) for _ in range(m)],
                "rules": [
                    {"if": rng.randrange(n), "then": rng.randrange(m), "weight": rng.choice([1.0, rng.random()])}
                    for _ in range(rng.randint(1, 64))
                ],
            }
        p = tmp / f"random-{k}.json"
        p.write_text(json.dumps(doc))
        cases.append((f"random-{k}", p))
    data = ROOT / "crates/fuzzynav-formats/tests/data"
    skipped = []
    for f in sorted(list(data.glob("*.f[il][sl]")) + list(data.glob("golden/*.f[il][sl]"))):
        r = subprocess.run([exe, "import", str(f)], capture_output=True, text=True)
        if r.returncode != 0:
            skipped.append(f"{f.name} ({r.stderr.strip()})")
            continue
        p = tmp / f"{f.parent.name}-{f.name}.json"
        p.write_text(r.stdout)
        cases.append((f"{f.parent.name}/{f.name}", p))

    worst = 0.0
    points = 0
    no_fire = 0
    subnormal = 0
    failures = []
    for name, path in cases:
        engine = fl.FllImporter().from_string(run("export", str(path), "--format", "fll"))
        for lo, hi in ((-math.pi / 2, math.pi / 2), (-3.0, 3.0)):
            rows = run("surface", str(path), "--from", repr(lo), "--to", repr(hi), "--samples", "1001")
            rows = [r.split(",") for r in rows.strip().splitlines()[1:]]
            e = fl.array([float(r[0]) for r in rows])
            ours = [float(r[1]) for r in rows]
            iv = engine.input_variables[0]
            iv.value = e
            engine.process()
            theirs = engine.output_variables[0].value
            # The strongest membership at each (clamped) e, by pyfuzzylite.
            clamped = np.clip(e, iv.minimum, iv.maximum)
            strongest = np.max(np.vstack([np.broadcast_to(t.membership(clamped), e.shape) for t in iv.terms]), axis=0)
            for x, a, b, top in zip(e, ours, theirs, strongest):
                if 0.0 < top < sys.float_info.min:
                    # Every membership subnormal: Σwz/Σw loses its digits in
                    # fuzzylite; the playground's relative weights keep them.
                    subnormal += 1
                    continue
                if math.isnan(float(b)):
                    # No rule fires: fuzzylite gives its `default: nan`, the
                    # playground the nearest set's rule (spec §3). Not Eq. 9.
                    no_fire += 1
                    continue
                d = abs(a - float(b))
                points += 1
                worst = max(worst, d)
                if d > TOLERANCE:
                    failures.append(f"{name}: e = {x!r}: fuzzynav {a!r}, pyfuzzylite {float(b)!r}")
    print(f"pyfuzzylite {fl.__version__}: {len(cases)} controllers, {points} points, "
          f"largest |difference| {worst:.3g} rad/s (tolerance {TOLERANCE:g}); "
          f"not compared: {no_fire} points where no rule fires (fuzzylite: nan), "
          f"{subnormal} where every membership is subnormal (fuzzylite loses the digits)")
    for s in skipped:
        print(f"  not imported by this core: {s}")
    if failures:
        print(f"FAIL: {len(failures)} points differ by more than {TOLERANCE:g}")
        for f in failures[:10]:
            print("  " + f)
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
