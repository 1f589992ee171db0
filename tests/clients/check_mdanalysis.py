#!/usr/bin/python3
"""Check that MDAnalysis (2.4) reads a granular-rheology particle dump as h5py reads it.

    /usr/bin/python3 check_mdanalysis.py DUMP.h5

It exercises what users run: workflow/granular_h5md.py's `load_dump(path)` (LAYOUT.md,
"Units, and how MDAnalysis users load a dump"; docs/file-formats.md), i.e. for a 3D dump

    u = mda.Universe.empty(n_particles, trajectory=True)
    u.load_new("run.dump.h5", format=GranularH5MDReader, convert_units=False)

with GranularH5MDReader the stock H5MDReader told our unit strings, and for a 2D dump the
h5py arrays padded (x, z) -> (x, 0, z) into a MemoryReader that carries the stored times.

Checks: n_frames equals the h5py frame count; every frame's positions and velocities
equal h5py's (MDAnalysis stores float32: rtol 1e-6); ts.dimensions equals the box
(edge lengths from box/edges/value, angles 90; 2D: [Lx, 0, Lz]); ts.time equals
position/time (float32 too); reader.units are the file's unit strings; the atoms' types
and radii are the species meanings and radii.  It also checks that stock MDAnalysis refuses
our unit strings with the RuntimeError LAYOUT.md documents, and (2D) that MDAnalysis' H5MD
reader refuses a 2D box with the documented ValueError (so we notice if either changes and
the workarounds become unnecessary).

Exit code 0 when all hold, 1 with a message per failure.
"""
import sys
import warnings

warnings.filterwarnings("ignore")  # MDAnalysis' DeprecationWarnings (xdrlib, ...) on import

import os  # noqa: E402

import h5py  # noqa: E402
import numpy as np  # noqa: E402

# The reader users load dumps with (workflow/granular_h5md.py), from this source tree.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow"))
from granular_h5md import GranularH5MDReader, load_dump  # noqa: E402

import MDAnalysis as mda  # noqa: E402


RTOL = 1e-6  # MDAnalysis keeps positions, velocities, time and box as float32


class Failures:
    def __init__(self):
        self.items = []

    def __call__(self, ok, message):
        if not ok:
            self.items.append(message)
        return ok


REQUIRED = ("particles/all/box", "particles/all/position/value", "particles/all/position/time",
            "particles/all/velocity/value", "particles/all/box/edges/value")


def read_h5(path):
    with h5py.File(path, "r") as f:
        missing = [p for p in REQUIRED if not isinstance(f.get(p), (h5py.Dataset, h5py.Group))]
        if missing:
            raise LookupError("not in the LAYOUT.md layout, missing: " + ", ".join(missing))
        if f["particles/all/box/edges/value"].ndim != 3:
            raise LookupError("box/edges/value must be [frames][D][D] (LAYOUT.md)")
        g = f["particles/all"]
        return dict(
            dimension=int(g["box"].attrs["dimension"]),
            pos=g["position/value"][()],
            vel=g["velocity/value"][()],
            time=g["position/time"][()],
            species=g["species"][()],
            meanings=dict(zip([int(v) for v in g["species"].attrs["values"]],
                              [str(m) for m in g["species"].attrs["meanings"]])),
            radius=g["radius"][()],
            edges=g["box/edges/value"][()],
            units={"length": g["position/value"].attrs.get("unit"),
                   "velocity": g["velocity/value"].attrs.get("unit"),
                   "time": g["position/time"].attrs.get("unit")})


def close(a, b):
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.allclose(a, b, rtol=RTOL, atol=1e-6 * max(1.0, np.abs(b).max(initial=0)))


