"""Check that ParaView 5.11 opens a particle dump's XDMF sidecar with all three XDMF readers.

    run_pvpython.sh check_paraview.py DUMP.h5.xdmf DUMP.h5      (pvpython under Xvfb)

For each of XDMFReader (XDMF 2), Xdmf3ReaderS and Xdmf3ReaderT it checks: the number of
timesteps equals the number of frames in DUMP.h5; TimestepValues equals the stored
particles/all/position/time (the physical time, not the frame index); at the first and the
last time the number of points equals the number of particles and the points equal h5py's
positions (2D: (x, z) shown as (X, Y, 0)).  Exit code 0 when all hold, 1 otherwise.
h5py and numpy come from Debian's python3, which pvpython shares.
"""
import sys

import h5py
import numpy as np
from paraview import servermanager as sm
from paraview import simple
from vtk.numpy_interface import dataset_adapter as dsa

READERS = ("XDMFReader", "Xdmf3ReaderS", "Xdmf3ReaderT")


def open_reader(name, xdmf):
    factory = getattr(simple, name)
    if name == "XDMFReader":
        return factory(FileNames=[xdmf])
    return factory(FileName=xdmf)


def first_block(data):
    """The Uniform grid of the current time (readers may wrap it in a multiblock)."""
    if data is not None and data.IsA("vtkCompositeDataSet"):
        it = data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            block = it.GetCurrentDataObject()
            if block is not None and block.GetNumberOfPoints() > 0:
                return block
            it.GoToNextItem()
        return None
    return data


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    xdmf, h5 = argv[1], argv[2]
    with h5py.File(h5, "r") as f:
        times = f["particles/all/position/time"][()]
        positions = f["particles/all/position/value"][()]
    n_frames, n_particles, dim = positions.shape
    problems = []
    for name in READERS:
        try:
            reader = open_reader(name, xdmf)
            reader.UpdatePipelineInformation()
            steps = list(reader.TimestepValues)
        except Exception as e:  # noqa: BLE001 - report whatever ParaView raised
            problems.append("%s: could not open %s: %s" % (name, xdmf, e))
            continue
        if len(steps) != n_frames:
            problems.append("%s: %d timesteps, %d frames stored" % (name, len(steps), n_frames))
        elif not np.array_equal(np.asarray(steps, dtype=np.float64), times):
            problems.append("%s: TimestepValues %s, stored times %s" % (name, steps, list(times)))
        for label, k in (("first", 0), ("last", n_frames - 1)):
            if k >= len(steps):
                continue
            reader.UpdatePipeline(time=steps[k])
            block = first_block(sm.Fetch(reader))
            n = 0 if block is None else block.GetNumberOfPoints()
            if n != n_particles:
                problems.append("%s: %d points at the %s time %r, %d particles"
                                % (name, n, label, steps[k], n_particles))
                continue
            points = np.asarray(dsa.WrapDataObject(block).Points, dtype=np.float64)
            want = positions[k] if dim == 3 else np.column_stack(
                [positions[k], np.zeros(n_particles)])
            if not np.allclose(points, want, rtol=1e-6, atol=1e-9):
                problems.append("%s: points at the %s time differ from h5py (max |diff| %g)"
                                % (name, label, np.abs(points - want).max()))
        simple.Delete(reader)
        del reader
    if problems:
        print("check_paraview: %s: %d problem(s)" % (xdmf, len(problems)))
        for p in problems:
            print("  " + p)
        return 1
    print("check_paraview: %s: OK (%s; %d timesteps at t = %s; %d points, %dD)"
          % (xdmf, ", ".join(READERS), n_frames, list(times), n_particles, dim))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
