#!/usr/bin/python3
"""workflow/rigid_limit.py: two made-up runs of one case at kappa = 1e4 and
1e5 whose Theta is Theta_rigid(I) + C(I) kappa^-1/2 give Theta_rigid back at
every plane of the stiff run (b = 1/2), the planes where the soft part is
nearly all of Theta are left out (stored as 0; cg's cut flags untouched),
and mu and I stay the stiff run's. A
pair whose cases differ in anything but kappa and delta_n is refused (exit 2), as is a pair with a missing file.

Usage: check_rigid_limit.py RIGID_LIMIT.py OUT_DIR
"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

script, out = sys.argv[1], os.path.abspath(sys.argv[2])
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from made_up_kappa_runs import C, I, rigid, write  # noqa: E402


soft, stiff = os.path.join(out, "soft.fields.h5"), os.path.join(out, "stiff.fields.h5")
write(soft, 1e4)
write(stiff, 1e5)
failures = []
run = subprocess.run(["/usr/bin/python3", script, "--family", "2d-mup0.4", "-o", os.path.join(out, "rl"), "--no-fit",
                      "--pair", soft + "=" + stiff], capture_output=True, text=True)
copy = os.path.join(out, "rl", "stiff.rigid.fields.h5")
if run.returncode != 0 or not os.path.exists(copy):
    failures.append("exit %d: %s" % (run.returncode, run.stderr))
else:
    with h5py.File(copy, "r") as f:
        p = f["fields/planar"]
        theta, err, cut = p["Theta"][:], p["Theta_error"][:], p["cut"][:]
        # Kept interior planes match to 2%: the soft run's bin medians,
        # interpolated in log I, follow a sum of two power laws only
        # approximately, and the extrapolation amplifies that where the soft
        # part is large.
        inner = (theta > 0) & (I > 2e-4) & (I < 2e-2)
        dev = np.abs(theta[inner] / rigid[inner] - 1)
        if inner.sum() < 20 or dev.max() > 0.02:
            failures.append("Theta_rigid off by up to %.3g on %d planes" % (dev.max(), inner.sum()))
        # Where the soft part dominates, the extrapolation's error exceeds half
        # of it: stored as 0 (left out by the fit), and the cut flags untouched.
        soft_share = (C / np.sqrt(1e5)) / (rigid + C / np.sqrt(1e5))
        # (The edge planes, outside the soft run's binned I range, are left out too.)
        interior = (I > 1.2e-4) & (I < 2e-2)
        dropped = (theta == 0) & interior
        if not dropped.any() or not (soft_share[dropped].min() > 0.5):
            failures.append("the planes left out are not where the soft part dominates")
        if np.any(theta[~dropped & interior] < 2 * err[~dropped & interior]):
            failures.append("an unresolved plane kept")
        if np.any(cut != 0):
            failures.append("cut flags changed")
        if not np.allclose(p["mu"][:], 0.25) or not np.array_equal(p["I"][:], I):
            failures.append("mu or I changed")
        if "rigid_limit" not in f.attrs:
            failures.append("no provenance attribute")

other = os.path.join(out, "other.fields.h5")
write(other, 1e5, lx="40")
bad = subprocess.run(["/usr/bin/python3", script, "--family", "2d-mup0.4", "-o", os.path.join(out, "bad"), "--no-fit",
                      "--pair", soft + "=" + other], capture_output=True, text=True)
if bad.returncode != 2 or "system.Lx" not in bad.stderr:
    failures.append("a pair with another Lx: exit %d, %r" % (bad.returncode, bad.stderr))
missing_out = os.path.join(out, "missing")
missing = subprocess.run(["/usr/bin/python3", script, "--family", "2d-mup0.4", "-o", missing_out, "--no-fit",
                          "--pair", soft + "=" + os.path.join(out, "nothing.fields.h5")], capture_output=True, text=True)
if missing.returncode != 2 or "nothing.fields.h5" not in missing.stderr or os.path.exists(missing_out):
    failures.append("a missing stiff file: exit %d, %r, out made: %s" % (
        missing.returncode, missing.stderr, os.path.exists(missing_out)))

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("ok: Theta_rigid recovered, soft-dominated planes left out, a mismatched pair and a missing file refused")
