#!/usr/bin/python3
"""Whole dem-run runs, not kernels (bench/README.md, "Real runs"): each case
from start to finish (compaction, production, in-situ coarse-graining as the
case file sets it, run file and fields written), with two dem-run binaries in
alternation. Prints a markdown table: wall and CPU seconds, particle-steps
(walls included) per CPU second, and the ratio.

usage: bench/real_runs.py --before OLD/dem-run --after NEW/dem-run [--threads 1]
                          [--work DIR] CASE.ini [CASE.ini ...]
"""
import argparse
import os
import resource
import subprocess
import sys
import time

import h5py


def run(binary, case, prefix, threads):
    """Runs one case; returns (wall s, cpu s)."""
    cmd = [binary, case, "--seed", "1", "-q", "--threads", str(threads), "-o", prefix, "--overwrite"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    rc = subprocess.call(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if rc != 0:
        sys.exit("real_runs: %s failed (exit %d)" % (" ".join(cmd), rc))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def particle_steps(prefix):
    with h5py.File(prefix + ".run.h5", "r") as f:
        steps = int(f["timeseries/step"][-1])
        fingerprint = f["run"].attrs["fingerprint"]
    with h5py.File(prefix + ".ckpt.h5", "r") as f:
        n = f["particles/x"].shape[0]
    return n, steps, fingerprint


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--before", required=True)
    ap.add_argument("--after", required=True)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--reps", type=int, default=1, help="alternations per case")
    ap.add_argument("--work", default="build/real_runs")
    ap.add_argument("cases", nargs="+")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    print("| case | particles | steps | wall s before | wall s after | CPU s before | CPU s after "
          "| particle-steps per CPU s before | after | speed-up (CPU) | same fingerprint |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for case in a.cases:
        name = os.path.splitext(os.path.basename(case))[0]
        t = {"before": [], "after": []}
        prints = {}
        for rep in range(a.reps):
            order = ("before", "after") if rep % 2 == 0 else ("after", "before")
            for which in order:
                prefix = os.path.join(a.work, "%s.%s" % (name, which))
                t[which].append(run(getattr(a, which), case, prefix, a.threads))
                prints[which] = particle_steps(prefix)
        n, steps, _ = prints["after"]
        wb = min(w for w, _ in t["before"]); wa = min(w for w, _ in t["after"])
        cb = min(c for _, c in t["before"]); ca = min(c for _, c in t["after"])
        same = "yes" if prints["before"][2] == prints["after"][2] else "NO"
        print("| %s | %d | %d | %.1f | %.1f | %.1f | %.1f | %.3g | %.3g | %.2f | %s |" % (
            name, n, steps, wb, wa, cb, ca, n * steps / cb, n * steps / ca, cb / ca, same), flush=True)


if __name__ == "__main__":
    main()
