#!/usr/bin/env bash
# The stiff S3-16 and S3-18 (kappa 1e5) in place of the soft seed-1 ones, and against them.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
S=results/reduced-2d-mup0.4-stiff/fields
out=results/reduced-2d-mup0.4-stiff/pairwise-p; mkdir -p $out
soft=$(ls results/reduced-2d-mup0.4-{subset,seed2}/fields/*.fields.h5 results/reduced-2d-seed3-slow-shear/fields/S3-*.fields.h5 | grep -v -E 'subset/fields/S3-1[68]-')
build/fit/fit --family 2d-mup0.4 --theta Theta --max-I-error 0.5 --chi2-errors xy --bootstrap 20 --bootstrap-fits 3 --seed 7 \
  -o $out/replaced.json $soft $S/S3-16-2d-mup0.4-shear_gravity.seed1.fields.h5 $S/S3-18-2d-mup0.4-shear_gravity.seed1.fields.h5 > $out/replaced.log 2>&1
grep -E '^p ' $out/replaced.log
/usr/bin/python3 workflow/pairwise_p.py --by run -o $out/replaced-by-run.png $out/replaced.points.csv > $out/replaced-by-run.txt
grep -E 'S3-1[68].seed. vs S3-(18|19|22|25).seed.' $out/replaced-by-run.txt
# soft against stiff, same rows: fit of the four files only (for the points)
build/fit/fit --family 2d-mup0.4 --theta Theta --max-I-error 0.5 --bootstrap 2 --bootstrap-fits 1 --seed 7 \
  -o $out/variants.json results/reduced-2d-mup0.4-subset/fields/S3-1[68]-*.fields.h5 $S/S3-1[68]-*.fields.h5 > $out/variants.log 2>&1
/usr/bin/python3 workflow/pairwise_p.py --by file -o $out/variants-by-file.png $out/variants.points.csv > $out/variants-by-file.txt
cat $out/variants-by-file.txt
