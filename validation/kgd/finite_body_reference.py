#!/usr/bin/python3
"""Finite-body reference for the toughness-dominated KGD fracture: how the benchmark's
200 x 150 mm specimen changes the infinite-body solution, by plane-strain finite elements.

The KGD solution (validation/kgd/check) is that of a crack in an infinite plane. The
benchmark's fracture runs down from the top face y = 0.15 m along x = 0.1 m in a finite
block, x in [0, 0.2], y in [0, 0.15], whose bottom and sides are free and whose top is held
in y (a symmetry plane: the crack and its mirror image above the top make a centre crack of
half-length l). This script computes, for the crack length l (from the top), by
independent finite elements,

    v(l) = V / p, the area of the crack (both faces) per unit uniform face pressure p
           [m^2/Pa]; for small l, v -> pi l^2 / E'  (E' = E / (1 - nu^2));
    G(l) = (p^2 / 2) dv/dl, the energy release rate at fixed pressure (the potential
           energy of the loaded body is -p V / 2 = -p^2 v / 2 per unit thickness);
    k(l) = K / p = sqrt(E' dv/dl / 2)   (G = K^2 / E');  for small l, k -> sqrt(pi l).

Model: the right half x in [0.1, 0.2] (symmetry), plane strain, E = 2.8e9, nu = 0.37:
u_x = 0 on x = 0.1 below the tip (the ligament y < 0.15 - l), pressure p pushing the
crack face 0.15 - l < y < 0.15 in +x, u_y = 0 on the top y = 0.15 (u_x free), bottom and
right face free. The 4 mm notch width and the injection tube are ignored (a zero-width
crack from the top). Elements: biquadratic 9-node Lagrange, 3 x 3 Gauss points, on a
tensor-product mesh graded around the tip for each l: element size
s(r) = h min(1/256 + r / 2 mm, 1 + r / 5 mm) at the distance r from the tip (in y) or
from the crack line (in x), so halving h halves every element. v = 2 x (Simpson) integral
of u_x over the crack face / p. dv/dl is the exact derivative of the discrete v along the
family of meshes whose y nodes move with the tip (node y_j moves by -phi(y_j) dl, phi = 1
at the tip, falling linearly to 0 at y = 0 and y = 0.15: a virtual crack extension, the
stiffness-derivative method): dv/dl = 2 (2 f'.u - u.K'.u) for the half model's load f
and stiffness K at p = 1, with K' and f' differentiated analytically in the element
heights. This needs one solve per l and no differencing of v(l) across meshes; the script
checks it against centred differences of the tabulated v(l).

Results scale with 1/E' and do not depend on E for fixed nu: the CSV holds v E' [m^2] and
k / sqrt(pi l), which serve any E' with nu = 0.37, e.g. the benchmark's PMMA (E = 2.8e9)
and the softer E = 3e7, nu = 0.37 material alike (one solve serves both).

Propagation (LEFM, toughness-dominated, no fluid lag and no viscous drop): the specimen is
compressed by sigma in x, which closes the faces by sigma, so the net pressure p_net =
p - sigma drives the crack. It grows when p_net k(l) = K_IC, so p(l) = sigma + K_IC / k(l),
and the volume injected into this one wing at Q per unit thickness is the crack area,
Q t = p_net v(l), so t(l) = K_IC v(l) / (k(l) Q). t(l) is not monotone over the whole
table: v / k rises to a maximum at l = l* ~ 140 mm (independent of E', K_IC and Q; for the
benchmark t(l*) ~ 93 ms) and falls beyond it: the top's u_y = 0 stops the halves rotating
about the ligament, which carries the opening more and more in tension, and k grows faster
than v as it thins (from l = 144 to 145 mm: k by 7.7 %, v by 5.4 %). Past l* the fracture
is unstable at the injected volume and runs through the ligament; finite_body_kgd()
inverts t(l) on l <= l* (where it checks that t increases) and gives NaN after t(l*).
At small l it reduces to the infinite-body KGD toughness solution for both wings fed at
q = 2 Q: l = (2 / pi^(2/3)) (E' q t / K')^(2/3), p_net = (pi^(1/3) / 8)
(K'^4 / (E' q t))^(1/3), K' = 4 sqrt(2/pi) K_IC; the script prints the comparison for the
benchmark (K_IC = 1.88e6, Q = 0.0008).

usage: finite_body_reference.py [--h 0.0005] [--out finite_body_kgd.csv]
Needs numpy and scipy (Debian python3-scipy); runs in about two and a half minutes on one
core (136 lengths, 10 to 145 mm every 1 mm, at up to 38k dofs; then the change of v and k
when h is halved, at five lengths).
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sparse
import scipy.sparse.linalg as sparse_linalg

E, NU = 2.8e9, 0.37          # benchmark PMMA (Table 3)
E_PRIME = E / (1 - NU ** 2)
HALF_WIDTH, DEPTH = 0.1, 0.15  # the half model x - 0.1 in [0, 0.1], y in [0, 0.15]
K_IC, Q_WING = 1.88e6, 0.0008  # benchmark toughness [Pa m^0.5], rate per unit thickness [m^2/s]
HERE = Path(__file__).resolve().parent
DEFAULT_TABLE = HERE / "finite_body_kgd.csv"
sys.path.insert(0, str(HERE.parent))
from plane_strain_q9 import reference_stiffness  # noqa: E402  (shared with sneddon_crack)

KA, KB, KC = reference_stiffness(E, NU)


def size(r: float, h: float) -> float:
    """Element size at the distance r [m] from the tip (or from the crack line)."""
    return h * min(1.0 / 256 + r / 0.002, 1.0 + r / 0.005)


def graded(length: float, h: float) -> np.ndarray:
    """Distances 0 = r_0 < r_1 < ... < r_n = length of element edges graded by size()."""
    edges = [0.0]
    while edges[-1] < length - 1e-15:
        s = size(edges[-1] + 0.5 * size(edges[-1], h), h)
        edges.append(min(length, edges[-1] + s))
        if length - edges[-1] < 0.3 * s:
            edges[-1] = length
    return np.array(edges)


def compliance(l: float, h: float) -> tuple[float, float, int]:
    """(v, dv/dl, number of dofs) for the crack length l [m] from the top, at p = 1."""
    tip = DEPTH - l
    xe = graded(HALF_WIDTH, h)                      # x - 0.1, from the crack line
    below = tip - graded(tip, h)[::-1]              # 0 ... tip
    above = tip + graded(l, h)                      # tip ... 0.15
    ye = np.concatenate([below, above[1:]])
    ye[0], ye[-1] = 0.0, DEPTH
    j_tip = len(below) - 1                          # ye[j_tip] = tip
    phi = np.where(ye <= tip, ye / tip, (DEPTH - ye) / l)  # node y moves by -phi dl
    nx, ny = len(xe) - 1, len(ye) - 1
    row = 2 * nx + 1
    ex, ey = (a.ravel() for a in np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy"))
    a, b = 0.5 * (xe[ex + 1] - xe[ex]), 0.5 * (ye[ey + 1] - ye[ey])
    db = -0.5 * (phi[ey + 1] - phi[ey])             # d b / d l
    nodes = np.stack([(2 * ey + iy) * row + 2 * ex + ix for iy in range(3) for ix in range(3)], 1)
    dofs = np.empty((len(ex), 18), dtype=np.int64)
    dofs[:, 0::2], dofs[:, 1::2] = 2 * nodes, 2 * nodes + 1
    ke = KA[None] * (b / a)[:, None, None] + KB[None] * (a / b)[:, None, None] + KC[None]
    ndof = 2 * row * (2 * ny + 1)
    stiffness = sparse.coo_matrix((ke.ravel(), (np.repeat(dofs, 18, 1).ravel(),
                                                 np.tile(dofs, (1, 18)).ravel())),
                                  shape=(ndof, ndof)).tocsr()
    load, dload = np.zeros(ndof), np.zeros(ndof)
    for e in range(j_tip, ny):  # crack face x = 0.1: consistent load (1, 4, 1) / 6, +x
        for k, share in enumerate((1 / 6, 4 / 6, 1 / 6)):
            load[2 * (2 * e + k) * row] += (ye[e + 1] - ye[e]) * share
            dload[2 * (2 * e + k) * row] += -(phi[e + 1] - phi[e]) * share
    held = np.zeros(ndof, bool)
    held[2 * row * np.arange(2 * j_tip + 1)] = True          # u_x = 0 on the ligament
    held[2 * (2 * ny * row + np.arange(row)) + 1] = True     # u_y = 0 on the top
    free = ~held
    u = np.zeros(ndof)
    u[free] = sparse_linalg.spsolve(stiffness[free][:, free].tocsc(), load[free],
                                     permc_spec="MMD_AT_PLUS_A")
    ue = u[dofs]
    dke = KA[None] * (db / a)[:, None, None] - KB[None] * (a * db / b ** 2)[:, None, None]
    u_dk_u = np.einsum("ei,eij,ej->", ue, dke, ue)
    return 2 * load @ u, 2 * (2 * dload @ u - u_dk_u), int(free.sum())


def load_table(table=None) -> np.ndarray:
    """The CSV (path, or None for finite_body_kgd.csv beside this file) as an array with
    columns l [m], v E' [m^2], k / sqrt(pi l); an array is returned as it is."""
    if table is None or isinstance(table, (str, Path)):
        return np.loadtxt(DEFAULT_TABLE if table is None else table, delimiter=",", skiprows=2)
    return np.asarray(table, dtype=float)


