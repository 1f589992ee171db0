#!/usr/bin/env bash
# The committed rigid-limit inputs of a family's headline collapse (REPRODUCTION.md,
# "The headline in the rigid limit"): each paired row's stiff run with its temperatures
# extrapolated to rigid contacts, Theta - Theta_rigid ~ kappa^-1/2 (workflow/rigid_limit.py
# --no-fit, b = 1/2), written to OUT as
#   ROW-....seedN.rigid.fields.h5   one per pair (mu, I and the rest are the stiff run's),
#   table.txt                       the correction per pair, by decade of I,
#   rigid-over-stiff.png            the same, plane by plane,
#   inputs.txt                      the pairs, one "SOFT = STIFF" line each.
# The whole of OUT is made in a scratch folder beside it and replaces the old OUT only when
# complete, so a refused or failed call leaves the committed inputs as they were. The rows
# that enter unchanged (OTHERS) are checked to exist and named in inputs.txt, not copied;
# workflow/collapse_family.sh then fits OUT/*.rigid.fields.h5 with them.
#   usage: workflow/rigid_inputs.sh FAMILY OUT --pairs SOFT_DIR STIFF_DIR "ROW..."
#            [--pairs ...]... [OTHERS...]
#   (a few seconds per pair)
set -euo pipefail
usage='usage: workflow/rigid_inputs.sh FAMILY OUT --pairs SOFT_DIR STIFF_DIR "ROW..." [--pairs ...]... [OTHERS...]'
[ $# -ge 3 ] || { echo "$usage" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
family=$1 out=${2%/}
shift 2
source "$root/workflow/pair_groups.sh"
pair_groups "$@" || { echo "$usage" >&2; exit 2; }
mkdir -p "$(dirname "$out")"
tmp=$(mktemp -d "$(dirname "$out")/.$(basename "$out").XXXX")
trap 'rm -rf "$tmp"' EXIT
chmod 755 "$tmp"  # (mktemp makes it private; the results are for everyone)
MPLBACKEND=Agg /usr/bin/python3 "$root/workflow/rigid_limit.py" --family "$family" -o "$tmp" --b 0.5 --no-fit \
  "${pairs[@]}" > "$tmp/table.txt"
{
  echo "# made by: workflow/rigid_inputs.sh $family $out, b = 1/2"
  for ((i = 1; i < ${#pairs[@]}; i += 2)); do echo "${pairs[i]/=/ = }"; done
  for f in "${others[@]}"; do echo "as it is: $f"; done
} > "$tmp/inputs.txt"
rm -rf "$out.old"
[ -d "$out" ] && mv "$out" "$out.old"
mv "$tmp" "$out"
trap - EXIT
rm -rf "$out.old"
cat "$out/table.txt"
