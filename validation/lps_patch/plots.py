"""Plots of the LPS patch validation (used by `check`); one PNG per question asked:
is the deviatoric lattice error within its band, are force and dilatation exact,
and (with --full) does the deviatoric error fall with delta / dx."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only; CI has no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

INFLUENCE_LABEL = {"gaussian": "Gaussian", "constant": "constant", "inverse_distance": "1/r"}
INFLUENCE_COLOR = {"gaussian": "tab:blue", "constant": "tab:orange", "inverse_distance": "tab:green"}
DEFORMATION_LABEL = {"uniaxial_x": "uniaxial x", "uniaxial_45": "uniaxial 45°",
                     "pure_shear": "pure shear", "isotropic": "isotropic"}
SHEARING = ("uniaxial_x", "uniaxial_45", "pure_shear")
PANELS = ((2, 0.0, "2D plane strain, lattice 0°"), (2, 45.0, "2D plane strain, lattice 45°"),
          (3, 0.0, "3D"))


def _value(results, case, metric):
    return results.get(case.name, {}).get(metric, np.nan)


def deviatoric_ratio(path: Path, cases, results, dev_tol, horizon) -> None:
    fig, axes = plt.subplots(1, 3, figsize=(16, 5.5), sharey=True)
    influences = list(dev_tol)
    for ax, (dim, angle, title) in zip(axes, PANELS):
        x = 0
        ticks, labels = [], []
        for influence in influences:
            tol = dev_tol[influence]
            start = x
            for deformation in SHEARING:
                for k, nu in enumerate((0.2, 0.37)):
                    match = [c for c in cases if (c.dim, c.angle, c.influence, c.deformation,
                                                  c.nu, c.horizon) ==
                             (dim, angle, influence, deformation, nu, horizon)]
                    value = _value(results, match[0], "deviatoric_ratio") if match else np.nan
                    ax.bar(x + (k - 0.5) * 0.38, value - 1, bottom=1, width=0.36,
                           color=INFLUENCE_COLOR[influence], alpha=1.0 if k == 0 else 0.55,
                           edgecolor="black", linewidth=0.5)
                    if np.isfinite(value):
                        ax.text(x + (k - 0.5) * 0.38, value + (0.004 if value >= 1 else -0.004),
                                f"{value:.3f}", ha="center", va="bottom" if value >= 1 else "top",
                                fontsize=6.5, rotation=90)
                ticks.append(x)
                labels.append(f"{INFLUENCE_LABEL[influence]}\n{DEFORMATION_LABEL[deformation]}")
                x += 1
            ax.fill_between([start - 0.5, x - 0.5], 1 - tol, 1 + tol, color="0.85", zorder=0)
        ax.axhline(1, color="black", linewidth=0.8)
        ax.set_xticks(ticks, labels, rotation=60, ha="right", fontsize=8)
        ax.set_xlim(-0.6, x - 0.4)
        ax.set_title(title)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("deviatoric energy ratio  W_dev,PD / W_dev,continuum")
    axes[0].set_ylim(0.86, 1.14)
    handles = [plt.Rectangle((0, 0), 1, 1, color="0.85", label="tolerance band"),
               plt.Rectangle((0, 0), 1, 1, facecolor="0.3", edgecolor="black", label="ν = 0.20"),
               plt.Rectangle((0, 0), 1, 1, facecolor="0.3", alpha=0.55, edgecolor="black",
                             label="ν = 0.37")]
    axes[2].legend(handles=handles, loc="upper right", fontsize=8)
    fig.suptitle(f"LPS patch test: deviatoric lattice error at δ = {horizon:g} dx "
                 "(interior mean; band ±0.10 Gaussian, ±0.03 constant and 1/r)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _scatter_panel(ax, cases, results, metric, transform, limit, ylabel):
    for i, case in enumerate(cases):
        value = transform(_value(results, case, metric))
        if not np.isfinite(value):
            continue
        marker = {(2, 0.0): "o", (2, 45.0): "s", (3, 0.0): "^"}[(case.dim, case.angle)]
        ax.scatter(i, max(value, 1e-20), color=INFLUENCE_COLOR[case.influence], marker=marker,
                   s=18)
    ax.axhline(limit, color="red", linestyle="--", label=f"tolerance {limit:.0e}")
    ax.set_yscale("log")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, which="both")


def _legend(ax):
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color=c, marker="o", linestyle="", label=INFLUENCE_LABEL[k])
               for k, c in INFLUENCE_COLOR.items()]
    handles += [Line2D([], [], color="0.3", marker=m, linestyle="", label=label)
                for m, label in (("o", "2D, lattice 0°"), ("s", "2D, lattice 45°"), ("^", "3D"))]
    handles.append(Line2D([], [], color="red", linestyle="--", label="tolerance"))
    ax.legend(handles=handles, fontsize=8, ncol=4, loc="upper left")


def force_residual(path: Path, cases, results, force_tol) -> None:
    fig, ax = plt.subplots(figsize=(12, 4.5))
    _scatter_panel(ax, cases, results, "force_ratio", lambda v: v, force_tol,
                   "max interior |f| / (E ε / dx)")
    ax.set_xlabel("case (dimension × influence × ν × deformation; see metrics.json)")
    ax.set_ylim(1e-13, 1e-5)
    _legend(ax)
    ax.set_title("Interior force density under homogeneous deformation: zero to round-off")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def dilatation_energy(path: Path, cases, results, dilatation_tol, energy_tol) -> None:
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(12, 7), sharex=True)
    _scatter_panel(top, cases, results, "dilatation_error", lambda v: v, dilatation_tol,
                   "max |θ − tr H| / ε")
    top.set_ylim(1e-14, 1e-4)
    top.set_title("Dilatation (every deformation) and isotropic energy: exact up to O(ε)")
    _legend(top)
    _scatter_panel(bottom, cases, results, "energy_ratio", lambda v: abs(v - 1), energy_tol,
                   "|W / W_continuum − 1| (isotropic)")
    bottom.set_ylim(1e-14, 1e-4)
    bottom.set_xlabel("case (dimension × influence × ν × deformation; see metrics.json)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def convergence(path: Path, cases, results) -> None:
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    styles = {"uniaxial_x": "-", "uniaxial_45": "--", "pure_shear": ":"}
    for ax, dim in zip(axes, (2, 3)):
        for influence, color in INFLUENCE_COLOR.items():
            for deformation, style in styles.items():
                pts = sorted((c.horizon, abs(_value(results, c, "deviatoric_ratio") - 1))
                             for c in cases if (c.dim, c.angle, c.nu, c.influence, c.deformation)
                             == (dim, 0.0, 0.2, influence, deformation))
                if pts:
                    ax.plot(*zip(*pts), style, marker="o", color=color,
                            label=f"{INFLUENCE_LABEL[influence]}, {DEFORMATION_LABEL[deformation]}")
        ax.set_yscale("log")
        ax.set_xlabel("δ / dx")
        ax.set_xticks([3, 4, 6])
        ax.set_title(f"{dim}D, ν = 0.2, lattice 0°")
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("|deviatoric ratio − 1|")
    # The 2D panel's lower half is empty (its three deformations share one error).
    axes[0].legend(fontsize=7, ncol=2, loc="lower left")
    axes[0].set_title("2D, ν = 0.2, lattice 0° (the three deformations coincide)")
    fig.suptitle("Deviatoric lattice error falls as the horizon spans more spacings")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_all(out: Path, cases, results, dev_tol, force_tol, dilatation_tol, energy_tol,
              horizon) -> list[Path]:
    written = [out / "deviatoric_ratio.png", out / "force_residual.png",
               out / "dilatation_energy.png"]
    deviatoric_ratio(written[0], cases, results, dev_tol, horizon)
    force_residual(written[1], cases, results, force_tol)
    dilatation_energy(written[2], cases, results, dilatation_tol, energy_tol)
    if any(c.horizon != horizon for c in cases):
        written.append(out / "deviatoric_convergence.png")
        convergence(written[-1], cases, results)
    return written
