#!/usr/bin/python3
"""Write a small reference particle dump exactly as tests/clients/LAYOUT.md specifies.

    /usr/bin/python3 make_reference_dump.py OUTDIR [--dimension 3|2|both] [--particles N]

writes OUTDIR/reference3d.dump.h5 + OUTDIR/reference3d.dump.h5.xdmf (and the 2d pair):
N particles (default 50), 4 frames at t = 0.0, 0.3, 0.6, 0.9 t0 (steps 0, 300, 600, 900),
a constant box stored in the time-dependent, matrix form that MDAnalysis needs.
It is the executable form of LAYOUT.md: dem-run's dump writer must produce the same tree
(same paths, shapes, dtypes, attributes and the same XDMF text up to the numbers).
Needs h5py and numpy (Debian's /usr/bin/python3 has both).
"""
import argparse
import os
import sys

import h5py
import numpy as np

# --- vocabulary (LAYOUT.md, "Units") -------------------------------------------------
UNIT_SYSTEM = ("granular-rheology reduced units: d = mean particle diameter, rho_s = solid "
               "density, P0 = confining stress, t0 = d sqrt(rho_s/P0); unit strings follow "
               "the H5MD units-module grammar over the symbols d, t0, rho_s, P0, rad, degree")
SPECIES_VALUES = [0, 1, 2]
SPECIES_MEANINGS = ["free", "bottom_wall", "top_wall"]
STRESS_COMPONENTS = {3: ["xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"],
                     2: ["xx", "xz", "zx", "zz"]}
AXES = {3: ["x", "y", "z"], 2: ["x", "z"]}

VLSTR = h5py.string_dtype(encoding="utf-8")  # variable-length UTF-8


def fixed_str(values):
    """H5MD mandates fixed-length strings for h5md/author, h5md/creator and box/boundary."""
    width = max(len(v.encode("utf-8")) for v in values) + 1
    return np.array([v.encode("utf-8") for v in values], dtype="S%d" % width)


def set_vl(obj, name, value):
    """A scalar (str) or 1-D (list) variable-length UTF-8 string attribute."""
    if isinstance(value, str):
        obj.attrs.create(name, value, dtype=VLSTR)
    else:
        obj.attrs.create(name, np.array(value, dtype=object), dtype=VLSTR)


def set_fixed(obj, name, value):
    tid = h5py.h5t.C_S1.copy()
    tid.set_size(len(value.encode("utf-8")) + 1)
    tid.set_strpad(h5py.h5t.STR_NULLTERM)
    tid.set_cset(h5py.h5t.CSET_UTF8)
    if obj.attrs.__contains__(name):
        del obj.attrs[name]
    space = h5py.h5s.create(h5py.h5s.SCALAR)
    aid = h5py.h5a.create(obj.id, name.encode(), tid, space)
    aid.write(np.array(value.encode("utf-8"), dtype="S%d" % tid.get_size()), mtype=tid)


def set_fixed_array(obj, name, values):
    arr = fixed_str(values)
    tid = h5py.h5t.C_S1.copy()
    tid.set_size(arr.dtype.itemsize)
    tid.set_strpad(h5py.h5t.STR_NULLTERM)
    tid.set_cset(h5py.h5t.CSET_UTF8)
    space = h5py.h5s.create_simple((len(values),))
    aid = h5py.h5a.create(obj.id, name.encode(), tid, space)
    aid.write(arr, mtype=tid)


def dataset(group, name, data, unit, description, maxshape=None, **extra):
    d = group.create_dataset(name, data=data, maxshape=maxshape,
                             chunks=True if maxshape is not None else None)
    set_vl(d, "unit", unit)
    set_vl(d, "description", description)
    for k, v in extra.items():
        if isinstance(v, (str, list)) and (isinstance(v, str) or isinstance(v[0], str)):
            set_vl(d, k, v)
        else:
            d.attrs[k] = v
    return d


def no_negative_zero(a):
    a = np.asarray(a, dtype=np.float64)
    return a + 0.0  # -0.0 + 0.0 == +0.0 in IEEE 754 round-to-nearest


