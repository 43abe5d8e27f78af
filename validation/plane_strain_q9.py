"""Element stiffness of the biquadratic 9-node plane-strain rectangle, shared by the
finite-element references of validation/sneddon_crack and validation/kgd (classical FE,
independent of perifrac, used to compute the finite bodies' apertures and K)."""
from __future__ import annotations

import numpy as np


def reference_stiffness(e: float, nu: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """K_e(a, b) = Ka b/a + Kb a/b + Kc for a rectangle of half-sides a (x), b (y) of a
    plane-strain material (E, nu): 9 nodes, local node iy*3 + ix, dofs interleaved x, y;
    3 x 3 Gauss points."""
    lam = e * nu / ((1 + nu) * (1 - 2 * nu))
    mu = e / (2 * (1 + nu))
    d = np.array([[lam + 2 * mu, lam, 0], [lam, lam + 2 * mu, 0], [0, 0, mu]])
    gauss = np.array([-np.sqrt(0.6), 0.0, np.sqrt(0.6)])
    weights = np.array([5.0, 8.0, 5.0]) / 9.0

    def shape(s):
        return np.array([s * (s - 1) / 2, 1 - s * s, s * (s + 1) / 2])

    def slope(s):
        return np.array([s - 0.5, -2 * s, s + 0.5])

    ka, kb, kc = (np.zeros((18, 18)) for _ in range(3))
    for i, s in enumerate(gauss):
        for j, t in enumerate(gauss):
            w = weights[i] * weights[j]
            dn_ds = np.outer(shape(t), slope(s)).ravel()
            dn_dt = np.outer(slope(t), shape(s)).ravel()
            bs, bt = np.zeros((3, 18)), np.zeros((3, 18))
            bs[0, 0::2] = dn_ds
            bs[2, 1::2] = dn_ds
            bt[1, 1::2] = dn_dt
            bt[2, 0::2] = dn_dt
            ka += w * bs.T @ d @ bs
            kb += w * bt.T @ d @ bt
            kc += w * (bs.T @ d @ bt + bt.T @ d @ bs)
    return ka, kb, kc
