description: >
  Tables S1-S5 exactly as published: the 107 runs of cases/paper/ (kappa 3.2e6,
  the paper's boxes, Delta n and N_out).
case_set: paper
threads: 2
