"""The steady-growth rig of the lattice calibration: a strip under grip displacement.

A strip of height H between two grips (layers one horizon thick whose points are driven in
y and free to slide in x, so that far ahead the strip is in uniaxial stress with no stress
along the crack: T-stress zero),
a straight precrack along its middle from the free end x = 0 to x = l0, and a long
uncracked ligament ahead. Far ahead of the tip the strip is in uniaxial stress, far behind
it is stress-free, so a tip advance da releases G da with G the strain energy per unit
length far ahead minus that far behind, whatever the crack length: the crack grows at the
same driving force all the way (a steady state; Rice 1968's strip, e.g. Freund, Dynamic
Fracture Mechanics, §5.3). G is read from the run itself (the strain energy of a band of
points far ahead and far behind, from the frames), so the peridynamic surface and grip
effects are in it. The grips are pulled apart slowly (60 wave transits over H); the G at
which the tip has advanced by one horizon (past the first bonds, which break near K_IC, the
crack runs on) is the driving force of sustained growth, and

  beta = sqrt(G_growth / G_c)   (K = sqrt(E' G)),

the ratio by which a crack on this lattice needs more than K_IC. D, the energy of the broken
bonds per crack area, comes from the energy balance of series.csv (no damping: grip work
less stored and kinetic energy).

2D plane strain, or 3D as a slab one bond reach thick between two symmetry planes, every
point held in z (plane strain on the 3D lattice, a straight crack front along z).
"""
from __future__ import annotations

import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import yaml
# Imported here, once: VTK's lazy module loading is not safe from the worker threads.
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

E, RHO, GC = 10e9, 2000.0, 100.0  # units cancel in beta; G_c of 100 J/m^2
TRANSITS = 60                     # ramp duration in wave transits over H
G_START, G_END = 0.05, 6.5        # G at the start and end of the ramp, in G_c (a low start: the
                                  # sudden release of the pre-strained crack faces overshoots)
ADVANCE_GROWTH = 1                # horizons of advance that define sustained growth (beta)
ADVANCE_STEADY = 4                # horizons of advance reported beside it (beta_4delta)
# The crack front: points with damage >= 0.25. A clean crack plane leaves the rows next to it
# at damage ~0.35-0.45 (Gaussian, m = 3), so 0.4 would see the tip only once bonds next to
# the plane break too (measured: 10 mm late in the LPS strip at dx = 1 mm).
DAMAGE_FRONT = 0.25


def poisson(model: str) -> float:
    return 0.25 if model == "pmb" else 0.3


def geometry(m: float, dx: float, height_horizons: float = 6.0) -> dict:
    delta = m * dx
    cells = 2 * round(height_horizons * delta / dx / 2)  # even: the crack on a cell face
    h = cells * dx
    return {"dx": dx, "delta": delta, "H": h, "L": 5 * h, "l0": 2 * h,
            "grip": math.ceil(delta / dx) * dx,
            "slab": math.ceil((delta + 0.87 * dx) / dx) * dx}


