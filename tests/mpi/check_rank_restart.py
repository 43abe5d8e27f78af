#!/usr/bin/python3
"""A checkpoint written at one rank count restarts at another (issue 21): the run continued
from it ends with the state_hash and series.csv of the uninterrupted serial run.

usage: check_rank_restart.py PERIFRAC CASE WORKDIR STEPS SPLIT WRITE_RANKS:RESTART_RANKS ... [-- ARGS]
  e.g. 3:2 (checkpoint at 3 ranks, restart at 2), 1:3, 2:1; rank count 1 runs without mpirun.
  ARGS go to every run (e.g. --unset apertures). A static case (time.solver: static) counts
  iterations: STEPS and SPLIT set time.max_iterations.
"""
import json
import os
import shutil
import subprocess
import sys


def run(ranks, args, env):
    prefix = [] if ranks == 1 else ["mpirun", "-np", str(ranks), "--oversubscribe"]
    result = subprocess.run(prefix + args, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode not in (0, 4):  # 4: a static run stopped at max_iterations, as asked
        sys.exit(f"FAIL: {' '.join(prefix + args)} exited {result.returncode}:\n{result.stdout[-3000:]}")


def outcome(out):
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out, "series.csv")) as f:
        return summary, f.read()


def main():
    perifrac, case, work, steps, split = sys.argv[1:6]
    rest = sys.argv[6:]
    extra = rest[rest.index("--") + 1:] if "--" in rest else []
    rest = rest[:rest.index("--")] if "--" in rest else rest
    pairs = [tuple(int(n) for n in pair.split(":")) for pair in rest]
    with open(case) as f:
        count = "time.max_iterations" if "solver: static" in f.read() else "time.steps"
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    straight = os.path.join(work, "straight")
    run(1, [perifrac, "run", case, "-o", straight, "--set", f"{count}={steps}",
            "--set", f"output.series_every={split}"] + extra, env)
    reference, reference_series = outcome(straight)
    print(f"straight serial run: state_hash {reference['state_hash']}, broken bonds {reference['broken_bonds']}")
    failed = False
    for write, restart in pairs:
        out = os.path.join(work, f"write_{write}_restart_{restart}")
        run(write, [perifrac, "run", case, "-o", out, "--set", f"{count}={split}",
                    "--set", f"output.series_every={split}", "--set", f"output.checkpoint_every={split}"] + extra,
            env)
        halfway, _ = outcome(out)
        run(restart, [perifrac, "run", "--restart", out, "--set", f"{count}={steps}"], env)
        summary, series = outcome(out)
        same = summary["state_hash"] == reference["state_hash"]
        print(f"checkpoint at {write} rank(s), step {halfway['steps']} (hash {halfway['state_hash']}); "
              f"restart at {restart}: ranks {summary['ranks']}, state_hash {summary['state_hash']} "
              f"{'==' if same else '!='} straight")
        if not same:
            failed = True
        if summary["ranks"] != restart or halfway["ranks"] != write:
            print("FAIL: the runs did not use the rank counts asked for")
            failed = True
        if halfway["state_hash"] == reference["state_hash"]:
            print("FAIL: the checkpoint's state is already the final one: the restart shows nothing")
            failed = True
        if series != reference_series:
            print("FAIL: series.csv differs from the straight run's")
            failed = True
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
