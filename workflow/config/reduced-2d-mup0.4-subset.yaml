description: >
  Table S3 (2D disks, mu_p = 0.4), a subset that spans every geometry of the table:
  simple shear at V_wall/V0 = 0.025, 0.4, 3.2 (rows 3, 6, 9), shear with gravity (16, 18), the vertical and the 60-degree chute (19, 22), concave (25); reduced: cases/reduced/ (kappa 1e4 or stiffer, a smaller periodic box, delta_n scaled by
  sqrt(kappa/3.2e6) so that each output is the paper's time apart) with the
  paper's N_out restored (dem-run --set run.n_out=N_out; the case files cap it
  at 200): the paper's simulated time, at reduced kappa and box.
  The committed fields of its loaded rows, S3-16, S3-18, S3-19 and S3-22 (kappa 1e4) and S3-25 (1e5), were made under the kappa rule before
  2026-12-25 (each file records its kappa); run again, this preset runs them at the new
  rule's kappa (at least 1e4 P_max, cases/README.md) and replaces them.
case_set: reduced
families: [2d-mup0.4]
rows: {S3: [3, 6, 9, 16, 18, 19, 22, 25]}
paper_time: true
