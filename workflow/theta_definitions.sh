#!/usr/bin/env bash
# The Lees-Edwards check of the temperature definitions (docs/coarse-graining.md,
# "Temperature: two definitions"): 2D homogeneous shear at several packing
# fractions (hence several I), each run coarse-grained from its dumps by
# theta-check against the fluctuation about the imposed profile; the rows go
# into one CSV, drawn by workflow/plot_theta_definitions.py.
#   usage: workflow/theta_definitions.sh [BUILD_DIR] [OUT_DIR]
#   defaults: build, results/theta-definitions   (about 2 min per run on one core)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
out=${2:-$root/results/theta-definitions}
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Packing fractions spanning I ~ 0.15 to 0.5 at the case's shear rate (0.5 / t0),
# in the case's box (Lx = 80 d, 500 disks) and in one half as long (Lx = 40 d,
# the same disks, so twice as tall): a plane then holds half as many disks.
phis=(0.76 0.74 0.72 0.70 0.68)
lengths=(80 40)
csv=$out/lees-edwards-2d.csv
first=1
for Lx in "${lengths[@]}"; do
  for phi in "${phis[@]}"; do
    name=le-Lx$Lx-phi$phi
    # From the repository root with the case's relative path: the files record
    # `cases/...`, no path of this machine.
    (cd "$root" && nice "$build/dem/dem-run" --seed 1 cases/small/lees-edwards2d-small.ini -q -o "$tmp/$name" \
      --set system.Lx="$Lx" --set system.packing_fraction="$phi" --set output.dump_every=1 \
      --set prepare.compaction_time=8) >/dev/null
    "$build/coarsegrain/theta-check" "$tmp/$name.run.h5" -o "$tmp/row.csv"
    if [ $first = 1 ]; then head -n 2 "$tmp/row.csv" >"$tmp/all.csv"; first=0; fi
    tail -n +3 "$tmp/row.csv" >>"$tmp/all.csv"
    rm -f "$tmp/$name".*
  done
done
mv "$tmp/all.csv" "$csv"
/usr/bin/python3 "$root/workflow/plot_theta_definitions.py" "$csv" -o "$out/lees-edwards-2d.png"
echo "csv: $csv"
