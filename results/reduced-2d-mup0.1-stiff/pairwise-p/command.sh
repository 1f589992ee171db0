#!/usr/bin/env bash
# The stiff loaded rows of Table S4 (kappa 1e5, seed 1: the shear-with-gravity rows S4-12 and
# S4-15, the chutes S4-18 and S4-21) against and in place of the soft ones (kappa 1e4):
# workflow/stiff_against_soft.sh's fits. About 10 minutes on two cores. Run from anywhere
# inside the repository, with build/ built.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
source workflow/stiff_against_soft.sh
stiff_against_soft 2d-mup0.1 results/reduced-2d-mup0.1-stiff/pairwise-p "S4-12 S4-15 S4-18 S4-21" \
  results/reduced-2d-mup0.1-{subset,seed2}/fields/*.fields.h5 results/reduced-2d-seed3-slow-shear/fields/S4-*.fields.h5