def make_data(dim, n, times, seed):
    rng = np.random.default_rng(seed)
    T = len(times)
    L = {3: np.array([6.0, 6.0, 10.0]), 2: np.array([40.0, 10.0])}[dim]
    pos = rng.uniform(0.0, 1.0, size=(T, n, dim)) * L
    vel = rng.normal(0.0, 0.3, size=(T, n, dim))
    if dim == 3:
        omega = rng.normal(0.0, 1.0, size=(T, n, 3))
    else:
        omega = rng.normal(0.0, 1.0, size=(T, n))
    stress = rng.normal(0.0, 1.0, size=(T, n, dim * dim))
    species = np.zeros(n, dtype=np.int32)
    species[:5] = 1
    species[-5:] = 2
    radius = rng.uniform(0.4, 0.6, size=n)
    edges = np.broadcast_to(np.diag(L), (T, dim, dim)).copy()
    return dict(L=L, pos=no_negative_zero(pos), vel=no_negative_zero(vel),
                omega=no_negative_zero(omega), stress=no_negative_zero(stress),
                species=species, radius=radius, edges=no_negative_zero(edges))


def write_h5(path, dim, n, times, steps, seed):
    data = make_data(dim, n, times, seed)
    T = len(times)
    ax = AXES[dim]
    with h5py.File(path, "w", libver=("v108", "latest")) as f:
        # --- /h5md --------------------------------------------------------------
        h5md = f.create_group("h5md")
        h5md.attrs.create("version", np.array([1, 1], dtype=np.int32))
        author = h5md.create_group("author")
        set_fixed(author, "name", "granular-rheology dem-run")
        creator = h5md.create_group("creator")
        set_fixed(creator, "name", "make_reference_dump.py")
        set_fixed(creator, "version", "reference-1")
        units = h5md.create_group("modules/units")
        units.attrs.create("version", np.array([1, 0], dtype=np.int32))
        set_vl(units, "system", UNIT_SYSTEM)

        # --- /particles/all -----------------------------------------------------
        g = f.create_group("particles/all")
        set_vl(g, "description", "every particle of the run, free and wall, in id order")
        pos_g = g.create_group("position")
        step = dataset(pos_g, "step", np.asarray(steps, dtype=np.int64), "1",
                       "integration step of each frame", maxshape=(None,))
        time = dataset(pos_g, "time", no_negative_zero(times), "t0",
                       "physical time of each frame (time since the start of production)",
                       maxshape=(None,))
        dataset(pos_g, "value", data["pos"], "d",
                "particle centre, wrapped into the periodic box; components " + " ".join(ax),
                maxshape=(None, n, dim))

        def element(name, value, unit, description, **extra):
            e = g.create_group(name)
            e["step"] = step  # hard links: one step/time per file (H5MD: box must link them)
            e["time"] = time
            dataset(e, "value", value, unit, description,
                    maxshape=(None,) + value.shape[1:], **extra)
            return e

        element("velocity", data["vel"], "d t0-1",
                "translational velocity; components " + " ".join(ax))
        if dim == 3:
            element("angular_velocity", data["omega"], "t0-1",
                    "angular velocity; components x y z")
        else:
            element("angular_velocity", data["omega"], "t0-1",
                    "angular velocity about the y axis (the 2D runs lie in the x-z plane): "
                    "the y component of the 3D angular-velocity vector")
        comps = STRESS_COMPONENTS[dim]
        element("contact_stress", data["stress"], "P0",
                "per-particle contact stress sigma_i[a][b] = (1/V_i) sum_c f_c[a] l_c[b] "
                "(tension positive; V_i the particle volume, area in 2D), flattened row-major: "
                + " ".join(comps),
                components=comps)

        box = g.create_group("box")
        box.attrs.create("dimension", np.int32(dim))
        set_fixed_array(box, "boundary", ["periodic", "periodic", "none"] if dim == 3
                        else ["periodic", "none"])
        set_vl(box, "description", "cuboid box; edges stored as a diagonal matrix per frame")
        edges = box.create_group("edges")
        edges["step"] = step
        edges["time"] = time
        dataset(edges, "value", data["edges"], "d",
                "box edge vectors as the rows of a D x D (diagonal) matrix; for a component "
                "whose boundary is none the entry is the extent of the particles' container "
                "(top-wall height)", maxshape=(None, dim, dim))

        dataset(g, "species", data["species"], "1",
                "particle kind; meanings in the attributes values/meanings",
                values=np.array(SPECIES_VALUES, dtype=np.int32), meanings=SPECIES_MEANINGS)
        dataset(g, "radius", data["radius"], "d", "particle radius")
        dataset(g, "id", np.arange(n, dtype=np.int64), "1",
                "particle identifier; equal to the index (particles are stored in id order)")

        # --- /parameters: run constants that are not H5MD elements ---------------
        p = f.create_group("parameters")
        dataset(p, "lees_edwards_velocity", np.float64(0.0), "d t0-1",
                "x velocity of the periodic image above the box (Lees-Edwards); 0 without")
    return data


# --- XDMF sidecar -------------------------------------------------------------------------
XDMF_ELEMENTS = ("position", "velocity", "angular_velocity", "contact_stress")


