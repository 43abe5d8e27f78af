#!/usr/bin/python3
"""Measures the lattice ratio beta = K at steady growth / K_IC of the energy-derived critical
stretch (strip.py) for every model, dimension, influence function, m = delta/dx and 2D
lattice angle, and regenerates the table the calibrated criterion uses.

usage: measure_ratio.py [--only TEXT ...] [--jobs N] [--out DIR] [--perifrac PATH]
                        [--spacings | --calibrated | --bilinear | --self-test] [--write-table] [--markdown]
                        [--plot PNG]

Writes ratio_table.csv beside this file (one row per combination: beta at one horizon of
advance, and beside it at the first broken bond, at 2 dx and at 4 horizons of advance,
D / G_c, crack speed, points, wall time); --write-table turns the CSV into
src/perifrac/solid/toughness_table.cpp. --spacings runs the spacing study instead (LPS,
Gaussian, m = 3, 2D at 0 degrees and 3D: the strip height fixed in metres, dx halved twice)
and writes ratio_spacings.csv. --calibrated reruns a few strips with fracture_calibration:
lattice (the energy a freely running crack dissipates, raw against calibrated) and writes
ratio_calibrated.csv. --markdown prints a CSV as the table of docs/fracture-calibration.md.
--only keeps the combinations whose name contains every TEXT.
"""
from __future__ import annotations

import argparse
import csv
import itertools
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.dont_write_bytecode = True
HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
sys.path.insert(0, str(HERE))

from strip import run_strip, strip_case  # noqa: E402

MODELS = ("lps", "pmb", "correspondence")
INFLUENCES = ("gaussian", "constant", "inverse_distance")
HORIZONS = (3, 4, 6)
COLUMNS = ("model", "calibration", "law", "softening_ratio", "height_horizons", "dimension", "influence", "m", "angle", "dx", "nu", "beta", "beta_first_bond",
           "beta_onset", "beta_4delta", "D_over_Gc", "speed_over_cs", "g_fit_rms", "valid", "g_end_ratio", "points", "steps", "wall_seconds", "status")
ENUM = {"lps": "M::lps", "pmb": "M::pmb", "correspondence": "M::correspondence",
        "gaussian": "I::gaussian", "constant": "I::constant", "inverse_distance": "I::inverse_distance"}


def combinations():
    # 3D at m = 3 only (and m = 4 for LPS, Gaussian): a 3D strip at m = 6 is ~10^8 bonds.
    for dim, model, influence, m in itertools.product((2, 3), MODELS, INFLUENCES, HORIZONS):
        if dim == 3 and m != 3 and not (m == 4 and model == "lps" and influence == "gaussian"):
            continue
        for angle in ((0.0, 45.0) if dim == 2 else (0.0,)):
            yield {"model": model, "dim": dim, "influence": influence, "m": m, "angle": angle, "dx": 1e-3}


def spacing_study():
    # The strip 36 mm high in every run (6 horizons at dx = 2 mm); 3D at two spacings only
    # (a 3D strip at dx = 1 mm and 12 horizons is 26,000 points x 4,000 steps).
    for dim in (2, 3):
        for dx, horizons in (((2e-3, 6.0), (1e-3, 12.0), (0.5e-3, 24.0)) if dim == 2 else
                             ((2e-3, 6.0), (1.5e-3, 8.0))):
            yield {"model": "lps", "dim": dim, "influence": "gaussian", "m": 3, "angle": 0.0, "dx": dx,
                   "height_horizons": horizons}


def bilinear_set():
    # fracture_law: bilinear at softening_ratio 4 (lps and pmb; correspondence has no softening).
    # Its cohesive zone is several horizons long, so the strip is twice as tall (12 horizons:
    # at 6, the zone spans the strip and the front jumps); 2D at m = 3 and 4, 3D at m = 3
    # for LPS with the default (Gaussian) influence only (a 12-horizon strip at m = 6 or in
    # 3D costs 10-20 minutes a run).
    for model, influence, m, angle in itertools.product(("lps", "pmb"), INFLUENCES, (3, 4), (0.0, 45.0)):
        yield {"model": model, "dim": 2, "influence": influence, "m": m, "angle": angle, "dx": 1e-3,
               "law": "bilinear", "softening_ratio": 4.0, "height_horizons": 12.0}
    yield {"model": "lps", "dim": 3, "influence": "gaussian", "m": 3, "angle": 0.0, "dx": 1e-3,
           "law": "bilinear", "softening_ratio": 4.0, "height_horizons": 12.0}


