description: >
  Table S4 (2D disks, mu_p = 0.1), a subset that spans every geometry of the table:
  simple shear at V_wall/V0 = 0.025, 0.4, 3.2 (rows 3, 6, 9), shear with gravity (12, 15), the vertical and the 60-degree chute (18, 21), concave (25); reduced: cases/reduced/ (kappa 1e4 or stiffer, a smaller periodic box, delta_n scaled by
  sqrt(kappa/3.2e6) so that each output is the paper's time apart) with the
  paper's N_out restored (dem-run --set run.n_out=N_out; the case files cap it
  at 200): the paper's simulated time, at reduced kappa and box.
  The committed fields of its loaded rows, S4-12, S4-15, S4-18 and S4-21 (kappa 1e4) and S4-25 (1e5), were made under the kappa rule before
  2026-12-25 (each file records its kappa); run again, this preset runs them at the new
  rule's kappa (at least 1e4 P_max, cases/README.md) and replaces them.
case_set: reduced
families: [2d-mup0.1]
rows: {S4: [3, 6, 9, 12, 15, 18, 21, 25]}
paper_time: true
