#!/usr/bin/python3
"""Writes this check's judged case (the crack flow, softening bonds, the calibrated
criterion: crack_flow_variant of case.yaml) at CI size (dx = 2 mm) or full size
(--full: dx = 1 mm, dt 5e-7 s), for the distributed tests and benchmarks (issue 21).

usage: judged_case.py OUT.yaml [--full]
"""
import importlib.machinery
import importlib.util
import os
import sys

import yaml

KGD = os.path.dirname(os.path.abspath(__file__))


def judged_case(full=False):
    sys.path.insert(0, KGD)
    sys.dont_write_bytecode = True
    loader = importlib.machinery.SourceFileLoader("kgd_check", os.path.join(KGD, "check"))
    spec = importlib.util.spec_from_loader("kgd_check", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    with open(os.path.join(KGD, "case.yaml")) as f:
        base = yaml.safe_load(f)
    if full:
        base = module.with_spacing(base, 0.001, 0.06, 5e-7)
    return module.crack_flow_variant(base)


def main():
    out = sys.argv[1]
    with open(out, "w") as f:
        yaml.safe_dump(judged_case("--full" in sys.argv[2:]), f, sort_keys=False)


if __name__ == "__main__":
    main()
