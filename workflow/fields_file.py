#!/usr/bin/python3
"""The one Python reader of fields files: dem-run run files and cg outputs.

Both hold the same layout (docs/file-formats.md, "Fields"): the planar fields
at /fields/planar, the inclined chute's line fields at /fields/lines, and the
run's case at /case (typed attributes in simulation units, docs/units.md;
the case text itself is never re-parsed). Every workflow/ script reads fields
files through this module; shell scripts use its command line:

    fields_file.py case FILE KEY [KEY ...]   print /case attributes, one line, space-separated
    fields_file.py finished FILE             exit 0 if FILE is a finished dem-run run file, else 1

Needs only Debian's python3-h5py and python3-numpy; run it with /usr/bin/python3.
"""

import os
import sys

import h5py
import numpy as np

PLANAR = "fields/planar"
LINES = "fields/lines"
CASE = "case"

# Cut bits (coarsegrain/planar_profiles.hpp, CutFlag): a point is kept where cut == 0.
CUT_LOW_SHEAR, CUT_DILUTE, CUT_NEAR_WALL, CUT_NO_PRESSURE = 1, 2, 4, 8

# /case attributes: always present, and present only where the geometry has them.
CASE_REQUIRED = ("source", "dem_version", "seed", "dimension", "geometry", "mu_p", "Lx")
CASE_OPTIONAL = ("Ly", "P_wall", "V_wall", "G", "theta_deg", "tan_theta", "shear_rate")


class FieldsFileError(Exception):
    """A file that is not a fields file of this layout (the message names it)."""


def _plain(v):
    """An attribute value as str, int or float."""
    if isinstance(v, bytes):
        return v.decode("utf-8", "replace")
    if isinstance(v, np.ndarray) and v.shape == ():
        v = v[()]
    if isinstance(v, np.generic):
        return v.item()
    return v


def _file(f):
    return f.filename if isinstance(f, (h5py.File, h5py.Group)) else str(f)


def read_case(f):
    """/case of an open file as a dict: every attribute (typed), plus 'text' and 'effective'.

    Optional attributes absent from the file are absent from the dict."""
    if CASE not in f or not isinstance(f[CASE], h5py.Group):
        raise FieldsFileError("%s: no /case group: not a dem-run run file or a cg output of one "
                              "(older files: tools/migrate_fields_layout.py)" % _file(f))
    g = f[CASE]
    out = {}
    for name in CASE_REQUIRED:
        if name not in g.attrs:
            raise FieldsFileError("%s: /case: attribute %s is missing" % (_file(f), name))
        out[name] = _plain(g.attrs[name])
    for name in CASE_OPTIONAL:
        if name in g.attrs:
            out[name] = _plain(g.attrs[name])
    for name in ("text", "effective"):
        out[name] = _plain(g[name][()])
    return out


def effective_keys(f):
    """The run's effective case (every key as dem-run resolved it) as {"section.key": text}."""
    keys = {}
    for line in str(read_case(f)["effective"]).splitlines():
        if "=" in line:
            k, v = line.split("=", 1)
            keys[k.strip()] = v.strip()
    return keys


def write_scratch_copy(src, dst, note_attribute, note, planar_values):
    """A copy of fields file src at dst (written as dst.part, then renamed) with some planar
    datasets replaced: planar_values maps a dataset name to its new values (same shape).

    The copy is scratch, for a fit to read: it has neither the whole-file seal nor the
    per-dataset checksums, which the readers accept for files written by other programs
    (docs/file-formats.md), and the root attribute note_attribute says what was changed."""
    with h5py.File(src, "r") as fin, h5py.File(dst + ".part", "w") as fout:
        for name in fin:
            fin.copy(name, fout)
        for k, v in fin.attrs.items():
            if k != "checksums":
                fout.attrs[k] = v
        fout.attrs[note_attribute] = note

        def strip(name, obj):
            if isinstance(obj, h5py.Dataset) and "checksum_fnv1a" in obj.attrs:
                del obj.attrs["checksum_fnv1a"]
        fout.visititems(strip)
        planar = fout[PLANAR]
        for name, values in planar_values.items():
            planar[name][...] = values
    os.replace(dst + ".part", dst)


def has_planar(f):
    return PLANAR in f and isinstance(f[PLANAR], h5py.Group)


def has_lines(f):
    return LINES in f and isinstance(f[LINES], h5py.Group)


def planar_group(f):
    """The planar fields group of an open file (FieldsFileError if absent)."""
    if not has_planar(f):
        raise FieldsFileError("%s: no /%s (planar fields of a dem-run run file or a cg output)" % (_file(f), PLANAR))
    return f[PLANAR]


def lines_group(f):
    """The line fields group of an open file (FieldsFileError if absent)."""
    if not has_lines(f):
        raise FieldsFileError("%s: no /%s (inclined-chute line fields of a dem-run run file or cg --lines)"
                              % (_file(f), LINES))
    return f[LINES]


def attrs_value(attributes, name, default=None):
    """One attribute of an h5py AttributeManager as a plain value, or default when absent."""
    return _plain(attributes[name]) if name in attributes else default


def attrs(obj):
    """All attributes of a group or dataset as a dict of plain values."""
    return {k: _plain(v) for k, v in obj.attrs.items()}


def run_finished(f):
    """True for a dem-run run file whose run has finished; False otherwise (also for cg outputs)."""
    return "run" in f and bool(_plain(f["run"].attrs.get("finished", 0)))


def _main(argv):
    if len(argv) >= 3 and argv[1] == "case":
        try:
            with h5py.File(argv[2], "r") as f:
                case = read_case(f)
        except (OSError, FieldsFileError) as e:
            print("fields_file.py: %s" % e, file=sys.stderr)
            return 2
        values = []
        for key in argv[3:]:
            if key not in case:
                print("fields_file.py: %s: /case has no %s (geometry %s)" % (argv[2], key, case["geometry"]),
                      file=sys.stderr)
                return 2
            v = case[key]
            values.append(repr(v) if isinstance(v, float) else str(v))
        print(" ".join(values))
        return 0
    if len(argv) == 3 and argv[1] == "finished":
        try:
            with h5py.File(argv[2], "r") as f:
                return 0 if run_finished(f) else 1
        except OSError:
            return 1
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(_main(sys.argv))
