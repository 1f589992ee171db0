# Settings every preset starts from (workflow/campaign.py merges the preset's
# own file over this one). docs/campaign.md explains each.

seed: 1
# OpenMP threads per dem-run; the Snakefile passes them as the rule's threads.
threads: 1

# Measured dem-run cost on this machine (2-core shared workstation, Release
# build, 1 thread), production phase, N_total = free + wall particles:
#   /usr/bin/python3 workflow/measure_speed.py cases/reduced/S3-04-2d-mup0.4-simple_shear.ini
#   /usr/bin/python3 workflow/measure_speed.py cases/reduced/S1-04-3d-mup0.4-simple_shear.ini
# Re-measure on another machine and put its figures here (or in a preset).
ns_per_particle_step:
  2: 60
  3: 75
# Speed-up of 2 threads over 1, as a fraction of 2 (measured the same way, --threads 2).
thread_efficiency:
  2: 0.85

# Rough-wall particles per unit floor area (3D, d^-2) or length (2D, d^-1),
# per wall: counted on dem-run's checkpoints (the RSA wall layer is near its
# jamming density; 1.01 in 2D and 1.00 in 3D over several boxes).
wall_particles_per_area:
  2: 1.01
  3: 1.00

# Memory request of one run (SLURM --mem): base + per particle (measured peak RSS).
mem_base_mb: 200
mem_kb_per_particle: 4

# fit options (fit --help); the defaults are the paper's analysis.
fit_options: []
# rheology that fv-planar and fv-chute use: "fitted" (this preset's fit of the
# run's family, falling back to the paper's built-in fit when the preset has no
# fit of that family) or "builtin" (always the paper's).
predictions_rheology: fitted
