description: >
  Table S2 (3D spheres, mu_p = 0.1), a subset that spans every geometry of the table:
  simple shear at V_wall/V0 = 0.05, 0.8, 3.2 (rows 5, 8, 11), shear with gravity (14, 16), the vertical and the 60-degree chute (17, 20), concave (24); reduced: cases/reduced/ (kappa 1e4 or stiffer, a smaller periodic box, delta_n scaled by
  sqrt(kappa/3.2e6) so that each output is the paper's time apart) with the
  paper's N_out restored (dem-run --set run.n_out=N_out; the case files cap it
  at 200): the paper's simulated time, at reduced kappa and box.
case_set: reduced
families: [3d-mup0.1]
rows: {S2: [5, 8, 11, 14, 16, 17, 20, 24]}
paper_time: true
