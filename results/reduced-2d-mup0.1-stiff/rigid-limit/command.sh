#!/usr/bin/env bash
# mu_p = 0.1's p with the stiff runs' temperatures extrapolated to rigid contacts, the same
# analysis as mu_p = 0.4's (results/reduced-2d-mup0.4-stiff/rigid-limit/command.sh;
# workflow/rigid_limit_family.sh). The four loaded rows S4-12, S4-15 (shear with gravity),
# S4-18 (vertical chute) and S4-21 (60-degree chute) are extrapolated from their soft (1e4) and
# stiff (1e5) runs of seed 1. The slow simple shear S4-03 enters as its stiff run (3e4) as it
# is: its Theta there (1.048e-4 at I = 0.00286) lies inside its three soft seeds' 1.038-1.070e-4,
# so it has no soft part to remove. S4-06, S4-09 and the concave S4-25 enter as they are
# (kappa 1e4 at I ~ 0.04, 1e5, 1e5), with the second seeds of S4-06 and S4-09: ten runs, as
# for mu_p = 0.4. About 25 minutes on one core.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
S=results/reduced-2d-mup0.1-stiff/fields; U=results/reduced-2d-mup0.1-subset/fields
workflow/rigid_limit_family.sh 2d-mup0.1 results/reduced-2d-mup0.1-stiff/rigid-limit --pairs $U $S "S4-12 S4-15 S4-18 S4-21" \
  $S/S4-03-*.fields.h5 $U/S4-{06,09,25}-*.fields.h5 results/reduced-2d-mup0.1-seed2/fields/S4-{06,09}-*.fields.h5
