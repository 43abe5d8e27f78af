#!/usr/bin/env bash
# Fresh Debian 12 machine -> dependencies, build, and the whole test suite
# (unit, verification, output and CI-sized validation cases).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
