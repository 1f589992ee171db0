"""Shared by submit.py, status.py and cancel.py: settings, the job chains' state.

A chain is one snakemake job: the SLURM job first submitted for it (whose id
snakemake knows) and the jobs resubmitted to continue it. Its state is a JSON
file .snakemake/gr-slurm/chains/<first id>.json in the folder snakemake runs in:
the sbatch command, the jobscript, the ids so far, and the DEM step each job
reached. A DEM job that stopped at its time limit leaves a marker
.snakemake/gr-slurm/markers/<job id>.resubmit (workflow/run_dem.py).
"""

import json
import os
import re
import subprocess
import time
from pathlib import Path

PROFILE = Path(__file__).resolve().parent
STATE = Path(os.environ.get("GR_SLURM_STATE", ".snakemake/gr-slurm")).resolve()
CHAINS = STATE / "chains"
MARKERS = STATE / "markers"
LOGS = STATE / "logs"


def settings():
    import yaml
    path = os.environ.get("GR_SLURM_SETTINGS") or str(PROFILE / "settings.yaml")
    with open(path) as fh:
        s = yaml.safe_load(fh) or {}
    s["_path"] = path
    return s


def job_properties(jobscript):
    pat = re.compile(r"^# properties = (.*)$")
    with open(jobscript) as fh:
        for line in fh:
            m = pat.match(line.strip())
            if m:
                return json.loads(m.group(1))
    raise SystemExit("slurm profile: %s has no '# properties' line (not a snakemake jobscript?)" % jobscript)


def save_chain(first, chain):
    CHAINS.mkdir(parents=True, exist_ok=True)
    tmp = CHAINS / ("%s.json.part" % first)
    with open(tmp, "w") as fh:
        json.dump(chain, fh, indent=1)
    os.replace(tmp, CHAINS / ("%s.json" % first))


def load_chain(first):
    try:
        with open(CHAINS / ("%s.json" % first)) as fh:
            return json.load(fh)
    except (OSError, ValueError):
        return None


def sbatch(args):
    """Submits; returns the job id (sbatch --parsable prints ID[;cluster])."""
    out = subprocess.run(["sbatch", "--parsable"] + args, capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit("sbatch failed (exit %d): %s" % (out.returncode, out.stderr.strip()))
    return out.stdout.strip().split(";")[0]


def job_state(jobid):
    """(STATE, exit code text) of a SLURM job from sacct, else scontrol, else squeue; (None, None) if unknown."""
    try:
        out = subprocess.run(["sacct", "-n", "-X", "-P", "-j", jobid, "-o", "State,ExitCode"],
                             capture_output=True, text=True, timeout=60)
        if out.returncode == 0 and out.stdout.strip():
            state, _, code = out.stdout.strip().splitlines()[0].partition("|")
            return state.split()[0].rstrip("+"), code
    except (OSError, subprocess.SubprocessError):
        pass
    try:
        out = subprocess.run(["scontrol", "-o", "show", "job", jobid], capture_output=True, text=True, timeout=60)
        if out.returncode == 0:
            m = re.search(r"\bJobState=(\S+)", out.stdout)
            c = re.search(r"\bExitCode=(\S+)", out.stdout)
            if m:
                return m.group(1), c.group(1) if c else ""
    except (OSError, subprocess.SubprocessError):
        pass
    try:
        out = subprocess.run(["squeue", "-h", "-j", jobid, "-o", "%T"], capture_output=True, text=True, timeout=60)
        if out.returncode == 0 and out.stdout.strip():
            return out.stdout.strip().split()[0], ""
    except (OSError, subprocess.SubprocessError):
        pass
    return None, None


def now():
    return time.time()
