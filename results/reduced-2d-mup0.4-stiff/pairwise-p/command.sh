#!/usr/bin/env bash
# The stiff loaded rows (kappa 1e5: S3-16, S3-18, S3-19, S3-22, seed 1) against and in place of
# the soft ones (kappa 1e4). Fast bootstrap (--bootstrap 20 --bootstrap-fits 3 --seed 7); about
# 15 minutes on two cores. Run from anywhere inside the repository, with build/ built.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
S=results/reduced-2d-mup0.4-stiff/fields
out=results/reduced-2d-mup0.4-stiff/pairwise-p; mkdir -p $out
loaded='S3-(16|18|19|22)-'
soft_all=$(ls results/reduced-2d-mup0.4-{subset,seed2}/fields/*.fields.h5 results/reduced-2d-seed3-slow-shear/fields/S3-*.fields.h5)
stiff=$(ls $S/S3-{16,18,19,22}-*.fields.h5)
fast="--family 2d-mup0.4 --theta Theta --max-I-error 0.5 --chi2-errors xy --bootstrap 20 --bootstrap-fits 3 --seed 7"
fit_family() {  # NAME FILES...: the fit, its p lines, and the pairs of rows
  local name=$1; shift
  build/fit/fit $fast -o $out/$name.json "$@" > $out/$name.log 2>&1
  echo "$name: $(grep -c . <<<"$(printf '%s\n' "$@")") runs"; grep -E '^p ' $out/$name.log
  /usr/bin/python3 workflow/pairwise_p.py --by run -o $out/$name-by-run.png $out/$name.points.csv > $out/$name-by-run.txt
}
# 1. Every loaded run stiff: the soft second seeds of the loaded rows left out too.
fit_family stiff-loaded $(grep -v -E "fields/$loaded" <<<"$soft_all") $stiff
# 2. The same runs with the soft seed-1 loaded runs instead (the like-for-like comparison of 1).
fit_family soft-loaded $(grep -v -E "seed2/fields/$loaded" <<<"$soft_all")
# 3. Soft against stiff, same rows: a fit of the eight files only, for the points.
build/fit/fit --family 2d-mup0.4 --theta Theta --max-I-error 0.5 --bootstrap 2 --bootstrap-fits 1 --seed 7 \
  -o $out/variants.json results/reduced-2d-mup0.4-subset/fields/S3-{16,18,19,22}-*.fields.h5 $stiff > $out/variants.log 2>&1
/usr/bin/python3 workflow/pairwise_p.py --by file -o $out/variants-by-file.png $out/variants.points.csv > $out/variants-by-file.txt
cat $out/variants-by-file.txt
# Stiff over soft Theta and mu of each row at matched I: the table and its figure.
/usr/bin/python3 workflow/plot_stiffness_bias.py $out/variants-by-file.json -o $out/stiffness-bias.png \
  --title "reduced-2d-mup0.4-stiff: stiff (kappa 1e5) over soft (kappa 1e4) at matched I" > $out/stiffness-bias.txt
cat $out/stiffness-bias.txt
# 4. The four stiff seed-1 runs in place of the soft seed-1 ones (the soft second seeds kept: 16 runs).
fit_family replaced $(grep -v -E "subset/fields/$loaded" <<<"$soft_all") $stiff
# 5. Every loaded run stiff, without the concave S3-25 (kappa 1e5 = 6600 P_max, below the rule's 1e4 P_max).
fit_family stiff-loaded-no-S3-25 $(grep -v -E "fields/$loaded|S3-25-" <<<"$soft_all") $stiff
