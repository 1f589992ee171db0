# Site settings of the SLURM profile (docs/campaign.md). Edit for your cluster,
# or point GR_SLURM_SETTINGS at a copy.

# sbatch --partition / --account / --qos (empty: the cluster's default)
partition: ""
account: ""
qos: ""
# The longest job the partition allows, in minutes. A DEM run whose estimate
# is longer is split: each job runs until shortly before its limit (dem-run
# --max-steps chunks sized from the measured speed), leaves its checkpoint,
# and is resubmitted with --restart until the run finishes.
max_runtime_min: 1440
# The shortest time limit asked for (minutes), so that short jobs are not
# killed by a small underestimate.
min_runtime_min: 10
# Memory per job is the rule's mem_mb (the cost model's estimate) at least this:
min_mem_mb: 500
# Extra sbatch options, one list item each (e.g. "--constraint=avx2", "--exclusive").
sbatch_extra: []
# Cap on the steps of one DEM job (0: none; the time limit decides). A test
# setting: it forces resubmission on a small cluster.
max_steps_per_job: 0
# Resubmissions of one DEM run at most (a run that makes no progress in a job
# is not resubmitted at all).
max_resubmits: 200
