"""The KGD M-vertex (zero toughness, viscosity dominated; Adachi & Detournay 2002), solved
here: the similarity solution's opening and pressure as Jacobi series whose finite Hilbert
transforms are closed forms (Tricomi), collocated. Used by kgd_solutions.py (which states the
equations and the scalings); split from it to keep each file short."""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy import optimize
from scipy import special as sp


def _tricomi(e: float, m: int, x: np.ndarray, deriv: bool = False) -> np.ndarray:
    """(1/pi) PV int_{-1}^{1} (1 - t^2)^e P_m^(e,e)(t) / (t - x) dt for |x| < 1 (Tricomi's
    finite Hilbert transform of a Jacobi weight times its polynomial), or its x-derivative:
    cot(pi e) (1 - x^2)^e P_m(x) - 2^(2e) G(e) G(m+e+1) / (pi G(m+2e+1)) 2F1(m+1, -m-2e;
    1-e; (1-x)/2)."""
    d = 2 ** (2 * e) * sp.gamma(e) * sp.gamma(m + e + 1) / (np.pi * sp.gamma(m + 2 * e + 1))
    cot = 1 / np.tan(np.pi * e)
    a, b, c = m + 1, -m - 2 * e, 1 - e
    z = (1 - x) / 2
    with np.errstate(divide="ignore", invalid="ignore"):
        if not deriv:
            return cot * (1 - x * x) ** e * sp.eval_jacobi(m, e, e, x) - d * sp.hyp2f1(a, b, c, z)
        p = sp.eval_jacobi(m, e, e, x)
        dp = (m + 2 * e + 1) / 2 * sp.eval_jacobi(m - 1, e + 1, e + 1, x) if m > 0 else 0 * x
        dw = -2 * e * x * (1 - x * x) ** (e - 1) * p + (1 - x * x) ** e * dp
        return cot * dw + d * 0.5 * a * b / c * sp.hyp2f1(a + 1, b + 1, c + 1, z)


def _family(p: float, n: int, x: np.ndarray):
    """phi = (1 - x^2)^p C_2n^(p+1/2)(x) on 0 <= x < 1: (phi, Pi[phi], dPi/dx, int_x^1 phi),
    Pi[phi] = -(1/(4 pi)) PV int phi'(t) dt / (t - x)."""
    lam, k = p + 0.5, 2 * n
    with np.errstate(invalid="ignore"):
        phi = np.clip(1 - x * x, 0, None) ** p * sp.eval_gegenbauer(k, lam, x)
    # phi' = f (1 - x^2)^(p-1) C_{k+1}^(lam-1) = f cm (1 - x^2)^e P_{k+1}^(e,e), e = p - 1
    e, m = p - 1, k + 1
    f = -(k + 1) * (k + 2 * lam - 1) / (2 * (lam - 1))
    cm = sp.poch(2 * e + 1, m) / sp.poch(e + 1, m)
    pres = -0.25 * f * cm * _tricomi(e, m, x)
    dpres = -0.25 * f * cm * _tricomi(e, m, x, deriv=True)
    if n == 0:
        tail = 0.5 * sp.beta(0.5, p + 1) * (1 - sp.betainc(0.5, p + 1, x * x))
    else:  # d/dx[(1 - x^2)^(p+1) C_{k-1}^(lam+1)] = -k (k + 2 lam) / (2 lam) phi
        tail = 2 * lam / (k * (k + 2 * lam)) * np.clip(1 - x * x, 0, None) ** (p + 1) \
            * sp.eval_gegenbauer(k - 1, lam + 1, x)
    return phi, pres, dpres, tail


