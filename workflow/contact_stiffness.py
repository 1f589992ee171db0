#!/usr/bin/python3
"""How stiff each run's contacts are against the largest pressure they carry.

The reduced preset picks kappa from the wall pressure (cases/README.md), but a
shear-with-gravity row also carries the layer's weight on its base, where the
flow creeps and p is decided. What matters for the rigid limit is kappa / P
where the grains are most loaded, so this table reads each fields file's
largest pressure away from the walls and prints kappa / P_max beside the I
found there:

    contact_stiffness.py FIELDS_H5... [--threshold 1e4]

One row per file: the run (case stem and seed), kappa (from the effective
case), P_wall, P_max over the planes not cut as near-wall or dilute, kappa /
P_max, the I of the slowest kept plane, and "soft" where kappa / P_max is
below the threshold (1e4, the reduced rule's kappa >= 1e4 P_max since
2026-12-25: cases/README.md; REPRODUCTION.md, "S3-18's place is the soft
contacts"). Needs only Debian's python3-h5py and python3-numpy.
"""

import argparse
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fields_file as ff  # noqa: E402


def effective_value(case, key):
    """One key of the effective case text (``section.key = value``) as a float."""
    for line in case["effective"].splitlines():
        name, _, value = line.partition("=")
        if name.strip() == key:
            return float(value)
    raise ff.FieldsFileError("%s: the effective case has no %s" % (case["source"], key))


def stiffness_row(path):
    with h5py.File(path, "r") as f:
        case = ff.read_case(f)
        g = ff.planar_group(f)
        P = g["P"][()]
        I = g["I"][()]
        phi = g["phi"][()]
        cut = g["cut"][()].astype(int)
    kappa = effective_value(case, "contact.kappa")
    away = ((cut & (ff.CUT_NEAR_WALL | ff.CUT_DILUTE | ff.CUT_NO_PRESSURE)) == 0) & np.isfinite(P) & (phi > 0)
    if not away.any():
        raise ff.FieldsFileError("%s: no plane away from the walls" % path)
    p_max = float(np.max(P[away]))
    kept = (cut == 0) & np.isfinite(I) & (I > 0)
    i_min = float(np.min(I[kept])) if kept.any() else float("nan")
    stem = os.path.basename(case["source"]).rsplit(".", 1)[0]
    return {"run": "%s.seed%d" % (stem, case["seed"]), "kappa": kappa,
            "P_wall": float(case.get("P_wall", float("nan"))), "P_max": p_max,
            "kappa_over_P_max": kappa / p_max, "I_min": i_min}


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("fields", nargs="+", help="fields files (dem-run run files or cg outputs)")
    ap.add_argument("--threshold", type=float, default=1e4,
                    help="kappa / P_max below which a run is marked soft (default 1e4, the reduced rule's)")
    a = ap.parse_args(argv)
    rows = []
    for path in a.fields:
        try:
            rows.append(stiffness_row(path))
        except (OSError, KeyError, ff.FieldsFileError) as e:
            print("contact_stiffness.py: %s: %s" % (path, e), file=sys.stderr)
            return 2
    print("| run | kappa | P_wall | P_max | kappa / P_max | slowest kept I | |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %.3g | %.3g | %.2f | %.0f | %.2g | %s |" % (
            r["run"], r["kappa"], r["P_wall"], r["P_max"], r["kappa_over_P_max"], r["I_min"],
            "soft" if r["kappa_over_P_max"] < a.threshold else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
