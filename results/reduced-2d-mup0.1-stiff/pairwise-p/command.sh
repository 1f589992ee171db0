#!/usr/bin/env bash
# The stiff shear-with-gravity rows of Table S4 (kappa 1e5: S4-12 and S4-15, seed 1) against and
# in place of the soft ones (kappa 1e4). Fast bootstrap (--bootstrap 20 --bootstrap-fits 3
# --seed 7). Run from anywhere inside the repository, with build/ built.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
S=results/reduced-2d-mup0.1-stiff/fields
out=results/reduced-2d-mup0.1-stiff/pairwise-p; mkdir -p $out
loaded='S4-(12|15)-'
soft_all=$(ls results/reduced-2d-mup0.1-{subset,seed2}/fields/*.fields.h5 results/reduced-2d-seed3-slow-shear/fields/S4-*.fields.h5)
stiff=$(ls $S/S4-{12,15}-*.fields.h5)
fast="--family 2d-mup0.1 --theta Theta --max-I-error 0.5 --chi2-errors xy --bootstrap 20 --bootstrap-fits 3 --seed 7"
fit_family() {  # NAME FILES...: the fit, its p lines, and the pairs of rows
  local name=$1; shift
  build/fit/fit $fast -o $out/$name.json "$@" > $out/$name.log 2>&1
  echo "$name: $(grep -c . <<<"$(printf '%s\n' "$@")") runs"; grep -E '^p ' $out/$name.log
  /usr/bin/python3 workflow/pairwise_p.py --by run -o $out/$name-by-run.png $out/$name.points.csv > $out/$name-by-run.txt
}
# 1. Both shear-with-gravity rows stiff: their soft runs (both seeds) left out.
fit_family stiff-loaded $(grep -v -E "fields/$loaded" <<<"$soft_all") $stiff
# 2. The same runs with the soft seed-1 ones instead (like for like).
fit_family soft-loaded $(grep -v -E "seed2/fields/$loaded" <<<"$soft_all")
# 3. Soft against stiff, same rows: a fit of the four files only, for the points.
build/fit/fit --family 2d-mup0.1 --theta Theta --max-I-error 0.5 --bootstrap 2 --bootstrap-fits 1 --seed 7 \
  -o $out/variants.json results/reduced-2d-mup0.1-subset/fields/S4-{12,15}-*.fields.h5 $stiff > $out/variants.log 2>&1
/usr/bin/python3 workflow/pairwise_p.py --by file -o $out/variants-by-file.png $out/variants.points.csv > $out/variants-by-file.txt
cat $out/variants-by-file.txt
# Stiff over soft Theta and mu of each row at matched I: the table and its figure.
/usr/bin/python3 workflow/plot_stiffness_bias.py $out/variants-by-file.json -o $out/stiffness-bias.png \
  --title "reduced-2d-mup0.1-stiff: stiff (kappa 1e5) over soft (kappa 1e4) at matched I" > $out/stiffness-bias.txt
cat $out/stiffness-bias.txt
