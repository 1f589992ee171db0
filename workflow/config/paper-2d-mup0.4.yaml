description: >
  Table S3 (2D disks, mu_p = 0.4) exactly as published (cases/paper/: kappa 3.2e6, the paper's box, Delta n and N_out).
case_set: paper
families: [2d-mup0.4]
threads: 2