def _inlet_terms(x: np.ndarray):
    """Omega* (pressure 2 - pi|x|) and Omega** (pressure |x|^3 - 4/(3 pi)), same tuple."""
    s = np.sqrt(np.clip(1 - x * x, 0, None))
    with np.errstate(divide="ignore", invalid="ignore"):
        # ln((1 - s) / (1 + s)) = 2 ln(x / (1 + s)); x^2 times it -> 0 at x = 0
        lm = np.where(x > 0, 2 * np.log(np.where(x > 0, x, 1.0) / (1 + s)), 0.0)
    o1 = 4 * s + 2 * x * x * lm
    p1, dp1 = 2 - np.pi * np.abs(x), -np.pi + 0 * x
    t1 = 2 * np.pi / 3 - ((2 / 3) * x ** 3 * lm + (8 / 3) * x * s + (4 / 3) * np.arcsin(x))
    lp = -lm
    o2 = (4 / np.pi) * ((x * x / 2 - 1) * s + x ** 4 * lp / 4)
    p2, dp2 = np.abs(x) ** 3 - 4 / (3 * np.pi), 3 * x * x
    t2 = -0.8 - (x ** 5 * lp + 2 * x ** 3 * s - 12 * x * s - 8 * np.arcsin(x)) / (5 * np.pi)
    return (o1, p1, dp1, t1), (o2, p2, dp2, t2)


def _columns(x: np.ndarray, n_two_thirds: int, n_a1: int, a1: float) -> list[np.ndarray]:
    """The basis at x: [Omegabar, Pi, dPi/dxi, int_x^1 Omegabar], each (n_basis, *x.shape)."""
    cols = list(_inlet_terms(x)) + [_family(2 / 3, n, x) for n in range(n_two_thirds)] \
        + [_family(a1, n, x) for n in range(n_a1)]
    return [np.array([c[j] for c in cols]) for j in range(4)]


def tip_correction_exponents() -> tuple[float, float]:
    """Roots of a (1 - a) cot(pi a) = 4 / (9 sqrt 3): the exponents a of the perturbations
    (1 - xi)^a of the zero-toughness tip w ~ (1 - xi)^(2/3) allowed by the linearised tip
    problem. Returns (h, a1): h ~ 0.1387 (singular at the tip, excited by toughness: Garagash
    & Detournay's small-K exponent) and a1 ~ 1.5858 (the first one of the K_m = 0 crack)."""
    f = lambda a: a * (1 - a) / np.tan(np.pi * a) - 4 / (9 * np.sqrt(3))  # noqa: E731
    return optimize.brentq(f, 0.01, 0.49), optimize.brentq(f, 1.5001, 1.9999)


