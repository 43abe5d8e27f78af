"""The plots of validation/sneddon_crack/check: aperture.png and error_vs_dx.png."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from aperture import SAMPLE_FRACTIONS, l1_error, opening_at, sneddon


def plot(out: Path, curves: list[tuple[str, dict, float]], table: list[dict], pressure: float,
         full_tol: float) -> list[Path]:
    import matplotlib
    matplotlib.use("Agg")  # files only; CI has no display
    import matplotlib.pyplot as plt

    written = []
    fig, ax = plt.subplots(figsize=(8, 5))
    for p in sorted({c[2] for c in curves}, reverse=True):
        ref = next(c[1] for c in curves if c[2] == p)
        xs = np.linspace(0, ref["l"], 400)
        ax.plot(xs, sneddon(xs, p, ref["l"], ref["e_prime"]) * 1e3, "k-", lw=1.2,
                label="Sneddon" if p == max(c[2] for c in curves) else None)
    for label, res, p in curves:
        ax.plot(res["x"], res["opening"] * 1e3, "--", lw=1.5, label=f"{label} (l1 error {l1_error(res, p):.3f})")
        ax.plot(SAMPLE_FRACTIONS * res["l"], opening_at(res, SAMPLE_FRACTIONS) * 1e3, "o", ms=3,
                color=ax.lines[-1].get_color())
    ax.set_xlabel("x [m] (crack from 0 to l = 1 m)")
    ax.set_ylabel("aperture w [mm]")
    ax.set_title("Crack under face pressure: aperture against Sneddon (dots: metric samples)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    written.append(out / "aperture.png")
    fig.savefig(written[-1], dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 5))
    drawn = False
    for variant, marker in (("direct", "o-"), ("fluid", "s-")):
        rows = sorted((r for r in table if r["pressure"] == pressure and r["variant"] == variant),
                      key=lambda r: r["dx"])
        if len({r["dx"] for r in rows}) < 2:
            continue
        dx = np.array([r["dx"] for r in rows])
        err = np.array([r["error_finite_body"] for r in rows])
        slope = np.polyfit(np.log(dx), np.log(err), 1)[0]
        ax.loglog(dx, err, marker, label=f"{variant}, against the finite body (slope {slope:.2f})")
        ax.loglog(dx, err[-1] * dx / dx[-1], "k:", lw=0.8)
        vs_sneddon = np.array([r["error"] for r in rows])
        ax.loglog(dx, vs_sneddon, marker, mfc="none", alpha=0.6,
                  label=f"{variant}, against Sneddon (infinite body)")
        drawn = True
    if drawn:
        ax.axhline(full_tol, color="tab:red", lw=0.8, ls="--", label=f"--full tolerance {full_tol}")
        ax.set_xlabel("dx [m]")
        ax.set_ylabel("l1 aperture error (p = 17.5 MPa)")
        ax.set_title("Aperture error against spacing (delta = 3 dx; dotted: first order)", fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
        fig.tight_layout()
        written.append(out / "error_vs_dx.png")
        fig.savefig(written[-1], dpi=120)
    plt.close(fig)
    return written
