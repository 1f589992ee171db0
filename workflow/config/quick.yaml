description: >
  Minutes on two cores: three small 2D mu_p = 0.4 planar runs (simple shear at
  two wall speeds, the vertical chute) and one small 3D inclined chute, with few
  outputs. Exercises every step of the campaign (DEM, kept fields, fit,
  fv-planar, fv-chute, every figure); the numbers are not physics. The
  campaign tests (ctest -L campaign) run it.
case_set: explicit
seed: 1
threads: 1
runs:
  - name: shear2d-fast
    case: cases/small/shear2d-small.ini
    family: 2d-mup0.4
    set: [run.n_out=150, load.V_wall_over_V0=1]
  - name: shear2d-slow
    case: cases/small/shear2d-small.ini
    family: 2d-mup0.4
    set: [run.n_out=150, load.V_wall_over_V0=0.4]
  - name: chute2d
    case: cases/small/chute2d-small.ini
    family: 2d-mup0.4
    set: [run.n_out=150]
  - name: inclined3d
    case: cases/small/inclined3d-small.ini
    family: inclined
    set: [prepare.compaction_time=10, run.n_out=30, coarsegrain.lines_y=20, coarsegrain.lines_z=20]
# The predictions (fv-planar, fv-chute) with the paper's laws: a few-second
# fit of three tiny runs gives p anywhere in its scan, at or below 0 for some
# trajectories (p = -0.1, the scan's edge, after the rebuild criterion for
# sliding walls reordered the pairs), and fv-planar rightly refuses such a
# law; the fit and its figure are still made and checked.
predictions_rheology: builtin
# A light fit: the runs are too short for the paper's analysis anyway.
fit_options: [--p-step, "0.02", --bootstrap, "10", --bootstrap-fits, "2"]
