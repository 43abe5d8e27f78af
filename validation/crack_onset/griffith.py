#!/usr/bin/python3
"""The volume-controlled pressurised Griffith crack (issue 15, part 1, the second set-up;
issue 16's p(V), a(V) check): a centre crack in a square plate, filled through the crack flow
by an inviscid fluid (coupling.crack_flow: lubrication, viscosity 0: one pressure in the
connected crack, fixed by its volume), so the crack grows as the enclosed volume V grows.

Closed form (plane strain, infinite plate, LEFM): a crack of half-length a under a uniform
pressure p opens w(x) = (4 p / E') sqrt(a^2 - x^2), so V = integral of w = 2 pi p a^2 / E'.
It grows when K = p sqrt(pi a) = K_IC, i.e. p^2 pi a = E' G_c (G_c = K_IC^2 / E'). Eliminating
a and p in turn:
    p(V) = [2 E' G_c^2 / (pi V)]^(1/3),      a(V) = [E' V^2 / (4 pi G_c)]^(1/3),
and a crack growing at K = beta K_IC (G = beta^2 G_c) gives p ~ beta^(4/3), a ~ beta^(-2/3):
beta_volume = (p / p(V))^(3/4). Beside it, from the measured half-length (the crack cells'
reach, crack_reach), K / K_IC = p sqrt(pi a) F(a / W) / K_IC with Feddersen's finite-width
factor F = sqrt(sec(pi a / 2W)) (a strip of width 2W; the square plate is a little more
compliant, so this under-corrects by about 1-2 % at a / W = 0.2).

usage: griffith.py [--dx 0.002] [--half-width 0.2] [--out DIR] [--perifrac PATH] [--threads N]
                   [--law brittle|bilinear] [--softening-ratio R]
                   [--calibration lattice|none] [--viscosity MU]
Writes DIR/metrics.json (reported: no tolerance yet, see docs/fracture-calibration.md) and
DIR/griffith.png (p and a against V, with the closed forms).
"""
from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
E, NU, RHO, K_IC = 2.8e9, 0.37, 1180.0, 1.88e6   # PMMA, as validation/kgd
A0 = 0.01                                         # precrack half-length [m]


