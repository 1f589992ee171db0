description: >
  Third seeds of the slowest simple-shear rows of both 2D families, S3-03 (mu_p = 0.4) and S4-03
  (mu_p = 0.1), V_wall/V0 = 0.025, at the paper's simulated time with the reduced kappa and box (as
  the subsets). Their cluster at I ~ 3e-3 sits on Theta_loc and is what the inhomogeneous rows'
  higher Theta at the same I must meet on one curve (REPRODUCTION.md, leaving one geometry out:
  for mu_p = 0.1 the simple-shear rows raise p by 0.035-0.04). A third seed tells how far the
  cluster's place scatters from seed to seed.
case_set: reduced
families: [2d-mup0.4, 2d-mup0.1]
rows: {S3: [3], S4: [3]}
paper_time: true
seed: 3
