#!/usr/bin/env bash
# The second README command: builds if needed, then runs the whole test suite
# (unit, physics, CLI, determinism, golden regression) under ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/build.sh"
# On a shared 2-core machine, spinning OpenMP threads wait a whole time slice
# for a descheduled partner (bench/README.md); passive waiting avoids it.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
ctest --test-dir "${BUILD_DIR:-$root/build}" --output-on-failure -j "${JOBS:-$(nproc)}"
