#!/usr/bin/python3
"""What does not run distributed yet is refused at set-up under mpirun: exit 2 on every rank,
one message naming the key, and no output folder (issue 21).

usage: check_refusal.py PERIFRAC CASE WORKDIR KEY [ARGS...]   (ARGS go to the run, e.g. --set)
"""
import os
import shutil
import subprocess
import sys

perifrac, case, work, key = sys.argv[1:5]
extra = sys.argv[5:]
env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
shutil.rmtree(work, ignore_errors=True)
out = os.path.join(work, "out")
result = subprocess.run(["mpirun", "-np", "2", "--oversubscribe", perifrac, "run", case, "-o", out] + extra,
                        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(result.stdout[-2000:])
failures = []
if result.returncode != 2:
    failures.append(f"exit {result.returncode}, expected 2")
if f"(key: {key})" not in result.stdout:
    failures.append(f"no message naming the key {key}")
if result.stdout.count("does not run on several ranks") != 1:
    failures.append("the message must come once (rank 0 speaks)")
if os.path.exists(out):
    failures.append(f"{out} was created")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
