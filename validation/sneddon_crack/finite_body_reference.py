#!/usr/bin/python3
"""Finite-body reference for the Sneddon crack: how much more the paper's 10 m x 10 m
quarter opens than an infinite body, by an independent classical method.

Sneddon's aperture is that of a crack in an infinite plane. The benchmark's body is finite
(the quarter model x, y in [0, 10] m, crack half-length l = 1 m, free outer edges), and a
finite body is more compliant: the peridynamic aperture converges to a limit about 1.4 %
above Sneddon, so its error against Sneddon stops falling with dx. This script computes
the factor

    c(x) = w_FE(x; 10 m quarter) / w_FE(x; 200 m quarter)

by plane-strain finite elements (biquadratic 9-node Lagrange elements, 3 x 3 Gauss points,
a tensor-product mesh of spacing h on [0, 1.2 l] x [0, 0.2 l] growing by 8 % per element
outside), with the benchmark's constraints: u_x = 0 on x = 0, u_y = 0 on y = 0 beyond the
tip, pressure p on the crack face, other edges free. Both bodies use the same mesh near the
crack, so the discretisation error (about 0.07 % at h = 5 mm, against Sneddon for the
200 m body) cancels in the ratio: c changes by less than 1e-4 from h = 10 mm to 5 mm. The
200 m body stands for the infinite one (scaling the 10 m body's 1.4 % by (10/200)^2, its
own offset is about 4e-5; estimated, not computed). `check` compares the peridynamic aperture with Sneddon x c(x) for the
convergence study (docs/validation.md).

usage: finite_body_reference.py [--h 0.005] [--out finite_body_factor.csv]
Needs numpy and scipy (Debian python3-scipy); runs in about two minutes.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import scipy.sparse as sparse
import scipy.sparse.linalg as sparse_linalg

E, NU, P, L_CRACK = 10e9, 0.2, 17.5e6, 1.0  # Table 2 rock; the factor is independent of p
HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from plane_strain_q9 import reference_stiffness  # noqa: E402  (shared with kgd)


def element_edges(length: float, h: float, fine_to: float, growth: float) -> np.ndarray:
    edges = list(np.arange(0.0, fine_to + 1e-12, h))
    size = h
    while edges[-1] < length - 1e-12:
        size *= growth
        edges.append(min(length, edges[-1] + size))
        if length - edges[-1] < 0.3 * size:
            edges[-1] = length
    return np.array(edges)


def aperture(body: float, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Nodes x on the crack line and the aperture w = 2 u_y(x, 0) of a quarter body x body."""
    xe = element_edges(body, h, 1.2 * L_CRACK, 1.08)
    ye = element_edges(body, h, 0.2 * L_CRACK, 1.08)
    nx, ny = len(xe) - 1, len(ye) - 1
    xn = np.empty(2 * nx + 1)
    xn[0::2], xn[1::2] = xe, 0.5 * (xe[:-1] + xe[1:])
    row = 2 * nx + 1
    ex, ey = (a.ravel() for a in np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy"))
    a, b = 0.5 * (xe[ex + 1] - xe[ex]), 0.5 * (ye[ey + 1] - ye[ey])
    nodes = np.stack([(2 * ey + iy) * row + 2 * ex + ix for iy in range(3) for ix in range(3)], 1)
    dofs = np.empty((len(ex), 18), dtype=np.int64)
    dofs[:, 0::2], dofs[:, 1::2] = 2 * nodes, 2 * nodes + 1
    ka, kb, kc = reference_stiffness(E, NU)
    ke = ka[None] * (b / a)[:, None, None] + kb[None] * (a / b)[:, None, None] + kc[None]
    ndof = 2 * row * (2 * ny + 1)
    stiffness = sparse.coo_matrix((ke.ravel(), (np.repeat(dofs, 18, 1).ravel(),
                                                 np.tile(dofs, (1, 18)).ravel())),
                                  shape=(ndof, ndof)).tocsr()
    load = np.zeros(ndof)
    for e in range(nx):  # consistent load of a quadratic edge: (1, 4, 1) / 6
        if xe[e + 1] <= L_CRACK + 1e-12:
            for k, share in enumerate((1 / 6, 4 / 6, 1 / 6)):
                load[2 * (2 * e + k) + 1] += P * (xe[e + 1] - xe[e]) * share
    held = np.zeros(ndof, bool)
    held[2 * row * np.arange(2 * ny + 1)] = True              # u_x = 0 on x = 0
    held[2 * np.flatnonzero(xn >= L_CRACK - 1e-12) + 1] = True  # u_y = 0 beyond the tip
    free = ~held
    u = np.zeros(ndof)
    u[free] = sparse_linalg.spsolve(stiffness[free][:, free].tocsc(), load[free])
    return xn, 2 * u[2 * np.arange(row) + 1]


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--h", type=float, default=0.005, help="element size at the crack [m]")
    parser.add_argument("--out", type=Path, default=HERE / "finite_body_factor.csv")
    args = parser.parse_args(argv)
    fractions = np.round(np.arange(1, 100) / 100.0, 2)
    x = fractions * L_CRACK
    e_prime = E / (1 - NU ** 2)
    sneddon = 4 * P * L_CRACK / e_prime * np.sqrt(1 - fractions ** 2)
    xs, w10 = aperture(10.0, args.h)
    xl, w200 = aperture(200.0, args.h)
    finite, infinite = np.interp(x, xs, w10), np.interp(x, xl, w200)
    factor = finite / infinite
    metric = slice(9, 90, 10)  # x / l = 0.1 ... 0.9
    print(f"h = {args.h} m: 200 m body against Sneddon, mean |w/w_a - 1| at the metric points "
          f"{np.mean(np.abs(infinite[metric] / sneddon[metric] - 1)):.2e}; "
          f"factor at x/l = 0.1 ... 0.9: {np.array2string(factor[metric], precision=5)}")
    header = (f"# c(x) = w(10 m quarter) / w(200 m quarter), plane-strain FE (9-node elements, "
              f"h = {args.h} m at the crack), E = {E:g}, nu = {NU}, l = {L_CRACK} m; "
              f"validation/sneddon_crack/finite_body_reference.py\nx_over_l,factor")
    np.savetxt(args.out, np.column_stack([fractions, factor]), delimiter=",", header=header,
               comments="", fmt=["%.2f", "%.7f"])
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
