#!/usr/bin/env bash
# The second README command: builds if needed, then runs the whole test suite
# (unit, physics, CLI, determinism, golden regression) under ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/build.sh"
ctest --test-dir "${BUILD_DIR:-$root/build}" --output-on-failure -j "${JOBS:-$(nproc)}"
