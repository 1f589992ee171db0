description: >
  Table S2 (3D spheres, mu_p = 0.1) exactly as published (cases/paper/: kappa 3.2e6, the paper's box, Delta n and N_out).
case_set: paper
families: [3d-mup0.1]
threads: 2