def strip_case(model: str, dim: int, influence: str, m: float, angle: float, dx: float,
               calibration: str = "none", height_horizons: float = 6.0,
               g_end: float = G_END, transits: float = TRANSITS, nu: float | None = None,
               law: str = "brittle", softening_ratio: float = 4.0) -> tuple[dict, dict]:
    g = geometry(m, dx, height_horizons)
    nu = poisson(model) if nu is None else nu
    # Far ahead: uniaxial stress in y (sigma_xx = 0, plane strain), so the stress along the
    # crack (the T-stress) is zero: the grips hold y only and slide in x.
    mod = E / (1 - nu ** 2)
    h, length, grip = g["H"], g["L"], g["grip"]
    c_p = math.sqrt(mod / RHO)
    t_ramp = transits * h / c_p
    strain = lambda gr: math.sqrt(2 * gr * GC / (mod * h))  # noqa: E731
    e0, e1 = strain(G_START), strain(g_end)
    velocity = (e1 - e0) * h / t_ramp
    lo = [0.0, 0.0] + ([0.0] if dim == 3 else [])
    hi = [length, h] + ([g["slab"]] if dim == 3 else [])
    box = lambda y0, y1: {"box": {"min": [lo[0] - dx, y0] + lo[2:], "max": [hi[0] + dx, y1] + hi[2:]}}  # noqa: E731
    gradient = [[0.0] * dim for _ in range(dim)]
    gradient[1][1] = e0
    gradient[0][0] = -nu / (1 - nu) * e0  # the lateral contraction of sigma_xx = 0
    mat = {"model": model, "density": RHO, "youngs_modulus": E, "poisson_ratio": nu,
           "influence": influence, "fracture_energy": GC, "fracture_calibration": calibration}
    if law == "bilinear":  # fracture_law: bilinear, the softening branch s_1 / s_0 = softening_ratio
        mat.update({"fracture_law": "bilinear", "softening_ratio": softening_ratio})
    held = ["y"] + (["z"] if dim == 3 else [])
    case = {"dimension": dim,
            "discretization": {"spacing": dx, "horizon": m},
            "materials": {"solid": mat},
            "bodies": [{"name": "strip", "material": "solid",
                        "region": {"box": {"min": lo, "max": hi}},
                        "initial_displacement_gradient": gradient}],
            "boundary_conditions": [
                {"name": "bottom", "region": box(-dx, grip), "fixed": held},
                {"name": "top", "region": box(h - grip, h + dx), "velocity": {"y": velocity},
                 **({"fixed": ["z"]} if dim == 3 else {})},
                # one column of the lower grip at the free end holds x (no rigid sliding)
                {"name": "anchor", "region": {"box": {"min": [lo[0] - dx, -dx] + lo[2:], "max": [lo[0] + dx, grip] + hi[2:]}},
                 "fixed": ["x"]}],
            "time": {"end_time": t_ramp},
            "output": {"frame_every": 0, "series_every": 0},
            "probes": [{"name": "crack", "field": "damage_front", "point": [0.0, h / 2] + ([0.0] if dim == 3 else []),
                        "direction": [1, 0] + ([0] if dim == 3 else []), "threshold": DAMAGE_FRONT}]}
    if dim == 2:
        case["thickness"] = 1.0
        case["discretization"]["lattice_angle"] = angle
        case["precracks"] = [{"segment": [[-1.0, h / 2], [g["l0"], h / 2]]}]
    else:
        case["boundary_conditions"].append({"name": "plane_strain", "region": box(-dx, h + dx), "fixed": ["z"]})
        case["symmetry_planes"] = [{"axis": "z", "position": 0.0}, {"axis": "z", "position": g["slab"]}]
        case["precracks"] = [{"rectangle": {"corner": [-1.0, h / 2, -1.0], "edge1": [1.0 + g["l0"], 0, 0],
                                            "edge2": [0, 0, 2.0 + g["slab"]]}}]
    info = dict(g, model=model, dimension=dim, influence=influence, m=m, angle=angle, nu=nu,
                modulus=mod, t_ramp=t_ramp, velocity=velocity, e0=e0, calibration=calibration, law=law,
                softening_ratio=softening_ratio if law == "bilinear" else 0.0, height_horizons=height_horizons)
    return case, info


def run_steps(path: Path, perifrac: Path) -> int:
    """The number of steps the case at path will run (from `perifrac check`)."""
    check = subprocess.run([str(perifrac), "check", str(path)], capture_output=True, text=True)
    if check.returncode != 0:
        raise RuntimeError(check.stderr + check.stdout)
    line = next(x for x in check.stdout.splitlines() if x.startswith("stable dt"))
    return int(line.split(",")[-1].split()[0])


