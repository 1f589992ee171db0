description: >
  The loaded rows of reduced-3d-mup0.1-subset (shear with gravity and the two chutes, S2 14, 16, 17, 20) and its concave row S2-24
  at a tenth of the kappa the reduced rule gives them (about 1e3 P_max instead of 1e4 P_max;
  cases/README.md), so that workflow/rigid_limit.py can extrapolate their temperatures to rigid
  contacts from the pair (REPRODUCTION.md, "Plan for the 3D families" and "S3-18's kappa
  series and the rigid limit"). Everything else is the subset's: its box, seed 1, the paper's
  N_out and simulated time (delta_n = the paper's Delta n x sqrt(kappa / 3.2e6);
  checkpoint_every = 20 delta_n). Each costs 1/sqrt(10) of its subset run. The concave row was
  added on 2026-12-25: in 2D the concave S3-25's Theta at I < 1e-3 came down to 0.60 of its
  run at about 6000 P_max when extrapolated (REPRODUCTION.md, "The concave rows' soft partners
  and the first stiff second seeds"), so the wall's load alone does not keep a row rigid.
case_set: explicit
seed: 1
threads: 1
runs:
  - name: S2-14-3d-mup0.1-shear_gravity
    case: cases/reduced/S2-14-3d-mup0.1-shear_gravity.ini
    family: 3d-mup0.1
    set: [contact.kappa=30000, run.delta_n=3873, run.checkpoint_every=77460, run.n_out=3600]
  - name: S2-16-3d-mup0.1-shear_gravity
    case: cases/reduced/S2-16-3d-mup0.1-shear_gravity.ini
    family: 3d-mup0.1
    set: [contact.kappa=10000, run.delta_n=2236, run.checkpoint_every=44720, run.n_out=3600]
  - name: S2-17-3d-mup0.1-chute-theta90
    case: cases/reduced/S2-17-3d-mup0.1-chute-theta90.ini
    family: 3d-mup0.1
    set: [contact.kappa=10000, run.delta_n=2236, run.checkpoint_every=44720, run.n_out=3600]
  - name: S2-20-3d-mup0.1-chute-theta60
    case: cases/reduced/S2-20-3d-mup0.1-chute-theta60.ini
    family: 3d-mup0.1
    set: [contact.kappa=30000, run.delta_n=3873, run.checkpoint_every=77460, run.n_out=3600]
  - name: S2-24-3d-mup0.1-concave
    case: cases/reduced/S2-24-3d-mup0.1-concave.ini
    family: 3d-mup0.1
    set: [contact.kappa=30000, run.delta_n=3873, run.checkpoint_every=77460, run.n_out=3600]
# The family's fit is made with the subset's runs by hand (workflow/rigid_limit_family.sh); the
# preset's own fit of these alone is a check that they run through.
