#!/usr/bin/python3
"""A distributed checkpoint whose write fails (PERIFRAC_FAIL_WRITE, as a full disk) fails on
every rank at once, as the one-rank run's does: exit 1, one error line naming the file,
summary.json "failed", the earlier checkpoint byte for byte as it was and no temporary left;
a restart from it then ends with the state_hash of the run never stopped. With parallel HDF5
every rank writes the file, and rank 0 decides the commit for all (io/checkpoint_parallel.cpp).

usage: check_checkpoint_fault.py PERIFRAC CASE WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys

perifrac, case, work = sys.argv[1:4]
env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
mpi = ["mpirun", "-np", "3", "--oversubscribe"]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)


def run(args, extra_env=None):
    result = subprocess.run(mpi + [perifrac] + args, env=dict(env, **(extra_env or {})),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return result.returncode, result.stdout


def summary(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


failures = []
out, straight = os.path.join(work, "out"), os.path.join(work, "straight")
code, text = run(["run", case, "-o", out, "--set", "time.steps=40", "--set", "output.checkpoint_every=40"])
if code != 0:
    sys.exit(f"FAIL: the first run exited {code}:\n{text[-2000:]}")
with open(os.path.join(out, "checkpoint.h5"), "rb") as f:
    before = f.read()
code, text = run(["run", "--restart", out, "--set", "time.steps=80"], {"PERIFRAC_FAIL_WRITE": "checkpoint.h5"})
errors = [line for line in text.splitlines() if line.startswith("perifrac: error:")]
print(f"failed write at 3 ranks: exit {code}, {len(errors)} error line(s): {errors[0] if errors else ''}")
if code != 1:
    failures.append(f"exit {code}, expected 1")
if len(errors) != 1 or "checkpoint.h5" not in errors[0]:
    failures.append(f"error lines {errors}, expected one naming checkpoint.h5")
if summary(out).get("status") != "failed":
    failures.append(f"summary status {summary(out).get('status')}")
with open(os.path.join(out, "checkpoint.h5"), "rb") as f:
    if f.read() != before:
        failures.append("the earlier checkpoint changed")
left = [name for name in os.listdir(out) if ".tmp." in name]
if left:
    failures.append(f"temporaries left: {left}")
code, text = run(["run", "--restart", out, "--set", "time.steps=80"])
code_straight, _ = run(["run", case, "-o", straight, "--set", "time.steps=80"])
if code != 0 or code_straight != 0:
    failures.append(f"restart exit {code}, straight run exit {code_straight}")
else:
    a, b = summary(out)["state_hash"], summary(straight)["state_hash"]
    print(f"restart from the kept checkpoint: state_hash {a}, straight run {b}")
    if a != b:
        failures.append("the restart's state_hash differs from the straight run's")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
