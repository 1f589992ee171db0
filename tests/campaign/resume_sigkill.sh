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

start_session_campaign "$out"
# Wait for a finished run and a dem-run of this session that has written a checkpoint.
wait_for_running_dem_run "$out" a-finished-run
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
