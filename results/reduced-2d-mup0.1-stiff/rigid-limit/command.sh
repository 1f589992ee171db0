#!/usr/bin/env bash
# mu_p = 0.1's p with the loaded rows' temperatures extrapolated to rigid contacts, the same
# analysis as mu_p = 0.4's (results/reduced-2d-mup0.4-stiff/rigid-limit/command.sh;
# workflow/rigid_limit_family.sh). Extrapolated from runs at two stiffnesses a decade apart:
#   - S4-12, S4-15 (shear with gravity), S4-18 (vertical chute) and S4-21 (60-degree chute)
#     seed 1 from their soft (1e4, the subset's) and stiff (1e5) runs; their seed 2 where its
#     stiff run exists (reduced-2d-mup0.1-stiff-seed2; the soft seed 2 is
#     reduced-2d-mup0.1-seed2's);
#   - the concave S4-25 from its 1e4 run (reduced-2d-concave-soft) and its 1e5 subset run.
# The slow simple shear S4-03 enters as its stiff run (3e4) as it is: its Theta there (1.048e-4
# at I = 0.00286) lies inside its three soft seeds' 1.038-1.070e-4, so it has no soft part to
# remove. S4-06 and S4-09 enter as they are (kappa 1e4 at I ~ 0.04, and 1e5), both seeds.
# About 10 minutes on two cores.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
# (The runs are the headline's, workflow/headline_runs.sh: the lists above, with each second
# seed paired once its stiff run has finished.)
source workflow/headline_runs.sh
headline_runs 2d-mup0.1
workflow/rigid_limit_family.sh 2d-mup0.1 results/reduced-2d-mup0.1-stiff/rigid-limit "${runs[@]}"
