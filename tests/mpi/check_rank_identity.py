#!/usr/bin/python3
"""A distributed run must be the run on one rank, bit for bit (issue 21).

Runs CASE once without mpirun (the serial path) and once under `mpirun -np N` for each N,
and compares summary.json's state_hash, the whole series.csv and every aperture_*.csv.
Exit 1 on any difference.

usage: check_rank_identity.py PERIFRAC CASE WORKDIR RANKS [--crack-across-ranks[=D]] [--set key=value ...]
  --crack-across-ranks: also require that the last frame's damage (points with damage >= D,
  default 0.5; a point beside a clean crack reaches ~0.4) lies on two or more ranks.
"""
import json
import os
import shutil
import subprocess
import sys


def run(command, env):
    result = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {result.returncode}:\n{result.stdout[-3000:]}")
    return result.stdout


def main():
    perifrac, case, work, ranks = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
    extra = sys.argv[5:]
    crack_across = None  # the damage threshold, when asked
    for a in extra:
        if a == "--crack-across-ranks":
            crack_across = 0.5
        elif a.startswith("--crack-across-ranks="):
            crack_across = float(a.split("=", 1)[1])
    extra = [a for a in extra if not a.startswith("--crack-across-ranks")]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    runs = {}
    for n in ["serial"] + ranks.split(","):
        out = os.path.join(work, f"ranks_{n}")
        prefix = [] if n == "serial" else ["mpirun", "-np", n, "--oversubscribe"]
        run(prefix + [perifrac, "run", case, "-o", out] + extra, env)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        with open(os.path.join(out, "series.csv")) as f:
            series = f.read()
        for name in sorted(os.listdir(out)):  # aperture profiles: part of the comparison
            if name.startswith("aperture_") and name.endswith(".csv"):
                with open(os.path.join(out, name)) as f:
                    series += f"\n{name}\n" + f.read()
        runs[n] = (summary, series)
        print(f"{n:>6}: ranks {summary['ranks']}, state_hash {summary['state_hash']}, "
              f"broken bonds {summary['broken_bonds']}, {summary['wall_seconds']:.2f} s")
    serial_summary, serial_series = runs["serial"]
    failed = False
    for n, (summary, series) in runs.items():
        if n != "serial" and summary["ranks"] != int(n):
            print(f"FAIL: the {n}-rank run reports {summary['ranks']} ranks")
            failed = True
        if summary["state_hash"] != serial_summary["state_hash"]:
            print(f"FAIL: state_hash at {n} ranks {summary['state_hash']} != serial {serial_summary['state_hash']}")
            failed = True
        if series != serial_series:
            print(f"FAIL: series.csv or an aperture file at {n} ranks differs from the serial run's")
            failed = True
    if crack_across is not None:  # the crack must cross rank boundaries, or the test shows little
        for n in runs:
            if n == "serial":
                continue
            pieces = damaged_pieces(os.path.join(work, f"ranks_{n}"), crack_across)
            print(f"{n:>6}: ranks holding damage >= {crack_across:g} in the last frame: {pieces}")
            if len(pieces) < 2:
                print(f"FAIL: at {n} ranks the crack lies on {len(pieces)} rank(s); it must cross between ranks")
                failed = True
    sys.exit(1 if failed else 0)


def damaged_pieces(out, threshold):
    """The ranks whose piece of the last frame holds a point with damage >= threshold."""
    import glob
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    last = sorted(glob.glob(os.path.join(out, "frames", "*.pvtu")))[-1]
    stem = last[:-len(".pvtu")]
    ranks = []
    for piece in sorted(glob.glob(stem + "_*.vtu")):
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(piece)
        reader.Update()
        damage = vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("damage"))
        if damage.size and damage.max() >= threshold:
            ranks.append(int(piece[len(stem) + 1:-len(".vtu")]))
    return ranks


if __name__ == "__main__":
    main()
