#!/usr/bin/python3
"""Pictures of a perifrac run folder, as PNG files.

usage: /usr/bin/python3 tools/plot.py RUN_DIR [--out DIR] [--frame N]

RUN_DIR is the folder `perifrac run` wrote (it holds <stem>.pvd, frames/, series.csv).
Writes into --out (default: RUN_DIR):

  <stem>_frame.png   the last frame (or frame N): the solid points coloured by damage (left)
                     and by displacement magnitude (right), at their deformed positions;
                     with fluid frames the fluid points are drawn on top, coloured by
                     pressure. 3D runs: the layer of points nearest the middle z.
  <stem>_series.png  series.csv over time: the energies (kinetic, strain, external work,
                     total, contact, and the dissipated-energy estimate E0 + W - K - U - C,
                     see below), damage and broken bonds, and where the
                     columns exist: fluid pressure probes, crack lengths (damage_front
                     probes), fluid fronts, reaction forces, a static run's residual.
  <stem>_aperture.png  for each aperture_<name>.csv: the crack opening along the face.

The dissipated-energy estimate follows from the balance K + U + C - W = E0 (docs/models.md;
E0 the total at the first row): what the solid no longer holds of the work done on it. W
integrates the power of every load but the bonds and contact (supports, body forces,
gravity, damping, the fluid's load on the solid), so what is left is the energy the broken
bonds took away, plus the time integration's error (the curve before the first broken bond
shows its size).

Needs numpy, matplotlib, scipy and vtk (Debian's python3-* packages, /usr/bin/python3).
Builds on tests/output/read_vtu_fields.py (reading) and tools/snapshot.py (one field of one
frame).
"""
import argparse
import csv
import math
import os
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "output"))
from read_vtu_fields import read_pvd, read_vtu  # noqa: E402


def find_pvd(run_dir: Path) -> Path | None:
    pvds = sorted(run_dir.glob("*.pvd"))
    return pvds[0] if pvds else None


