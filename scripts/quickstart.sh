#!/usr/bin/env bash
# Fresh Debian 12 machine -> dependencies, build, and the default example run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
PERIFRAC_BUILD_TARGET=perifrac scripts/build.sh   # the program only: the tests build with scripts/test.sh
# The default example: a fluid-driven fracture (examples/README.md), then its pictures.
build/perifrac run examples/fluid_fracture.yaml -o out/fluid_fracture --overwrite
/usr/bin/python3 tools/plot.py out/fluid_fracture
echo "Output in out/fluid_fracture: out/fluid_fracture/fluid_fracture_frame.png (damage with the"
echo "well's water, the crack's water pressure), fluid_fracture_series.png; open fluid_fracture.pvd in ParaView."
