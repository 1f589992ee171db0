#!/usr/bin/python3
"""Prints the JSON record of a finished dem-run run file (results/PRESET/runs/STEM.json).

    run_record.py RUN.run.h5 [RUN.log]

fingerprint, steps, outputs, compaction steps, dt, the dem-run version, the
case file's path, seed and effective --set overrides (the `/case/effective`
keys that differ from the case text are not re-derived: the whole effective
case is in the fields file), and from the log the wall time of each dem-run
invocation. The Snakefile writes it beside the kept fields file so that a
fresh clone knows what was run and can compare fingerprints.
"""

import json
import re
import sys
from pathlib import Path

import h5py

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fields_file  # noqa: E402


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    with h5py.File(argv[1], "r") as f:
        case = fields_file.read_case(f)
        run = fields_file.attrs(f["run"])
        if not run.get("finished"):
            print("run_record.py: %s: the run has not finished" % argv[1], file=sys.stderr)
            return 1
        n_steps = int(f["timeseries/step"][-1]) if "timeseries/step" in f and len(f["timeseries/step"]) else None
    rec = {
        "run_file": Path(argv[1]).name,
        "fingerprint": run.get("fingerprint", ""),
        "steps": n_steps,
        "outputs": run.get("outputs_written"),
        "compaction_steps": run.get("compaction_steps"),
        "delta_n": run.get("delta_n"),
        "dt": run.get("dt"),
        "dem_version": case.get("dem_version"),
        "case": case.get("source"),
        "seed": case.get("seed"),
        "geometry": case.get("geometry"),
        "dimension": case.get("dimension"),
    }
    if len(argv) > 2:
        try:
            text = open(argv[2]).read()
            rec["invocations"] = len(re.findall(r"^== run_dem ", text, re.M))
            fps = re.findall(r"^fingerprint: ([0-9a-f]+)$", text, re.M)
            if fps and fps[-1] != rec["fingerprint"]:
                print("run_record.py: the log's last fingerprint %s differs from the run file's %s"
                      % (fps[-1], rec["fingerprint"]), file=sys.stderr)
                return 1
        except OSError:
            pass
    json.dump(rec, sys.stdout, indent=1, sort_keys=True)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
