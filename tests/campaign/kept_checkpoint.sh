#!/usr/bin/env bash
# Runs that outlive a machine. On "machine 1" every DEM job stops after 20000
# steps (GR_MAX_STEPS_PER_JOB, as when the user stops a campaign that cannot
# finish): each unfinished run's latest checkpoint is then under
# results/quick/checkpoints/. A "fresh clone" that has only results/ (what git
# carries) runs the campaign again: it continues those checkpoints, finishes
# with the uninterrupted campaign's fingerprints, and removes the kept
# checkpoints. Finally a kept checkpoint of an unknown format (as an older or
# newer dem-run might have written) is refused with a clear message and left
# as it was.
#   usage: tests/campaign/kept_checkpoint.sh OUT_DIR BUILD_DIR REFERENCE_DIR
source "$(dirname "$0")/campaign_lib.sh"
out=$1 BUILD=$2 ref=$3
rm -rf "$out"
m1=$out/machine1 clone=$out/fresh-clone refused=$out/refused

GR_MAX_STEPS_PER_JOB=20000 campaign "$m1" runs -q >"$out.machine1.txt" 2>&1 && {
  echo "FAIL: the step-limited campaign finished" >&2; exit 1; }
kept=$(cd "$m1/results/quick/checkpoints" && ls *.ckpt.h5)
echo "kept checkpoints after machine 1 stopped:" $kept
[ "$(echo "$kept" | wc -w)" -ge 2 ] || { echo "FAIL: expected kept checkpoints of the unfinished runs" >&2; exit 1; }
"$ROOT/workflow/status" quick --workdir "$m1"

mkdir -p "$clone"
cp -r "$m1/results" "$clone/results"
campaign "$clone" runs -q
for c in $kept; do
  stem=${c%.ckpt.h5}
  grep -q 'continuing from the kept checkpoint' "$clone/runs/quick/$stem.log" || {
    echo "FAIL: $stem did not continue from its kept checkpoint" >&2; exit 1; }
  grep -q 'restart from step 20000' "$clone/runs/quick/$stem.log" || {
    echo "FAIL: $stem did not restart at step 20000" >&2; exit 1; }
done
left=$(ls "$clone/results/quick/checkpoints" 2>/dev/null | wc -l)
[ "$left" = 0 ] || { echo "FAIL: kept checkpoints left after the runs finished" >&2; exit 1; }
if ! diff <(fingerprints_of_records "$ref") <(fingerprints_of_records "$clone"); then
  echo "FAIL: the continued campaign's fingerprints differ from the uninterrupted one's" >&2; exit 1
fi
echo "the fresh clone continued the kept checkpoints; fingerprints agree with the uninterrupted campaign"
"$ROOT/workflow/status" quick --workdir "$clone"

# A checkpoint this dem-run cannot read: refused, not misread, not deleted.
stem=${kept%%.ckpt.h5*}; stem=$(echo "$kept" | head -1); stem=${stem%.ckpt.h5}
mkdir -p "$refused"
cp -r "$m1/results" "$refused/results"
ck=$refused/results/quick/checkpoints/$stem.ckpt.h5
/usr/bin/python3 -c 'import h5py, sys; f = h5py.File(sys.argv[1], "r+"); f.attrs["format"] = 99' "$ck"
sum_before=$(md5sum <"$ck")
if campaign "$refused" "runs/quick/$stem.run.h5" -q >"$out.refused.txt" 2>&1; then
  echo "FAIL: a checkpoint of format 99 was accepted" >&2; exit 1
fi
# Patching the attribute also breaks the checkpoint's seal (a whole-file
# checksum checked before the format), so either refusal is the clear one.
grep -Eq 'unknown checkpoint format 99|damaged checkpoint' "$refused/runs/quick/$stem.log" || {
  echo "FAIL: dem-run's message about the format is missing" >&2; cat "$refused/runs/quick/$stem.log"; exit 1; }
grep -q 'refused the checkpoint' "$refused/runs/quick/$stem.job.log" || {
  echo "FAIL: run_dem.py's explanation is missing" >&2; cat "$refused/runs/quick/$stem.job.log"; exit 1; }
[ "$(md5sum <"$ck")" = "$sum_before" ] || { echo "FAIL: the refused checkpoint was changed" >&2; exit 1; }
[ ! -e "$refused/runs/quick/$stem.run.h5" ] || { echo "FAIL: a run file was written from a refused checkpoint" >&2; exit 1; }
echo "a checkpoint of unknown format was refused:"
grep -h 'refused the checkpoint' "$refused/runs/quick/$stem.job.log" | sed 's/^/  /'
