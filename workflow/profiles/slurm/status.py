#!/usr/bin/python3
"""snakemake --cluster-status command: prints running, success or failed for a job id that submit.py printed.

It follows the job's chain (slurm_common.py): when the latest SLURM job of a
DEM run stopped for its time limit (its marker says so, or SLURM reports
TIMEOUT, PREEMPTED or NODE_FAIL) and the run progressed in that job, the same
jobscript is resubmitted (the DEM job continues from the checkpoint) and the
chain is reported running.
"""

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import slurm_common as sc  # noqa: E402

RUNNING = {"PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED", "REQUEUED", "REQUEUE_HOLD",
           "REQUEUE_FED", "RESIZING", "SIGNALING", "STAGE_OUT", "RESV_DEL_HOLD", "STOPPED"}
RETRYABLE = {"TIMEOUT", "PREEMPTED", "NODE_FAIL"}


def log(msg):
    print("slurm status: " + msg, file=sys.stderr)


def main(argv):
    first = argv[1]
    chain = sc.load_chain(first)
    latest = chain["jobs"][-1] if chain else first
    state, code = sc.job_state(latest)
    if state is None:
        # Not (yet, or no longer) known to SLURM: just submitted, or purged long after its end.
        if chain and sc.now() - chain.get("submitted", 0) < 120:
            print("running")
        else:
            log("job %s unknown to sacct, scontrol and squeue" % latest)
            print("failed")
        return 0
    if state in RUNNING:
        print("running")
        return 0
    if state == "COMPLETED":
        print("success")
        return 0
    marker = sc.MARKERS / ("%s.resubmit" % latest)
    if chain and (marker.exists() or (state in RETRYABLE and chain.get("rule") == "dem_run")):
        step = None
        if marker.exists():
            try:
                step = json.load(open(marker)).get("step")
            except (OSError, ValueError):
                pass
        steps = chain.get("steps", [])
        progressed = step is None or not steps or steps[-1] is None or step > steps[-1]
        s = sc.settings()
        if progressed and chain.get("resubmits", 0) < int(s.get("max_resubmits", 200)):
            newid = sc.sbatch(chain["sbatch"])
            chain["jobs"].append(newid)
            chain["steps"] = steps + [step]
            chain["resubmits"] = chain.get("resubmits", 0) + 1
            chain["submitted"] = sc.now()
            sc.save_chain(first, chain)
            log("%s: job %s stopped (%s) at step %s; resubmitted as %s" % (chain["name"], latest, state, step, newid))
            print("running")
            return 0
        log("%s: job %s stopped (%s) without progress or too often; not resubmitted" % (chain["name"], latest, state))
    print("failed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
