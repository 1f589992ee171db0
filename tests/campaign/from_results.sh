#!/usr/bin/env bash
# A fresh clone redoes every fit and figure of the quick preset from the
# committed fields files alone (results/quick/fields/, results/quick/runs/):
# `snakemake figures_from_results` makes every product and runs no DEM.
#   usage: tests/campaign/from_results.sh OUT_DIR BUILD_DIR
source "$(dirname "$0")/campaign_lib.sh"
out=$1 BUILD=$2
rm -rf "$out"
mkdir -p "$out/results/quick"
cp -r "$ROOT/results/quick/fields" "$ROOT/results/quick/runs" "$out/results/quick/"
campaign "$out" figures_from_results -q
expect_files "$out/results/quick" "${QUICK_PRODUCTS[@]}"
[ ! -e "$out/runs" ] || { echo "FAIL: figures_from_results ran the DEM" >&2; exit 1; }
for png in $(cd "$out/results/quick" && find . -name '*.png'); do
  head -c 8 "$out/results/quick/$png" | od -An -tx1 | grep -q '89 50 4e 47' || { echo "FAIL: $png is not a PNG" >&2; exit 1; }
done
echo "figures_from_results: $(cd "$out/results/quick" && find . -name '*.png' | wc -l) figures from the committed fields, no DEM"
