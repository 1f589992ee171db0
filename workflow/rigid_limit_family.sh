#!/usr/bin/env bash
# One family's p with its loaded rows' temperatures extrapolated to rigid contacts
# (workflow/rigid_limit.py, Theta - Theta_rigid ~ kappa^-b), the one recipe behind
# results/reduced-2d-mup0.*-stiff/rigid-limit/command.sh:
#   1. rigid_limit.py with b = 1/2 (the form S3-18's kappa series follows); each group
#      `--pairs SOFT_DIR STIFF_DIR "ROW..."` pairs every ROW as SOFT_DIR/ROW-*.fields.h5 =
#      STIFF_DIR/ROW-*.fields.h5 (one group per seed, or per row whose soft and stiff runs
#      live in other presets), the OTHERS enter as they are; it fits the family twice
#      (rigid copies, stiff runs as they are) and writes table.txt, rigid.json, stiff.json,
#      their points and rigid-over-stiff.png;
#   2. workflow/pairwise_p.py --by row of both fits (rigid-by-row.*, stiff-by-row.*);
#   3. the rigid fit again with b = 0.35 and 0.7 (b0.35/, b0.7/): how much the assumed
#      exponent moves p.
# The fits use rigid_limit.py's default options (the headline's, fast bootstrap). The
# extrapolated copies (*.rigid.fields.h5) are scratch, remade here and not committed.
#   usage: workflow/rigid_limit_family.sh FAMILY OUT --pairs SOFT_DIR STIFF_DIR "ROW..."
#            [--pairs SOFT_DIR STIFF_DIR "ROW..."]... OTHERS...
#   (about 25 minutes on one core for ten runs; the b sweep runs its two fits side by side)
set -euo pipefail
usage='usage: workflow/rigid_limit_family.sh FAMILY OUT --pairs SOFT_DIR STIFF_DIR "ROW..." [--pairs ...]... OTHERS...'
[ $# -ge 3 ] || { echo "$usage" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
family=$1 out=$2
shift 2
source "$root/workflow/pair_groups.sh"
pair_groups "$@" || { echo "$usage" >&2; exit 2; }
set -- "${others[@]}"
mkdir -p "$out"
/usr/bin/python3 "$root/workflow/rigid_limit.py" --family "$family" -o "$out" --b 0.5 "${pairs[@]}" "$@" | tee "$out/table.txt"
for fit in rigid stiff; do
  /usr/bin/python3 "$root/workflow/pairwise_p.py" --by row -o "$out/$fit-by-row.png" "$out/$fit.points.csv" > "$out/$fit-by-row.txt"
done
sweep=()
for b in 0.35 0.7; do
  mkdir -p "$out/b$b"
  /usr/bin/python3 "$root/workflow/rigid_limit.py" --family "$family" -o "$out/b$b" --b $b --rigid-fit-only \
    "${pairs[@]}" "$@" > "$out/b$b/table.txt" &
  sweep+=($!)
done
for pid in "${sweep[@]}"; do wait "$pid"; done  # (each, so that a failed fit stops the script)
for b in 0.35 0.7; do tail -n 1 "$out/b$b/table.txt"; done
