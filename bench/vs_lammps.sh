#!/usr/bin/env bash
# dem-run against LAMMPS (bench/README.md, "dem-run against LAMMPS"; not run by CI):
# prepares the same sheared Lees-Edwards states for both codes, times both on
# the same steps in alternation and prints ns per particle-step, the ratio
# LAMMPS / dem-run and a physics check (contacts, shear stress).
#   usage: bench/vs_lammps.sh [--large] [--reps 3] [--dims 3,2] [--sizes 2000,8000] [--threads 1,2] ...
#          (bench/vs_lammps.py --help lists every option)
# Needs: /usr/bin/python3 with h5py and numpy; LAMMPS as `lmp` with the
# GRANULAR package (29Sep2021 checked), and mpirun for 2 ranks.
# BUILD_DIR (default build/) is configured and dem-run built there when missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
if [[ ! -x $build/dem/dem-run || ! -x $build/bench/start_state_from_checkpoint || ! -x $build/bench/core_link_round_trip ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGR_BUILD_BENCHMARKS=ON >/dev/null
  nice cmake --build "$build" -j"${JOBS:-2}" --target dem-run start_state_from_checkpoint core_link_round_trip >/dev/null
fi
command -v "${LMP:-lmp}" >/dev/null || { echo "vs_lammps.sh: LAMMPS (lmp) not found" >&2; exit 2; }
echo "# $(date -u +%Y-%m-%dT%H:%MZ), $(uname -sm), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), uptime:$(uptime)"
echo "# $("${LMP:-lmp}" -h | grep -m1 'Large-scale' | sed 's/^ *//'); dem-run $(git -C "$root" describe --always --dirty 2>/dev/null || echo '?')"
# Two-thread speed-ups follow the distance between the cores, which a
# virtual machine's host may change while the table runs: measured before and after.
"$build/bench/core_link_round_trip" | sed 's/^/# before: /'
/usr/bin/python3 "$root/bench/vs_lammps.py" --dem-run "$build/dem/dem-run" \
  --start-state-tool "$build/bench/start_state_from_checkpoint" --lmp "${LMP:-lmp}" "$@"
"$build/bench/core_link_round_trip" | sed 's/^/# after: /'
