#!/usr/bin/env bash
# Smoke test of workflow/Snakefile on one tiny run (the golden shear2d run's
# settings, well under a second): a preset file of one run, `snakemake runs`
# into a fresh OUT_DIR; the run must finish and leave its kept fields file and
# record, a second call must find nothing to do, and plot_fields.py must draw
# the kept fields. (The full campaign tests are tests/campaign/, label campaign.)
#   usage: tests/workflow/snakefile_smoke.sh OUT_DIR BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$1 build=$2
export MPLBACKEND=Agg
rm -rf "$out"
mkdir -p "$out"
cat >"$out/tiny.yaml" <<'YAML'
description: one tiny 2D shear run (tests/workflow/snakefile_smoke.sh)
case_set: explicit
runs:
  - name: tiny
    case: cases/small/shear2d-small.ini
    family: 2d-mup0.4
    set: [run.n_out=10, prepare.compaction_time=8]
YAML
smk=(snakemake -s "$root/workflow/Snakefile" -d "$out/wd" --profile "$root/workflow/profiles/local" --cores 2)
"${smk[@]}" runs -q --config preset="$out/tiny.yaml" build="$build"
/usr/bin/python3 "$root/workflow/fields_file.py" finished "$out/wd/runs/tiny/tiny.seed1.run.h5"
grep -q '"fingerprint": "[0-9a-f]\{16\}"' "$out/wd/results/tiny/runs/tiny.seed1.json"
"${smk[@]}" runs -n --config preset="$out/tiny.yaml" build="$build" | tee "$out/second.txt"
grep -q 'Nothing to be done' "$out/second.txt"
/usr/bin/python3 "$root/tests/workflow/check_png.py" --fresh "$out/figure" --expect tiny.png -- \
  /usr/bin/python3 "$root/workflow/plot_fields.py" "$out/wd/results/tiny/fields/tiny.seed1.fields.h5" -o "$out/figure/tiny.png"
