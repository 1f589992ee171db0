#!/usr/bin/env bash
# mu_p = 0.4's p with the stiff runs' temperatures extrapolated to rigid contacts
# (workflow/rigid_limit_family.sh: Theta - Theta_rigid ~ kappa^-1/2, the form S3-18's kappa
# series follows, results/shortcuts/kappa/S3-18/). The four loaded rows S3-16, S3-18, S3-19, S3-22
# are extrapolated from their soft (1e4) and stiff (1e5) runs of seed 1. The slow simple shear S3-03
# enters as its stiff run (3e4) as it is: its kappa study (results/shortcuts/kappa/S3-03/) has
# Theta at 3e4 within 1% of the paper's 3.2e6, so its soft part is gone there and a kappa^-1/2
# extrapolation would overcorrect it. The rows without a stiff rerun enter as they are: S3-06
# (I ~ 0.04, kappa 1e4, where the soft part is a few percent), S3-09 and the concave S3-25
# (already at 1e5), both seeds of S3-06 and S3-09. The same ten runs are fitted with the loaded
# rows' stiff runs as they are, for the like-for-like comparison; then b = 0.35 and 0.7.
# About 25 minutes on one core.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
S=results/reduced-2d-mup0.4-stiff/fields; U=results/reduced-2d-mup0.4-subset/fields
workflow/rigid_limit_family.sh 2d-mup0.4 results/reduced-2d-mup0.4-stiff/rigid-limit --pairs $U $S "S3-16 S3-18 S3-19 S3-22" \
  $S/S3-03-*.fields.h5 $U/S3-{06,09,25}-*.fields.h5 results/reduced-2d-mup0.4-seed2/fields/S3-{06,09}-*.fields.h5
