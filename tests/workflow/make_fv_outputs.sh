#!/usr/bin/env bash
# Test fixture of the workflow smoke tests: fresh fv-planar and fv-chute outputs
# on golden inputs, so that the figure scripts are also run on what the current
# programs write (the committed outputs may predate a format change).
#   usage: tests/workflow/make_fv_outputs.sh OUT_DIR FV_PLANAR FV_CHUTE
# Writes OUT_DIR/planar_chute.h5 (fv-planar on a golden cg fields file) and
# OUT_DIR/chute_theta.h5, chute_local.h5 (fv-chute under mu(I, Theta) and mu(I),
# each with --compare against the golden inclined-chute run), ~1 s in all.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$1; fv_planar=$2; fv_chute=$3
rm -rf "$out"
mkdir -p "$out"
run=$root/golden/dem/inclined3d.run.h5
"$fv_planar" "$root/golden/fit/S3-19-2d-mup0.4-chute-theta90.seed1.fields.h5" --builtin 2d-mup0.4 \
  -o "$out/planar_chute.h5"
"$fv_chute" --mu-model theta --theta-file "$run" --compare "$run" --W 10 -o "$out/chute_theta.h5" \
  2>"$out/chute_theta.log"
"$fv_chute" --mu-model local --compare "$run" --W 10 --ny 21 --nz 25 -o "$out/chute_local.h5" \
  2>"$out/chute_local.log"
