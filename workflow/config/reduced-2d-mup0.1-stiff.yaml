description: >
  The rows of reduced-2d-mup0.1-subset whose contacts are softest against their largest
  pressure, rerun at kappa = 1e5, to check on Table S4 what the stiffness did to mu_p = 0.4's
  p (REPRODUCTION.md, "S3-18's place is the soft contacts"). The reduced rule sets kappa from
  the wall pressure, but a shear-with-gravity row carries the layer's weight on its base: at
  kappa = 1e4, S4-12 (G = 16 G0) reaches P = 8.1 at its base and S4-15 (G = 8 G0) 4.6, so
  kappa / P_max is 1200 and 2200, as soft as S3-18 (9.4, 1060) whose creeping base the soft
  contacts heated 3.3x at I ~ 1e-4. Both are cheap (3370 disks, about 30 minutes each on one
  core). The slow simple shear S4-03 follows at 3e4, as S3-03 did. The loaded chutes S4-18 and
  S4-21 (P_max 4.2 and 5.5) come last at 1e5, about 1.5 hours each. Everything else is the
  subset's: the 80 d box, seed 1, the paper's N_out and simulated time (delta_n = the paper's
  Delta n x sqrt(kappa / 3.2e6); checkpoint_every = 20 delta_n).
case_set: explicit
seed: 1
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
  - name: S4-03-2d-mup0.1-simple_shear
    case: cases/reduced/S4-03-2d-mup0.1-simple_shear.ini
    family: 2d-mup0.1
    set: [contact.kappa=30000, run.delta_n=3873, run.checkpoint_every=77460, run.n_out=3600]
  - name: S4-18-2d-mup0.1-chute-theta90
    case: cases/reduced/S4-18-2d-mup0.1-chute-theta90.ini
    family: 2d-mup0.1
    set: [contact.kappa=100000, run.delta_n=7071, run.checkpoint_every=141420, run.n_out=3600]
  - name: S4-21-2d-mup0.1-chute-theta60
    case: cases/reduced/S4-21-2d-mup0.1-chute-theta60.ini
    family: 2d-mup0.1
    set: [contact.kappa=100000, run.delta_n=7071, run.checkpoint_every=141420, run.n_out=3600]
# The family's fit is made with the subset's other rows by hand (workflow/collapse_family.sh);
# the preset's own fit of these alone is a check that they run through.
