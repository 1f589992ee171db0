#!/usr/bin/env bash
# SIGKILL of snakemake and of a running dem-run, then the same command again:
# the campaign finishes with the fingerprints of the uninterrupted one
# (reference.sh), the killed run continued from its checkpoint, and no run that
# had finished before the kill ran again.
#   usage: tests/campaign/resume_sigkill.sh OUT_DIR BUILD_DIR REFERENCE_DIR
source "$(dirname "$0")/campaign_lib.sh"
out=$1 BUILD=$2 ref=$3
rm -rf "$out"
mkdir -p "$out"

# The campaign in its own session, so that its dem-runs can be told from any other.
setsid snakemake -s "$ROOT/workflow/Snakefile" -d "$out" --profile "$ROOT/workflow/profiles/local" \
  --cores 2 --config preset=quick build="$BUILD" -q >"$out/first.txt" 2>&1 &
smk=$!

# Wait for a finished run and a dem-run of this session that has written a checkpoint.
victim="" vprefix=""
for _ in $(seq 1 1200); do
  sleep 0.1
  kill -0 "$smk" 2>/dev/null || { cat "$out/first.txt"; echo "FAIL: snakemake ended before it could be killed" >&2; exit 1; }
  ls "$out"/results/quick/runs/*.json >/dev/null 2>&1 || continue
  for pid in $(ps -e -o pid=,sid=,comm= | awk -v s="$smk" '$2 == s && $3 == "dem-run" { print $1 }'); do
    prefix=$(tr '\0' '\n' <"/proc/$pid/cmdline" 2>/dev/null | sed -n '/^-o$/{n;p;q}') || continue
    [ -n "$prefix" ] || continue
    case $prefix in /*) ;; *) prefix="$out/$prefix" ;; esac
    if [ -f "$prefix.ckpt.h5" ] && ! /usr/bin/python3 "$ROOT/workflow/fields_file.py" finished "$prefix.run.h5"; then
      victim=$pid vprefix=$prefix
      break 2
    fi
  done
done
[ -n "$victim" ] || { echo "FAIL: no running dem-run with a checkpoint found" >&2; exit 1; }
done_before=$(cd "$out/results/quick/runs" && ls *.json | sed 's/\.json$//')
kill -KILL "$smk"
kill -KILL "$victim"
echo "killed snakemake ($smk) and the dem-run of $(basename "$vprefix") ($victim) at checkpoint step" \
  "$(/usr/bin/python3 -c 'import h5py,sys; print(int(h5py.File(sys.argv[1])["scalars/integers"][4]))' "$vprefix.ckpt.h5")"
echo "finished before the kill: $done_before"
wait "$smk" 2>/dev/null || true

# The same command again.
campaign "$out" -q
expect_files "$out/results/quick" "${QUICK_PRODUCTS[@]}"
same_fingerprints "$ref" "$out"
grep -q 'restart from step' "$vprefix.log" || { echo "FAIL: $vprefix.log: the killed run did not restart from its checkpoint" >&2; exit 1; }
echo "the killed run resumed: $(grep '^== run_dem .*restart' "$vprefix.log" | head -1)"
for run in $done_before; do
  n=$(grep -c '^== run_dem ' "$out/runs/quick/$run.log" || true)
  [ "$n" = 1 ] || { echo "FAIL: $run had finished before the kill but ran $n times" >&2; exit 1; }
done
echo "runs finished before the kill were not run again"