@dataclass(frozen=True)
class MVertex:
    """The zero-toughness similarity solution: gamma_m and Omega(xi), Pi(xi) (module
    docstring). coefficients: Omega*, Omega**, then the (2/3)- and a1-families."""
    gamma: float
    coefficients: np.ndarray
    n_two_thirds: int
    n_a1: int
    a1: float
    max_flux_residual: float
    tip_coefficient: float

    def _basis(self, xi):
        cols = _columns(np.abs(np.asarray(xi, dtype=float)), self.n_two_thirds, self.n_a1, self.a1)
        return [np.einsum("i,i...->...", self.coefficients, c) for c in cols]

    def omega_bar(self, xi):
        """Omegabar = Omega / gamma_m (0 for |xi| >= 1)."""
        x = np.asarray(xi, dtype=float)
        return np.where(np.abs(x) < 1, self._basis(np.minimum(np.abs(x), 1.0))[0], 0.0)

    def omega(self, xi):
        """Omega(xi): w = eps L Omega."""
        return self.gamma * self.omega_bar(xi)

    def pi(self, xi):
        """Pi(xi): p = eps E' Pi (-inf at |xi| = 1, nan beyond)."""
        x = np.asarray(xi, dtype=float)
        with np.errstate(divide="ignore", invalid="ignore"):
            v = self._basis(np.minimum(np.abs(x), 1.0))[1]
        return np.where(np.abs(x) < 1, v, np.where(np.abs(x) == 1, -np.inf, np.nan))

    def dpi(self, xi):
        """dPi/dxi for 0 <= xi < 1 (the right-hand derivative at 0)."""
        return self._basis(np.abs(np.asarray(xi, dtype=float)))[2]

    def tail_volume(self, xi):
        """int_xi^1 Omegabar."""
        return self._basis(np.abs(np.asarray(xi, dtype=float)))[3]

    def flux_residual(self, xi):
        """1 + Omegabar^3 Pi' / [(2/3) xi Omegabar + int_xi^1 Omegabar] on 0 <= xi < 1: the
        cubic-law flux of the solution against the flux mass balance needs, relative."""
        x = np.abs(np.asarray(xi, dtype=float))
        om, _, dp, tail = self._basis(x)
        return 1 + om ** 3 * dp / ((2 / 3) * x * om + tail)

    @functools.cached_property
    def pi_mean(self) -> float:
        """Mean of Pi over the crack, int_0^1 Pi dxi (xi = 1 - u^3 takes out the tip's
        (1 - xi)^(-1/3); 400-point Gauss-Legendre in u)."""
        u, wt = np.polynomial.legendre.leggauss(400)
        u = 0.5 * (u + 1)
        return float(np.sum(0.5 * wt * self.pi(1 - u ** 3) * 3 * u ** 2))

    def pi_inner_mean(self, fraction: float = 0.05) -> float:
        """Mean of Pi over 0 <= xi <= fraction (100-point Gauss-Legendre)."""
        s, wt = np.polynomial.legendre.leggauss(100)
        return float(np.sum(0.5 * wt * self.pi(0.5 * fraction * (s + 1))))


def solve_m_vertex(n_two_thirds: int = 8, n_a1: int = 4, n_points: int | None = None) -> MVertex:
    """Solve the M-vertex similarity problem (module docstring) by least-squares
    collocation; see MVertex."""
    _, a1 = tip_correction_exponents()
    nb = 2 + n_two_thirds + n_a1
    m = n_points or 4 * nb + 10
    x = 0.5 * (1 - np.cos(np.pi * (np.arange(m) + 0.5) / m))  # Chebyshev points of (0, 1)
    om, _, dpi, tail = _columns(x, n_two_thirds, n_a1, a1)
    tip = np.zeros(nb)  # Omegabar -> (sum of the 2/3 family's C_2n^(7/6)(1)) (1 - xi^2)^(2/3)
    tip[2:2 + n_two_thirds] = [sp.eval_gegenbauer(2 * n, 7 / 6, 1.0) for n in range(n_two_thirds)]

    def residual(c):
        o = c @ om
        r = 1 + o ** 3 * (c @ dpi) / ((2 / 3) * x * o + c @ tail)
        return np.append(r, 10 * (c @ tip - np.sqrt(3)))

    c0 = np.zeros(nb)
    c0[0], c0[2] = 0.07, np.sqrt(3)
    sol = optimize.least_squares(residual, c0, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15,
                                 max_nfev=20000)
    c = sol.x
    vol = float(c @ _columns(np.zeros(1), n_two_thirds, n_a1, a1)[3][:, 0])  # int_0^1 Omegabar
    kw = dict(gamma=(2 * vol) ** -0.5, coefficients=c, n_two_thirds=n_two_thirds, n_a1=n_a1, a1=a1,
              tip_coefficient=float(c @ tip))
    worst = float(np.max(np.abs(MVertex(max_flux_residual=np.nan, **kw).flux_residual(
        np.linspace(0, 0.9999, 4001)))))
    mv = MVertex(max_flux_residual=worst, **kw)
    if not worst < 1e-3:
        raise RuntimeError(f"M-vertex solve did not converge (flux residual {worst:.2e})")
    return mv


@functools.lru_cache(maxsize=None)
def m_vertex() -> MVertex:
    """The M-vertex solution at the module's resolution (solved once, about a second)."""
    return solve_m_vertex()
