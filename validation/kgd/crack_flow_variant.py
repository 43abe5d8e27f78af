"""The KGD check's crack-flow run (issue 17, part 1): the paper's specimen and confinement
with the fluid carried in the crack by the lubrication model (coupling.crack_flow:
lubrication, docs/coupling.md "Crack flow") and the calibrated fracture criterion
(fracture_calibration: lattice, docs/fracture-calibration.md) of softening bonds, instead of fluid points pushed
down a tube into a 4 mm notch.

What changes from case.yaml (the paper's method, kept and reported beside it):
  - the notch is a cut 10 mm deep from the top face (the same precrack line, no 4 mm void):
    the crack flow lives on broken and cut bonds, and a void 2 spacings wide holds no cell;
    the tube's rigid strips go with it;
  - water (rho0 1000, c0 1500 m/s, mu 1e-3 Pa s) has no points: it is fed into the crack
    cell at the top of the notch at the paper's rate, crack_injection_rate = 0.2 m/s x 4 mm
    x thickness = 8e-4 m^3/s (one wing; the check's consistent reading q = 2 x that);
    K_m = K' / (E'^3 mu' q)^(1/4) = 7.9 (toughness-dominated: K_m > 4);
  - fracture_calibration: lattice (the paper's criterion: none) and fracture_law: bilinear
    (softening bonds, beyond the paper: the crack grows a row at a time instead of in bursts
    that the water then refills slowly; check --law brittle runs the brittle bonds instead).
Length: the crack cells' reach from the inlet (crack_reach: the deepest broken or cut
nearest-neighbour bond), not a damage threshold; pressure: the inlet cell's.
"""
from __future__ import annotations

import copy

import numpy as np

from finite_body_reference import finite_body_kgd, load_table

DEPTH, NOTCH, CENTRE, TOP = 0.15, 0.01, 0.1, 0.15
WATER = {"name": "water", "rho0": 1000, "sound_speed": 1500, "viscosity": 1e-3}


def crack_flow_variant(case: dict, law: str = "bilinear") -> dict:
    """The crack-flow case from the paper's case (after with_spacing), with bonds of `law`."""
    c = copy.deepcopy(case)
    specimen = next(b for b in c["bodies"] if b["name"] == "specimen")
    specimen["region"] = {"box": {"min": [0, 0], "max": [0.2, DEPTH]}}
    c["bodies"] = [specimen]
    c["precracks"] = [{"segment": [[CENTRE, TOP - NOTCH], [CENTRE, TOP + 0.05]]}]
    for mat in c["materials"].values():
        mat["fracture_calibration"] = "lattice"
        if law == "bilinear":
            mat["fracture_law"] = "bilinear"
    fluid = c["fluids"][0]
    notch_width = fluid["region"]["box"]["max"][0] - fluid["region"]["box"]["min"][0]
    speed = abs(float(fluid["inflow"]["velocity"][1]))
    c["fluids"] = [dict(WATER)]
    c["coupling"] = {"crack_flow": "lubrication", "crack_inlet": [CENTRE, TOP],
                     "crack_injection_rate": speed * notch_width * float(c["thickness"])}
    c["probes"] = [p for p in c["probes"] if p["field"] == "damage_front"]
    return c


def evaluate_crack_flow(res: dict, k_ic: float, kgd, confinement) -> dict:
    """Metrics of a crack-flow KGD run (flat; see check's docstring); kgd and confinement
    are check's (the infinite-plane solution, the case's confining stress)."""
    c, s = res["case"], res["series"]
    mat = next(iter(c["materials"].values()))
    e, nu = float(mat["youngs_modulus"]), float(mat["poisson_ratio"])
    sigma = confinement(c)
    e_prime, k_prime = e / (1 - nu ** 2), 4 * np.sqrt(2 / np.pi) * k_ic
    t, p = s["time"], s["crack_inlet_pressure"]
    length = np.maximum(NOTCH, s["crack_reach"])
    rate = float(c["coupling"]["crack_injection_rate"]) / float(c["thickness"])
    dx = float(c["discretization"]["spacing"])
    grown = np.nonzero(length > NOTCH + 3 * dx)[0]
    first = grown[0] if grown.size else len(t) - 1
    peak = int(np.argmax(p[: first + 1]))  # breakdown: the pressure maximum before growth
    reach = np.nonzero(length >= 0.8 * DEPTH)[0]
    last = reach[0] if reach.size else len(t) - 1
    w = slice(peak, last + 1)
    m = {"rate_per_thickness": rate, "t_peak": float(t[peak]), "p_peak": float(p[peak]),
         "t_window_end": float(t[last]), "window_rows": int(last + 1 - peak),
         "final_length": float(length[-1]), "fluid_reach_final": float(s["crack_fluid_reach"][-1])}
    l_f, p_f = finite_body_kgd(t[w], rate, e_prime, k_ic)
    ok = np.isfinite(l_f)
    m["finite_body_rows"] = int(ok.sum())
    m["length_rel_error"] = float(np.mean(np.abs(length[w][ok] - l_f[ok]) / l_f[ok]))
    m["pressure_rel_error"] = float(np.mean(np.abs(p[w][ok] - sigma - p_f[ok]) / p_f[ok]))
    for tag, q in (("_infinite", 2 * rate), ("_infinite_paper", rate)):
        l_a, p_a, _ = kgd(t[w], q, e_prime, k_prime)
        m["length_rel_error" + tag] = float(np.mean(np.abs(length[w] - l_a) / l_a))
        m["pressure_rel_error" + tag] = float(np.mean(np.abs(p[w] - sigma - p_a) / p_a))
    # The toughness the run grew at: K = p_net k(l) with the specimen's k(l) = K/p (FE) at the
    # run's own length; its median over the window after breakdown (the growth, not the onset).
    table = load_table()
    k_of_l = np.interp(length, table[:, 0], table[:, 2]) * np.sqrt(np.pi * length)
    growth = slice(first, last + 1)
    m["growth_toughness_ratio"] = float(np.median((p[growth] - sigma) * k_of_l[growth] / k_ic))
    m["breakdown_toughness_ratio"] = float((p[peak] - sigma) * k_of_l[peak] / k_ic)
    injected, stored = s["crack_injected_volume"], s["crack_stored_volume"]
    m["mass_balance_rel_error"] = float((stored[-1] - injected[-1]) / injected[-1])
    m["compressed_volume_fraction"] = float(s["crack_compressed_volume"][-1] / stored[-1])
    m["fluid_lag_final"] = float(length[-1] - max(NOTCH, s["crack_fluid_reach"][-1]))
    summ = res["summary"]
    m["wall_seconds"] = float(summ["wall_seconds"])
    m["solid_points"], m["steps"] = summ["points"], summ["steps"]
    m["point_steps"] = summ["points"] * summ["steps"]
    m["point_steps_per_second"] = m["point_steps"] / max(m["wall_seconds"], 1e-9)
    res.update(e_prime=e_prime, k_prime=k_prime, k_ic=k_ic, rate=rate, window=w, sigma=sigma,
               pressure_series=p, length_series=length, length_label="crack reach (broken bonds)",
               fluid_front_series=np.maximum(NOTCH, s["crack_fluid_reach"]))
    l_end, _, w0_end = kgd(np.array([t[-1]]), 2 * rate, e_prime, k_prime)
    depth = np.linspace(0, l_end[0], 100)
    res["opening_reference"] = (depth, w0_end[0] * np.sqrt(np.clip(1 - (depth / l_end[0]) ** 2, 0, 1)))
    return m
