description: >
  Second seeds of the reduced-2d-mup0.4-subset rows (Table S3, 2D disks, mu_p = 0.4) except the
  concave S3-25 (a quarter of the subset's cost by itself): simple shear (rows 3, 6, 9), shear
  with gravity (16, 18), the vertical and the 60-degree chute (19, 22), each with seed 2, at the
  paper's simulated time with the reduced kappa and box (as the subset). Their fields join the
  subset's in the fit: more runs for the bootstrap over runs, and the seed-to-seed scatter of
  each geometry's Theta(I) where p is decided.
  The committed fields of its loaded rows, S3-16, S3-18, S3-19 and S3-22 (kappa 1e4), were made under the kappa rule before
  2026-12-25 (each file records its kappa); run again, this preset runs them at the new
  rule's kappa (at least 1e4 P_max, cases/README.md) and replaces them.
case_set: reduced
families: [2d-mup0.4]
rows: {S3: [3, 6, 9, 16, 18, 19, 22]}
paper_time: true
seed: 2
