#!/usr/bin/python3
"""Reference solutions of the plane-strain KGD hydraulic fracture (issue 17, part 3).

Conventions (the same as validation/kgd/check and shared/reference/analytic.md):
  * an infinite, impermeable, linear elastic plane; a straight fracture of half-length l
    (tip to tip 2 l), fed at its centre x = 0 by a Newtonian fluid at the rate q [m^2/s]
    per unit thickness INTO BOTH WINGS TOGETHER (each wing takes q / 2);
  * x is the distance from the inlet along one wing (0 <= x <= l); every profile is even
    in x; xi = x / l;
  * w is the full opening (both faces), p the net pressure (fluid pressure minus the
    closing stress), no fluid lag (the fluid reaches the tip), no leak-off;
  * E' = E / (1 - nu^2),  K' = 4 sqrt(2/pi) K_IC,  mu' = 12 mu;
  * lubrication (cubic law):  dw/dt = (1/mu') d/dx (w^3 dp/dx);
    elasticity:  p(x) = -(E' / (4 pi)) PV int_{-l}^{l} (dw/ds) ds / (s - x);
    volume:      2 int_0^l w dx = q t;    propagation:  K_I = K_IC.
  The benchmark (validation/kgd/case.yaml) grows ONE wing down from the top face (held in
  y, a symmetry plane) fed at Q per unit thickness: it is one wing of this fracture with
  q = 2 Q (the "consistent reading" of validation/kgd/check), l the depth of the crack.

Two limits ("vertices") of the solution are given, with the dimensionless toughness
  K_m = K' / (E'^3 mu' q)^(1/4)      (time-independent for the plane-strain KGD)
telling which applies: K_m = 0 is the viscosity-dominated M-vertex, K_m -> infinity the
toughness-dominated K-vertex. Detournay (2004) places the viscosity-dominated regime at
K_m < ~1 and the toughness-dominated one at K_m > ~4. small_toughness_correction() gives
the first correction in K_m (Garagash & Detournay 2005): the M-vertex length is 0.34 % too
long at K_m = 0.5 and 3 % at K_m = 1.

K-vertex (zero viscosity; uniform pressure, elliptic opening; Spence & Sharp 1985,
Detournay 2004):
  l = (2 / pi^(2/3)) (E' q t / K')^(2/3),  p = (pi^(1/3) / 8) (K'^4 / (E' q t))^(1/3),
  w(x) = w0 sqrt(1 - xi^2),  w0 = pi^(-1/3) (K'^2 q t / E'^2)^(1/3)  (= 4 p l / E').

M-vertex (zero toughness; Adachi & Detournay 2002; Detournay 2004; Garagash & Detournay
2005): with the viscosity scaling
  eps = (mu' / (E' t))^(1/3),   L = (E' q^3 t^4 / mu')^(1/6),
  l = gamma_m L,   w = eps L Omega(xi) = eps L gamma_m Omegabar(xi),   p = eps E' Pi(xi),
so l ~ t^(2/3), w ~ t^(1/3), p ~ t^(-1/3). In these variables the problem is, for
0 <= xi < 1 (Omegabar = Omega / gamma_m, which removes gamma_m from it):
  Pi(xi) = -(1 / (4 pi)) PV int_{-1}^{1} Omegabar'(s) ds / (s - xi)            (elasticity)
  Omegabar^3 dPi/dxi = -[(2/3) xi Omegabar + int_xi^1 Omegabar ds]              (lubrication,
          integrated once from the tip; at xi = 0 it is the inlet flux q / 2)
  gamma_m = (2 int_0^1 Omegabar dxi)^(-1/2)                                     (volume)
  Omegabar -> sqrt(3) (1 - xi^2)^(2/3) at the tip                               (zero toughness:
          w -> beta_m (mu' V / E')^(1/3) (l - x)^(2/3), beta_m = 2^(1/3) 3^(5/6), V = dl/dt)
This module solves it (m_vertex()) by least-squares collocation on a basis that holds the
solution's non-smooth parts exactly:
  * Omega*(xi) = 4 sqrt(1 - xi^2) + 2 xi^2 ln[(1 - sqrt(1 - xi^2)) / (1 + sqrt(1 - xi^2))],
    whose pressure is 2 - pi |xi| (the inlet kink of the pressure; Adachi & Detournay);
  * Omega**(xi) = (4/pi) [(xi^2/2 - 1) sqrt(1 - xi^2) + (xi^4/4) ln((1 + s)/(1 - s))],
    s = sqrt(1 - xi^2), whose pressure is |xi|^3 - 4 / (3 pi) (the next inlet term);
  * (1 - xi^2)^(2/3) C_2n^(7/6)(xi), n < 8 (the tip's 2/3 power times even polynomials);
  * (1 - xi^2)^a1 C_2n^(a1 + 1/2)(xi), n < 4, a1 = 1.585788 the first tip correction
    exponent of the zero-toughness crack (a root of a (1 - a) cot(pi a) = 4 / (9 sqrt 3),
    the linearised tip problem; the same equation's root 0.138673 is the exponent h of
    Garagash & Detournay's small-toughness correction, which checks it).
The pressure of each term is exact: the finite Hilbert transform of Jacobi weight times
Jacobi polynomial (Tricomi), with Gauss hypergeometric functions (scipy). The collocation
residual is the relative flux residual 1 + Omegabar^3 Pi' / [(2/3) xi Omegabar +
int_xi^1 Omegabar] (the fluid flux that the cubic law carries against the flux that mass
balance needs, both exact in the basis), on 66 Chebyshev points of (0, 1), with the tip
coefficient held at sqrt(3).

Result (printed by `kgd_solutions.py`, checked by test_kgd_solutions.py):
  gamma_m = 0.615411, Omega_m(0) = 1.125835 (Omegabar(0) = 1.829404), Pi_m(0) = 0.544818
  (each to within 3e-7 of the solutions with 6+3 and 10+5 family terms),
  Omega(0) Pi(0) = 0.613375, Omega(0)^2 / gamma_m = 2.0596; Pi(0.05) = 0.534129, the mean of
  Pi over 0 <= xi <= 0.05 0.539460, over the whole crack 0.363892; largest relative flux
  residual on [0, 0.9999] 1.5e-4 (at the inlet).
Published: gamma_m = 0.61524 (Adachi & Detournay 2002, quoted by Garagash & Detournay 2005),
0.616 (the zeroth-order approximation, Detournay 2004); the 3-term series of Garagash &
Detournay (2005, appendix D): Omega(0) = 1.1329, Pi(0) = 0.5469; w(0)^2 = 2.1 (mu' q / E')^(1/2) l
and w(0) p(0) = 0.62 (mu' q E')^(1/2) (shared/reference/analytic.md). The net pressure of
the KGD M-vertex is finite at the inlet (the logarithmic singularity there belongs to the
radial fracture); it falls to -infinity as (1 - xi)^(-1/3) at the tip.

usage: kgd_solutions.py [--write-profile]    prints the constants against the published
       values and the proposed viscosity-regime case (CASE) with its table; --write-profile
       rewrites m_vertex_profile.csv (xi, Omega, Pi, Omegabar) beside this file.
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

HERE = Path(__file__).resolve().parent
PROFILE_CSV = HERE / "m_vertex_profile.csv"

# Published constants, for comparison only (nothing below uses them).
PUBLISHED = {
    "gamma_m": (0.61524, "Adachi & Detournay 2002, IJNAMG 26:579; Garagash & Detournay 2005, JAM 72:916"),
    "gamma_m0": (0.616, "Detournay 2004, Int. J. Geomech. 4:35 (zeroth-order M-vertex)"),
    "Omega_m0_3term": (0.61524 * (3 ** 0.5 - 0.15601 + 2 * 0.13264),
                       "Garagash & Detournay 2005, app. D, 3-term series at xi = 0"),
    "Pi_m0_3term": (0.475449 - 0.061178 + 2 * 0.066322, "Garagash & Detournay 2005, app. D"),
    "w0_sq_over_l": (2.1, "analytic.md: w(0)^2 = 2.1 (mu' q / E')^(1/2) l"),
    "w0_p0": (0.62, "analytic.md: w(0) p(0) = 0.62 (mu' q E')^(1/2)"),
    "h_small_K": (0.13867, "Garagash & Detournay 2005: small-K correction ~ (1 - xi^2)^h"),
}
# Adachi & Detournay (2002) 7-term series in Omegabar (as tabulated in the KGDSolutions
# Mathematica package of the EPFL Geo-Energy Lab): B Omega* + sum_j A_j (1 - xi^2)^(2/3)
# C_{2j-2}^(1/6)(xi). Used only by the tests, to compare profiles.
AD2002_A = (1.61750, 0.39650, 1.00297e-2, 1.06179e-2, -2.97947e-3, -0.74268e-3, -1.34675e-3)
AD2002_B = 0.06858
# Garagash & Detournay (2005) first-order small-toughness correction (M-scaling):
# gamma = gamma_m + e gamma_1, Omegabar = Omegabar_m + e Omegabar_1, Pi = Pi_m + e Pi_1,
# e = 0.1076 K_m^3.16796 (3.16796 = 4 - 6 h); gamma_1 = -0.17475; at xi = 0:
# Omegabar_1(0) = a11 + a12 + 2 a14 = 0.752028, Pi_1(0) = b11 + b12 + 2 b14 = 0.096834.
GD2005_SMALL_K = {"B": 0.1076, "b": 3.16796, "gamma_1": -0.17475,
                  "omegabar_1_0": 0.908354 + 0.025574 + 2 * -0.09095,
                  "pi_1_0": 0.170654 + 0.017132 + 2 * -0.045476}

BETA_M = 2 ** (1 / 3) * 3 ** (5 / 6)  # M-vertex tip: w = BETA_M (mu' V / E')^(1/3) (l - x)^(2/3)


# ---------------------------------------------------------------------------------------
# Material groups and the dimensionless toughness

def plane_strain_modulus(E: float, nu: float) -> float:
    """E' = E / (1 - nu^2) [Pa]."""
    return E / (1 - nu ** 2)


