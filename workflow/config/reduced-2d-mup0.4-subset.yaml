description: >
  Table S3 (2D disks, mu_p = 0.4), a subset that spans every geometry of the table:
  simple shear at V_wall/V0 = 0.025, 0.4, 3.2 (rows 3, 6, 9), shear with gravity (16, 18), the vertical and the 60-degree chute (19, 22), concave (25); reduced: cases/reduced/ (kappa 1e4 or stiffer, a smaller periodic box, delta_n scaled by
  sqrt(kappa/3.2e6) so that each output is the paper's time apart) with the
  paper's N_out restored (dem-run --set run.n_out=N_out; the case files cap it
  at 200): the paper's simulated time, at reduced kappa and box.
case_set: reduced
families: [2d-mup0.4]
rows: {S3: [3, 6, 9, 16, 18, 19, 22, 25]}
paper_time: true
