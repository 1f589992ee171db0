#!/usr/bin/env bash
# The first README command: installs every Debian package, builds, and runs
# the main job on a small default case (a 2D simple-shear run of 800 disks,
# about ten seconds), which shows its progress and prints its fingerprint.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
mkdir -p "$root/runs"
cd "$root/runs"
"$root/build/dem/dem-run" --seed 1 "$root/cases/small/shear2d-small.ini"
echo "quickstart: outputs in runs/ (shear2d-small.seed1.run.h5); next: README.md, 'Running a case'"
