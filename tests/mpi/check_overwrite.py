#!/usr/bin/python3
"""--overwrite removes a distributed run's frames too (its .pvtu and per-rank pieces), and a
folder holding a distributed run is refused without it (issue 20's output-folder rule).

usage: check_overwrite.py PERIFRAC CASE WORKDIR
"""
import glob
import os
import shutil
import subprocess
import sys

perifrac, case, work = sys.argv[1:4]
env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
shutil.rmtree(work, ignore_errors=True)
out = os.path.join(work, "out")
short = ["--set", "time.steps=20", "--set", "output.frame_every=10"]
failures = []
first = subprocess.run(["mpirun", "-np", "2", "--oversubscribe", perifrac, "run", case, "-o", out] + short,
                       env=env, capture_output=True, text=True)
pieces = glob.glob(os.path.join(out, "frames", "*.pvtu")) + glob.glob(os.path.join(out, "frames", "*_1.vtu"))
if first.returncode != 0 or not pieces:
    failures.append(f"the 2-rank run exited {first.returncode} with {len(pieces)} .pvtu/piece files")
again = subprocess.run([perifrac, "run", case, "-o", out] + short, env=env, capture_output=True, text=True)
if again.returncode != 2:
    failures.append(f"a run into the distributed run's folder without --overwrite exited {again.returncode}, not 2")
replaced = subprocess.run([perifrac, "run", case, "-o", out, "--overwrite"] + short, env=env,
                          capture_output=True, text=True)
left = glob.glob(os.path.join(out, "frames", "*.pvtu")) + glob.glob(os.path.join(out, "frames", "*_?.vtu"))
if replaced.returncode != 0 or left:
    failures.append(f"--overwrite exited {replaced.returncode} and left {sorted(left)[:4]}")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
