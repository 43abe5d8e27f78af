#!/usr/bin/python3
"""End-to-end check that a run's frames open in VTK.

    check_vtu.py PERIFRAC_BINARY CASE_YAML WORKDIR

Runs `PERIFRAC_BINARY run CASE_YAML -o WORKDIR/out --set time.end_time=6e-6` (about 20 steps), then
reads WORKDIR/out/<case-stem>.pvd, opens every frame it lists with
vtkXMLUnstructuredGridReader and checks, per frame:
  * the point count equals summary.json's "points", one VTK_VERTEX cell each;
  * displacement (3), velocity (3), damage (1), material (1), body (1) exist
    with those component counts, are finite, material/body are integers and
    damage lies in [0, 1].
The .pvd must be well-formed with strictly increasing times; if this VTK build
has a PVD reader (ParaView's vtkPVDReader) it is also opened with that.
Exit status 0 if everything holds, 1 otherwise (every failure is listed).
"""
from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from read_vtu_fields import OutputFormatError, read_pvd, read_vtu  # noqa: E402

REQUIRED = {"displacement": 3, "velocity": 3, "damage": 1, "material": 1, "body": 1}
INTEGER = {"material", "body"}
RUN_TIMEOUT_S = 600


class Checker:
    def __init__(self) -> None:
        self.failures: list[str] = []

    def expect(self, ok: bool, message: str) -> bool:
        if not ok:
            self.failures.append(message)
        return ok


def run_case(binary: str, case: Path, out: Path, chk: Checker) -> bool:
    # A stale folder from an earlier run could hide a command that writes
    # nothing, so start from an empty one.
    if out.exists():
        shutil.rmtree(out)
    cmd = [binary, "run", str(case), "-o", str(out), "--overwrite", "--set", "time.end_time=6e-6", "--set", "output.frame_every=5"]
    print("running:", " ".join(cmd), flush=True)
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=RUN_TIMEOUT_S)
    except (OSError, subprocess.TimeoutExpired) as e:
        return chk.expect(False, f"could not run the command: {e}")
    if proc.returncode != 0:
        sys.stdout.write(proc.stdout[-4000:])
        sys.stderr.write(proc.stderr[-4000:])
    return chk.expect(proc.returncode == 0, f"command exited with status {proc.returncode}")


def check_pvd_with_vtk(pvd: Path, frames: int, chk: Checker) -> str:
    """Optional: only ParaView's VTK (or old VTK with vtkXMLCollectionReader)
    ships a .pvd reader; plain VTK 9 pip/apt builds do not."""
    import vtk

    cls = None
    for name in ("vtkPVDReader", "vtkXMLCollectionReader"):
        cls = getattr(vtk, name, None)
        if cls is not None:
            break
    if cls is None:
        return "skipped (no PVD reader class in this VTK build)"
    reader = cls()
    errors: list[str] = []
    reader.AddObserver("ErrorEvent", lambda obj, ev: errors.append(ev))
    reader.SetFileName(str(pvd))
    reader.UpdateInformation()
    info = reader.GetExecutive().GetOutputInformation(0)
    key = vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS()
    steps = info.Get(key) if info.Has(key) else None
    n = len(steps) if steps is not None else 0
    chk.expect(not errors, f"{cls.__name__} reported errors reading {pvd}")
    chk.expect(n == frames, f"{cls.__name__} sees {n} time steps, the .pvd lists {frames}")
    return f"{cls.__name__}: {n} time steps"


def check_frame(vtu: Path, points: int | None, chk: Checker) -> str:
    try:
        frame = read_vtu(vtu)
    except Exception as e:  # noqa: BLE001 - any failure to read is a finding, not a crash
        chk.expect(False, str(e) if isinstance(e, OutputFormatError)
                   else f"{vtu}: {type(e).__name__}: {e}")
        return f"{vtu.name}: UNREADABLE"
    n = len(frame.points)
    if points is not None:
        chk.expect(n == points, f"{vtu.name}: {n} points, summary.json says {points}")
    chk.expect(frame.cells == n, f"{vtu.name}: {frame.cells} cells for {n} points")
    chk.expect(bool(np.all(frame.cell_types == 1)), f"{vtu.name}: cells are not all VTK_VERTEX")
    chk.expect(bool(np.all(np.isfinite(frame.points))), f"{vtu.name}: non-finite positions")
    for name, comps in REQUIRED.items():
        v = frame.fields.get(name)
        if not chk.expect(v is not None, f"{vtu.name}: no point-data array '{name}'"):
            continue
        got = 1 if v.ndim == 1 else v.shape[1]
        chk.expect(got == comps, f"{vtu.name}: '{name}' has {got} components, expected {comps}")
        chk.expect(len(v) == n, f"{vtu.name}: '{name}' has {len(v)} tuples for {n} points")
        chk.expect(bool(np.all(np.isfinite(v))), f"{vtu.name}: '{name}' has non-finite values")
        if name in INTEGER:
            chk.expect(name in frame.integer_fields, f"{vtu.name}: '{name}' is not an integer array")
    d = frame.fields.get("damage")
    if d is not None and d.size:
        lo, hi = float(np.min(d)), float(np.max(d))
        chk.expect(lo >= 0.0 and hi <= 1.0, f"{vtu.name}: damage outside [0, 1]: [{lo}, {hi}]")
        return f"{vtu.name}: {n} points, {len(frame.fields)} arrays, damage [{lo:.4g}, {hi:.4g}]"
    return f"{vtu.name}: {n} points, {len(frame.fields)} arrays"


def main(argv: list[str]) -> int:
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 1
    binary, case, workdir = argv[1], Path(argv[2]), Path(argv[3])
    out = workdir / "out"
    chk = Checker()
    workdir.mkdir(parents=True, exist_ok=True)

    if run_case(binary, case, out, chk):
        points = None
        summary_path = out / "summary.json"
        try:
            summary = json.loads(summary_path.read_text())
            points = int(summary["points"])
        except (OSError, ValueError, KeyError, TypeError) as e:
            chk.expect(False, f"{summary_path}: cannot read 'points': {e}")

        pvd = out / f"{case.stem}.pvd"
        frames: list[tuple[float, Path]] = []
        try:
            frames = read_pvd(pvd)
            chk.expect(len(frames) > 0, f"{pvd}: lists no frames")
        except (OSError, OutputFormatError) as e:
            chk.expect(False, f"{pvd}: {e}")
        times = [t for t, _ in frames]
        chk.expect(all(math.isfinite(t) for t in times), f"{pvd}: non-finite timestep")
        chk.expect(all(a < b for a, b in zip(times, times[1:])),
                   f"{pvd}: timesteps not strictly increasing: {times}")

        print(f"{pvd}: {len(frames)} frame(s), t = {times[0] if times else '-'} .. "
              f"{times[-1] if times else '-'}; summary.json points = {points}")
        for _, vtu in frames:
            print("  " + check_frame(vtu, points, chk))
        if frames:
            print("  PVD reader: " + check_pvd_with_vtk(pvd, len(frames), chk))

    if chk.failures:
        print(f"FAIL: {len(chk.failures)} problem(s)")
        for f in chk.failures:
            print("  - " + f)
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
