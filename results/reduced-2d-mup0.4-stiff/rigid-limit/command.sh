#!/usr/bin/env bash
# mu_p = 0.4's p with the loaded rows' temperatures extrapolated to rigid contacts
# (workflow/rigid_limit_family.sh: Theta - Theta_rigid ~ kappa^-1/2, the form S3-18's kappa
# series follows, results/shortcuts/kappa/S3-18/). Every loaded row with runs at two
# stiffnesses a decade apart is extrapolated:
#   - S3-16, S3-18, S3-19, S3-22 seed 1 from their soft (1e4, the subset's) and stiff (1e5)
#     runs; their seed 2 where its stiff run exists (reduced-2d-mup0.4-stiff-seed2; the soft
#     seed 2 is reduced-2d-mup0.4-seed2's);
#   - the concave S3-25 from its 1e4 run (reduced-2d-concave-soft) and its 1e5 subset run.
# The slow simple shear S3-03 enters as its stiff run (3e4) as it is: its kappa study
# (results/shortcuts/kappa/S3-03/) has Theta at 3e4 within 1% of the paper's 3.2e6, so its soft
# part is gone there and a kappa^-1/2 extrapolation would overcorrect it. S3-06 (I ~ 0.04,
# kappa 1e4, where the soft part is a few percent) and S3-09 (1e5) enter as they are, both
# seeds. The same runs are fitted with the loaded rows' stiff runs as they are, for the
# like-for-like comparison; then b = 0.35 and 0.7. About 10 minutes on two cores.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
# (The runs are the headline's, workflow/headline_runs.sh: the lists above, with each second
# seed paired once its stiff run has finished.)
source workflow/headline_runs.sh
headline_runs 2d-mup0.4
workflow/rigid_limit_family.sh 2d-mup0.4 results/reduced-2d-mup0.4-stiff/rigid-limit "${runs[@]}"
