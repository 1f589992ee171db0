#!/usr/bin/python3
"""A stricter total-shear cut: copies of fields files in which the kept planes whose
total shear |gamma_dot| x (averaging time) is below MIN are left out of the fit.

    total_shear_cut.py --min-shear 5 -o OUT FIELDS...

The paper's cut (docs/coarse-graining.md, kCutLowShear) leaves out planes that
sheared less than once over the averaging time. The planes just above it, the
deepest kept planes of a shear-with-gravity row, sheared a few times only, and
if their Theta and mu had not reached their steady relation they would pull p.
This writes, for each FIELDS file, OUT/NAME with the three temperatures (and
their errors) set to 0 on the kept planes below MIN, which the fit leaves out
(the readers accept only cg's cut flags, so those stay as they were, as in
rigid_limit.py's copies), and prints one line per file: planes kept, planes
newly left out. Fit OUT/* to see what the stricter cut does to p
(REPRODUCTION.md, "The headline in the rigid limit").

The copies have no seal and no checksums (fields_file.write_scratch_copy); the
root attribute total_shear_cut says what was changed. A missing file, one
without planar fields or without the averaging_time attribute of cg's planar
group, or a MIN that is not positive: exit 2, before anything is written.
Needs /usr/bin/python3 with h5py and numpy.
"""
import argparse
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fields_file as ff  # noqa: E402

TEMPERATURES = ("Theta", "Theta_centre", "Theta_collective")


def refuse(message):
    sys.stderr.write("total_shear_cut: %s\n" % message)
    sys.exit(2)


def newly_cut(path, min_shear):
    """(kept, below, values): the kept planes, those of them below min_shear, and the copy's
    temperatures {name: array} with the latter set to 0."""
    with h5py.File(path, "r") as f:
        if not ff.has_planar(f):
            refuse("%s: no /%s" % (path, ff.PLANAR))
        g = f[ff.PLANAR]
        if "averaging_time" not in g.attrs:
            refuse("%s: /%s has no averaging_time attribute (not written by cg)" % (path, ff.PLANAR))
        shear = np.abs(g["gamma_dot"][:]) * float(g.attrs["averaging_time"])
        kept = (g["cut"][:] == 0) & (g["Theta"][:] > 0)
        below = kept & (shear < min_shear)
        values = {}
        for name in TEMPERATURES:
            for key in (name, name + "_error"):
                if key in g:
                    v = g[key][:].copy()
                    v[below] = 0.0
                    values[key] = v
    return int(kept.sum()), int(below.sum()), values


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--min-shear", type=float, required=True, help="the least total shear a kept plane must have")
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("fields", nargs="+")
    a = ap.parse_args()
    if not a.min_shear > 0:
        refuse("--min-shear %g: must be positive" % a.min_shear)
    missing = [p for p in a.fields if not os.path.isfile(p)]
    if missing:
        refuse("no such fields file: %s" % ", ".join(missing))
    cuts = [(p,) + newly_cut(p, a.min_shear) for p in a.fields]   # (every file checked before one is written)
    os.makedirs(a.out, exist_ok=True)
    print("run | planes kept | left out, total shear below %g" % a.min_shear)
    for path, kept, below, values in cuts:
        ff.write_scratch_copy(path, os.path.join(a.out, os.path.basename(path)), "total_shear_cut",
                              "kept planes with total shear below %g left out (temperatures 0; "
                              "workflow/total_shear_cut.py)" % a.min_shear, values)
        print("%s | %d | %d" % (os.path.basename(path), kept, below))


if __name__ == "__main__":
    main()
