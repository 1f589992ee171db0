#!/usr/bin/python3
"""workflow/rigid_inputs.sh, the headline's committed rigid-limit inputs: from a
--pairs group of made-up runs at kappa 1e4 and 1e5 (Theta = Theta_rigid + C
kappa^-1/2) it writes OUT with the stiff run's rigid copy (Theta_rigid back on
the interior planes), table.txt, rigid-over-stiff.png and inputs.txt naming the
pair and the run that enters as it is. A refused call (a row with no stiff
run) exits 2 and leaves the OUT of the good call as it was, with no scratch
folder left beside it; a second good call replaces OUT whole.

Usage: check_rigid_inputs.py RIGID_INPUTS.sh OUT_DIR
"""
import glob
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from made_up_kappa_runs import I, rigid, write  # noqa: E402

script, out = sys.argv[1], os.path.abspath(sys.argv[2])
shutil.rmtree(out, ignore_errors=True)
for d in ("soft", "stiff"):
    os.makedirs(os.path.join(out, d))
soft = os.path.join(out, "soft", "S9-01-shear_gravity.seed1.fields.h5")
stiff = os.path.join(out, "stiff", "S9-01-shear_gravity.seed1.fields.h5")
other = os.path.join(out, "stiff", "S9-03-simple_shear.seed1.fields.h5")
write(soft, 1e4)
write(stiff, 1e5)
write(other, 3e4)
inputs = os.path.join(out, "inputs")
env = dict(os.environ, MPLBACKEND="Agg")


def call(*rows_and_others):
    return subprocess.run(["bash", script, "2d-mup0.4", inputs, "--pairs", os.path.join(out, "soft"),
                           os.path.join(out, "stiff")] + list(rows_and_others),
                          capture_output=True, text=True, env=env)


failures = []
good = call("S9-01", other)
copy = os.path.join(inputs, "S9-01-shear_gravity.seed1.rigid.fields.h5")
if good.returncode != 0:
    failures.append("good call: exit %d: %s" % (good.returncode, good.stderr))
else:
    for name in ("table.txt", "rigid-over-stiff.png", "inputs.txt", os.path.basename(copy)):
        if not os.path.isfile(os.path.join(inputs, name)):
            failures.append("no %s in OUT" % name)
    listed = open(os.path.join(inputs, "inputs.txt")).read()
    if "%s = %s" % (soft, stiff) not in listed or "as it is: %s" % other not in listed:
        failures.append("inputs.txt does not name the pair and the other run:\n%s" % listed)
    if os.path.exists(copy):
        with h5py.File(copy, "r") as f:
            theta = f["fields/planar/Theta"][:]
        inner = (theta > 0) & (I > 2e-4) & (I < 2e-2)
        if inner.sum() < 20 or np.abs(theta[inner] / rigid[inner] - 1).max() > 0.02:
            failures.append("the copy's Theta is not Theta_rigid")
    before = {p: os.path.getmtime(p) for p in glob.glob(os.path.join(inputs, "*"))}
    refused = call("S9-01 S9-02", other)
    after = {p: os.path.getmtime(p) for p in glob.glob(os.path.join(inputs, "*"))}
    if refused.returncode != 2 or "S9-02" not in refused.stderr:
        failures.append("a row without runs: exit %d, %r" % (refused.returncode, refused.stderr))
    if after != before:
        failures.append("the refused call changed OUT")
    again = call("S9-01")
    if again.returncode != 0 or "as it is" in open(os.path.join(inputs, "inputs.txt")).read():
        failures.append("the second good call did not replace OUT (exit %d)" % again.returncode)
leftovers = glob.glob(os.path.join(out, ".inputs*"))
if leftovers:
    failures.append("scratch left beside OUT: %s" % leftovers)

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("ok: rigid copy, table, figure and inputs.txt written; a refused call leaves OUT alone; a new call replaces it")
