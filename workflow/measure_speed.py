#!/usr/bin/python3
"""Measures dem-run's cost in ns per particle-step on this machine.

Runs one case through its compaction and PRODUCTION_STEPS production steps
(dem-run --max-steps, into a temporary folder), timestamps dem-run's progress
lines as they arrive, and prints the ns per particle-step of the production
phase (N_total = free + wall particles, as the cost model counts them) and of
the whole run. The figure to put in workflow/config/common.yaml
(ns_per_particle_step) is the production one: it is what long runs pay.

    /usr/bin/python3 workflow/measure_speed.py cases/reduced/S3-04-2d-mup0.4-simple_shear.ini
    /usr/bin/python3 workflow/measure_speed.py CASE --threads 2 --production-steps 50000 --set run.n_out=3600

On a shared machine run it when the machine is otherwise idle, or take the
best of a few runs (--repeat).
"""

import argparse
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import campaign  # noqa: E402

LINE = re.compile(r"^(compaction|production) step (\d+)/(\d+)")


def measure(dem_run, case, overrides, threads, production_steps):
    run = campaign.Run(Path(case).stem, Path(case).resolve(), 1, overrides, "", campaign.load_common())
    with tempfile.TemporaryDirectory() as tmp:
        args = [str(dem_run)] + run.dem_args() + ["--threads", str(threads), "--log-interval", "1",
                                                   "--max-steps", str(run.compaction_steps + production_steps),
                                                   "-o", tmp + "/m"]
        t0 = time.monotonic()
        p = subprocess.Popen(args, stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        points = []  # (time, phase, step)
        for line in p.stderr:
            m = LINE.match(line.strip())
            if m:
                points.append((time.monotonic(), m.group(1), int(m.group(2))))
        out = p.stdout.read()
        rc = p.wait()
        t1 = time.monotonic()
        if rc != 0:
            sys.exit("measure_speed: dem-run exited %d" % rc)
        import h5py
        with h5py.File(tmp + "/m.ckpt.h5", "r") as f:
            n_total = f["particles/x"].shape[0]
            steps = int(f["scalars/integers"][4])
    prod = [p for p in points if p[1] == "production"]
    result = {"case": case, "threads": threads, "n_total": n_total, "steps": steps,
              "ns_whole": (t1 - t0) * 1e9 / (n_total * steps)}
    if len(prod) >= 2:
        (ta, _, sa), (tb, _, sb) = prod[0], prod[-1]
        result["ns_production"] = (tb - ta) * 1e9 / (n_total * (sb - sa))
        result["production_steps_timed"] = sb - sa
    del out
    return result


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--set", action="append", default=[], help="a case override, as dem-run --set")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--production-steps", type=int, default=30000)
    ap.add_argument("--repeat", type=int, default=1, help="runs; the fastest is reported")
    ap.add_argument("--dem-run", default=str(campaign.REPO / "build" / "dem" / "dem-run"))
    a = ap.parse_args(argv)
    best = None
    for _ in range(a.repeat):
        r = measure(a.dem_run, a.case, a.set, a.threads, a.production_steps)
        key = r.get("ns_production", r["ns_whole"])
        if best is None or key < best.get("ns_production", best["ns_whole"]):
            best = r
    print("case: %s" % best["case"])
    print("threads: %d" % best["threads"])
    print("N_total (free + wall): %d" % best["n_total"])
    print("steps: %d" % best["steps"])
    print("ns per particle-step, whole run (compaction + production, wall clock): %.1f" % best["ns_whole"])
    if "ns_production" in best:
        print("ns per particle-step, production (%d steps timed): %.1f"
              % (best["production_steps_timed"], best["ns_production"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