def k_prime(K_IC: float) -> float:
    """K' = 4 sqrt(2/pi) K_IC [Pa m^0.5]."""
    return 4 * np.sqrt(2 / np.pi) * K_IC


def mu_prime(mu: float) -> float:
    """mu' = 12 mu [Pa s]."""
    return 12 * mu


def dimensionless_toughness(E: float, nu: float, K_IC: float, mu: float, q: float) -> float:
    """K_m = K' / (E'^3 mu' q)^(1/4), q the total rate per unit thickness (both wings).
    Time-independent for the plane-strain KGD. K_m < ~1: viscosity-dominated (M-vertex),
    K_m > ~4: toughness-dominated (K-vertex) (Detournay 2004)."""
    return k_prime(K_IC) / (plane_strain_modulus(E, nu) ** 3 * mu_prime(mu) * q) ** 0.25


def small_toughness_correction(K_m: float) -> dict:
    """Relative change of the length, the mouth opening and the inlet net pressure from the
    M-vertex (K_m = 0) to toughness K_m, at first order in e = 0.1076 K_m^3.168 (Garagash &
    Detournay 2005, J. Appl. Mech. 72:916; their series, cited, not re-derived here: its
    exponents h = 0.13867 and 4 - 6 h are checked by test_kgd_solutions.py, and its gamma_1
    against the volume of its own Omegabar_1). Valid for K_m <= ~1. The correction is
    taken relative to the published M-vertex values it belongs with (gamma_m = 0.61524 and
    the 3-term Omega(0), Pi(0))."""
    c = GD2005_SMALL_K
    e = c["B"] * K_m ** c["b"]
    g0 = PUBLISHED["gamma_m"][0]
    omb0 = PUBLISHED["Omega_m0_3term"][0] / g0
    pi0 = PUBLISHED["Pi_m0_3term"][0]
    return {"epsilon": e,
            "length": e * c["gamma_1"] / g0,
            "mouth_opening": e * (c["gamma_1"] * omb0 + g0 * c["omegabar_1_0"]) / (g0 * omb0),
            "inlet_pressure": e * c["pi_1_0"] / pi0,
            "valid": bool(K_m <= 1.0)}


