#!/usr/bin/python3
"""tools/plot.py on a short run: runs CASE for a few steps and checks that the tool writes
its PNG files, non-empty and with a PNG signature.

usage: check_plot.py PERIFRAC CASE.yaml WORK_DIR [--set KEY=VALUE ...]
"""
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
PLOT = HERE.parent.parent / "tools" / "plot.py"


def main():
    perifrac, case, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    sets = sys.argv[4:]
    run_dir, png_dir = work / "run", work / "png"
    cmd = [perifrac, "run", str(case), "-o", str(run_dir), "--threads", "1", "--overwrite"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    for old in png_dir.glob("*.png"):
        old.unlink()
    out = subprocess.run(["/usr/bin/python3", str(PLOT), str(run_dir), "--out", str(png_dir)],
                         check=True, capture_output=True, text=True)
    print(out.stdout, end="")
    stem = case.stem
    expected = [png_dir / f"{stem}_frame.png", png_dir / f"{stem}_series.png"]
    failed = False
    for path in expected:
        data = path.read_bytes() if path.is_file() else b""
        ok = len(data) > 1000 and data[:8] == b"\x89PNG\r\n\x1a\n"
        print(f"{path.name}: {len(data)} bytes {'ok' if ok else 'MISSING OR NOT A PNG'}")
        failed |= not ok
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
