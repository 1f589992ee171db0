#!/usr/bin/python3
"""Self-test of check_h5_conventions.py: a file with one of each problem must be caught,
and the same file with the problems fixed must pass.   /usr/bin/python3 selftest_h5_conventions.py DIR"""
import os
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
VL = h5py.string_dtype("utf-8")


def write(path, bad):
    with h5py.File(path, "w") as f:
        d = f.create_dataset("ok", data=np.arange(3.0))
        d.attrs.create("unit", "d t0-1", dtype=VL)
        d.attrs.create("description", "fine", dtype=VL)
        d = f.create_dataset("negzero", data=np.array([1.0, -0.0 if bad else 0.0]))
        d.attrs.create("unit", "P0", dtype=VL)
        d.attrs.create("description", "a -0.0", dtype=VL)
        d = f.create_dataset("nan", data=np.array([1.0, np.nan]))
        d.attrs.create("unit", "1", dtype=VL)
        d.attrs.create("description", "a NaN", dtype=VL)
        if not bad:
            d.attrs.create("nan_means", "no particle in the bin", dtype=VL)
        d = f.create_dataset("nounit", data=np.arange(2))
        if not bad:
            d.attrs.create("unit", "1", dtype=VL)
        d.attrs.create("description", "no unit", dtype=VL)
        d = f.create_dataset("badunit", data=np.arange(2.0))
        d.attrs.create("unit", "1/t0" if bad else "t0-1", dtype=VL)
        d.attrs.create("description", "legacy unit", dtype=VL)
        d = f.create_dataset("nodesc", data=np.arange(2.0))
        d.attrs.create("unit", "d", dtype=VL)
        if not bad:
            d.attrs.create("description", "now described", dtype=VL)
        if bad:
            f.attrs["fixed"] = np.bytes_("fixed-length")  # h5py writes numpy bytes fixed-length
            f.create_dataset("text", data=np.bytes_("fixed text"))
        else:
            f.attrs.create("fixed", "variable-length", dtype=VL)
            f.create_dataset("text", data="variable text", dtype=VL)
        f["text"].attrs.create("description", "a text dataset (no unit needed)", dtype=VL)


def run(path):
    p = subprocess.run([sys.executable, os.path.join(HERE, "check_h5_conventions.py"), path],
                       capture_output=True, text=True)
    return p.returncode, p.stdout


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(out, exist_ok=True)
    bad, good = os.path.join(out, "conventions_bad.h5"), os.path.join(out, "conventions_good.h5")
    write(bad, True)
    write(good, False)
    rc, text = run(bad)
    expected = ["/negzero: negative zero", "/nan: NaN without", "/nounit: no `unit`",
                "/badunit: unit '1/t0'", "/nodesc: no (non-empty", "attribute 'fixed': fixed-length",
                "/text: fixed-length"]
    missing = [e for e in expected if e not in text]
    ok = rc == 1 and not missing and "9 problem(s)" in text  # ASCII + fixed for both fixed strings
    rc2, text2 = run(good)
    ok = ok and rc2 == 0
    print(text + text2)
    if not ok:
        print("selftest FAILED: rc %d/%d, not reported: %s" % (rc, rc2, missing))
        return 1
    print("selftest OK: every seeded problem reported, the fixed file passes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
