#!/usr/bin/python3
"""Turn a dem-run Lees-Edwards checkpoint (PREFIX.ckpt.h5) into a LAMMPS data file.

    /usr/bin/python3 bench/lammps_data_from_checkpoint.py IN.ckpt.h5 OUT.data [--tilt-lead-time T]

Output: `atom_style sphere` data (Atoms: id type diameter density x y z;
Velocities: id vx vy vz wx wy wz) in a triclinic box whose tilt is the current
Lees-Edwards shift wrapped into [-Lx/2, Lx/2). Read with
`units lj`, `dimension 2|3`, `atom_style sphere`, `read_data OUT.data`
(bench/vs_lammps.in).

The checkpoint layout is dem/checkpoint.cpp: particles/{x,y,z,vx,...,wz,radius,
final_radius,mass,inv_inertia,id,kind}, one dataset per real scalar
(scalars/Lx, Ly, Lz, shear_rate, le_shift, ...; checkpoint format 2) and
scalars/integers = [dimension, periodic_z, ...].

Frames
- 3D: identical axes. dem-run shears v_x along z (the image above, z + Lz, is
  shifted by +le_shift in x), so the tilt is LAMMPS's xz.
- 2D: dem-run's disks live in the x-z plane (y = 0); LAMMPS's in x-y. The map is
  the proper rotation (x, y, z) -> (x, z, -y) about x: positions (x, z, 0),
  velocities (vx, vz, 0), angular velocity (wx, wz, -wy) = (0, 0, -wy) for disks.
  The tilt is xy.

Masses: LAMMPS 29Sep2021 read_data computes rmass = density * (4/3) pi r^3
for atom_style sphere in 2D as well (atom_vec_sphere.cpp, data_atom_post). The
density written is therefore mass / ((4/3) pi r^3) with dem-run's own mass
(rho_s pi r^2 in 2D, rho_s (4/3) pi r^3 in 3D), so that LAMMPS ends up with
exactly dem-run's mass; `--density-rule area` is for a LAMMPS that uses the
disk area in 2D. bench/vs_lammps.in prints mass(all) and bench/vs_lammps.py
checks it. The moment of inertia needs `fix nve/sphere disc` in 2D (0.5 m r^2
as dem-run's disks; 3D 0.4 m r^2 in both codes).

Time alignment (--tilt-lead-time): dem-run advances the shift in the drift,
before the force evaluation of the same step. LAMMPS 29Sep2021's fix deform
updates the box in end_of_step, so the force of step n+1 sees the tilt of
step n. Writing the tilt one step ahead (T = dt times shear_rate Lz added)
makes every LAMMPS force evaluation use the same shift as dem-run's.
"""
import argparse
import math
import sys

import h5py
import numpy as np


