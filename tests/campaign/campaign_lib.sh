# Helpers of the campaign tests (sourced). ROOT = the repository, BUILD = the
# build folder whose programs the campaign uses.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
export MPLBACKEND=Agg OMP_WAIT_POLICY=passive

# campaign DIR [snakemake args...]: the quick preset in DIR on the workstation profile.
campaign() {
  local dir=$1; shift
  mkdir -p "$dir"
  # targets and options first: --config takes every word after it
  snakemake "$@" -s "$ROOT/workflow/Snakefile" -d "$dir" --profile "$ROOT/workflow/profiles/local" \
    --cores 2 --config preset=quick build="$BUILD"
}

# same_fingerprints A B: the two campaign folders' results/quick/fingerprints.tsv agree.
same_fingerprints() {
  local a=$1/results/quick/fingerprints.tsv b=$2/results/quick/fingerprints.tsv
  if ! diff <(cut -f1,2,3 "$a") <(cut -f1,2,3 "$b"); then
    echo "FAIL: fingerprints of $1 and $2 differ" >&2
    return 1
  fi
  echo "fingerprints of $(basename "$1") and $(basename "$2") agree:"
  cut -f1,2 "$b" | tail -n +2 | sed 's/^/  /'
}

# fingerprints_of_records DIR: run<TAB>fingerprint from results/quick/runs/*.json (sorted).
fingerprints_of_records() {
  /usr/bin/python3 - "$1" <<'PY'
import glob, json, os, sys
for p in sorted(glob.glob(os.path.join(sys.argv[1], "results/quick/runs/*.json"))):
    print("%s\t%s" % (os.path.basename(p)[:-5], json.load(open(p))["fingerprint"]))
PY
}

# expect_files DIR FILE...: every FILE exists under DIR and is not empty.
expect_files() {
  local dir=$1; shift
  for f in "$@"; do
    [ -s "$dir/$f" ] || { echo "FAIL: $dir/$f missing or empty" >&2; return 1; }
  done
}

# The quick preset's analysis products (results/quick/...).
QUICK_PRODUCTS=(
  fingerprints.tsv fit/2d-mup0.4/rheology.json fit/2d-mup0.4/rheology.points.csv fit/2d-mup0.4/rheology.png
  figures/shear2d-fast.seed1.fields.png figures/shear2d-slow.seed1.fields.png figures/chute2d.seed1.fields.png
  planar/shear2d-fast.seed1.planar.h5 planar/shear2d-fast.seed1.planar.png planar/chute2d.seed1.planar.png
  chute/inclined3d.seed1/chute_theta.h5 chute/inclined3d.seed1/chute_local.h5
  chute/inclined3d.seed1/chute_comparison.png chute/inclined3d.seed1/chute_collapse.png
)
