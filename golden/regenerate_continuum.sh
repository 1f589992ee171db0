#!/usr/bin/env bash
# Regenerates the continuum golden files (docs/golden-files.md):
# fv-chute and fv-planar solutions on golden inputs (the golden DEM runs and
# fit fields). golden/continuum/manifest.json lists each command, the datasets
# the regression test (tests/cli/golden/continuum_golden_test.cpp) compares
# and its tolerance. Regenerating is deliberate: commit with the reason.
#   usage: golden/regenerate_continuum.sh [BUILD_DIR]   (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=$root/golden/continuum
manifest=$out/manifest.json
cd "$root"
/usr/bin/python3 - "$manifest" "$build" "$out" <<'PY'
import json, subprocess, sys
manifest, build, out = sys.argv[1:4]
entries = json.load(open(manifest))["entries"]
for e in entries:
    argv = [build + "/" + e["program"]] + [a.replace("{out}", out + "/" + e["output"]) for a in e["args"]]
    print("+", " ".join(argv))
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
PY
ls -l "$out"