def run_strip(case: dict, info: dict, out: Path, perifrac: Path, frames: int = 120) -> dict:
    """Runs the strip (or reuses a finished run of the same case in out) and evaluates it."""
    path = out / "strip.yaml"
    summary = out / "run" / "summary.json"
    # An interrupted (SIGTERM) or otherwise unfinished run is not reused: only the endings the
    # caller accepts (exit 0 completed, exit 3 failed after the onset).
    finished = summary.exists() and json.loads(summary.read_text()).get("status") in ("completed", "failed")
    if path.exists() and finished:
        old = yaml.safe_load(path.read_text())
        old.pop("output", None)
        if old == {k: v for k, v in case.items() if k != "output"}:
            return evaluate(out / "run", info)
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    steps = run_steps(path, perifrac)
    case["output"] = {"frame_every": max(1, steps // frames), "series_every": max(1, steps // 2000),
                      "fields": ["strain_energy_density", "volume", "displacement", "damage"]}
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    proc = subprocess.run([str(perifrac), "run", str(path), "-o", str(out / "run"), "--overwrite", "--threads", "1"],
                          capture_output=True, text=True)
    if proc.returncode not in (0, 3):
        raise RuntimeError(proc.stderr[-3000:])
    return evaluate(out / "run", info)


def read_frame(path: Path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(str(path))
    r.Update()
    o = r.GetOutput()
    xyz = vtk_to_numpy(o.GetPoints().GetData())
    pd = o.GetPointData()
    return xyz, {pd.GetArrayName(k): vtk_to_numpy(pd.GetArray(k)) for k in range(pd.GetNumberOfArrays())}


def frame_list(out: Path) -> list[tuple[float, Path]]:
    """(time, file) of every frame, from the .pvd collection."""
    import re

    pvd = next(out.glob("*.pvd"))
    found = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd.read_text())
    return [(float(t), out / f) for t, f in found]


def evaluate(out: Path, info: dict) -> dict:
    s = np.genfromtxt(out / "series.csv", delimiter=",", names=True)
    summary = json.loads((out / "summary.json").read_text())
    h, dx, delta = info["H"], info["dx"], info["delta"]
    depth = 1.0 if info["dimension"] == 2 else info["slab"]
    width = h / 2
    ahead_x, behind_x = 4.0 * h, 1.0 * h
    times, ahead, behind, tips = [], [], [], []
    for time, f in frame_list(out):
        xyz, fields = read_frame(f)
        ref = xyz - fields["displacement"]
        energy = fields["strain_energy_density"] * fields["volume"]
        times.append(time)
        # The tip for D: damaged points along the crack line, away from the far end (whose
        # surface points, with small families, are damaged by the waves before the crack
        # arrives; the damage_front probe sees them too).
        line = (np.abs(ref[:, 1] - h / 2) <= 2 * dx) & (ref[:, 0] < info["L"] - 2 * delta) & \
               (fields["damage"] >= DAMAGE_FRONT)
        tips.append(float(ref[line, 0].max()) if line.any() else 0.0)
        for centre, dest in ((ahead_x, ahead), (behind_x, behind)):
            sel = np.abs(ref[:, 0] - centre) < width / 2
            dest.append(float(energy[sel].sum()) / (width * depth))
    t_frames = np.array(times)
    g_frames = np.array(ahead) - np.array(behind)
    t = s["time"]
    advance = s["crack_length"] - info["l0"]
    result = {k: info.get(k) for k in ("model", "dimension", "influence", "m", "angle", "dx", "nu", "calibration",
                                       "law", "softening_ratio", "height_horizons")}
    result.update(points=summary["points"], steps=summary["steps"], wall_seconds=summary["wall_seconds"],
                  status=summary["status"])
    dissipated = s["external_work"] - s["strain_energy"] - s["kinetic_energy"]

    # The band energies carry the waves of the released pre-strain (a few per cent of G).
    # Quasi-statically the far field is uniaxial stress growing linearly in time, so
    # sqrt(G) is linear in t: fit it over the frames before the tip moves (after the first
    # tenth of the ramp) and read G from the fit.
    moved = np.nonzero(advance >= 2 * dx)[0]  # the onset (at_advance(2 dx) below)
    t_moved = float(t[moved[0]]) if moved.size else float(t[-1])
    fit = (t_frames > 0.1 * info["t_ramp"]) & (t_frames <= t_moved)
    if fit.sum() >= 3:
        slope, intercept = np.polyfit(t_frames[fit], np.sqrt(np.maximum(g_frames[fit], 0)), 1)
        g_of_t = lambda x: (intercept + slope * x) ** 2  # noqa: E731
        result["g_fit_rms"] = float(np.sqrt(np.mean((g_of_t(t_frames[fit]) - g_frames[fit]) ** 2))) / GC
    else:
        g_of_t = lambda x: float(np.interp(x, t_frames, g_frames))  # noqa: E731

    def at_advance(a: float):
        idx = np.nonzero(advance >= a)[0]
        if not idx.size:
            return None
        k = idx[0]
        return float(t[k]), float(g_of_t(t[k])) / GC, k

    # Growth from the tip, not damage elsewhere (a spurious band near a grip or the end
    # shows as a first damage front far from l0): such a run is not a measurement.
    damaged = np.nonzero(s["crack_length"] > 0)[0]
    result["valid"] = bool(damaged.size and advance[damaged[0]] <= 2 * delta)
    onset = at_advance(2 * dx)
    growth = at_advance(ADVANCE_GROWTH * delta)
    steady = at_advance(ADVANCE_STEADY * delta)
    first = np.nonzero(s["broken_bonds"] > 0)[0]
    result["g_end_ratio"] = float(g_frames[-1]) / GC
    if first.size:
        result["beta_first_bond"] = math.sqrt(max(0.0, float(g_of_t(t[first[0]])) / GC))
    if onset:
        result["beta_onset"] = math.sqrt(onset[1])
    if growth:
        result["beta"] = math.sqrt(growth[1])
    if steady:
        result["beta_4delta"] = math.sqrt(steady[1])
        result["t_steady"] = steady[0]
        # crack speed over the growth to steady, as a fraction of the shear wave speed
        c_s = math.sqrt(E / (2 * (1 + info["nu"])) / RHO)
        result["speed_over_cs"] = (ADVANCE_STEADY * delta - 2 * dx) / max(steady[0] - onset[0], 1e-30) / c_s
    # D: dissipated per crack area while the tip (from the frames) runs from one horizon past
    # l0 to 2 H short of the far end.
    tip = np.maximum.accumulate(np.array(tips))
    run = np.nonzero((tip >= info["l0"] + delta) & (tip <= info["L"] - 2 * h))[0]
    if run.size >= 2 and tip[run[-1]] - tip[run[0]] > 2 * delta:
        f1, f2 = run[0], run[-1]
        diss = np.interp(t_frames[[f1, f2]], t, dissipated)
        result["D_over_Gc"] = float(diss[1] - diss[0]) / ((tip[f2] - tip[f1]) * depth) / GC
    return result
