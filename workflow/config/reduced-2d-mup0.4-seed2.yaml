description: >
  Second seeds of the reduced-2d-mup0.4-subset rows (Table S3, 2D disks, mu_p = 0.4) except the
  concave S3-25 (a quarter of the subset's cost by itself): simple shear (rows 3, 6, 9), shear
  with gravity (16, 18), the vertical and the 60-degree chute (19, 22), each with seed 2, at the
  paper's simulated time with the reduced kappa and box (as the subset). Their fields join the
  subset's in the fit: more runs for the bootstrap over runs, and the seed-to-seed scatter of
  each geometry's Theta(I) where p is decided.
case_set: reduced
families: [2d-mup0.4]
rows: {S3: [3, 6, 9, 16, 18, 19, 22]}
paper_time: true
seed: 2
