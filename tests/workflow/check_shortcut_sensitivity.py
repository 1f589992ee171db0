#!/usr/bin/python3
"""Test of workflow/shortcut_sensitivity.py on the golden fit files.

A made-up summary says the simple-shear rows' I is 2x too high and their
Theta 0.5x at matched planes, and their Theta 4x too high at matched I.
Undoing it must (1) write copies of exactly the simple-shear files whose
fields, errors included, are the originals divided by the ratios of the
chosen matching (--match planes: I and Theta; --match I: Theta alone),
every other field unchanged, and (2) give a fit that differs from the
uncorrected one, which it prints beside it. VALUE/TARGET divides by the
ratio of VALUE's ratio to TARGET's; two undos on one file multiply.
    check_shortcut_sensitivity.py SCRIPT BUILD OUT GOLDEN_FIT_DIR
"""
import glob
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

script, build, out, golden = sys.argv[1:5]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
summary = os.path.join(out, "made-up.summary.json")
with open(summary, "w") as fh:
    json.dump([{"value": 1.0, "seed": 1, "I_ratio_median": 2.0, "Theta_ratio_median": 0.5,
                "Theta_at_I_ratio_median": 4.0},
               {"value": 2.0, "seed": 1, "I_ratio_median": 1.0, "Theta_at_I_ratio_median": 2.0}], fh)
fields = sorted(glob.glob(os.path.join(golden, "*.fields.h5")))


def check(match, values, divisors):
    folder = os.path.join(out, match + "-" + "-and-".join(values).replace("/", "-to-"))
    undos = []
    for value in values:
        undos += ["--undo", "undone=simple_shear:%s:%s" % (summary, value)]
    cmd = [script, "--family", "2d-mup0.4", "-o", folder, "--build", build, "--match", match] + undos + fields + [
           "--", "--theta", "Theta", "--bootstrap", "2", "--bootstrap-fits", "0", "--seed", "7"]
    table = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    print(table)
    lines = [l for l in table.splitlines() if l.startswith("| as measured") or l.startswith("| undone")]
    assert len(lines) == 2, "expected one line as measured and one per scenario"
    assert lines[1].split("|")[2].strip() == "3", "three simple-shear files should be corrected: " + lines[1]
    assert lines[0].split("|")[3] != lines[1].split("|")[3], "undoing the bias left p's chi^2 fit unchanged"
    copies = sorted(glob.glob(os.path.join(folder, "undone", "*.fields.h5")))
    assert [os.path.basename(c) for c in copies] == [os.path.basename(f) for f in fields if "simple_shear" in f]
    for copy in copies:
        src = os.path.join(golden, os.path.basename(copy))
        with h5py.File(src, "r") as a, h5py.File(copy, "r") as b:
            pa, pb = a["fields/planar"], b["fields/planar"]
            for name in pa:
                want = pa[name][...] / divisors.get(name.replace("_error", ""), 1.0)
                assert np.array_equal(pb[name][...], want), "%s: %s not divided as asked (%s)" % (copy, name, match)
            assert "checksums" not in b.attrs, "a scratch copy must not promise checksums it does not carry"


check("planes", ["1"], {"I": 2.0, "Theta": 0.5})
check("I", ["1"], {"Theta": 4.0})
check("I", ["1/2"], {"Theta": 2.0})   # value 1's ratio to value 2's: 4 / 2
check("I", ["1", "2"], {"Theta": 8.0})   # two undos on the same files: 4 x 2
print("check_shortcut_sensitivity: ok")