def calibrated_set():
    for dim, model, angle in ((2, "lps", 0.0), (2, "lps", 45.0), (2, "pmb", 0.0), (3, "lps", 0.0), (3, "pmb", 0.0)):
        yield {"model": model, "dim": dim, "influence": "gaussian", "m": 3, "angle": angle, "dx": 1e-3,
               "calibration": "lattice"}


def name(c: dict) -> str:
    return (f"{c['dim']}d_{c['model']}_{c['influence']}_m{c['m']}_a{int(c['angle'])}_dx{c['dx'] * 1e3:g}mm"
            + (f"_bilinear{c['softening_ratio']:g}" if c.get("law") == "bilinear" else "")
            + ("_calibrated" if c.get("calibration") == "lattice" else ""))


def measure(c: dict, out: Path, perifrac: Path) -> dict:
    case, info = strip_case(c["model"], c["dim"], c["influence"], c["m"], c["angle"], c["dx"],
                            calibration=c.get("calibration", "none"),
                            height_horizons=c.get("height_horizons", 6.0), law=c.get("law", "brittle"),
                            softening_ratio=c.get("softening_ratio", 4.0))
    try:
        r = run_strip(case, info, out / name(c), perifrac)
    except Exception as error:  # one failed run must not lose the others
        print(f"{name(c)}: failed: {error}", flush=True)
        return dict(info, dimension=c["dim"], status=f"error: {str(error)[:200]}", points=0, steps=0,
                    wall_seconds=0.0)
    print(f"{name(c):48s} beta {r.get('beta', float('nan')):6.3f}  onset {r.get('beta_onset', float('nan')):6.3f}  "
          f"D/Gc {r.get('D_over_Gc', float('nan')):5.2f}  {r['points']} points, {r['wall_seconds']:.0f} s",
          flush=True)
    return r


def write_table(rows: list[dict]) -> None:
    lines = []
    for r in rows:
        if not r.get("beta") or str(r.get("valid")) != "True":
            continue
        law = r.get("law") or "brittle"
        ratio = float(r.get("softening_ratio") or 0) if law == "bilinear" else 0.0
        lines.append(f"      {{{ENUM[r['model']]}, {r['dimension']}, {ENUM[r['influence']]}, {float(r['m']):g}, "
                     f"{float(r['angle']):g}, {float(r['beta']):.4f}, L::{law}, {ratio:g}}},")
    text = (HERE / "toughness_table.cpp.in").read_text().replace("@ROWS@", "\n".join(lines))
    (REPO / "src/perifrac/solid/toughness_table.cpp").write_text(text)
    print(f"wrote {len(lines)} rows to src/perifrac/solid/toughness_table.cpp")


