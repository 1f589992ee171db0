#!/usr/bin/env bash
# The first README command: installs every Debian package, builds, and runs
# the main job on a small default case (a 2D simple-shear run of 800 disks,
# about ten seconds), which shows its progress and prints its fingerprint,
# then one continuum chute solve on the committed DEM fields.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
mkdir -p "$root/runs"
cd "$root/runs"
"$root/build/dem/dem-run" --seed 1 "$root/cases/small/shear2d-small.ini" --overwrite  # rerunnable
# The end of the pipeline, in a second: the continuum chute under mu(I, Theta)
# with Theta from the committed DEM line fields, compared with the DEM.
lines="$root/results/inclined-chute/tan0.5/lines.fields.h5"
"$root/build/continuum/fv-chute" --mu-model theta --theta-file "$lines" --compare "$lines" -o chute_theta.h5 2>/dev/null
echo "quickstart: outputs in runs/ (shear2d-small.seed1.run.h5, chute_theta.h5); next: README.md, 'Running a case'"