# ---------------------------------------------------------------------------------------
# M-vertex: the similarity solution, solved in m_vertex.py

from m_vertex import MVertex, _tricomi, m_vertex, solve_m_vertex, tip_correction_exponents  # noqa: E402,F401


# ---------------------------------------------------------------------------------------
# Dimensional solutions

@dataclass(frozen=True)
class KGDSolution:
    """A vertex solution at time(s) t. Scalars are arrays when t is. x in opening(x),
    pressure(x) is the distance from the inlet (|x| used; broadcast against t).
      length                 half-length l [m] (the depth of the benchmark's one wing)
      mouth_opening          w(0) [m]
      net_pressure_inlet     p(0) [Pa] (finite for the KGD, also for the M-vertex)
      net_pressure_mean      mean of p over the crack [Pa]
      net_pressure_xi05      p at x = 0.05 l [Pa]
      net_pressure_inner5    mean of p over 0 <= x <= 0.05 l [Pa]
    """
    regime: str
    t: np.ndarray
    length: np.ndarray
    mouth_opening: np.ndarray
    net_pressure_inlet: np.ndarray
    net_pressure_mean: np.ndarray
    net_pressure_xi05: np.ndarray
    net_pressure_inner5: np.ndarray
    _opening: Callable = field(repr=False)
    _pressure: Callable = field(repr=False)

    def opening(self, x):
        """w(x) [m], 0 beyond the tip."""
        return self._opening(np.asarray(x, dtype=float))

    def pressure(self, x):
        """p(x) [Pa], nan beyond the tip."""
        return self._pressure(np.asarray(x, dtype=float))