def plot_table(rows: list[dict], path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(12, 4), sharey=True)
    styles = {"gaussian": "o", "constant": "s", "inverse_distance": "^"}
    for ax, model in zip(axes, MODELS):
        for influence, marker in styles.items():
            for dim, angle, colour, ls in ((2, 0.0, "C0", "-"), (2, 45.0, "C1", "--"), (3, 0.0, "C2", ":")):
                pts = sorted((float(r["m"]), float(r["beta"])) for r in rows
                             if r["model"] == model and r["influence"] == influence and int(r["dimension"]) == dim
                             and float(r["angle"]) == angle and r.get("valid") == "True" and r.get("beta"))
                if pts:
                    ax.plot(*zip(*pts), marker=marker, color=colour, ls=ls,
                            label=f"{dim}D {int(angle)}°, {influence}" if model == "lps" else None)
        ax.axhline(1, color="k", lw=0.8)
        ax.set_title(model)
        ax.set_xlabel("m = horizon / spacing")
        ax.set_xticks(HORIZONS)
    axes[0].set_ylabel("beta = K at growth / K_IC (energy-derived s_c)")
    fig.legend(loc="upper center", ncol=5, fontsize=7)
    fig.tight_layout(rect=(0, 0, 1, 0.86))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def print_markdown(rows: list[dict]) -> None:
    def num(r, k, f="{:.3f}"):
        return f.format(float(r[k])) if r.get(k) not in (None, "") else "—"

    print("| model | D | ω | m | angle | Δx mm | β | first bond | 2Δx | 4δ | D/G_c | valid |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['model']} | {r['dimension']} | {r['influence']} | {r['m']} | {float(r['angle']):g} | "
              f"{float(r['dx']) * 1e3:g} | {num(r, 'beta')} | {num(r, 'beta_first_bond')} | {num(r, 'beta_onset')} | "
              f"{num(r, 'beta_4delta')} | {num(r, 'D_over_Gc', '{:.2f}')} | {'yes' if r.get('valid') == 'True' else 'NO'} |")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", nargs="*", default=[])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", type=Path, default=REPO / "validation_out" / "crack_onset_ratio")
    ap.add_argument("--perifrac", type=Path, default=REPO / "build" / "perifrac")
    ap.add_argument("--spacings", action="store_true")
    ap.add_argument("--calibrated", action="store_true")
    ap.add_argument("--bilinear", action="store_true",
                    help="the table of fracture_law: bilinear (ratio_table_bilinear.csv)")
    ap.add_argument("--markdown", action="store_true", help="print the CSV as a markdown table")
    ap.add_argument("--plot", type=Path, help="draw beta against m from ratio_table.csv into this PNG")
    ap.add_argument("--self-test", action="store_true",
                    help="one calibrated strip (2D LPS, Gaussian, m = 3, 0 deg): exit 0 if it grows "
                         "within 5 %% of K_IC (the table is applied and the onset scales with s_c)")
    ap.add_argument("--write-table", action="store_true", help="only regenerate the C++ table from the CSV")
    args = ap.parse_args()
    if args.self_test:
        c = {"model": "lps", "dim": 2, "influence": "gaussian", "m": 3, "angle": 0.0, "dx": 1e-3,
             "calibration": "lattice"}
        r = measure(c, args.out, args.perifrac)
        beta = float(r.get("beta", float("nan")))
        ok = abs(beta - 1) <= 0.05
        print(f"calibrated strip: K at growth / K_IC = {beta:.3f}  [within 0.05 of 1]  {'pass' if ok else 'FAIL'}")
        return 0 if ok else 1
    csv_path = HERE / ("ratio_spacings.csv" if args.spacings else
                       "ratio_calibrated.csv" if args.calibrated else
                       "ratio_table_bilinear.csv" if args.bilinear else "ratio_table.csv")
    if args.plot:
        with csv_path.open() as f:
            plot_table(list(csv.DictReader(f)), args.plot)
        return 0
    if args.markdown:
        with csv_path.open() as f:
            print_markdown(list(csv.DictReader(f)))
        return 0
    if args.write_table:  # both laws' tables
        rows = []
        for table in ("ratio_table.csv", "ratio_table_bilinear.csv"):
            if (HERE / table).exists():
                with (HERE / table).open() as f:
                    rows += list(csv.DictReader(f))
        write_table(rows)
        return 0
    todo = [c for c in (spacing_study() if args.spacings else calibrated_set() if args.calibrated else
                        bilinear_set() if args.bilinear else combinations())
            if all(o in name(c) for o in args.only)]
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(lambda c: measure(c, args.out, args.perifrac), todo))
    old = []
    if csv_path.exists():  # keep rows of combinations not rerun
        with csv_path.open() as f:
            done = {(r["model"], int(r["dimension"]), r["influence"], float(r["m"]), float(r["angle"]), float(r["dx"]))
                    for r in results}
            old = [r for r in csv.DictReader(f)
                   if (r["model"], int(r["dimension"]), r["influence"], float(r["m"]), float(r["angle"]),
                       float(r["dx"])) not in done]
    rows = old + results
    rows.sort(key=lambda r: (int(r["dimension"]), r["model"], r["influence"], float(r["m"]), float(r["angle"]), float(r["dx"])))
    with csv_path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {csv_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
