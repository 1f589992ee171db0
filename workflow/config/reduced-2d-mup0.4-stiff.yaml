description: >
  The slow rows of reduced-2d-mup0.4-subset rerun stiffer, to measure what the stiffness
  shortcut does to p (REPRODUCTION.md, "S3-18's place is the soft contacts"). The reduced
  rule sets kappa from the wall pressure, but the shear-with-gravity rows carry the layer's
  weight on their base (P_max 7.0 in S3-16 and 9.4 in S3-18, against P_wall = 4), so at
  kappa = 1e4 their kappa / P_max is 1460 and 1070 (workflow/contact_stiffness.py). Here the
  slow simple shear S3-03 runs at 3e4 (P = 1) and the shear-with-gravity rows S3-16 and S3-18
  and the vertical and 60-degree chutes S3-19 and S3-22 at 1e5. Everything else is the
  subset's: the 80 d box, seed 1, the paper's N_out and simulated time (delta_n = the paper's
  Delta n x sqrt(kappa / 3.2e6); checkpoint_every = 20 delta_n). Measured: at I ~ 1e-4 the
  soft contacts had heated S3-18's creeping base 3.3x and S3-16's 1.8x, and the chutes' 2-5x
  below I = 5e-4 (mu within 2-5%), unevenly from row to row; with all four loaded rows stiff
  the family's p rises (0.247 chi^2, 0.157 fit-free, against 0.154 and 0.123 soft on the same
  runs), so at I < 1e-3 neither kappa is the rigid limit. An estimate from one median ratio per
  row, made before these runs, had said the stiffness leaves p where it was, and is withdrawn. The faster rows keep their subset runs: S3-06 moves by 4.5% in Theta between 1e4
  and 1e5, and S3-09 and S3-25 already run at 1e5.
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
