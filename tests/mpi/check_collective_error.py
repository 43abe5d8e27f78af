#!/usr/bin/python3
"""A distributed run that goes unstable stops on every rank at once with the message of the
one-rank run (issue 21: errors collective): exit 3, the message printed once, and
summary.json "failed" with it. Two ways to fail: a time step far above the stable one (the
energy guard, a global total) and a point moving more than a spacing in a step (found on
one rank: every rank throws the first failing rank's error).

usage: check_collective_error.py PERIFRAC CASE WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys

perifrac, case, work = sys.argv[1:4]
env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
shutil.rmtree(work, ignore_errors=True)
failures = []
for name, sets in [("energy_guard", ["time.dt=2e-6", "time.steps=50"]),
                   ("point_too_fast", ["bodies.0.initial_velocity=[5000, 0]", "time.steps=50"])]:
    args = [a for s in sets for a in ("--set", s)]
    outcome = {}
    for ranks in (1, 3):
        out = os.path.join(work, f"{name}_{ranks}")
        prefix = [] if ranks == 1 else ["mpirun", "-np", str(ranks), "--oversubscribe"]
        result = subprocess.run(prefix + [perifrac, "run", case, "-o", out] + args, env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        errors = [line for line in result.stdout.splitlines() if line.startswith("perifrac: error:")]
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        outcome[ranks] = (result.returncode, errors, summary.get("status"), summary.get("message"))
        print(f"{name} at {ranks} rank(s): exit {result.returncode}, {len(errors)} error line(s): "
              f"{errors[0] if errors else ''}")
    serial, distributed = outcome[1], outcome[3]
    if distributed[0] != 3 or serial[0] != 3:
        failures.append(f"{name}: exit {serial[0]} (1 rank) and {distributed[0]} (3 ranks), expected 3")
    if len(distributed[1]) != 1:
        failures.append(f"{name}: {len(distributed[1])} error lines at 3 ranks, expected one")
    if distributed[1] != serial[1] or distributed[3] != serial[3]:
        failures.append(f"{name}: the 3-rank message differs from the 1-rank one")
    if distributed[2] != "failed":
        failures.append(f"{name}: summary status {distributed[2]}")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
