#!/usr/bin/python3
"""fv-planar's prediction error on each planar DEM run, under several
rheologies side by side: the table of REPRODUCTION.md ("The planar
predictions under our own fit").

usage: workflow/planar_error_table.py [--build BUILD] --law LABEL=SPEC [--law ...] FIELDS [FIELDS ...]

SPEC is `builtin:NAME` (fv-planar --builtin NAME, e.g. the paper's
2d-mup0.4), a rheology.json written by `fit` (fv-planar --rheology FILE),
or `leave-one-out`: for each run, `fit` on all the other FIELDS (with
--fit-args, e.g. "--family 2d-mup0.4 --max-I-error 0.5"), so that no run is
predicted by a law fitted to it.
For every fields file (cg --in-situ --no-series) and law, fv-planar predicts
the velocity profile from the run's own P, sigma_xz and Theta and reports
the relative L2 error over the uncut planes under mu Theta^p = f(I) and, when
the law has one, under the local law mu_loc(I). The solves run in a scratch
directory; nothing else is written. Prints a markdown table.
"""
import argparse
import os
import subprocess
import sys
import tempfile

import h5py

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def law_arguments(spec, fields, others, fit_args, build, tmp):
    if spec == "leave-one-out":
        out = os.path.join(tmp, os.path.basename(fields) + ".held-out.json")
        argv = [os.path.join(build, "fit", "fit")] + [os.path.abspath(o) for o in others] + fit_args.split() + ["-o", out]
        r = subprocess.run(argv, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit("planar_error_table.py: %s failed (exit %d):\n%s" % (" ".join(argv), r.returncode, r.stderr))
        return ["--rheology", out]
    if spec.startswith("builtin:"):
        return ["--builtin", spec[len("builtin:"):]]
    if not os.path.exists(spec):
        sys.exit("planar_error_table.py: no rheology file %s" % spec)
    return ["--rheology", os.path.abspath(spec)]


def predict(fv_planar, fields, law, out):
    argv = [fv_planar, os.path.abspath(fields)] + law + ["-o", out]
    r = subprocess.run(argv, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("planar_error_table.py: %s failed (exit %d):\n%s" % (" ".join(argv), r.returncode, r.stderr))
    with h5py.File(out, "r") as f:
        a = f.attrs
        theta = float(a["theta_relative_l2_error"])
        local = float(a["local_relative_l2_error"]) if "local_relative_l2_error" in a else None
        uncut = int(a["uncut_planes"])
    return theta, local, uncut


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--law", action="append", required=True, help="LABEL=builtin:NAME or LABEL=rheology.json")
    ap.add_argument("--fit-args", default="", help="options of `fit` for a leave-one-out law")
    ap.add_argument("fields", nargs="+")
    a = ap.parse_args()
    laws = []
    for item in a.law:
        if "=" not in item:
            sys.exit("planar_error_table.py: --law takes LABEL=SPEC, not %s" % item)
        laws.append(tuple(item.split("=", 1)))
    fv_planar = os.path.join(a.build, "continuum", "fv-planar")
    head = ["run", "uncut planes"]
    for label, _ in laws:
        head += ["%s: mu Theta^p = f(I)" % label, "%s: mu_loc(I)" % label]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    with tempfile.TemporaryDirectory(prefix="planar_error_table.") as tmp:
        for fields in a.fields:
            cells, uncut = [], None
            others = [f for f in a.fields if f != fields]
            for label, spec in laws:
                law = law_arguments(spec, fields, others, a.fit_args, a.build, tmp)
                theta, local, uncut = predict(fv_planar, fields, law, os.path.join(tmp, "p.h5"))
                cells += ["%.3f" % theta, "-" if local is None else "%.3f" % local]
            name = os.path.basename(fields).replace(".fields.h5", "")
            print("| " + " | ".join([name, str(uncut)] + cells) + " |")


if __name__ == "__main__":
    main()
