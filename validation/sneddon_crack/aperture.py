"""The Sneddon aperture and the l1 errors of validation/sneddon_crack/check."""
from __future__ import annotations

from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
SAMPLE_FRACTIONS = np.arange(1, 10) / 10.0  # x / l = 0.1 ... 0.9
FINITE_BODY = np.genfromtxt(HERE / "finite_body_factor.csv", delimiter=",", names=True,
                            skip_header=1)  # line 1: provenance


def sneddon(x: np.ndarray, p: float, l: float, e_prime: float) -> np.ndarray:
    return 4 * p * l / e_prime * np.sqrt(np.clip(1 - (x / l) ** 2, 0, None))


def opening_at(res: dict, fractions: np.ndarray) -> np.ndarray:
    # The CSV samples lie at k/(samples + 1) of the face; interpolate at x = f l exactly.
    return np.interp(fractions * res["l"], res["x"], res["opening"])


def l1_error(res: dict, p: float) -> float:
    x = SAMPLE_FRACTIONS * res["l"]
    w_a = sneddon(x, p, res["l"], res["e_prime"])
    return float(np.mean(np.abs(opening_at(res, SAMPLE_FRACTIONS) - w_a) / w_a))


def l1_error_finite_body(res: dict, p: float) -> float:
    """As l1_error, against the finite body's aperture Sneddon x c(x)."""
    x = SAMPLE_FRACTIONS * res["l"]
    factor = np.interp(SAMPLE_FRACTIONS, FINITE_BODY["x_over_l"], FINITE_BODY["factor"])
    w_fb = sneddon(x, p, res["l"], res["e_prime"]) * factor
    return float(np.mean(np.abs(opening_at(res, SAMPLE_FRACTIONS) - w_fb) / w_fb))


def max_rel_diff(res: dict, reference: dict) -> float:
    """Largest |w - w_ref| / |w_ref| of two runs' openings at the metric samples."""
    w, w_ref = opening_at(res, SAMPLE_FRACTIONS), opening_at(reference, SAMPLE_FRACTIONS)
    return float(np.max(np.abs(w - w_ref) / np.abs(w_ref)))
