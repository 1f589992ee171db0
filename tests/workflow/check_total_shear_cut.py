#!/usr/bin/python3
"""workflow/total_shear_cut.py: on a made-up fields file whose total shear
|gamma_dot| T runs from 0.5 to 50 over its planes, --min-shear 5 zeroes the
temperatures of exactly the kept planes below 5 (a plane cut by cg already
stays as it was, and so do its cut flags and mu), and a file without the
averaging_time attribute is refused with exit 2 before any copy is written.

Usage: check_total_shear_cut.py TOTAL_SHEAR_CUT.py OUT_DIR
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
T = 100.0
shear = np.geomspace(0.5, 50, 40)
cut = np.where(shear < 1, 1, 0).astype(np.uint8)   # cg's own cut below 1
cut[30] = 4                                          # a plane near a wall


def write(path, with_time=True):
    with h5py.File(path, "w") as f:
        p = f.create_group("fields/planar")
        if with_time:
            p.attrs["averaging_time"] = T
        p["gamma_dot"] = -shear / T                    # (the sign must not matter)
        p["cut"] = cut
        p["mu"] = np.full(len(shear), 0.3)
        for name in ("Theta", "Theta_centre", "Theta_collective"):
            p[name] = np.full(len(shear), 1e-3)
            p[name + "_error"] = np.full(len(shear), 1e-4)


good, bad = os.path.join(out, "good.fields.h5"), os.path.join(out, "bad.fields.h5")
write(good)
write(bad, with_time=False)
failures = []
r = subprocess.run(["/usr/bin/python3", script, "--min-shear", "5", "-o", os.path.join(out, "cut"), good],
                   capture_output=True, text=True)
copy = os.path.join(out, "cut", "good.fields.h5")
if r.returncode != 0 or not os.path.exists(copy):
    failures.append("good file: exit %d: %s" % (r.returncode, r.stderr))
else:
    with h5py.File(copy, "r") as f:
        p = f["fields/planar"]
        want_zero = (cut == 0) & (shear < 5)
        for name in ("Theta", "Theta_centre_error", "Theta_collective"):
            if not np.array_equal(p[name][:] == 0, want_zero):
                failures.append("%s: zeroed planes are not the kept ones below 5" % name)
        if not np.array_equal(p["cut"][:], cut) or not np.allclose(p["mu"][:], 0.3):
            failures.append("cut flags or mu changed")
        if "total_shear_cut" not in f.attrs:
            failures.append("no provenance attribute")
    if "| %d | %d" % (int((cut == 0).sum()), int(((cut == 0) & (shear < 5)).sum())) not in r.stdout:
        failures.append("the table does not count the planes: %r" % r.stdout)
bad_out = os.path.join(out, "refused")
r = subprocess.run(["/usr/bin/python3", script, "--min-shear", "5", "-o", bad_out, good, bad],
                   capture_output=True, text=True)
if r.returncode != 2 or "averaging_time" not in r.stderr or os.path.exists(bad_out):
    failures.append("no averaging_time: exit %d, %r, out made: %s" % (r.returncode, r.stderr, os.path.exists(bad_out)))

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("ok: the kept planes below the total shear are left out, the rest unchanged; a file without its time refused")
