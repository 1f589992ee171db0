description: >
  Second seeds of the reduced-2d-mup0.1-subset rows (Table S4, 2D disks, mu_p = 0.1) except the
  concave S4-25 (a quarter of the subset's cost by itself): simple shear (rows 3, 6, 9), shear
  with gravity (12, 15), the vertical and the 60-degree chute (18, 21), each with seed 2, at the
  paper's simulated time with the reduced kappa and box (as the subset). Their fields join the
  subset's in the fit: more runs for the bootstrap over runs, and the seed-to-seed scatter of
  each geometry's Theta(I) where p is decided.
  The committed fields of its loaded rows, S4-12, S4-15, S4-18 and S4-21 (kappa 1e4), were made under the kappa rule before
  2026-12-25 (each file records its kappa); run again, this preset runs them at the new
  rule's kappa (at least 1e4 P_max, cases/README.md) and replaces them.
case_set: reduced
families: [2d-mup0.1]
rows: {S4: [3, 6, 9, 12, 15, 18, 21]}
paper_time: true
seed: 2