def finite_body_kgd(t, Q: float, e_prime: float, k_ic: float, table=None):
    """Toughness-dominated KGD in the benchmark's finite specimen (one wing).

    t: time(s) [s] since injection started into a crack of zero length (scalar or array);
    Q: injected rate per unit thickness into this one wing [m^2/s] (the infinite-body
    formula's q is 2 Q); e_prime: E / (1 - nu^2) [Pa] (nu = 0.37 for the table); k_ic [Pa
    m^0.5]; table: an array (l, v E', k / sqrt(pi l)) or the CSV path (None: the default).
    Returns (l, p_net) as float arrays shaped like t: the crack length from the top [m] and
    the net pressure p - sigma [Pa], from t(l) = k_ic v(l) / (k(l) Q), interpolated
    (log-log) in the tabulated range up to the maximum of t(l) (l* ~ 140 mm, the onset of
    unstable growth through the ligament); NaN where t is below t(10 mm) or above t(l*).
    """
    tab = load_table(table)
    k_tab = tab[:, 2] * np.sqrt(np.pi * tab[:, 0])
    stable = int(np.argmax(tab[:, 1] / k_tab)) + 1  # rows up to the maximum of t(l)
    l_tab, ratio_tab, k_tab = tab[:stable, 0], tab[:stable, 2], k_tab[:stable]
    t_tab = k_ic * (tab[:stable, 1] / e_prime) / (k_tab * Q)
    if np.any(np.diff(t_tab) <= 0):
        raise ValueError("tabulated t(l) does not increase up to its maximum")
    t = np.asarray(t, dtype=float)
    inside = (t >= t_tab[0]) & (t <= t_tab[-1])
    log_t = np.log(np.where(inside, t, t_tab[0]))
    l = np.exp(np.interp(log_t, np.log(t_tab), np.log(l_tab)))
    p_net = k_ic / (np.interp(l, l_tab, ratio_tab) * np.sqrt(np.pi * l))
    return np.where(inside, l, np.nan), np.where(inside, p_net, np.nan)


