#!/usr/bin/env bash
# pairwise-p/ of a family's headline: workflow/pairwise_p.py on the kept points
# of results/collapse-FAMILY/rheology.points.csv, by geometry, row and run, and
# by geometry in the slow and the fast half of I apart. Called by
# collapse_family.sh; alone it remakes pairwise-p/ from the committed headline
# (seconds).
#   usage: workflow/pairwise_family.sh FAMILY
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[ $# -eq 1 ] || { echo "usage: workflow/pairwise_family.sh FAMILY" >&2; exit 2; }
family=$1
out=$root/results/collapse-$family
[ -f "$out/rheology.points.csv" ] || { echo "pairwise_family.sh: no $out/rheology.points.csv (run collapse_family.sh first)" >&2; exit 2; }
# The halves are split at I = 5e-3, above the slowest simple shear's I of
# about 3e-3, so that no homogeneous run is cut in two. A pair whose p
# differs between the halves is pulled by one of them (REPRODUCTION.md,
# "The headline in the rigid limit").
split=5e-3
pairwise_runs=("by-geometry --by geometry" "by-row --by row" "by-run --by run"
               "by-geometry-slow --by geometry --I-max $split" "by-geometry-fast --by geometry --I-min $split")
# Written into a scratch directory beside it and swapped in when complete.
tmp=$(mktemp -d "$out/.pairwise-p.XXXX")
trap 'rm -rf "$tmp"' EXIT
chmod 755 "$tmp"
rel_tmp=results/collapse-$family/$(basename "$tmp")
title_of() {  # by-row -> "by row"; by-geometry-slow -> "by geometry, I < 5e-3"
  case $1 in
    *-slow) echo "by geometry, I < $split" ;;
    *-fast) echo "by geometry, I >= $split" ;;
    *) echo "${1//-/ }" ;;
  esac
}
for spec in "${pairwise_runs[@]}"; do
  read -r name options <<<"$spec"
  (cd "$root" && MPLBACKEND=Agg /usr/bin/python3 workflow/pairwise_p.py $options \
     --rheology "results/collapse-$family/rheology.json" \
     --title "collapse-$family: p implied at matched I, $(title_of "$name") (the headline's kept points)" \
     -o "$rel_tmp/$name.png" "results/collapse-$family/rheology.points.csv" > "$rel_tmp/$name.txt")
done
{
  echo "# The p implied by each pair of groups at matched I (workflow/pairwise_p.py), from"
  echo "# the headline fit's kept points; made by workflow/pairwise_family.sh $family (which"
  echo "# workflow/collapse_family.sh calls), each alone by:"
  for spec in "${pairwise_runs[@]}"; do
    read -r name options <<<"$spec"
    echo "/usr/bin/python3 workflow/pairwise_p.py $options --rheology results/collapse-$family/rheology.json \\"
    echo "    --title \"collapse-$family: p implied at matched I, $(title_of "$name") (the headline's kept points)\" \\"
    echo "    -o results/collapse-$family/pairwise-p/$name.png results/collapse-$family/rheology.points.csv \\"
    echo "    > results/collapse-$family/pairwise-p/$name.txt"
  done
} > "$tmp/command.txt"
rm -rf "$out/pairwise-p.old"
[ -d "$out/pairwise-p" ] && mv "$out/pairwise-p" "$out/pairwise-p.old"
mv "$tmp" "$out/pairwise-p"
trap - EXIT
rm -rf "$out/pairwise-p.old"
