description: >
  Soft partners of the two concave rows, S3-25 (mu_p = 0.4) and S4-25 (mu_p = 0.1), for the
  rigid-limit extrapolation (workflow/rigid_limit.py). Their committed subset runs are at
  kappa = 1e5 (kappa / P_max about 6000: P_wall = 16 P0 plus the layer's weight), and no other
  kappa of them existed, so each row entered the rigid-limit fits as it is and pulled p up
  (each row against the rest: S4-25 0.323 +- 0.055, REPRODUCTION.md). Here both run at 1e4,
  the soft end of S3-18's measured kappa series (1e4 to 1e6, where Theta(kappa) followed
  Theta_rigid + c kappa^-1/2 within 2.7% at I >= 3e-4); at 1e4 kappa / P_max is about 600, softer
  than any pair measured so far, which REPRODUCTION.md reports with the result. Everything else
  is the subset's: the 80 d box, seed 1, the paper's N_out and simulated time (delta_n = the
  paper's Delta n x sqrt(kappa / 3.2e6); checkpoint_every = 20 delta_n). About 0.5 hour each
  on one core (83e9 particle-steps at about 20 ns).
case_set: explicit
seed: 1
threads: 1
runs:
  - name: S3-25-2d-mup0.4-concave
    case: cases/reduced/S3-25-2d-mup0.4-concave.ini
    family: 2d-mup0.4
    set: [contact.kappa=10000, run.delta_n=2236, run.checkpoint_every=44720, run.n_out=3600]
  - name: S4-25-2d-mup0.1-concave
    case: cases/reduced/S4-25-2d-mup0.1-concave.ini
    family: 2d-mup0.1
    set: [contact.kappa=10000, run.delta_n=2236, run.checkpoint_every=44720, run.n_out=3600]
# The rigid-limit fits pair these with the subset's 1e5 runs
# (results/reduced-2d-mup0.*-stiff/rigid-limit/command.sh).
