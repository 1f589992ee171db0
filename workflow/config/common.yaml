# Settings every preset starts from (workflow/campaign.py merges the preset's
# own file over this one). docs/campaign.md explains each.

seed: 1
# OpenMP threads per dem-run; the Snakefile passes them as the rule's threads.
threads: 1

# Measured dem-run cost on this machine (2-core shared VM, Release build,
# OMP_WAIT_POLICY=passive), production phase, N_total = free + wall particles,
# commit 16b4c41 of dem-run:
#   /usr/bin/python3 workflow/measure_speed.py cases/reduced/S3-04-2d-mup0.4-simple_shear.ini
#     1 thread: 79 ns (load ~1.5); 100 ns with the machine loaded (load ~4)
#   /usr/bin/python3 workflow/measure_speed.py cases/reduced/S1-04-3d-mup0.4-simple_shear.ini --production-steps 15000
#     1 thread: 135 ns (load ~2); 169 ns loaded; 2 threads: 79 ns (0.85 of 2x)
# (The compaction phase, dilute at first, costs less per particle-step: 65 and
# 101 ns over the whole of those runs; the production figure is the one long
# runs pay.) Re-measure on another machine and put its figures here, or in a preset.
# 2026-12-21 (another host, the planar 2D force loop, machine otherwise idle):
#   measure_speed.py cases/reduced/S3-16-2d-mup0.4-shear_gravity.ini --production-steps 20000
#     (Lx = 80, N_total 10067) 1 thread: 83.5 ns production, 62.5 over the whole run
# 2026-12-24 (after issue 10's speed work, fd9c165): the campaign's own
# progress lines (dem-run's particle-steps/s over each invocation), 1 thread
# per run, two runs and a fit sharing the 2 cores, reduced-2d-mup0.1-seed2:
#   simple shear (3532 particles) 2.99e7, 3.65e7, 4.85e7 particle-steps/s
#   (33, 27, 21 ns); shear with gravity (10067) 2.53e7, 2.62e7 (40, 38 ns);
#   60-degree chute (10067, the previous session) 1.87e7 (53 ns).
# 2D now plans at 45 ns, the 10067-particle rows that cost most, with a
# margin.
# 2026-12-24 (dd25437, machine otherwise idle, 1 thread), the walled 3D rows:
#   measure_speed.py cases/reduced/S1-03-3d-mup0.4-simple_shear.ini --production-steps 20000
#     (N_total 4742) 36.7 ns production, 33.6 over the whole run
#   measure_speed.py cases/reduced/S1-17-3d-mup0.4-chute-theta90.ini --production-steps 20000
#     (4742) 46.7 ns production, 37.5 over the whole run
#   With both forms of the force passes (5bb2c20; at 4742 particles the list
#   is under 1 MB, so the passes run one after the other): 35.7 and 43.8 ns;
#   the binary before issue 10's last change (27b7236): 36.4 and 41.7 ns.
# 3D plans at 55 ns: the chute's 44-47 with a margin for a loaded machine.
ns_per_particle_step:
  2: 45
  3: 55
# Speed-up of N threads over 1, as a fraction of N (3D, measured as above with
# --threads 2; the small 2D reduced boxes scale worse, 0.55: run them on 1 thread).
thread_efficiency:
  2: 0.85

# Rough-wall particles per unit floor area (3D, d^-2) or length (2D, d^-1),
# per wall: counted on dem-run's checkpoints (the RSA wall layer is near its
# jamming density; 1.01 in 2D and 1.00 in 3D over several boxes).
wall_particles_per_area:
  2: 1.01
  3: 1.00

# Memory request of one run (SLURM --mem): base + per particle + twice the
# in-situ snapshot series dem-run keeps (bytes per plane, or line, per output;
# run files hold ~170). Measured: peak RSS 18 MB (881 particles), 25 MB (20058).
mem_base_mb: 200
mem_kb_per_particle: 1
series_bytes_per_bin_output: 200

# fit options (fit --help); the defaults are the paper's analysis.
fit_options: []
# rheology that fv-planar and fv-chute use: "fitted" (this preset's fit of the
# run's family, falling back to the paper's built-in fit when the preset has no
# fit of that family) or "builtin" (always the paper's).
predictions_rheology: fitted
