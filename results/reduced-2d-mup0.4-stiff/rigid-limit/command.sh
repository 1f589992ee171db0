#!/usr/bin/env bash
# mu_p = 0.4's p with the stiff runs' temperatures extrapolated to rigid contacts
# (workflow/rigid_limit.py: Theta - Theta_rigid ~ kappa^-1/2, the form S3-18's kappa series
# follows, results/shortcuts/kappa/S3-18/). The four loaded rows S3-16, S3-18, S3-19, S3-22 are
# extrapolated from their soft (1e4) and stiff (1e5) runs of seed 1. The slow simple shear S3-03
# enters as its stiff run (3e4) as it is: its kappa study (results/shortcuts/kappa/S3-03/) has
# Theta at 3e4 within 1% of the paper's 3.2e6, so its soft part is gone there and a kappa^-1/2
# extrapolation would overcorrect it. The rows without a stiff rerun enter as they are: S3-06
# (I ~ 0.04, kappa 1e4, where the soft part is a few percent), S3-09 and the concave S3-25
# (already at 1e5), both seeds of S3-06 and S3-09. The same ten runs are fitted with the loaded
# rows' stiff runs as they are, for the like-for-like comparison. Fast bootstrap (--bootstrap 20
# --bootstrap-fits 3 --seed 7); about 8 minutes on one core. The extrapolated copies
# (*.rigid.fields.h5) are scratch: remade here, not committed.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
S=results/reduced-2d-mup0.4-stiff/fields; U=results/reduced-2d-mup0.4-subset/fields
out=results/reduced-2d-mup0.4-stiff/rigid-limit; mkdir -p $out
pairs=()
for r in S3-16 S3-18 S3-19 S3-22; do pairs+=(--pair "$(ls $U/$r-*.fields.h5)=$(ls $S/$r-*.fields.h5)"); done
others=$(ls $S/S3-03-*.fields.h5 $U/S3-{06,09,25}-*.fields.h5 results/reduced-2d-mup0.4-seed2/fields/S3-{06,09}-*.fields.h5)
/usr/bin/python3 workflow/rigid_limit.py --family 2d-mup0.4 -o $out --b 0.5 "${pairs[@]}" $others | tee $out/table.txt
# The p implied by each pair of rows at matched I, with the loaded rows extrapolated and as they are.
for fit in rigid stiff; do
  /usr/bin/python3 workflow/pairwise_p.py --by row -o $out/$fit-by-row.png $out/$fit.points.csv > $out/$fit-by-row.txt
done
# How much the assumed exponent matters: b = 0.35 and 0.7 around the 1/2 of S3-18's series.
for b in 0.35 0.7; do
  mkdir -p $out/b$b
  /usr/bin/python3 workflow/rigid_limit.py --family 2d-mup0.4 -o $out/b$b --b $b --rigid-fit-only "${pairs[@]}" $others \
    | tee $out/b$b/table.txt | tail -2
done
