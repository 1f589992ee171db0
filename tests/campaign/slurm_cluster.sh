#!/usr/bin/env bash
# The quick campaign through workflow/profiles/slurm on a real SLURM cluster:
# a single-node cluster on this machine (Debian's slurm-wlm and munge:
# munged, slurmctld and slurmd on localhost, every file in a temporary folder,
# started here and stopped on exit). Each DEM job may do at most 30000 steps
# (settings max_steps_per_job), so the 2D runs (79k steps) continue over
# three SLURM jobs each, resubmitted by the profile from their checkpoints.
# The fingerprints must be those of the local uninterrupted campaign.
# Exit 77 (ctest: skipped) when the cluster cannot be started (not root, a
# program missing, or the daemons do not come up).
#   usage: tests/campaign/slurm_cluster.sh OUT_DIR BUILD_DIR REFERENCE_DIR
source "$(dirname "$0")/campaign_lib.sh"
out=$1 BUILD=$2 ref=$3
skip() { echo "SKIP: $*" >&2; exit 77; }
[ "$(id -u)" = 0 ] || skip "slurmd must run as root"
for p in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  command -v "$p" >/dev/null || [ -x "/usr/sbin/$p" ] || skip "$p not installed (tools/debian-packages.txt: slurm-wlm, munge)"
done
export PATH=$PATH:/usr/sbin
rm -rf "$out"
mkdir -p "$out"
T=$(mktemp -d /tmp/gr-slurm.XXXXXX)   # short: the munge socket path must fit a sockaddr_un
pids=()
cleanup() {
  set +e
  [ -f "$T/slurm.conf" ] && SLURM_CONF=$T/slurm.conf scancel --user=root >/dev/null 2>&1
  for f in "$T/slurmd.pid" "$T/slurmctld.pid" "$T/munged.pid"; do
    [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null
  done
  sleep 1
  for f in "$T/slurmd.pid" "$T/slurmctld.pid" "$T/munged.pid"; do
    [ -s "$f" ] && kill -KILL "$(cat "$f")" 2>/dev/null
  done
  mkdir -p "$out/daemon-logs" && cp "$T"/log/* "$out/daemon-logs/" 2>/dev/null
  rm -rf "$T"
}
trap cleanup EXIT

mkdir -p "$T/munge" "$T/log" "$T/spool/ctld" "$T/spool/d"
chmod 700 "$T/munge"
mungekey --create --keyfile="$T/munge/munge.key" >/dev/null 2>&1 || skip "mungekey failed"
chmod 600 "$T/munge/munge.key"
/usr/sbin/munged --force --key-file="$T/munge/munge.key" --socket="$T/munge/socket" --pid-file="$T/munged.pid" \
  --log-file="$T/log/munged.log" --seed-file="$T/munge/seed" || skip "munged did not start"

# The node as slurmd sees it (name, CPUs, memory), and two free ports.
read -r node cpus mem < <(/usr/sbin/slurmd -C | awk '/^NodeName/ {
  for (i = 1; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] } print v["NodeName"], v["CPUs"], v["RealMemory"] }')
[ -n "$node" ] || skip "slurmd -C printed no node"
read -r port1 port2 < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
: >"$T/plugstack.conf"
cat >"$T/slurm.conf" <<CONF
ClusterName=grcampaign
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port1
SlurmdPort=$port2
AuthType=auth/munge
AuthInfo=socket=$T/munge/socket
CredType=cred/munge
StateSaveLocation=$T/spool/ctld
SlurmdSpoolDir=$T/spool/d
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
PlugStackConfig=$T/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
MinJobAge=3600
KillWait=10
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=campaign Nodes=$node Default=YES MaxTime=30 State=UP
CONF
export SLURM_CONF=$T/slurm.conf
/usr/sbin/slurmctld -f "$SLURM_CONF" || skip "slurmctld did not start"
/usr/sbin/slurmd -f "$SLURM_CONF" -N "$node" || skip "slurmd did not start"
up=""
for _ in $(seq 1 60); do
  sleep 0.5
  state=$(sinfo -h -N -o %t 2>/dev/null | head -1)
  [ "$state" = idle ] && { up=1; break; }
done
[ -n "$up" ] || { cat "$T"/log/*.log >&2; skip "the node did not come up (state '$state')"; }
echo "SLURM cluster up: node $node ($cpus CPUs, $mem MB), slurmctld port $port1, slurmd port $port2"

cat >"$out/settings.yaml" <<CONF
partition: campaign
account: ""
qos: ""
max_runtime_min: 10
min_runtime_min: 2
min_mem_mb: 100
sbatch_extra: []
max_steps_per_job: 30000
max_resubmits: 20
CONF
export GR_SLURM_SETTINGS=$out/settings.yaml
work=$out/work
mkdir -p "$work"
# CI=true: snakemake 7 polls its cluster jobs every second instead of every 10 s.
CI=true snakemake -s "$ROOT/workflow/Snakefile" -d "$work" --profile "$ROOT/workflow/profiles/slurm" \
  --max-status-checks-per-second 10 --config preset=quick build="$BUILD" -q >"$out/snakemake.txt" 2>&1 || {
  tail -50 "$out/snakemake.txt" >&2; echo "FAIL: the campaign through SLURM failed" >&2; exit 1; }
expect_files "$work/results/quick" "${QUICK_PRODUCTS[@]}"
same_fingerprints "$ref" "$work"

# Every job ran under SLURM, and the 2D runs went on over several jobs from their checkpoints.
/usr/bin/python3 - "$work/.snakemake/gr-slurm/chains" <<'PY'
import glob, json, os, sys
chains = [json.load(open(p)) for p in glob.glob(os.path.join(sys.argv[1], "*.json"))]
dem = [c for c in chains if c["rule"] == "dem_run"]
print("%d SLURM job chains, %d of them DEM runs" % (len(chains), len(dem)))
for c in sorted(dem, key=lambda c: c["name"]):
    print("  %s: jobs %s" % (c["name"], " ".join(c["jobs"])))
if len(dem) != 4:
    sys.exit("FAIL: expected 4 DEM chains")
if sum(1 for c in dem if len(c["jobs"]) >= 3) < 3:
    sys.exit("FAIL: the 2D runs (79k steps, 30k a job) should have taken 3 jobs each")
PY
for log in "$work"/runs/quick/shear2d-fast.seed1.log; do
  grep -q 'restart from step 30000, at most 30000 steps (SLURM job' "$log" || {
    echo "FAIL: $log: no resubmitted SLURM job continued from step 30000" >&2; exit 1; }
done
echo "the SLURM campaign matches the local one"
