#!/usr/bin/python3
"""contact_stiffness.py on made-up fields files.

A shear-with-gravity-like profile whose pressure rises linearly to 8 at the
base, with a near-wall plane at 50 (a wall's contact spike) that must not
count: P_max is 8, kappa / P_max = 1250 at kappa = 1e4, marked soft; the same
at kappa = 1e6 is 125000 and not soft. A file without /case is refused with
exit code 2.

    check_contact_stiffness.py CONTACT_STIFFNESS_PY OUT_DIR
"""

import os
import subprocess
import sys

import h5py
import numpy as np

CUT_NEAR_WALL = 4


def write_fields(path, kappa):
    n = 40
    z = np.linspace(0.0, 40.0, n)
    P = 4.0 + 4.0 * (40.0 - z) / (40.0 - z[1])  # 8 at the first plane off the wall
    cut = np.zeros(n, dtype=np.int32)
    P[0], cut[0] = 50.0, CUT_NEAR_WALL
    I = 1e-4 * np.exp((z - z[1]) / 8.0)  # the slowest kept plane at 1e-4
    with h5py.File(path, "w") as f:
        c = f.create_group("case")
        for k, v in (("source", "cases/reduced/X-01-2d-mup0.4-shear_gravity.ini"), ("dem_version", "test"),
                     ("seed", 3), ("dimension", 2), ("geometry", "shear_gravity"), ("mu_p", 0.4),
                     ("Lx", 80.0), ("P_wall", 4.0)):
            c.attrs[k] = v
        c["text"] = "made up"
        c["effective"] = "system.dimension = 2\ncontact.kappa = %g\ncontact.mu_p = 0.4\n" % kappa
        g = f.create_group("fields/planar")
        g["z"], g["P"], g["I"], g["cut"] = z, P, I, cut
        g["phi"] = np.full(n, 0.8)


def main(script, out):
    os.makedirs(out, exist_ok=True)
    soft, stiff, bad = (os.path.join(out, n) for n in ("soft.h5", "stiff.h5", "bad.h5"))
    write_fields(soft, 1e4)
    write_fields(stiff, 1e6)
    with h5py.File(bad, "w") as f:
        f["x"] = 1.0
    r = subprocess.run([sys.executable, script, soft, stiff], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = [l for l in r.stdout.splitlines() if l.startswith("| X-01")]
    assert len(rows) == 2, r.stdout
    cells = [[c.strip() for c in l.strip("|").split("|")] for l in rows]
    assert cells[0][0] == "X-01-2d-mup0.4-shear_gravity.seed3", cells[0]
    assert float(cells[0][3]) == 8.0 and float(cells[0][4]) == 1250 and cells[0][6] == "soft", cells[0]
    assert float(cells[1][4]) == 125000 and cells[1][6] == "", cells[1]
    assert float(cells[0][5]) == 1e-4, cells[0]
    r = subprocess.run([sys.executable, script, soft, bad], capture_output=True, text=True)
    assert r.returncode == 2 and "bad.h5" in r.stderr, (r.returncode, r.stderr)
    print("contact_stiffness: P_max 8 (the wall spike ignored), kappa/P_max 1250 soft, 125000 not; bad file refused")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
