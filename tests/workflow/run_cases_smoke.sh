#!/usr/bin/env bash
# Smoke test of workflow/run_cases.sh: a batch of one tiny case (the golden
# shear2d run's settings, well under a second) into a fresh OUT_DIR; the run
# file must say finished, a second call must skip it, and plot_fields.py must
# draw it. run_cases.sh itself exits 0 when a run fails (it goes on with the
# batch), so the run file is checked here.
#   usage: tests/workflow/run_cases_smoke.sh OUT_DIR DEM_RUN
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$1
export DEM_RUN=$2 MPLBACKEND=Agg
rm -rf "$out"
mkdir -p "$out/runs"
# cases/small/shear2d-small.ini with golden/regenerate.sh's shear2d overrides.
sed 's/^n_out *=.*/n_out = 10/' "$root/cases/small/shear2d-small.ini" >"$out/tiny.ini"
printf '\n[prepare]\ncompaction_time = 8\n' >>"$out/tiny.ini"
grep -q '^n_out = 10$' "$out/tiny.ini"

bash "$root/workflow/run_cases.sh" "$out/runs" 1 "$out/tiny.ini" | tee "$out/first.txt"
grep -q '^run_cases: tiny *$' "$out/first.txt"
/usr/bin/python3 - "$out/runs/tiny.seed1.run.h5" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    if not f["run"].attrs["finished"]:
        sys.exit("%s: run not finished" % sys.argv[1])
PY
bash "$root/workflow/run_cases.sh" "$out/runs" 1 "$out/tiny.ini" | tee "$out/second.txt"
grep -qx 'run_cases: tiny done' "$out/second.txt"

/usr/bin/python3 "$root/tests/workflow/check_png.py" --fresh "$out/figure" --expect tiny.png -- \
  /usr/bin/python3 "$root/workflow/plot_fields.py" "$out/runs/tiny.seed1.run.h5" -o "$out/figure/tiny.png"
