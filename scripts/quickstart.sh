#!/usr/bin/env bash
# Fresh Debian 12 machine -> dependencies, build, and the default example run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build/perifrac run examples/plate_tension.yaml -o out/plate_tension --overwrite
echo "Output in out/plate_tension: open out/plate_tension/plate_tension.pvd in ParaView."
