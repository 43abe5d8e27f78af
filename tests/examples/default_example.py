#!/usr/bin/python3
"""The default example as the quick start runs it (examples/fluid_fracture.yaml, whole run):
a fluid-driven fracture whose fluid follows it (issue 16: the crack's fluid front within
2 spacings of its damage front; issue 22: summary.json shows fluid points and broken bonds).

usage: default_example.py PERIFRAC EXAMPLE OUT_DIR
Checks, printed one per line with its tolerance; exit 0 only if all hold:
  fluid_points > 0, broken_bonds > 0 (summary.json)
  crack_growth: crack_reach at the end - the 10 mm notch >= 5 spacings
  front_gap_final: |crack_reach - crack_fluid_reach| <= 2 spacings at the end (the fluid at
             the tip, not left behind in the well)
  lagging_share: the share of the rows since the crack grew past the notch with a gap above
             2 spacings <= 0.1 (a burst runs ahead of the fluid, which catches up within ~2 ms;
             the largest gap and when are reported)
  max_damage: reported (a clean crack leaves its face points at ~0.4 on this lattice)
"""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

SPACING, NOTCH = 0.004, 0.010


def main() -> int:
    perifrac, example, out = sys.argv[1], sys.argv[2], Path(sys.argv[3])
    run = subprocess.run([perifrac, "run", example, "-o", str(out), "--overwrite", "--threads", "2"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        print(run.stderr[-2000:])
        return 1
    summary = json.loads((out / "summary.json").read_text())
    s = np.genfromtxt(out / "series.csv", delimiter=",", names=True)
    reach, fluid = s["crack_reach"], s["crack_fluid_reach"]
    grown = reach > NOTCH + 1e-9
    gaps = np.abs(reach - fluid)
    final_gap = float(gaps[-1])
    lagging = float(np.mean(gaps[grown] > 2 * SPACING)) if grown.any() else 1.0
    worst = int(np.argmax(np.where(grown, gaps, 0)))
    checks = [("fluid_points", summary["fluid_points"], "> 0", summary["fluid_points"] > 0),
              ("broken_bonds", summary["broken_bonds"], "> 0", summary["broken_bonds"] > 0),
              ("crack_growth [m]", reach[-1] - NOTCH, f">= {5 * SPACING}", reach[-1] - NOTCH >= 5 * SPACING),
              ("front_gap_final [m]", final_gap, f"<= {2 * SPACING}", final_gap <= 2 * SPACING),
              ("lagging_share", lagging, "<= 0.1", lagging <= 0.1)]
    ok = True
    for name, value, tol, good in checks:
        print(f"{name:<22} {value:>12.6g}   {tol:<10} {'ok' if good else 'FAIL'}")
        ok &= bool(good)
    print(f"{'largest gap [m]':<22} {gaps[worst]:>12.6g}   (reported, at t = {s['time'][worst]:.4g} s)")
    print(f"{'max_damage':<22} {summary['max_damage']:>12.6g}   (reported)")
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
