description: >
  Table S5 (3D inclined chute, mu_p = 0.4) exactly as published (cases/paper/: kappa 3.2e6, the paper's box, Delta n and N_out).
case_set: paper
families: [inclined]
threads: 2