def check_frames(u, h, fail, label):
    T, n = h["pos"].shape[:2]
    traj = u.trajectory
    fail(traj.n_frames == T, "%s: n_frames %d, h5py has %d frames" % (label, traj.n_frames, T))
    fail(traj.n_atoms == n, "%s: n_atoms %d, h5py has %d particles" % (label, traj.n_atoms, n))
    seen = 0
    for ts in traj:
        k = ts.frame
        seen += 1
        pos, vel = h["pos"][k], h["vel"][k]
        if pos.shape[1] == 2:  # 2D recipe: (x, z) -> (x, 0, z)
            pos = np.stack([pos[:, 0], np.zeros(n), pos[:, 1]], axis=1)
            vel = np.stack([vel[:, 0], np.zeros(n), vel[:, 1]], axis=1)
        fail(close(ts.positions, pos), "%s frame %d: positions differ from h5py (max |diff| %g)"
             % (label, k, np.abs(ts.positions - pos).max()))
        fail(ts.has_velocities and close(ts.velocities, vel),
             "%s frame %d: velocities missing or different from h5py" % (label, k))
        edges = np.diag(h["edges"][k])
        if edges.size == 2:
            edges = np.array([edges[0], 0.0, edges[1]])
        dims = ts.dimensions
        fail(dims is not None, "%s frame %d: ts.dimensions is None" % (label, k))
        if dims is not None:
            if edges[1] == 0.0:  # 2D recipe: no y extent
                fail(close(dims[[0, 2]], edges[[0, 2]]) and close(dims[3:], [90, 90, 90]),
                     "%s frame %d: dimensions %s, box %s" % (label, k, dims, edges))
            else:
                fail(close(dims, list(edges) + [90, 90, 90]),
                     "%s frame %d: dimensions %s, box %s" % (label, k, dims, edges))
        fail(np.isclose(ts.time, h["time"][k], rtol=RTOL, atol=1e-7),
             "%s frame %d: ts.time %r, stored time %r" % (label, k, ts.time, h["time"][k]))
    fail(seen == T, "%s: iterated %d frames, expected %d" % (label, seen, T))


def check_3d(path, h, fail):
    n = h["pos"].shape[1]
    # 1. stock MDAnalysis refuses our unit strings, as LAYOUT.md says.
    try:
        mda.Universe.empty(n, trajectory=True).load_new(path, format="H5MD", convert_units=False)
        fail(False, "stock H5MDReader accepted unit %r: LAYOUT.md's recipe may be unneeded now"
             % h["units"]["length"])
    except RuntimeError as e:
        fail("not recognized by H5MDReader" in str(e),
             "stock H5MDReader failed otherwise than documented: %s" % e)
    # 2. what users run.
    check_load_dump(path, h, fail)


def check_load_dump(path, h, fail):
    try:
        u = load_dump(path)
    except Exception as e:  # noqa: BLE001 - report whatever MDAnalysis raised
        fail(False, "load_dump could not load %s: %s: %s" % (path, type(e).__name__, e))
        return
    want = {k: v for k, v in h["units"].items()}
    got = {k: u.trajectory.units.get(k) for k in want}
    fail(got == want, "reader units %s, file units %s" % (got, want))
    types = np.array([h["meanings"][int(s)] for s in h["species"]])
    fail(np.array_equal(np.asarray(u.atoms.types, dtype=str), types), "atom types differ from the species")
    fail(close(u.atoms.radii, h["radius"]), "atom radii differ from the radii")
    check_frames(u, h, fail, "load_dump")


def check_2d(path, h, fail):
    n = h["pos"].shape[1]
    try:
        mda.Universe.empty(n, trajectory=True).load_new(path, format=GranularH5MDReader,
                                                        convert_units=False)
        fail(False, "MDAnalysis now loads a 2D H5MD box: update LAYOUT.md's 2D section")
    except ValueError as e:
        fail("only supports 3-dimensional" in str(e),
             "2D load failed otherwise than documented: %s" % e)
    # the documented 2D route: (x, z) padded to (x, 0, z) in a MemoryReader with the times
    check_load_dump(path, h, fail)


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    path = argv[1]
    fail = Failures()
    try:
        h = read_h5(path)
    except (OSError, LookupError) as e:
        print("check_mdanalysis: %s: %s" % (path, e))
        return 1
    if h["dimension"] == 3:
        check_3d(path, h, fail)
    elif h["dimension"] == 2:
        check_2d(path, h, fail)
    else:
        fail(False, "box/dimension is %d" % h["dimension"])
    if fail.items:
        print("check_mdanalysis: %s: %d problem(s)" % (path, len(fail.items)))
        for m in fail.items:
            print("  " + m)
        return 1
    print("check_mdanalysis: %s: OK (MDAnalysis %s, %d frames, %d particles, %dD)"
          % (path, mda.__version__, h["pos"].shape[0], h["pos"].shape[1], h["dimension"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
