# Snakemake 7 profile for a SLURM cluster (docs/campaign.md, "On a SLURM cluster"):
#   snakemake --profile workflow/profiles/slurm --config preset=reduced-2d-mup0.4-subset
# Run it on a login node, from a folder every compute node sees (the
# repository checkout, or --directory). Site settings (partition, account,
# the longest job allowed, extra sbatch options) are in settings.yaml next to
# this file, or in the file GR_SLURM_SETTINGS names.
#
# One SLURM job per snakemake job (so per DEM run), submitted by submit.py with
# the rule's threads, mem_mb and runtime. status.py reports each job's state to
# snakemake and resubmits a DEM job that stopped at its time limit (it
# continues from its checkpoint), so a run longer than the cluster allows goes
# on over as many jobs as it needs; cancel.py cancels the latest job of each chain.
cluster: "submit.py"
cluster-status: "status.py"
cluster-cancel: "cancel.py"
cluster-cancel-nargs: 50
jobs: 200
max-status-checks-per-second: 2
# The rules that only collect file names run on the login node.
local-cores: 1
# As the local profile: resumable after a kill, finished runs never redone.
nolock: true
rerun-incomplete: true
rerun-triggers: mtime
keep-going: true
# Files written on a compute node may take a while to appear on the login node (NFS).
latency-wait: 60
