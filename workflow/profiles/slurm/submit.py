#!/usr/bin/python3
"""snakemake --cluster command: submits one snakemake jobscript as one SLURM job; prints its id.

Resources come from the rule (workflow/Snakefile): threads -> --cpus-per-task,
mem_mb -> --mem, runtime (minutes, the cost model's estimate with a margin)
-> --time, clipped to settings.yaml's max_runtime_min. A DEM run longer than
that continues over several jobs (status.py resubmits it).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import slurm_common as sc  # noqa: E402


def main(argv):
    jobscript = argv[-1]
    props = sc.job_properties(jobscript)
    s = sc.settings()
    res = props.get("resources", {}) or {}
    rule = props.get("rule") or "group-%s" % props.get("groupid", "job")
    wc = props.get("wildcards", {}) or {}
    name = rule + ("-" + "-".join(str(v) for v in wc.values()) if wc else "")
    threads = int(props.get("threads", 1) or 1)
    runtime = int(res.get("runtime", 0) or 0) or int(s.get("min_runtime_min", 10))
    runtime = max(int(s.get("min_runtime_min", 10)), min(runtime, int(s.get("max_runtime_min", 1440))))
    mem = max(int(res.get("mem_mb", 0) or 0), int(s.get("min_mem_mb", 500)))
    sc.LOGS.mkdir(parents=True, exist_ok=True)
    sc.MARKERS.mkdir(parents=True, exist_ok=True)
    args = ["--job-name", name[:100], "--cpus-per-task", str(threads), "--mem", "%dM" % mem,
            "--time", str(runtime), "--nodes", "1", "--ntasks", "1",
            "--output", str(sc.LOGS / (name[:100] + "-%j.out")),
            "--export", "ALL,GR_RESUBMIT_DIR=%s,GR_MAX_STEPS_PER_JOB=%d,OMP_WAIT_POLICY=passive"
            % (sc.MARKERS, int(s.get("max_steps_per_job", 0) or 0))]
    for key in ("partition", "account", "qos"):
        if s.get(key):
            args += ["--%s" % key, str(s[key])]
    args += [str(x) for x in s.get("sbatch_extra", []) or []]
    args.append(jobscript)
    jobid = sc.sbatch(args)
    sc.save_chain(jobid, {"rule": rule, "name": name, "jobscript": jobscript, "sbatch": args, "jobs": [jobid],
                          "steps": [], "resubmits": 0, "submitted": sc.now()})
    print(jobid)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
