#!/usr/bin/python3
"""Load a dem-run particle dump (PREFIX.dump.h5, H5MD 1.1) into MDAnalysis.

    import sys; sys.path.insert(0, "/path/to/granular-rheology/workflow")
    from granular_h5md import load_dump
    u = load_dump("run.dump.h5")          # an MDAnalysis Universe, one frame per dump frame
    for ts in u.trajectory:
        ts.time, ts.positions, ts.velocities, ts.dimensions

or from the shell, a summary of what MDAnalysis sees:

    /usr/bin/python3 workflow/granular_h5md.py run.dump.h5

Needs Debian's python3-mdanalysis (2.4) and python3-h5py: run with /usr/bin/python3.
Units stay the file's reduced units (length d, time t0, velocity d t0-1): MDAnalysis
cannot convert them to Angstrom and ps, so nothing is converted.

* 3D dumps are read by MDAnalysis' own H5MD reader, subclassed only to know our unit
  strings (``GranularH5MDReader``; the stock reader raises "length unit 'd' is not
  recognized"), with ``convert_units=False``. Frames are read from the file on demand.
* 2D dumps (box/dimension = 2, positions (x, z)) are refused by MDAnalysis 2.4 ("only
  supports 3-dimensional simulation boxes"). ``load_dump`` reads them with h5py, pads
  (x, z) to (x, 0, z) (velocities alike) and loads the arrays into memory
  (``GranularMemoryReader``, a MemoryReader that also carries each frame's time, so
  ``ts.time`` is the stored time, not frame * dt). ``ts.dimensions`` is
  [Lx, 0, Lz, 90, 90, 90]; the whole dump is held in memory.

In both, the atoms carry ``types`` (the species meaning: "free", "bottom_wall",
"top_wall"; so ``u.select_atoms("type free")`` selects the free particles) and ``radii``.
Box z: Lz for Lees-Edwards runs, otherwise the top of the highest particle of the frame
(see docs/file-formats.md). The layout is tests/clients/LAYOUT.md.
"""
import sys
import warnings

import h5py
import numpy as np

with warnings.catch_warnings():
    # MDAnalysis 2.4 imports the deprecated xdrlib after installing a warnings filter of its
    # own (so an "ignore" here would not hold): import it first, silently.
    warnings.simplefilter("ignore", DeprecationWarning)
    try:
        import xdrlib  # noqa: F401
    except ImportError:
        pass
    import MDAnalysis as mda
    from MDAnalysis.coordinates.H5MD import H5MDReader
    from MDAnalysis.coordinates.memory import MemoryReader

__all__ = ["GranularH5MDReader", "GranularMemoryReader", "load_dump", "UNITS"]

# The file's unit strings, as the readers report them (u.trajectory.units).
UNITS = {"time": "t0", "length": "d", "velocity": "d t0-1", "force": None}


class GranularH5MDReader(H5MDReader):
    """MDAnalysis' H5MD reader, told the granular-rheology unit strings (use convert_units=False)."""

    format = "GRANULAR_H5MD"  # a new name: the stock "H5MD" registration stays as it is
    _unit_translation = {k: dict(v) for k, v in H5MDReader._unit_translation.items()}
    _unit_translation["time"]["t0"] = "t0"
    _unit_translation["length"]["d"] = "d"
    _unit_translation["velocity"]["d t0-1"] = "d t0-1"


class GranularMemoryReader(MemoryReader):
    """A MemoryReader whose frames carry given times (``times=``, one per frame, in t0)."""

    format = "GRANULAR_MEMORY"  # keep the stock "MEMORY" registration

    def __init__(self, coordinate_array, order="fac", times=None, **kwargs):
        n_frames = np.asarray(coordinate_array).shape[order.find("f")]
        self._times = None if times is None else np.asarray(times, dtype=np.float64)
        if self._times is not None and self._times.shape != (n_frames,):
            raise ValueError("times has shape %s, expected (%d,)" % (self._times.shape, n_frames))
        super().__init__(coordinate_array, order=order, **kwargs)
        self._kwargs = dict(self._kwargs, times=self._times)  # copy() passes them on
        self.units = dict(UNITS)

    def _read_next_timestep(self, ts=None):
        ts = super()._read_next_timestep(ts)
        if self._times is not None:
            ts.time = self._times[ts.frame]
        return ts


def _pad_xz(a):
    """(..., 2) arrays of (x, z) -> (..., 3) of (x, 0, z)."""
    return np.stack([a[..., 0], np.zeros(a.shape[:-1]), a[..., 1]], axis=-1)


def _add_particle_attributes(u, species, meanings_by_value, radius):
    u.add_TopologyAttr("types", np.array([meanings_by_value.get(int(s), str(int(s))) for s in species],
                                         dtype=object))
    u.add_TopologyAttr("radii", np.asarray(radius, dtype=np.float64))


def load_dump(path):
    """An MDAnalysis Universe over every frame of the dump at `path` (3D, or a 2D dump padded)."""
    with h5py.File(path, "r") as f:
        g = f["particles/all"]
        dimension = int(g["box"].attrs["dimension"])
        n = g["position/value"].shape[1]
        species = g["species"][()]
        values = [int(v) for v in g["species"].attrs["values"]]
        meanings = [m.decode() if isinstance(m, bytes) else str(m) for m in g["species"].attrs["meanings"]]
        radius = g["radius"][()]
        if dimension == 2:
            pos = g["position/value"][()]
            vel = g["velocity/value"][()]
            times = g["position/time"][()]
            box = np.diagonal(g["box/edges/value"][()], axis1=1, axis2=2)  # (T, 2): Lx, Lz
    if dimension not in (2, 3):
        raise ValueError("%s: box dimension %d (2 or 3 expected)" % (path, dimension))
    u = mda.Universe.empty(n, trajectory=True)
    if dimension == 3:
        u.load_new(path, format=GranularH5MDReader, convert_units=False)
    else:
        dims = np.zeros((len(times), 6))
        dims[:, 0], dims[:, 2], dims[:, 3:] = box[:, 0], box[:, 1], 90.0
        u.load_new(_pad_xz(pos), format=GranularMemoryReader, order="fac", velocities=_pad_xz(vel),
                   dimensions=dims, times=times, dt=float(times[1] - times[0]) if len(times) > 1 else 1.0)
    _add_particle_attributes(u, species, dict(zip(values, meanings)), radius)
    return u


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    u = load_dump(argv[1])
    traj = u.trajectory
    print("%s: %s, %d atoms, %d frames, units %s" % (argv[1], type(traj).__name__, traj.n_atoms,
                                                       traj.n_frames, traj.units))
    kinds = {t: int(np.count_nonzero(u.atoms.types == t)) for t in np.unique(u.atoms.types)}
    print("  types: %s" % kinds)
    for k in sorted({0, traj.n_frames - 1}):
        ts = traj[k]
        print("  frame %d: time %r t0, dimensions %s, first position %s, first velocity %s"
              % (k, ts.time, ts.dimensions, ts.positions[0], ts.velocities[0]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
