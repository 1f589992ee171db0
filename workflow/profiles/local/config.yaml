# Snakemake 7 profile for a workstation (docs/campaign.md):
#   snakemake --profile workflow/profiles/local --config preset=quick
# Every option here is a snakemake command-line option; the command line overrides it.
cores: all
# Resumable after a kill: snakemake's own lock would have to be cleared with
# --unlock after a SIGKILL; workflow/run_dem.py locks each DEM run itself
# (flock, released by the kernel when its holder dies), so a restarted
# campaign never runs one run twice at a time. The other jobs are cheap and
# write their outputs atomically.
nolock: true
# A job that was running when snakemake died is run again (its run picks up its checkpoint).
rerun-incomplete: true
# Only a changed input file (by modification time) reruns a job: not a changed
# binary, parameter or script, so a finished run is never redone by accident.
rerun-triggers: mtime
keep-going: true
printshellcmds: false
latency-wait: 5