def case(dx: float, w: float, calibration: str, viscosity: float, rate: float, end: float,
         law: str = "brittle", softening_ratio: float = 4.0) -> dict:
    material = {"model": "lps", "density": RHO, "youngs_modulus": E, "poisson_ratio": NU,
                "fracture_toughness": K_IC, "fracture_calibration": calibration}
    if law == "bilinear":
        material.update({"fracture_law": "bilinear", "softening_ratio": softening_ratio})
    return {"dimension": 2, "thickness": 1,
            "discretization": {"spacing": dx, "horizon": 3},
            "materials": {"pmma": material},
            "bodies": [{"name": "plate", "material": "pmma", "region": {"box": {"min": [-w, -w], "max": [w, w]}}}],
            "precracks": [{"segment": [[-A0, 0.0], [A0, 0.0]]}],
            "fluids": [{"name": "fluid", "rho0": 1000, "sound_speed": 1500, "viscosity": viscosity}],
            "coupling": {"crack_flow": "lubrication", "crack_inlet": [0.0, 0.0], "crack_injection_rate": rate},
            "time": {"end_time": end},
            "output": {"frame_every": 0, "series_every": 20}}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dx", type=float, default=0.002)
    ap.add_argument("--half-width", type=float, default=0.2)
    ap.add_argument("--calibration", default="lattice")
    ap.add_argument("--viscosity", type=float, default=0.0)
    ap.add_argument("--law", default="brittle", choices=["brittle", "bilinear"])
    ap.add_argument("--softening-ratio", type=float, default=4.0)
    ap.add_argument("--out", type=Path, default=Path("out/validation/griffith"))
    ap.add_argument("--perifrac", type=Path, default=REPO / "build" / "perifrac")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--series", type=Path, default=None, help="evaluate this series.csv instead of running")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    w = args.half_width
    if args.series is None:
        # Growth from a0 to ~4 a0 (a / W <= 0.2) over ~55 wave transits of the half-width.
        e_prime = E / (1 - NU ** 2)
        p_end = K_IC / math.sqrt(math.pi * 4 * A0)
        v_end = 2 * math.pi * p_end * (4 * A0) ** 2 / e_prime
        end = 0.009 * w / 0.2  # 9 ms at W = 0.2 m: ~55 transits of W at 1.2 km/s
        c = case(args.dx, w, args.calibration, args.viscosity, v_end / end, end, args.law,
                 args.softening_ratio)
        path = args.out / "griffith.yaml"
        path.write_text(yaml.safe_dump(c, sort_keys=False))
        run = subprocess.run([str(args.perifrac), "run", str(path), "-o", str(args.out / "run"), "--overwrite",
                              "--threads", str(args.threads)], capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stderr[-2000:])
            return 1
        series = args.out / "run" / "series.csv"
    else:
        series = args.series
    s = np.genfromtxt(series, delimiter=",", names=True)
    e_prime = E / (1 - NU ** 2)
    g_c = K_IC ** 2 / e_prime
    t, p, v = s["time"], s["crack_inlet_pressure"], s["crack_stored_volume"]
    a = np.maximum(A0, s["crack_reach"])
    dx = args.dx
    grown = np.nonzero(a > A0 + 2 * dx)[0]
    if grown.size == 0:
        print("the crack did not grow")
        return 1
    win = slice(grown[0], len(t))
    p_ref = (2 * e_prime * g_c ** 2 / (math.pi * v[win])) ** (1 / 3)
    a_ref = (e_prime * v[win] ** 2 / (4 * math.pi * g_c)) ** (1 / 3)
    k_over = p[win] * np.sqrt(math.pi * a[win]) * np.sqrt(1 / np.cos(math.pi * a[win] / (2 * w))) / K_IC
    calibration = args.calibration
    m = {"dx": dx, "half_width": w, "calibration": calibration, "law": args.law,
         "softening_ratio": args.softening_ratio if args.law == "bilinear" else None,
         "viscosity": args.viscosity,
         "window_start": float(t[grown[0]]), "final_half_length": float(a[-1]),
         "pressure_rel_error_mean_signed": float(np.mean(p[win] / p_ref - 1)),
         "pressure_rel_error_mean_abs": float(np.mean(np.abs(p[win] / p_ref - 1))),
         "length_rel_error_mean_signed": float(np.mean(a[win] / a_ref - 1)),
         "length_rel_error_mean_abs": float(np.mean(np.abs(a[win] / a_ref - 1))),
         "beta_volume_mean": float(np.mean((p[win] / p_ref) ** 0.75)),
         "k_over_kic_mean": float(np.mean(k_over)), "k_over_kic_max": float(np.max(k_over)),
         "k_over_kic_min": float(np.min(k_over))}
    (args.out / "metrics.json").write_text(json.dumps(m, indent=2) + "\n")
    for k, val in m.items():
        print(f"{k:<34} {val}")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    vv = np.linspace(max(v[win].min(), 1e-9), v.max(), 200)
    ax[0].plot(v * 1e6, p / 1e6, label="perifrac: crack pressure")
    ax[0].plot(vv * 1e6, (2 * e_prime * g_c ** 2 / (math.pi * vv)) ** (1 / 3) / 1e6, "k", label="closed form p(V)")
    ax[0].set(xlabel="enclosed volume V [mm²] (per m)", ylabel="pressure [MPa]", ylim=(0, 1.6 * p.max() / 1e6))
    ax[1].plot(v * 1e6, a * 1e3, label="perifrac: half-length (crack cells' reach)")
    ax[1].plot(vv * 1e6, (e_prime * vv ** 2 / (4 * math.pi * g_c)) ** (1 / 3) * 1e3, "k", label="closed form a(V)")
    ax[1].set(xlabel="enclosed volume V [mm²] (per m)", ylabel="half-length [mm]")
    for x in ax:
        x.grid(alpha=0.3)
        x.legend(fontsize=8)
    fig.suptitle(f"volume-controlled Griffith crack, dx = {dx * 1e3:g} mm, plate 2W = {2 * w:g} m, "
                 f"{args.law}{f' (ratio {args.softening_ratio:g})' if args.law == 'bilinear' else ''}, "
                 f"calibration {calibration}, viscosity {args.viscosity:g}")
    fig.tight_layout()
    fig.savefig(args.out / "griffith.png", dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
