description: >
  Second seeds of the loaded rows of reduced-2d-mup0.4-stiff, at the kappa the reduced rule now
  gives them (1e5: at least 1e4 P_max, cases/README.md): the shear-with-gravity rows S3-16 and
  S3-18 and the vertical and 60-degree chutes S3-19 and S3-22, seed 2. With them every loaded
  run of the family's fit is stiff and the seed-to-seed scatter of each row's Theta(I) is
  measured at the new stiffness, as the soft second seeds did for the old one. Each is about 1.3-2
  hours on one core; the 80 d box, the paper's N_out and simulated time (delta_n = the paper's
  Delta n x sqrt(kappa / 3.2e6); checkpoint_every = 20 delta_n).
case_set: explicit
seed: 2
threads: 1
runs:
  - name: S3-16-2d-mup0.4-shear_gravity
    case: cases/reduced/S3-16-2d-mup0.4-shear_gravity.ini
    family: 2d-mup0.4
    set: [contact.kappa=100000, run.delta_n=7071, run.checkpoint_every=141420, run.n_out=3600]
  - name: S3-18-2d-mup0.4-shear_gravity
    case: cases/reduced/S3-18-2d-mup0.4-shear_gravity.ini
    family: 2d-mup0.4
    set: [contact.kappa=100000, run.delta_n=7071, run.checkpoint_every=141420, run.n_out=3600]
  - name: S3-19-2d-mup0.4-chute-theta90
    case: cases/reduced/S3-19-2d-mup0.4-chute-theta90.ini
    family: 2d-mup0.4
    set: [contact.kappa=100000, run.delta_n=7071, run.checkpoint_every=141420, run.n_out=3600]
  - name: S3-22-2d-mup0.4-chute-theta60
    case: cases/reduced/S3-22-2d-mup0.4-chute-theta60.ini
    family: 2d-mup0.4
    set: [contact.kappa=100000, run.delta_n=7071, run.checkpoint_every=141420, run.n_out=3600]
# The family's fit is made with the other presets' rows by hand (workflow/collapse_family.sh).
