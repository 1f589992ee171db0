#!/usr/bin/env bash
# The uninterrupted quick campaign that the other campaign tests compare with
# (ctest fixture campaign_reference): every product made, every run finished once.
#   usage: tests/campaign/reference.sh OUT_DIR BUILD_DIR
source "$(dirname "$0")/campaign_lib.sh"
out=$1 BUILD=$2
rm -rf "$out"
campaign "$out" -q
expect_files "$out/results/quick" "${QUICK_PRODUCTS[@]}"
for log in "$out"/runs/quick/*.seed1.log; do
  n=$(grep -c '^== run_dem ' "$log" || true)
  [ "$n" = 1 ] || { echo "FAIL: $log: $n dem-run invocations in an uninterrupted campaign" >&2; exit 1; }
done
# A second call finds nothing to do.
campaign "$out" -n | tee "$out/second.txt"
grep -q 'Nothing to be done' "$out/second.txt"
cut -f1,2 "$out/results/quick/fingerprints.tsv"
