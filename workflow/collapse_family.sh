#!/usr/bin/env bash
# One family's collapse from every committed fields file of it: the
# deliverable results/collapse-FAMILY/ of the campaign issue (REPRODUCTION.md).
# fields/ links to the fields files used (relative links into the presets'
# results/PRESET/fields/, nothing copied); rheology.json, rheology.points.csv
# and rheology.png are `fit` and plot_rheology.py of them, under the paper's
# Theta with the resolution cut of REPRODUCTION.md (--max-I-error 0.5: with it
# both of p's minima lie inside the scan) and the chi^2 of f with the errors
# of I (--chi2-errors xy, since 2026-12-24: REPRODUCTION.md, "The chi^2 of f
# with the errors of I"); command.txt is what made them; pairwise-p/ is
# workflow/pairwise_p.py of the kept points (REPRODUCTION.md, "Which pairs of
# rows disagree about p"). FIT_OPTIONS after `--` are added to these.
#   usage: workflow/collapse_family.sh FAMILY FIELDS... [-- FIT_OPTIONS...]
#   e.g.   workflow/collapse_family.sh 2d-mup0.1 results/reduced-2d-mup0.1-{subset,seed2}/fields/*.fields.h5
#   (a few minutes per family; BUILD_DIR=build by default)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
[ $# -ge 2 ] || { echo "usage: workflow/collapse_family.sh FAMILY FIELDS... [-- FIT_OPTIONS...]" >&2; exit 2; }
family=$1
shift
fields=()  # relative to the repository root, so that rheology.json names no path of this machine
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  [ -f "$1" ] || { echo "collapse_family.sh: no such fields file: $1" >&2; exit 2; }
  fields+=("$(realpath --relative-to="$root" "$1")")
  shift
done
[ $# -gt 0 ] && shift
fit_options=(--theta Theta --max-I-error 0.5 --chi2-errors xy "$@")
out=$root/results/collapse-$family
tmp=$(mktemp -d "$root/results/.collapse-$family.XXXX")
trap 'rm -rf "$tmp"' EXIT
chmod 755 "$tmp"  # (mktemp makes it private; the results are for everyone)
mkdir -p "$tmp/fields"
for f in "${fields[@]}"; do
  rel=$(realpath -m --relative-to="$root/results/collapse-$family/fields" "$root/$f")
  ln -s "$rel" "$tmp/fields/$(basename "$f")"
done
(cd "$root" && "$build/fit/fit" --family "$family" "${fit_options[@]}" -o "$tmp/rheology.json" \
   "${fields[@]}") > "$tmp/fit.log"
{
  echo "# made by: workflow/collapse_family.sh $family ${fields[*]} -- $*"
  echo "build/fit/fit --family $family ${fit_options[*]} -o results/collapse-$family/rheology.json ${fields[*]}"
} > "$tmp/command.txt"
# The side studies of the old directory (chi2-errors-y/ and the like, each
# made by its own command.txt) are carried over; fields/ and pairwise-p/ are
# remade here.
if [ -d "$out" ]; then
  for d in "$out"/*/; do
    name=$(basename "$d")
    case $name in fields | pairwise-p) ;; *) cp -a "$d" "$tmp/" ;; esac
  done
fi
# The new directory replaces the old one only when complete.
rm -rf "$out.old"
[ -d "$out" ] && mv "$out" "$out.old"
mv "$tmp" "$out"
trap - EXIT
rm -rf "$out.old"
sed -i "s|$tmp|results/collapse-$family|g" "$out/fit.log"
# (Drawn in place, so that the figure names the file it draws.)
(cd "$root" && MPLBACKEND=Agg /usr/bin/python3 workflow/plot_rheology.py "results/collapse-$family/rheology.json" \
   -o "results/collapse-$family/rheology.png" >/dev/null)
# Which pairs of rows disagree about p (REPRODUCTION.md): pairwise-p/.
"$root/workflow/pairwise_family.sh" "$family"
cat "$out/fit.log"
