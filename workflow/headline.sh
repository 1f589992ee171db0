#!/usr/bin/env bash
# A family's headline collapse in the rigid limit (REPRODUCTION.md, "The headline in the
# rigid limit"): the runs of workflow/headline_runs.sh, their loaded rows' temperatures
# extrapolated to rigid contacts into results/rigid-inputs-FAMILY/ (workflow/rigid_inputs.sh,
# committed: they are the fit's inputs), then results/collapse-FAMILY/ from those copies and
# the runs that enter as they are (workflow/collapse_family.sh: the full bootstrap, the
# headline's fit options). Its command.txt says it was made here. Last, planar-predictions.md:
# fv-planar's velocity-profile error on each of the headline's runs under the paper's law,
# ours, and (if present) the soft headline's of soft-16-runs/, on the loaded rows' stiff runs
# as they are (their own Theta, stress and velocity; the rigid copies leave a plane without a
# rigid Theta, which fv-planar takes as not flowing; REPRODUCTION.md).
#   usage: workflow/headline.sh FAMILY     (2d-mup0.4 or 2d-mup0.1; about 15 minutes each)
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: workflow/headline.sh FAMILY" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
family=$1
source workflow/headline_runs.sh
source workflow/pair_groups.sh
headline_runs "$family" || exit 2
pair_groups "${runs[@]}" || exit 2   # (the runs that enter as they are: `others`)
inputs=results/rigid-inputs-$family
workflow/rigid_inputs.sh "$family" "$inputs" "${runs[@]}"
workflow/collapse_family.sh "$family" "$inputs"/*.rigid.fields.h5 "${others[@]}"
out=results/collapse-$family
{ echo "# made by: workflow/headline.sh $family (the rigid-limit inputs: $inputs/inputs.txt)"; cat "$out/command.txt"; } \
  > "$out/command.txt.part"
mv "$out/command.txt.part" "$out/command.txt"
# The stiff originals of the rigid copies (each --pair word is SOFT=STIFF), and the runs that
# entered as they are.
predicted=()
for ((i = 1; i < ${#pairs[@]}; i += 2)); do predicted+=("${pairs[i]#*=}"); done
predicted+=("${others[@]}")
laws=(--law "paper=builtin:$family" --law "ours, rigid limit=$out/rheology.json")
[ -f "$out/soft-16-runs/rheology.json" ] && laws+=(--law "ours, soft 16 runs=$out/soft-16-runs/rheology.json")
/usr/bin/python3 workflow/planar_error_table.py "${laws[@]}" "${predicted[@]}" > "$out/planar-predictions.md.part"
mv "$out/planar-predictions.md.part" "$out/planar-predictions.md"
