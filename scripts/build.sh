#!/usr/bin/env bash
# Configures and builds perifrac into build/ (warnings are errors): everything, or the
# target in PERIFRAC_BUILD_TARGET.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPERIFRAC_WERROR=ON "$@"
# PERIFRAC_BUILD_TARGET=perifrac builds the program alone (scripts/quickstart.sh: no tests,
# no benchmarks, about a third of the full build).
cmake --build build -j"$(nproc)" ${PERIFRAC_BUILD_TARGET:+--target "$PERIFRAC_BUILD_TARGET"}