def wrap_half(value, length):
    """value into [-length/2, length/2)."""
    return value - length * math.floor(value / length + 0.5)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("checkpoint")
    ap.add_argument("data")
    ap.add_argument("--tilt-lead-time", type=float, default=0.0,
                    help="add shear_rate*Lz*T to the shift (see the module docstring); 0 by default")
    ap.add_argument("--density-rule", choices=["sphere", "area"], default="sphere",
                    help="how the target LAMMPS turns density into mass in 2D (29Sep2021: sphere)")
    a = ap.parse_args(argv)

    with h5py.File(a.checkpoint, "r") as f:
        p = {k: np.asarray(f["particles/" + k][:]) for k in
             ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "radius", "final_radius", "mass",
              "inv_inertia", "id", "kind")}
        Lx, Ly, Lz, rate, shift = (float(np.asarray(f["scalars/" + c][()]).ravel()[0])
                                   for c in ("Lx", "Ly", "Lz", "shear_rate", "le_shift"))
        ints = np.asarray(f["scalars/integers"][:])
    dim, periodic_z = int(ints[0]), int(ints[1])
    if not periodic_z:
        sys.exit("lammps_data_from_checkpoint: not a Lees-Edwards checkpoint (periodic_z = 0)")
    if np.any(p["kind"] != 0):
        sys.exit("lammps_data_from_checkpoint: wall particles present; only free particles are supported")
    if not np.array_equal(p["radius"], p["final_radius"]):
        sys.exit("lammps_data_from_checkpoint: particles still growing (checkpoint taken during compaction)")
    r, m = p["radius"], p["mass"]
    n = len(r)
    k_inertia = 0.4 if dim == 3 else 0.5
    inertia = 1.0 / p["inv_inertia"]
    if np.max(np.abs(inertia / (k_inertia * m * r * r) - 1.0)) > 1e-12:
        sys.exit("lammps_data_from_checkpoint: moment of inertia is not %g m r^2" % k_inertia)

    tilt = wrap_half(shift + rate * Lz * a.tilt_lead_time, Lx)
    x, vx = p["x"].copy(), p["vx"].copy()
    # h: dem-run's z, the gradient axis (LAMMPS z in 3D, y in 2D).
    h, vh = p["z"].copy(), p["vz"].copy()
    Lh = Lz
    # Through z (dem-run) with the Lees-Edwards jump: h in [0, Lh), x shifted
    # by the (unwrapped) shift, v_x by the image velocity.
    k = np.floor(h / Lh)
    h -= k * Lh
    x -= k * shift
    vx -= k * rate * Lz
    # x into the tilted cell at that height: lamda_x = (x - tilt*h/Lh)/Lx in [0, 1).
    x -= Lx * np.floor((x - tilt * h / Lh) / Lx)

    if a.density_rule == "sphere" or dim == 3:
        density = m / (4.0 / 3.0 * math.pi * r ** 3)
    else:
        density = m / (math.pi * r ** 2)

    out = []
    out.append("LAMMPS data file from dem-run checkpoint %s (dimension %d, N = %d, Lees-Edwards shift %.17g, "
               "shear rate %.17g)" % (a.checkpoint, dim, n, shift, rate))
    out.append("")
    out.append("%d atoms" % n)
    out.append("1 atom types")
    out.append("")
    if dim == 3:
        out.append("0 %.17g xlo xhi" % Lx)
        out.append("0 %.17g ylo yhi" % Ly)
        out.append("0 %.17g zlo zhi" % Lz)
        out.append("0 %.17g 0 xy xz yz" % tilt)
    else:
        out.append("0 %.17g xlo xhi" % Lx)
        out.append("0 %.17g ylo yhi" % Lz)
        out.append("-0.5 0.5 zlo zhi")
        out.append("%.17g 0 0 xy xz yz" % tilt)
    out.append("")
    out.append("Atoms # sphere")
    out.append("")
    order = np.argsort(p["id"], kind="stable")
    for i in order:
        tag = int(p["id"][i]) + 1
        if dim == 3:
            pos = (x[i], float(p["y"][i]) - Ly * math.floor(float(p["y"][i]) / Ly), h[i])
        else:
            pos = (x[i], h[i], 0.0)
        out.append("%d 1 %.17g %.17g %.17g %.17g %.17g" % (tag, 2.0 * r[i], density[i], pos[0], pos[1], pos[2]))
    out.append("")
    out.append("Velocities")
    out.append("")
    for i in order:
        tag = int(p["id"][i]) + 1
        if dim == 3:
            v = (vx[i], p["vy"][i], vh[i], p["wx"][i], p["wy"][i], p["wz"][i])
        else:
            v = (vx[i], vh[i], 0.0, p["wx"][i], p["wz"][i], -p["wy"][i])
        out.append("%d %.17g %.17g %.17g %.17g %.17g %.17g" % ((tag,) + tuple(float(c) for c in v)))
    out.append("")
    with open(a.data, "w") as f:
        f.write("\n".join(out))
    print("wrote %s: %dD, N = %d, box %.6g x %.6g, tilt %.6g, total mass %.17g"
          % (a.data, dim, n, Lx, Ly if dim == 3 else Lz, tilt, float(np.sum(m))))


if __name__ == "__main__":
    main()
