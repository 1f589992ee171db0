#!/usr/bin/python3
"""plot_stiffness_bias.py on a made-up pairwise_p --by file report.

Two presets, "a-stiff" and "a-subset", hold the same row R.seed1; at two I the
stiff run's ln Theta is lower by ln 2 and ln 4/3 and its ln mu higher by
ln 1.02: the table must give Theta ratios 0.5 and 0.75 and mu ratios 1.02.
A row present only soft, Q.seed1, is left out. A report with no stiff/soft
pair is refused with exit code 2, and nothing is written.

    check_stiffness_bias.py PLOT_STIFFNESS_BIAS_PY OUT_DIR
"""

import json
import math
import os
import subprocess
import sys


def group(ln_theta, ln_mu):
    return {"ln_Theta": ln_theta, "s_ln_Theta": 0.01, "ln_mu": ln_mu, "s_ln_mu": 0.005}


def main(script, out):
    os.makedirs(out, exist_ok=True)
    report = {"groups": ["a-stiff/R.seed1", "a-subset/R.seed1", "a-subset/Q.seed1"],
              "slices": [{"I": 1e-4, "groups": {"a-stiff/R.seed1": group(-12.0 - math.log(2), -1.5 + math.log(1.02)),
                                                 "a-subset/R.seed1": group(-12.0, -1.5),
                                                 "a-subset/Q.seed1": group(-11.0, -1.4)}},
                         {"I": 1e-3, "groups": {"a-stiff/R.seed1": group(-10.0 - math.log(4 / 3), -1.2 + math.log(1.02)),
                                                 "a-subset/R.seed1": group(-10.0, -1.2)}}]}
    path = os.path.join(out, "report.json")
    with open(path, "w") as fh:
        json.dump(report, fh)
    png = os.path.join(out, "bias.png")
    r = subprocess.run([sys.executable, script, path, "-o", png, "--label", "R.seed1=R (test)"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = [l.split() for l in r.stdout.splitlines()[1:]]
    assert [x[0] for x in rows] == ["R.seed1", "R.seed1"], r.stdout
    assert abs(float(rows[0][2]) - 0.5) < 1e-3 and abs(float(rows[1][2]) - 0.75) < 1e-3, r.stdout
    assert all(abs(float(x[4]) - 1.02) < 1e-3 for x in rows), r.stdout
    assert os.path.getsize(png) > 1000
    report["groups"] = ["a-subset/R.seed1", "a-subset/Q.seed1"]
    with open(path, "w") as fh:
        json.dump(report, fh)
    os.unlink(png)
    r = subprocess.run([sys.executable, script, path, "-o", png], capture_output=True, text=True)
    assert r.returncode == 2 and "no row" in r.stderr and not os.path.exists(png), (r.returncode, r.stderr)
    print("stiffness_bias: Theta ratios 0.5 and 0.75, mu ratio 1.02; a soft-only row left out; no pair refused")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