def infinite_body_kgd(t, q: float, e_prime: float, k_ic: float):
    """Infinite-body toughness-dominated KGD, q into both wings: (half-length l, p_net)."""
    k_prime = 4 * np.sqrt(2 / np.pi) * k_ic
    t = np.asarray(t, dtype=float)
    return (2 / np.pi ** (2 / 3) * (e_prime * q * t / k_prime) ** (2 / 3),
            np.pi ** (1 / 3) / 8 * (k_prime ** 4 / (e_prime * q * t)) ** (1 / 3))


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--h", type=float, default=0.0005, help="element size scale [m]")
    parser.add_argument("--out", type=Path, default=DEFAULT_TABLE)
    args = parser.parse_args(argv)
    start = time.time()
    lengths = np.round(np.arange(10, 145.5, 1.0), 1) * 1e-3
    results = np.array([compliance(l, args.h) for l in lengths])
    v, dv = results[:, 0], results[:, 1]
    k = np.sqrt(E_PRIME * dv / 2)
    v_ratio, k_ratio = v * E_PRIME / (np.pi * lengths ** 2), k / np.sqrt(np.pi * lengths)
    print(f"h = {args.h} m: {len(lengths)} crack lengths, {int(results[:, 2].max())} dofs at "
          f"most, {time.time() - start:.0f} s")
    print("closed forms (centre crack of half-length l in an infinite plane):\n"
          "   l [mm]   v E'/(pi l^2)   k/sqrt(pi l)")
    for l in (0.0025, 0.005):  # below the table, only to show the approach to 1
        v_s, dv_s, _ = compliance(l, args.h)
        print(f"   {1e3 * l:6.1f}   {v_s * E_PRIME / (np.pi * l ** 2):13.5f}   "
              f"{np.sqrt(E_PRIME * dv_s / (2 * np.pi * l)):12.5f}")
    for i in range(0, len(lengths), 5):
        print(f"   {1e3 * lengths[i]:6.1f}   {v_ratio[i]:13.5f}   {k_ratio[i]:12.5f}")
    central = (v[2:] - v[:-2]) / (lengths[2:] - lengths[:-2])
    interior = lengths[1:-1] <= 0.12
    worst = np.max(np.abs(central / dv[1:-1] - 1)[interior])
    print(f"dv/dl (virtual crack extension) against centred differences of v(l) (1 mm), "
          f"l <= 120 mm: max rel. difference {worst:.1e}")
    print(f"halving h to {args.h / 2} m:")
    for l in (0.010, 0.015, 0.050, 0.100, 0.140):
        i = int(np.argmin(np.abs(lengths - l)))
        v2, dv2, n2 = compliance(l, args.h / 2)
        print(f"   l = {1e3 * l:5.1f} mm: v changes by {v2 / v[i] - 1:+.1e}, "
              f"k by {np.sqrt(dv2 / dv[i]) - 1:+.1e} ({n2} dofs)")
    table = np.column_stack([lengths, v * E_PRIME, k_ratio])
    t_l = K_IC * v / (k * Q_WING)
    peak = int(np.argmax(t_l))
    rising = bool(np.all(np.diff(t_l[:peak + 1]) > 0))
    if 0 < peak < len(lengths) - 1:  # parabola through the three points about the maximum
        c2, c1, _ = np.polyfit(lengths[peak - 1:peak + 2], t_l[peak - 1:peak + 2], 2)
        l_star = -c1 / (2 * c2)
    else:
        l_star = lengths[peak]
    print(f"t(l) = K_IC v / (k Q) increases up to l* = {1e3 * l_star:.1f} mm (benchmark: t = "
          f"{1e3 * t_l[peak]:.1f} ms; strictly increasing on the table up to it: {rising}) "
          f"and falls to {1e3 * t_l[-1]:.1f} ms at {1e3 * lengths[-1]:.0f} mm: unstable "
          f"growth through the ligament past l*")
    times = np.array([0.005, 0.010, 0.025, 0.050, 0.075])
    l_f, p_f = finite_body_kgd(times, Q_WING, E_PRIME, K_IC, table)
    l_i, p_i = infinite_body_kgd(times, 2 * Q_WING, E_PRIME, K_IC)
    print(f"KGD, E = {E:g}, nu = {NU}, K_IC = {K_IC:g}, Q = {Q_WING} per wing (q = 2 Q):")
    print("   t [ms]   l finite [mm]   l infinite [mm]   p_net finite [MPa]   p_net infinite [MPa]")
    for row in zip(times, l_f, l_i, p_f, p_i):
        print(f"   {1e3 * row[0]:6.1f}   {1e3 * row[1]:13.2f}   {1e3 * row[2]:15.2f}   "
              f"{1e-6 * row[3]:18.3f}   {1e-6 * row[4]:20.3f}")
    i15 = int(np.argmin(np.abs(lengths - 0.015)))
    t15 = K_IC * v[i15] / (k[i15] * Q_WING)
    l_i15, p_i15 = infinite_body_kgd(t15, 2 * Q_WING, E_PRIME, K_IC)
    print(f"at l = 15 mm (finite body, t = {1e3 * t15:.3f} ms): infinite-body l = "
          f"{1e3 * l_i15:.3f} mm ({l_i15 / 0.015 - 1:+.2%}), p_net finite / infinite = "
          f"{K_IC / k[i15] / p_i15:.4f}")
    header = (f"# Finite-body KGD reference: half model x in [0.1, 0.2], y in [0, 0.15] m, crack "
              f"down from the top y = 0.15 (u_y = 0) along x = 0.1, plane-strain FE (9-node, "
              f"mesh graded at the tip, h = {args.h} m), nu = {NU} (any E'): l = crack length [m]; "
              f"vE = v E' [m^2], v = crack area (both faces) per unit pressure; k_ratio = "
              f"k / sqrt(pi l), k = K/p = sqrt(E' dv/dl / 2); v/k peaks at l = {l_star:.4f} m; "
              f"validation/kgd/finite_body_reference.py\nl,vE,k_ratio")
    np.savetxt(args.out, table, delimiter=",", header=header, comments="",
               fmt=["%.4f", "%.9e", "%.7f"])
    print(f"wrote {args.out} ({time.time() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
