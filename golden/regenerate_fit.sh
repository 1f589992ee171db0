#!/usr/bin/env bash
# Regenerates the fit golden files (docs/golden-files.md) from the finished runs of a
# 2D mu_p = 0.4 family: small fields files (cg --in-situ --no-series) and the
# rheology.json that `fit` makes of them. Deliberate: commit with the reason.
#   usage: golden/regenerate_fit.sh RUN_DIR [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=$1
build=${2:-$root/build}
out=$root/golden/fit
rm -f "$out"/*.fields.h5 "$out"/*.fields.csv
for run in "$runs"/*.run.h5; do
  /usr/bin/python3 "$root/workflow/fields_file.py" finished "$run" || { echo "skip unfinished $run"; continue; }
  name=$(basename "$run" .run.h5)
  "$build/coarsegrain/cg" "$run" --in-situ --no-series -o "$out/$name.fields.h5" >/dev/null
  rm -f "$out/$name.fields.csv"
done
# The fit options of the regression test (tests/cli/golden/fit_golden_test.cpp).
cd "$out"
"$build/fit/fit" *.fields.h5 --family 2d-mup0.4 --p-step 0.01 --bootstrap 20 --bootstrap-fits 3 --seed 7 \
  -o rheology.json
