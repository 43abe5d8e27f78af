"""Crack onset in the solid alone, for validation/kgd/check: how much more than K_IC a
peridynamic precrack needs before it grows.

A straight precrack of length l0 from the top of the KGD specimen (200 x 150 mm, top fixed
in y, no confinement, no fluid), both faces loaded by a face pressure ramped over 20 ms.
LEFM: it grows when p k(l0) = K_IC, k = K/p of the block from finite_body_reference.py.
The breakdown pressure (the damage >= 0.4 front 2 dx past l0) gives the peridynamic
crack's apparent toughness, K_app / K_IC = p_break k(l0) / K_IC; the first broken bond is
reported too. Pressure control is unstable for this crack (k grows with l), so the
specimen splits and the run may end in the stability guard's exit 3 once the halves fly
apart: the series up to there is used.
"""
from __future__ import annotations

import shutil
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from finite_body_reference import load_table

TOP, CENTRE = 0.15, 0.1

TOUGHNESS_RAMP = 0.02
TOUGHNESS_L0 = (0.02, 0.04)


def toughness_case(case: dict, l0: float) -> dict:
    dx = float(case["discretization"]["spacing"])
    mat_name, mat = next(iter(case["materials"].items()))
    _, p_lefm = lefm_breakdown(l0, float(mat["fracture_toughness"]))
    p_max = 3 * p_lefm
    dt = 5e-4 * dx
    steps = int(round(TOUGHNESS_RAMP / dt))
    face = [[CENTRE, TOP - l0], [CENTRE, TOP]]
    return {
        "dimension": 2, "thickness": 1, "discretization": dict(case["discretization"]),
        "materials": {mat_name: dict(mat)},
        "bodies": [{"name": "specimen", "material": mat_name,
                    "region": {"box": {"min": [0, 0], "max": [0.2, TOP]}}}],
        "precracks": [{"segment": [[CENTRE, TOP - l0], [CENTRE, TOP + 0.05]]}],
        "boundary_conditions": [
            {"name": "top", "body": "specimen", "region": {"box": {"min": [0, TOP - dx], "max": [0.2, TOP]}},
             "fixed": ["y"]},
            {"name": "face_left", "body": "specimen", "ramp_steps": steps,
             "pressure": {"value": p_max, "face": face, "normal": [-1, 0]}},
            {"name": "face_right", "body": "specimen", "ramp_steps": steps,
             "pressure": {"value": p_max, "face": face, "normal": [1, 0]}}],
        "time": {"dt": dt, "end_time": TOUGHNESS_RAMP},
        "output": {"frame_every": steps // 4, "series_every": max(1, steps // 1000)},
        "probes": [{"name": "crack", "field": "damage_front", "point": [CENTRE, TOP],
                    "direction": [0, -1], "threshold": 0.4}]}


def lefm_breakdown(l0: float, k_ic: float) -> tuple[float, float]:
    """(k(l0), K_IC / k(l0)) from the finite-body table (k = K/p does not depend on E')."""
    l, _, k_ratio = load_table(None).T
    k = float(np.interp(l0, l, k_ratio)) * np.sqrt(np.pi * l0)
    return float(k), float(k_ic / k)


def evaluate_toughness(res: dict, l0: float) -> dict:
    c, s = res["case"], res["series"]
    mat = next(iter(c["materials"].values()))
    k_ic = float(mat["fracture_toughness"])
    k, p_lefm = lefm_breakdown(l0, k_ic)
    dx = float(c["discretization"]["spacing"])
    p_max = float(c["boundary_conditions"][1]["pressure"]["value"])
    ramp = lambda row: p_max * min(1.0, float(s["time"][row]) / TOUGHNESS_RAMP)  # noqa: E731
    first = np.nonzero(s["broken_bonds"] > 0)[0]  # the precrack's bonds are never counted
    p_first = ramp(first[0]) if first.size else float("nan")
    grown = np.nonzero(s["crack_length"] >= l0 + 2 * dx)[0]
    if not grown.size:
        return {"l0": l0, "p_lefm": p_lefm, "p_first_break": p_first, "p_break": float("nan"),
                "apparent_toughness_ratio": float("nan")}
    p_break = ramp(grown[0])
    return {"l0": l0, "p_lefm": p_lefm, "p_first_break": p_first, "p_break": p_break,
            "first_break_ratio": p_first * k / k_ic, "apparent_toughness_ratio": p_break * k / k_ic,
            "wall_seconds": float(res["summary"].get("wall_seconds", float("nan")))}


def toughness_runs(case: dict, stem: str, args, metrics: dict, run) -> float:
    """The solid-only breakdown runs (run: check's runner); returns the apparent toughness
    ratio at the longest l0."""
    print("--- the solid alone: breakdown of a precrack under a ramped face pressure (no tolerance)")
    jobs = [(f"{stem}_toughness_l{round(l0 * 1e3)}", toughness_case(case, l0), l0) for l0 in TOUGHNESS_L0]
    with ThreadPoolExecutor(max_workers=len(jobs) if args.parallel else 1) as pool:
        done = list(pool.map(lambda job: run(job[0], job[1], args, may_blow_up=True), jobs))
    ratio = float("nan")
    for (job_name, _, l0), r in zip(jobs, done):
        t_m = evaluate_toughness(r, l0)
        metrics[job_name] = t_m
        ratio = t_m["apparent_toughness_ratio"]
        print(f"l0 = {l0 * 1e3:4.0f} mm: first bond break at {t_m['p_first_break'] / 1e6:7.3f} MPa, "
              f"breakdown {t_m['p_break'] / 1e6:7.3f} MPa, LEFM (finite body) {t_m['p_lefm'] / 1e6:7.3f} MPa, "
              f"apparent_toughness_ratio {ratio:.3f}")
        if not args.keep:
            shutil.rmtree(r["out"], ignore_errors=True)
    return ratio
