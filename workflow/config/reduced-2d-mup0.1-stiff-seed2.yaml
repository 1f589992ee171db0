description: >
  Second seeds of the loaded rows of reduced-2d-mup0.1-stiff at kappa = 1e5, the same rows and
  settings as seed 1 there: the shear-with-gravity rows S4-12 and S4-15 (3370 disks, about half
  an hour each on one core) and the vertical and 60-degree chutes S4-18 and S4-21 (9905 disks,
  about 1.5 hours each). With them each loaded row of Table S4 has a soft and a stiff run for
  both seeds (the soft seed 2 is reduced-2d-mup0.1-seed2), so the rigid-limit extrapolation
  (workflow/rigid_limit.py) can be bootstrapped over two seeds per row, as mu_p = 0.4's second
  stiff seeds do (reduced-2d-mup0.4-stiff-seed2). The 80 d box, the paper's N_out and
  simulated time (delta_n = the paper's Delta n x sqrt(kappa / 3.2e6); checkpoint_every =
  20 delta_n).
case_set: explicit
seed: 2
threads: 1
runs:
  - name: S4-12-2d-mup0.1-shear_gravity
    case: cases/reduced/S4-12-2d-mup0.1-shear_gravity.ini
    family: 2d-mup0.1
    set: [contact.kappa=100000, run.delta_n=7071, run.checkpoint_every=141420, run.n_out=3600]
  - name: S4-15-2d-mup0.1-shear_gravity
    case: cases/reduced/S4-15-2d-mup0.1-shear_gravity.ini
    family: 2d-mup0.1
    set: [contact.kappa=100000, run.delta_n=7071, run.checkpoint_every=141420, run.n_out=3600]
  - name: S4-18-2d-mup0.1-chute-theta90
    case: cases/reduced/S4-18-2d-mup0.1-chute-theta90.ini
    family: 2d-mup0.1
    set: [contact.kappa=100000, run.delta_n=7071, run.checkpoint_every=141420, run.n_out=3600]
  - name: S4-21-2d-mup0.1-chute-theta60
    case: cases/reduced/S4-21-2d-mup0.1-chute-theta60.ini
    family: 2d-mup0.1
    set: [contact.kappa=100000, run.delta_n=7071, run.checkpoint_every=141420, run.n_out=3600]
# The family's fit is made with the other presets' rows by hand (workflow/collapse_family.sh).