def frame_view_path(element, frame):
    """Where LAYOUT.md puts the per-frame virtual view of particles/all/<element>/value."""
    return "/xdmf/%s/%06d" % (element, frame)


def add_frame_views(f, frame):
    """One HDF5 virtual dataset per element and frame: value[frame] with no copy of the data.

    ParaView's Xdmf3 readers cannot read HyperSlab (or any reference) DataItems, so the XDMF
    points every frame at a plain dataset; these views are that dataset.
    """
    for element in XDMF_ELEMENTS:
        src = f["particles/all/%s/value" % element]
        layout = h5py.VirtualLayout(shape=src.shape[1:], dtype=src.dtype)
        # '.' = this same file (so the view survives renaming and moving the file)
        layout[...] = h5py.VirtualSource(".", src.name, shape=src.shape, dtype=src.dtype)[frame]
        d = f.create_virtual_dataset(frame_view_path(element, frame), layout)
        set_vl(d, "unit", src.attrs["unit"])
        set_vl(d, "description", "frame %d of particles/all/%s/value (HDF5 virtual dataset, "
               "no copy; for XDMF readers)" % (frame, element))
    g = f.require_group("xdmf")
    set_vl(g, "description", "per-frame virtual views of the H5MD elements, referenced by "
           "the .xdmf sidecar; not part of H5MD")


def xdmf_text(h5name, dim, n, widths, times):
    """One Temporal collection of Uniform grids, one per frame, at the physical time."""

    def item(path, shape, number_type="Float", precision=8):
        return ('     <DataItem Dimensions="{d}" NumberType="{nt}" Precision="{p}" '
                'Format="HDF">{h5}:{path}</DataItem>\n').format(
                    d=" ".join(str(s) for s in shape), nt=number_type, p=precision,
                    h5=h5name, path=path)

    def frame_item(element, k):
        return item(frame_view_path(element, k), (n,) + widths[element])

    out = ['<?xml version="1.0" encoding="utf-8"?>\n<Xdmf Version="3.0">\n <Domain>\n'
           '  <Grid Name="particles" GridType="Collection" CollectionType="Temporal">\n']
    for k, t in enumerate(times):
        out.append('   <Grid Name="frame{k}" GridType="Uniform">\n'
                   '    <Time Value="{t}"/>\n'
                   '    <Topology TopologyType="Polyvertex" NumberOfElements="{n}"/>\n'
                   '    <Geometry GeometryType="{g}">\n'.format(
                       k=k, t=repr(float(t)), n=n, g="XYZ" if dim == 3 else "XY"))
        out.append(frame_item("position", k))
        out.append('    </Geometry>\n')
        for element in XDMF_ELEMENTS[1:]:
            width = widths[element]
            kind = {(): "Scalar", (3,): "Vector", (2,): "Vector", (9,): "Tensor",
                    (4,): "Matrix"}[width]
            out.append('    <Attribute Name="%s" AttributeType="%s" Center="Node">\n'
                       % (element, kind))
            out.append(frame_item(element, k))
            out.append('    </Attribute>\n')
        for name, nt, prec in (("radius", "Float", 8), ("species", "Int", 4), ("id", "Int", 8)):
            out.append('    <Attribute Name="%s" AttributeType="Scalar" Center="Node">\n' % name)
            out.append(item("/particles/all/" + name, (n,), nt, prec))
            out.append('    </Attribute>\n')
        out.append('   </Grid>\n')
    out.append('  </Grid>\n </Domain>\n</Xdmf>\n')
    return "".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--dimension", choices=["2", "3", "both"], default="both")
    ap.add_argument("--particles", type=int, default=50)
    args = ap.parse_args(argv)
    os.makedirs(args.outdir, exist_ok=True)
    times = [0.0, 0.3, 0.6, 0.9]
    steps = [0, 300, 600, 900]
    dims = [3, 2] if args.dimension == "both" else [int(args.dimension)]
    for dim in dims:
        stem = os.path.join(args.outdir, "reference%dd.dump.h5" % dim)
        write_h5(stem, dim, args.particles, times, steps, seed=dim)
        with h5py.File(stem, "a") as f:
            for k in range(len(times)):
                add_frame_views(f, k)
            widths = {e: f["particles/all/%s/value" % e].shape[2:] for e in XDMF_ELEMENTS}
        with open(stem + ".xdmf", "w", encoding="utf-8") as o:
            o.write(xdmf_text(os.path.basename(stem), dim, args.particles, widths, times))
        print("wrote", stem, "and", stem + ".xdmf")
    return 0


if __name__ == "__main__":
    sys.exit(main())