def toughness_vertex(E: float, nu: float, K_IC: float, q: float, t) -> KGDSolution:
    """K-vertex (zero viscosity): uniform net pressure (inlet = mean = everywhere),
    elliptic opening. q: total rate per unit thickness into both wings [m^2/s]."""
    t = np.asarray(t, dtype=float)
    ep, kp = plane_strain_modulus(E, nu), k_prime(K_IC)
    l = 2 / np.pi ** (2 / 3) * (ep * q * t / kp) ** (2 / 3)
    p = np.pi ** (1 / 3) / 8 * (kp ** 4 / (ep * q * t)) ** (1 / 3)
    w0 = np.pi ** (-1 / 3) * (kp ** 2 * q * t / ep ** 2) ** (1 / 3)

    def opening(x):
        xi = np.abs(x) / l
        return np.where(xi < 1, w0 * np.sqrt(np.clip(1 - xi * xi, 0, None)), 0.0)

    def pressure(x):
        return np.where(np.abs(x) <= l, p + 0 * x, np.nan)

    return KGDSolution("K", t, l, w0, p, p, p, p, opening, pressure)


def viscosity_scales(E: float, nu: float, mu: float, q: float, t):
    """(eps, L) = ((mu'/(E' t))^(1/3), (E' q^3 t^4 / mu')^(1/6))."""
    t = np.asarray(t, dtype=float)
    ep, mp = plane_strain_modulus(E, nu), mu_prime(mu)
    return (mp / (ep * t)) ** (1 / 3), (ep * q ** 3 * t ** 4 / mp) ** (1 / 6)


def viscosity_vertex(E: float, nu: float, mu: float, q: float, t) -> KGDSolution:
    """M-vertex (zero toughness), from the similarity solution m_vertex(): l = gamma_m L,
    w = eps L Omega(x / l), p = eps E' Pi(x / l). q: total rate into both wings [m^2/s]."""
    mv = m_vertex()
    t = np.asarray(t, dtype=float)
    ep = plane_strain_modulus(E, nu)
    eps, L = viscosity_scales(E, nu, mu, q, t)
    l, ws, ps = mv.gamma * L, eps * L, eps * ep
    pi0, pi05 = float(mv.pi(0.0)), float(mv.pi(0.05))
    return KGDSolution(
        "M", t, l, ws * float(mv.omega(0.0)), ps * pi0, ps * mv.pi_mean, ps * pi05,
        ps * mv.pi_inner_mean(0.05),
        lambda x: ws * mv.omega(np.abs(x) / l),
        lambda x: ps * mv.pi(np.abs(x) / l))


# ---------------------------------------------------------------------------------------
# The proposed viscosity-regime case of validation/kgd_viscosity

# The benchmark's block, notch, tube and inflow (validation/kgd/case.yaml), PMMA's E and nu,
# a viscous fluid and half PMMA's toughness (README.md, "The case"). Q is the sim's rate per
# unit thickness into its one wing; the KGD formulas take q = 2 Q.
CASE = {"E": 2.8e9, "nu": 0.37, "K_IC": 0.94e6, "mu": 10.0, "Q_wing": 0.0008,
        "end_time": 0.04, "times": (0.005, 0.01, 0.02, 0.03, 0.04), "notch": 0.01,
        "confinement": 1e6}


def case_table(case: dict = CASE, times=None) -> list[dict]:
    """Rows (t, l, w0, p(0), p(notch), p(0.05 l), K-vertex l and p) of the case."""
    q = 2 * case["Q_wing"]
    times = np.asarray(case["times"] if times is None else times, dtype=float)
    m = viscosity_vertex(case["E"], case["nu"], case["mu"], q, times)
    k = toughness_vertex(case["E"], case["nu"], case["K_IC"], q, times)
    rows = []
    for i, t in enumerate(times):
        mi = viscosity_vertex(case["E"], case["nu"], case["mu"], q, t)
        rows.append({"t": t, "l": m.length[i], "w0": m.mouth_opening[i],
                     "p0": m.net_pressure_inlet[i], "p_notch": float(mi.pressure(case["notch"])),
                     "p_xi05": m.net_pressure_xi05[i], "p_inner5": m.net_pressure_inner5[i],
                     "l_K": k.length[i], "p_K": k.net_pressure_inlet[i]})
    return rows


