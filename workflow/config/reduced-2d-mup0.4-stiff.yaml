description: >
  The slow rows of reduced-2d-mup0.4-subset rerun stiffer, to measure what the stiffness
  shortcut does to p (REPRODUCTION.md, "What the stiffness and the box do to mu_p = 0.4's p").
  At kappa = 1e4 the paper's Theta at matched I is 1.23-1.27x the rigid limit's in the slow
  simple shear (kappa / P = 1e4) and 1.40x in the loaded shear with gravity (kappa / P = 2500);
  at kappa / P >= 2.5e4 the excess is 6-14%. So every row here has kappa >= 2.5e4 P: the slow
  simple shear S3-03 at 3e4 (P = 1), the shear-with-gravity rows S3-16 and S3-18 and the
  vertical and 60-degree chutes S3-19 and S3-22 at 1e5 (P_wall = 4). Everything else is the
  subset's: the 80 d box, seed 1, the paper's N_out and simulated time (delta_n = the paper's
  Delta n x sqrt(kappa / 3.2e6); checkpoint_every = 20 delta_n). The faster rows keep their
  subset runs: S3-06 moves by 4.5% in Theta between 1e4 and 1e5, and S3-09 and S3-25 already
  run at 1e5. The excess is similar in every slow geometry, and undone on all of them in the
  fit it leaves p where it was (0.176 against 0.177), so these runs are a direct check of that
  estimate rather than an expected fix.
case_set: explicit
seed: 1
threads: 1
runs:
  - name: S3-03-2d-mup0.4-simple_shear
    case: cases/reduced/S3-03-2d-mup0.4-simple_shear.ini
    family: 2d-mup0.4
    set: [contact.kappa=30000, run.delta_n=1936, run.checkpoint_every=38720, run.n_out=3600]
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
# The family's fit is made with the subset's other rows by hand (workflow/collapse_family.sh);
# the preset's own fit of these five alone is a check that they run through.
