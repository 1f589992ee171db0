description: >
  Table S3 (2D disks, mu_p = 0.4), every row, reduced: cases/reduced/ (kappa 1e4 or stiffer, a smaller periodic box, delta_n scaled by
  sqrt(kappa/3.2e6) so that each output is the paper's time apart) with the
  paper's N_out restored (dem-run --set run.n_out=N_out; the case files cap it
  at 200): the paper's simulated time, at reduced kappa and box.
case_set: reduced
families: [2d-mup0.4]
paper_time: true