def read_series(path: Path) -> dict[str, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    data = np.array([[float(v) for v in r] for r in body], dtype=float).reshape(len(body), len(header))
    return {name: data[:, i] for i, name in enumerate(header)}


def spacing_of(points: np.ndarray) -> float:
    """Median nearest-neighbour distance: the lattice spacing of the (deformed) points."""
    if len(points) < 2:
        return 1.0
    from scipy.spatial import cKDTree
    d, _ = cKDTree(points).query(points, k=2)
    d = d[:, 1]
    d = d[d > 0]
    return float(np.median(d)) if len(d) else 1.0


def middle_layer(points: np.ndarray, dx: float) -> np.ndarray:
    """Mask of the points in the layer nearest the middle of the z range (3D runs)."""
    z = points[:, 2]
    if np.ptp(z) == 0:
        return np.ones(len(z), dtype=bool)
    zmid = 0.5 * (z.min() + z.max())
    nearest = z[np.argmin(np.abs(z - zmid))]
    return np.abs(z - nearest) < 0.5 * dx


def last_frames(pvd: Path, index: int | None):
    """(time, solid path, fluid path or None) of the chosen frame."""
    entries = read_pvd(pvd)
    solid = [(t, p) for t, p in entries if "_fluid_" not in p.name]
    fluid = {t: p for t, p in entries if "_fluid_" in p.name}
    if not solid:
        raise SystemExit(f"{pvd}: lists no solid frame")
    k = len(solid) - 1 if index is None else index % len(solid)
    t, path = solid[k]
    return t, path, fluid.get(t), k, len(solid)


def marker_size(ax, fig, dx: float) -> float:
    """Scatter size (points²) of a disc about one spacing across at the axes' scale."""
    fig.canvas.draw()
    x0, _ = ax.transData.transform((0.0, 0.0))
    x1, _ = ax.transData.transform((dx, 0.0))
    pixels = abs(x1 - x0)
    pts = pixels * 72.0 / fig.dpi
    return max(0.3, (0.9 * pts) ** 2)


def plot_frame(pvd: Path, out: Path, index: int | None) -> Path:
    t, solid_path, fluid_path, k, count = last_frames(pvd, index)
    solid = read_vtu(solid_path)
    fluid = read_vtu(fluid_path) if fluid_path is not None and fluid_path.is_file() else None
    pts = solid.points
    all_pts = pts if fluid is None else np.vstack([pts, fluid.points])
    dx = spacing_of(all_pts)
    three_d = np.ptp(all_pts[:, 2]) > 0
    mask = middle_layer(pts, dx) if three_d else np.ones(len(pts), dtype=bool)
    fmask = None
    if fluid is not None:
        fmask = middle_layer(fluid.points, dx) if three_d else np.ones(len(fluid.points), dtype=bool)

    damage = solid.fields["damage"]
    disp = solid.fields["displacement"]
    umag = np.sqrt((disp ** 2).sum(axis=1))
    rigid = (solid.fields["constrained"].astype(int) & 2) != 0 if "constrained" in solid.fields else None
    deformable = mask if rigid is None else mask & ~rigid
    lo, hi = all_pts[:, :2].min(axis=0), all_pts[:, :2].max(axis=0)
    pad = dx
    width, height = max(hi[0] - lo[0], dx) + 2 * pad, max(hi[1] - lo[1], dx) + 2 * pad
    wide = width >= 1.6 * height
    nrows, ncols = (2, 1) if wide else (1, 2)
    if not deformable.any():  # rigid walls only: one panel, the fluid
        nrows, ncols = 1, 1
    panel_w = 7.0 if wide else 5.5
    panel_h = min(6.0, max(2.5, panel_w * height / width)) + 1.2
    fig, axes = plt.subplots(nrows, ncols, figsize=(panel_w * ncols + 1.5 * ncols, panel_h * nrows),
                             squeeze=False)
    axes = axes.ravel()
    for ax in axes:
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    s = marker_size(axes[0], fig, dx)
    panels = [(damage, "damage (0 … 1)", "viridis", (0.0, 1.0)),
              (umag, "|displacement| (m)", "plasma", None)]
    crack_p = solid.fields.get("crack_pressure")
    if crack_p is not None and np.any(crack_p > 0):  # the crack flow's water, on its faces
        panels[1] = (np.where(crack_p > 0, crack_p, np.nan), "crack fluid pressure (Pa)", "coolwarm",
                     (0.0, float(np.nanmax(crack_p))))
    for ax, (values, label, cmap, lim) in zip(axes, panels):
        kw = {} if lim is None else {"vmin": lim[0], "vmax": lim[1]}
        m = mask.copy()
        if rigid is not None and rigid.any():
            r = m & rigid
            ax.scatter(pts[r, 0], pts[r, 1], c="0.6", s=s, marker="s", linewidths=0)
            m &= ~rigid
        if m.any():
            shown = values[m]
            if np.isnan(shown).all():  # e.g. crack fluid elsewhere than the slice drawn
                ax.scatter(pts[m, 0], pts[m, 1], c="0.85", s=s, linewidths=0)
                ax.set_title(f"{label}: none in this slice", fontsize=9)
            else:
                sc = ax.scatter(pts[m, 0], pts[m, 1], c=shown, s=s, cmap=cmap, linewidths=0, **kw)
                fig.colorbar(sc, ax=ax, label=f"solid: {label}", shrink=0.85)
        if fluid is not None:
            p = fluid.fields["pressure"][fmask]
            norm = None
            if len(p) and p.min() < 0 < p.max():  # white at p = 0, red above, blue below
                norm = matplotlib.colors.TwoSlopeNorm(vcenter=0.0, vmin=p.min(), vmax=p.max())
            fs = ax.scatter(fluid.points[fmask, 0], fluid.points[fmask, 1], c=p, s=s,
                            cmap="coolwarm", norm=norm, linewidths=0)
            fig.colorbar(fs, ax=ax, label="fluid pressure (Pa)", shrink=0.85)
    where = " (middle z layer)" if three_d else ""
    extra = "; grey: rigid points" if rigid is not None and rigid.any() else ""
    fig.suptitle(f"{pvd.stem}: frame {k} of 0…{count - 1}, t = {t:.4g} s{where}{extra}")
    fig.tight_layout()
    path = out / f"{pvd.stem}_frame.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def columns_like(series, suffix=None, prefix=None):
    names = []
    for name in series:
        if suffix is not None and not name.endswith(suffix):
            continue
        if prefix is not None and not name.startswith(prefix):
            continue
        names.append(name)
    return names


def plot_series(series: dict[str, np.ndarray], stem: str, out: Path) -> Path | None:
    if "time" not in series or len(series["time"]) == 0:
        return None
    static = "residual" in series
    if static:
        x = series["step"] if "step" in series else np.arange(len(series["time"]))
        xlabel = "iteration"
    else:
        x, xlabel = series["time"], "time (s)"
    panels = []

    energy = [("kinetic_energy", "kinetic K"), ("strain_energy", "strain U"),
              ("external_work", "external work W"), ("total_energy", "total K + U + C − W"),
              ("contact_energy", "contact C")]
    energy = [(c, l) for c, l in energy if c in series]
    if energy:
        def draw_energy(ax):
            for c, label in energy:
                ax.plot(x, series[c], label=label)
            if not static and all(c in series for c in ("kinetic_energy", "strain_energy",
                                                        "external_work", "total_energy")):
                # K + U + C − W = E0 up to what is dissipated: E_d = E0 − total.
                dissipated = series["total_energy"][0] - series["total_energy"]
                ax.plot(x, dissipated, "k--", label="dissipated (estimate): E0 + W − K − U − C")
            for c, label in (("fluid_kinetic_energy", "fluid kinetic (not in total)"),
                             ("fluid_potential_energy", "fluid potential (not in total)")):
                if c in series:
                    ax.plot(x, series[c], ":", label=label)
            ax.set_ylabel("energy (J; 2D: for the case's thickness)")
            ax.set_title("energies")
            ax.legend(fontsize=8)
        panels.append(draw_energy)

    if "max_damage" in series and (np.any(series["max_damage"] > 0) or
                                   np.any(series.get("broken_bonds", np.zeros(1)) > 0)):
        def draw_damage(ax):
            ax.plot(x, series["max_damage"], color="C0", label="max damage")
            for i, c in enumerate(c for c in series if c.endswith("_damage") and c != "max_damage"):
                ax.plot(x, series[c], ":", color=f"C{i + 4}", label=f"{c} (probe)")
            if len(ax.get_lines()) > 1:
                ax.legend(fontsize=8, loc="center right")
            ax.set_ylabel("max damage (0 … 1)", color="C0")
            ax.set_ylim(-0.02, 1.02)
            if "broken_bonds" in series:
                ax2 = ax.twinx()
                ax2.plot(x, series["broken_bonds"], color="C3", label="broken bonds")
                ax2.set_ylabel("broken bonds", color="C3")
            ax.set_title("damage")
        panels.append(draw_damage)

    def simple(cols, ylabel, title, log=False):
        def draw(ax):
            for c in cols:
                ax.plot(x, series[c], label=c)
            ax.set_ylabel(ylabel)
            ax.set_title(title)
            if log:
                ax.set_yscale("log")
            ax.legend(fontsize=8)
        return draw

    pressure = columns_like(series, suffix="_pressure")
    if pressure:
        panels.append(simple(pressure, "pressure (Pa)", "fluid pressure probes"))
    lengths = columns_like(series, suffix="_length")
    if lengths:
        panels.append(simple(lengths, "length (m)", "crack length (damage_front probes)"))
    fronts = [c for c in series if "_front_" in c]
    if fronts:
        panels.append(simple(fronts, "position (m)", "fluid front (fluid_front probes)"))
    reactions = columns_like(series, prefix="reaction_")
    if reactions:
        panels.append(simple(reactions, "force (N; 2D: for the case's thickness)", "reaction forces"))
    if static and np.all(series["residual"] > 0):
        panels.append(simple(["residual"], "relative residual", "static solver", log=True))

    if not panels:
        return None
    ncols = 2 if len(panels) > 1 else 1
    nrows = math.ceil(len(panels) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(6.5 * ncols, 3.8 * nrows), squeeze=False)
    axes = axes.ravel()
    for ax, draw in zip(axes, panels):
        draw(ax)
        ax.ticklabel_format(axis="x", style="sci", scilimits=(-3, 4))
        if ax.get_yscale() == "linear":
            ax.ticklabel_format(axis="y", useOffset=False)  # no "1e-5 + 6.499e-2" offsets
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
    for ax in axes[len(panels):]:
        ax.set_visible(False)
    fig.suptitle(f"{stem}: series.csv")
    fig.tight_layout()
    path = out / f"{stem}_series.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def plot_apertures(run_dir: Path, stem: str, out: Path) -> Path | None:
    files = sorted(run_dir.glob("aperture_*.csv"))
    if not files:
        return None
    fig, ax = plt.subplots(figsize=(7, 4))
    for f in files:
        a = read_series(f)
        if "s" not in a or len(a["s"]) == 0:
            continue
        ax.plot(a["s"], a["opening"], "o-", ms=3, label=f"{f.stem[len('aperture_'):]} (t = {a['time'][0]:.4g} s)")
    ax.set_xlabel("distance along the face s (m)")
    ax.set_ylabel("opening (m)")
    ax.set_title(f"{stem}: crack opening (aperture output)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = out / f"{stem}_aperture.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir", type=Path, help="the folder perifrac run wrote")
    parser.add_argument("--out", type=Path, default=None, help="where to write the PNGs (default: RUN_DIR)")
    parser.add_argument("--frame", type=int, default=None,
                        help="solid frame to draw (index into the .pvd, negative from the end; default: last)")
    args = parser.parse_args()
    run_dir = args.run_dir
    if not run_dir.is_dir():
        sys.exit(f"plot.py: {run_dir}: not a folder")
    out = args.out or run_dir
    out.mkdir(parents=True, exist_ok=True)
    pvd = find_pvd(run_dir)
    stem = pvd.stem if pvd else run_dir.name
    written = []
    if pvd is not None:
        written.append(plot_frame(pvd, out, args.frame))
    series_path = run_dir / "series.csv"
    if series_path.is_file():
        p = plot_series(read_series(series_path), stem, out)
        if p:
            written.append(p)
    p = plot_apertures(run_dir, stem, out)
    if p:
        written.append(p)
    if not written:
        sys.exit(f"plot.py: {run_dir}: no .pvd and no series.csv to plot")
    for p in written:
        print(p)


if __name__ == "__main__":
    main()
