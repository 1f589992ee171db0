#!/usr/bin/env bash
# A campaign stopped the polite way (SIGTERM to snakemake, which waits for its
# jobs, then to the running job, as scancel or a shutdown script does), then the
# same command again: the stopped run continues from its checkpoint and the
# campaign ends with the fingerprints of the uninterrupted one (reference.sh).
# Before the fix, run_dem.py exited without stopping its dem-run, which then
# wrote PREFIX.run.h5 again after snakemake had removed the failed job's output;
# the next campaign took that unfinished file for dem_run's output and never
# continued the run. The test also plants such a file (as an older version left
# it) and checks that the campaign sets it aside.
#   usage: tests/campaign/resume_sigterm.sh OUT_DIR BUILD_DIR REFERENCE_DIR
source "$(dirname "$0")/campaign_lib.sh"
out=$1 BUILD=$2 ref=$3
rm -rf "$out"
mkdir -p "$out"

start_session_campaign "$out"
# A dem-run of this session that has written a checkpoint and its run file, and is not finished.
wait_for_running_dem_run "$out" its-run-file
cp "$vprefix.run.h5" "$out/unfinished.run.h5"   # dem-run renames whole files into place: a consistent copy

# The job of the victim: run_dem.py, dem-run's parent.
job=$(ps -o ppid= -p "$victim" | tr -d ' ')
kill -TERM "$smk"
sleep 1
kill -TERM "$job"
for _ in $(seq 1 600); do kill -0 "$smk" 2>/dev/null || break; sleep 0.1; done
kill -0 "$smk" 2>/dev/null && { echo "FAIL: snakemake still running 60 s after SIGTERM" >&2; exit 1; }
# run_dem.py stops its dem-run before it exits; anything still alive could write the run file later.
sleep 1
if kill -0 "$victim" 2>/dev/null; then
  echo "FAIL: dem-run ($victim) outlived its stopped job" >&2; kill -KILL "$victim"; exit 1
fi
if [ -f "$vprefix.run.h5" ] && ! /usr/bin/python3 "$ROOT/workflow/fields_file.py" finished "$vprefix.run.h5"; then
  echo "FAIL: an unfinished $vprefix.run.h5 is left after the stop" >&2; exit 1
fi
echo "stopped $(basename "$vprefix"): its dem-run ended with its job; no unfinished run file left"

# What an older run_dem.py left: the unfinished run file back in place.
cp "$out/unfinished.run.h5" "$vprefix.run.h5"
campaign "$out" -q 2>&1 | tee "$out/second.txt"
grep -q "an unfinished run file that no job is writing moved to" "$out/second.txt" ||
  { echo "FAIL: the campaign did not set the unfinished run file aside" >&2; exit 1; }
expect_files "$out/results/quick" "${QUICK_PRODUCTS[@]}"
same_fingerprints "$ref" "$out"
grep -q 'restart from step' "$vprefix.log" || { echo "FAIL: $vprefix.log: the stopped run did not restart from its checkpoint" >&2; exit 1; }
echo "the stopped run resumed: $(grep '^== run_dem .*restart' "$vprefix.log" | head -1)"
