#!/usr/bin/env bash
# Proves the repository is self-contained: clones the committed HEAD of SRC
# into a fresh temporary folder that has no siblings, then, from the clone
# alone, checks that no tracked file names a sibling folder of the repository,
# regenerates-and-compares the case files from the in-repository run table,
# configures and builds the programs, and runs a small DEM case and a chute
# solve. Any read of a sibling folder (or of the source
# checkout) would fail here, because neither exists beside the clone.
#   usage: clone_and_run.sh SRC [JOBS]
set -euo pipefail
src=$1
jobs=${2:-2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
git clone -q --no-local "$src" "$tmp/repo"
cd "$tmp/repo"
echo "standalone: cloned $(git rev-parse --short HEAD) into $tmp/repo (siblings: $(ls "$tmp" | grep -vc '^repo$'))"

# Written as two pieces so that this script does not match itself.
outside='\.\./'shared'|/wo''rk/'
if git grep -nIE "$outside"; then
  echo "standalone: tracked files name paths outside the repository (above)" >&2
  exit 1
fi

/usr/bin/python3 cases/generate_cases.py --check

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGR_BUILD_TESTS=OFF -DGR_BUILD_BENCHMARKS=OFF >/dev/null
nice cmake --build build -j "$jobs" --target dem-run fv-chute >/dev/null

mkdir out
build/dem/dem-run --seed 1 cases/small/shear2d-small.ini -q -o out/shear --set run.n_out=3
test -s out/shear.run.h5
build/continuum/fv-chute --mu-model local -o out/chute.h5 2>/dev/null
test -s out/chute.h5
echo "standalone: the clone builds and runs on its own"
