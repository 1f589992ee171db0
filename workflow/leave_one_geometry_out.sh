#!/usr/bin/env bash
# p of a family with one geometry's runs left out at a time (REPRODUCTION.md,
# "Leaving one geometry out"): which geometry pulls p where. One fit per
# geometry found among the files' names, with the golden test's fast
# bootstrap (the point estimates do not depend on it), two at a time; prints
# one line per geometry and keeps each fit's json and log in OUT (default
# build/leave-one-geometry-out-FAMILY).
# Options after `--` go to every fit (e.g. `-- --chi2-errors xy`).
#   usage: workflow/leave_one_geometry_out.sh FAMILY FIELDS... [-- FIT_OPTIONS...]
#   e.g.   workflow/leave_one_geometry_out.sh 2d-mup0.4 results/reduced-2d-mup0.4-{subset,seed2}/fields/*.fields.h5
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
[ $# -ge 2 ] || { echo "usage: workflow/leave_one_geometry_out.sh FAMILY FIELDS..." >&2; exit 2; }
family=$1
shift
all=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do all+=("$1"); shift; done
[ $# -gt 0 ] && shift
fit_options=("$@")
out=${OUT:-$build/leave-one-geometry-out-$family}
mkdir -p "$out"
# The geometry is the part of a fields file's name after the family: STEM-FAMILY-GEOMETRY.seedN.fields.h5.
geometries=$(for f in "${all[@]}"; do basename "$f" | sed -E "s/^.*-$family-(.*)\.seed[0-9]+\.fields\.h5$/\1/"; done | sort -u)
fit_without() {
  local g=$1 keep=() f
  for f in "${all[@]}"; do [[ $(basename "$f") == *-$family-$g.seed* ]] || keep+=("$f"); done
  nice "$build/fit/fit" --family "$family" --theta Theta --max-I-error 0.5 --bootstrap 20 --bootstrap-fits 3 \
    --seed 7 "${fit_options[@]}" -o "$out/without-$g.json" "${keep[@]}" > "$out/without-$g.log" 2>&1
  echo "without $g (${#keep[@]} runs): $(grep -E '^p ' "$out/without-$g.log" | tr -s ' ' | tr '\n' ' ')"
}
running=0
for g in $geometries; do
  fit_without "$g" &
  running=$((running + 1))
  if [ $running -eq 2 ]; then wait -n; running=$((running - 1)); fi
done
wait
