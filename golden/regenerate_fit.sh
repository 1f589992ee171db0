#!/usr/bin/env bash
# Regenerates the fit golden files (docs/golden-files.md) from the finished
# runs of a 2D mu_p = 0.4 family: small fields files (cg --in-situ --no-series)
# and the rheology.json that `fit` makes of them. SOURCE_DIR holds either
# dem-run run files (*.run.h5; each finished one is coarse-grained) or fields
# files that the campaign already made the same way and committed
# (results/PRESET/fields/*.fields.h5; copied as they are). Deliberate: commit
# with the reason.
#   usage: golden/regenerate_fit.sh SOURCE_DIR [BUILD_DIR]
#   today's files: golden/regenerate_fit.sh results/reduced-2d-mup0.4-subset/fields
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
src=$1
build=${2:-$root/build}
out=$root/golden/fit
shopt -s nullglob
runs=("$src"/*.run.h5) fields=("$src"/*.fields.h5)
if [ ${#runs[@]} -eq 0 ] && [ ${#fields[@]} -eq 0 ]; then
  echo "regenerate_fit.sh: no *.run.h5 or *.fields.h5 in $src" >&2
  exit 2
fi
rm -f "$out"/*.fields.h5 "$out"/*.fields.csv
for run in "${runs[@]}"; do
  /usr/bin/python3 "$root/workflow/fields_file.py" finished "$run" || { echo "skip unfinished $run"; continue; }
  name=$(basename "$run" .run.h5)
  "$build/coarsegrain/cg" "$run" --in-situ --no-series -o "$out/$name.fields.h5" >/dev/null
  rm -f "$out/$name.fields.csv"
done
for f in "${fields[@]}"; do cp "$f" "$out/"; done
# The fit options of the regression test (tests/cli/golden/fit_golden_test.cpp);
# --max-I-error 0.5 is the resolution cut of REPRODUCTION.md, with which both
# of p's minima lie inside the scan on these runs.
cd "$out"
"$build/fit/fit" *.fields.h5 --family 2d-mup0.4 --p-step 0.01 --bootstrap 20 --bootstrap-fits 3 --seed 7 \
  --max-I-error 0.5 -o rheology.json
