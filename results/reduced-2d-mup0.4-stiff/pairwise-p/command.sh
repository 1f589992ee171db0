#!/usr/bin/env bash
# The stiff loaded rows (kappa 1e5: S3-16, S3-18, S3-19, S3-22, seed 1) against and in place of
# the soft ones (kappa 1e4): workflow/stiff_against_soft.sh's fits, then every loaded run stiff
# without the concave S3-25 (kappa 1e5 = 6600 P_max, below the rule's 1e4 P_max). About 15
# minutes on two cores. Run from anywhere inside the repository, with build/ built.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
source workflow/stiff_against_soft.sh
stiff_against_soft 2d-mup0.4 results/reduced-2d-mup0.4-stiff/pairwise-p "S3-16 S3-18 S3-19 S3-22" \
  results/reduced-2d-mup0.4-{subset,seed2}/fields/*.fields.h5 results/reduced-2d-seed3-slow-shear/fields/S3-*.fields.h5
fit_family stiff-loaded-no-S3-25 $(grep -v -E "fields/$loaded|S3-25-" <<<"$soft_all") $stiff
