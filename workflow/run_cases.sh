#!/usr/bin/env bash
# Runs a list of case files one after another into OUTDIR, resuming any run
# that left a checkpoint (so a batch killed at the end of a session continues
# where it stopped next time). Finished runs (their run file says finished)
# are skipped.
#   usage: workflow/run_cases.sh OUTDIR SEED CASE.ini [CASE.ini ...]
#   env:   THREADS (default 1), DEM_RUN (default build/dem/dem-run)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$1; seed=$2; shift 2
dem_run=${DEM_RUN:-$root/build/dem/dem-run}
mkdir -p "$out"
for case in "$@"; do
  name=$(basename "$case" .ini)
  prefix="$out/$name.seed$seed"
  if [ -f "$prefix.run.h5" ] && /usr/bin/python3 "$root/workflow/fields_file.py" finished "$prefix.run.h5"; then
    echo "run_cases: $name done"
    continue
  fi
  # Continue from a checkpoint (the newest, or dem-run falls back to the
  # previous one); else start again, replacing what an earlier attempt left.
  restart=()
  if [ -f "$prefix.ckpt.h5" ] || [ -f "$prefix.ckpt.prev.h5" ]; then restart=(--restart); fi
  echo "run_cases: $name ${restart[*]}"
  [ ${#restart[@]} -eq 0 ] && restart=(--overwrite)
  "$dem_run" --seed "$seed" "$case" -o "$prefix" --threads "${THREADS:-1}" --log-interval 60 "${restart[@]}" \
    > "$prefix.log" 2>&1 || echo "run_cases: $name failed (exit $?), see $prefix.log"
done