def write_profile(path: Path = PROFILE_CSV, n: int = 201) -> None:
    """Tabulate Omega, Pi, Omegabar at xi = 0, 0.005, ..., 0.995 and 9 points to 1 - 1e-4."""
    mv = m_vertex()
    xi = np.concatenate([np.linspace(0, 1, n)[:-1], 1 - np.geomspace(4e-3, 1e-4, 9)])
    with open(path, "w") as f:
        f.write(f"# KGD M-vertex (zero toughness), viscosity scaling: l = gamma_m L, w = eps L Omega(xi), "
                f"p = eps E' Pi(xi), eps = (mu'/(E' t))^(1/3), L = (E' q^3 t^4/mu')^(1/6), mu' = 12 mu, "
                f"q total into both wings, xi = x/l; gamma_m = {mv.gamma:.6f}; Omegabar = Omega/gamma_m; "
                f"validation/kgd_viscosity/kgd_solutions.py\n")
        f.write("xi,Omega,Pi,Omegabar\n")
        for x in xi:
            f.write(f"{x:.10f},{float(mv.omega(x)):.12e},{float(mv.pi(x)):.12e},{float(mv.omega_bar(x)):.12e}\n")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--write-profile", action="store_true")
    args = ap.parse_args()
    mv = m_vertex()
    h, a1 = tip_correction_exponents()
    print("M-vertex (KGD, zero toughness), solved here vs published")
    print(f"  gamma_m        {mv.gamma:.6f}   published {PUBLISHED['gamma_m'][0]} (A&D 2002), "
          f"{PUBLISHED['gamma_m0'][0]} (zeroth order)")
    print(f"  Omega_m(0)     {float(mv.omega(0)):.6f}   3-term series {PUBLISHED['Omega_m0_3term'][0]:.4f}")
    print(f"  Pi_m(0)        {float(mv.pi(0)):.6f}   3-term series {PUBLISHED['Pi_m0_3term'][0]:.4f}")
    print(f"  Pi_m(0.05)     {float(mv.pi(0.05)):.6f}   mean over xi<0.05 {mv.pi_inner_mean():.6f}   "
          f"mean over crack {mv.pi_mean:.6f}")
    print(f"  w0^2/(l sqrt(mu'q/E'))  {float(mv.omega(0)) ** 2 / mv.gamma:.4f}   published 2.1")
    print(f"  w0 p0/sqrt(mu'qE')      {float(mv.omega(0)) * float(mv.pi(0)):.4f}   published 0.62")
    print(f"  tip coefficient {mv.tip_coefficient:.6f} (sqrt 3 = {np.sqrt(3):.6f}); exponents h = {h:.6f} "
          f"(published 0.13867), a1 = {a1:.6f}")
    print(f"  max relative flux residual on [0, 0.9999]: {mv.max_flux_residual:.2e}")
    c = CASE
    q = 2 * c["Q_wing"]
    km = dimensionless_toughness(c["E"], c["nu"], c["K_IC"], c["mu"], q)
    corr = small_toughness_correction(km)
    print(f"\nCase: E {c['E']:.3g} Pa, nu {c['nu']}, K_IC {c['K_IC']:.3g} Pa m^0.5, mu {c['mu']} Pa s, "
          f"Q {c['Q_wing']} m^2/s into one wing (q = {q}), end {c['end_time']} s")
    print(f"  K_m = {km:.3f}; first-order K_m correction (G&D 2005): length {100 * corr['length']:+.2f} %, "
          f"w0 {100 * corr['mouth_opening']:+.2f} %, p0 {100 * corr['inlet_pressure']:+.2f} %")
    print(f"  {'t [s]':>7} {'l [mm]':>8} {'w0 [mm]':>8} {'p0 [MPa]':>9} {'p(notch)':>9} {'p(.05l)':>9} "
          f"{'p<.05l':>9} {'l_K [mm]':>9} {'p_K [MPa]':>9}")
    for r in case_table():
        print(f"  {r['t']:7.3f} {1e3 * r['l']:8.2f} {1e3 * r['w0']:8.3f} {1e-6 * r['p0']:9.2f} "
              f"{1e-6 * r['p_notch']:9.2f} {1e-6 * r['p_xi05']:9.2f} {1e-6 * r['p_inner5']:9.2f} "
              f"{1e3 * r['l_K']:9.2f} {1e-6 * r['p_K']:9.2f}")
    if args.write_profile:
        write_profile()
        print(f"wrote {PROFILE_CSV}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
