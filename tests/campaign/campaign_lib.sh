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

# start_session_campaign DIR: the quick preset in DIR in its own session (so
# that its dem-runs can be told from any other), in the background; sets smk.
start_session_campaign() {
  setsid snakemake -s "$ROOT/workflow/Snakefile" -d "$1" --profile "$ROOT/workflow/profiles/local" \
    --cores 2 --config preset=quick build="$BUILD" -q >"$1/first.txt" 2>&1 &
  smk=$!
}

# wait_for_running_dem_run DIR NEED: waits (up to 2 min) for an unfinished
# dem-run of session $smk that has written a checkpoint; NEED adds a
# condition: "a-finished-run" (some run's record exists) or "its-run-file"
# (its PREFIX.run.h5 exists). Sets victim (its pid) and vprefix (its prefix).
wait_for_running_dem_run() {
  local dir=$1 need=$2 pid prefix
  victim="" vprefix=""
  for _ in $(seq 1 1200); do
    sleep 0.1
    kill -0 "$smk" 2>/dev/null || { cat "$dir/first.txt"; echo "FAIL: snakemake ended before it could be stopped" >&2; exit 1; }
    if [ "$need" = a-finished-run ]; then ls "$dir"/results/quick/runs/*.json >/dev/null 2>&1 || continue; fi
    for pid in $(ps -e -o pid=,sid=,comm= | awk -v s="$smk" '$2 == s && $3 == "dem-run" { print $1 }'); do
      prefix=$(tr '\0' '\n' <"/proc/$pid/cmdline" 2>/dev/null | sed -n '/^-o$/{n;p;q}') || continue
      [ -n "$prefix" ] || continue
      case $prefix in /*) ;; *) prefix="$dir/$prefix" ;; esac
      [ -f "$prefix.ckpt.h5" ] || continue
      if [ "$need" = its-run-file ]; then [ -f "$prefix.run.h5" ] || continue; fi
      if ! /usr/bin/python3 "$ROOT/workflow/fields_file.py" finished "$prefix.run.h5"; then
        victim=$pid vprefix=$prefix
        return 0
      fi
    done
  done
  echo "FAIL: no running dem-run with a checkpoint found" >&2
  exit 1
}
