#!/usr/bin/env bash
# Regenerates the DEM golden files (docs/golden-files.md). Regenerating is a
# deliberate act: commit the result with the reason the numbers changed.
#   usage: golden/regenerate.sh [BUILD_DIR]   (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
dem_run=$(cd "$build" && pwd)/dem/dem-run
out=$root/golden/dem
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# name | case | seed | overrides (space-separated section.key=value)
golden_runs=(
  "shear2d|cases/small/shear2d-small.ini|1|prepare.compaction_time=8 run.n_out=10"
  "shear3d|cases/small/shear3d-small.ini|3|prepare.compaction_time=4 run.n_out=4"
  "chute2d|cases/small/chute2d-small.ini|2|prepare.compaction_time=8 run.n_out=5"
  "lees-edwards3d|cases/small/lees-edwards3d-small.ini|4|prepare.compaction_time=4 run.n_out=4"
  "inclined3d|cases/small/inclined3d-small.ini|5|prepare.compaction_time=3 run.n_out=3 coarsegrain.lines_y=20 coarsegrain.lines_z=20"
)

for entry in "${golden_runs[@]}"; do
  IFS='|' read -r name case seed overrides <<<"$entry"
  # Run from the repository root with the case's relative path, so the file
  # records `cases/...` and no path of this machine.
  args=(--seed "$seed" "$case" -q --threads 2 -o "$tmp/$name")
  for o in $overrides; do args+=(--set "$o"); done
  (cd "$root" && "$dem_run" "${args[@]}") >"$tmp/$name.out"
  fingerprint=$(sed -n 's/^fingerprint: //p' "$tmp/$name.out")
  cp "$tmp/$name.run.h5" "$out/$name.run.h5"
  /usr/bin/python3 - "$out/$name.json" "$name" "$case" "$seed" "$fingerprint" $overrides <<'PY'
import json, sys
path, name, case, seed, fp, *overrides = sys.argv[1:]
json.dump({
    "name": name,
    "program": "dem-run",
    "case": case,
    "seed": int(seed),
    "set": overrides,
    "fingerprint": fp,
    "run_file": name + ".run.h5",
    "tolerance": "bitwise: fingerprint, every time series and every in-situ coarse-grained field "
                 "(docs/dem-model.md determinism contract)",
    "regenerate": "golden/regenerate.sh",
}, open(path, "w"), indent=2)
open(path, "a").write("\n")
PY
  echo "$name: $fingerprint"
done
