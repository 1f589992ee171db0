description: >
  Table S1 (3D spheres, mu_p = 0.4), a subset that spans every geometry of the table:
  simple shear at V_wall/V0 = 0.05, 0.4, 3.2 (rows 3, 6, 9), shear with gravity (13, 16), the vertical and the 60-degree chute (17, 20), concave (24); reduced: cases/reduced/ (kappa 1e4 or stiffer, a smaller periodic box, delta_n scaled by
  sqrt(kappa/3.2e6) so that each output is the paper's time apart) with the
  paper's N_out restored (dem-run --set run.n_out=N_out; the case files cap it
  at 200): the paper's simulated time, at reduced kappa and box.
case_set: reduced
families: [3d-mup0.4]
rows: {S1: [3, 6, 9, 13, 16, 17, 20, 24]}
paper_time: true
