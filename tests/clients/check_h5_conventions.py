#!/usr/bin/python3
"""Check the project's HDF5 conventions on output files (LAYOUT.md, "Conventions for every file").

    /usr/bin/python3 check_h5_conventions.py [--ignore PREFIX ...] FILE.h5 [FILE.h5 ...]

--ignore PREFIX (repeatable) drops the problems of the object PREFIX and everything under it
(e.g. --ignore /fields --ignore /case), for a test that owns only part of a file.

Walks every dataset (and every attribute) of each file with h5py and reports:
  * a dataset without a `unit` attribute (string datasets are exempt), or whose unit is not
    a unit string of the project's vocabulary (below);
  * a dataset without a non-empty `description` attribute;
  * a string attribute or string dataset that is fixed-length, not declared UTF-8, or not
    valid UTF-8 (h5py hands such strings back as bytes) -- except the few attributes that
    H5MD 1.1 itself declares fixed-length (h5md/author, h5md/creator, box/boundary), which
    may be fixed-length but must still be valid UTF-8;
  * a negative zero (-0.0) anywhere in float data (datasets and attributes);
  * a NaN in a dataset that has no `nan_means` attribute saying what a NaN stands for.
Exit code 0 if no file has a problem, 1 with the list of problems otherwise, 2 on bad usage.

Unit strings follow the H5MD units-module grammar: "1" for dimensionless, else an optional
leading number then space-separated factors, each a symbol optionally followed by a signed
non-zero integer power, each symbol at most once; e.g. "d", "t0", "d t0-1", "t0-1", "P0",
"P0 d+3", "d+2 t0-2", "rho_s d+3".  Symbols: d (mean particle diameter), t0 (d sqrt(rho_s/P0)),
rho_s (solid density), P0 (confining stress), rad, degree.
"""
import re
import sys

import h5py
import numpy as np

SYMBOLS = ("d", "t0", "rho_s", "P0", "rad", "degree")
_FACTOR = re.compile(r"^(%s)([+-][1-9][0-9]*)?$" % "|".join(re.escape(s) for s in SYMBOLS))
_NUMBER = re.compile(r"^[0-9]+(\.[0-9]+)?([+-][0-9]+)?$")

# What the old spellings are in the vocabulary (a hint in the report).
LEGACY_HINTS = {
    "1/t0": "t0-1",
    "sqrt(P0/rho_s)": "d t0-1",
    "d/t0": "d t0-1",
    "P0/rho_s": "d+2 t0-2",
    "P0 d^3 (3D), P0 d^2 (2D)": "P0 d+3 in a 3D file, P0 d+2 in a 2D file",
}

# Attributes H5MD 1.1 declares as fixed-length strings: (object path pattern, attribute name).
H5MD_FIXED_LENGTH = (
    (re.compile(r"^(.*/)?h5md/author$"), "name"),
    (re.compile(r"^(.*/)?h5md/author$"), "email"),
    (re.compile(r"^(.*/)?h5md/creator$"), "name"),
    (re.compile(r"^(.*/)?h5md/creator$"), "version"),
    (re.compile(r"^(.*/)?particles/[^/]+/box$"), "boundary"),
    (re.compile(r"^(.*/)?particles/[^/]+/charge(/value)?$"), "type"),
    # Ours: the per-dataset checksum (docs/file-formats.md, "Integrity") is 16
    # ASCII hex digits stored in the attribute, out of the global heap.
    (re.compile(r".*"), "checksum_fnv1a"),
)

BLOCK_ELEMENTS = 1 << 22  # read big datasets in slabs of about 32 MiB of float64


def unit_problem(unit):
    """None if `unit` is in the vocabulary, else why not."""
    if unit == "1":
        return None
    factors = unit.split(" ")
    if factors and _NUMBER.match(factors[0]):
        factors = factors[1:]
    if not factors or any(f == "" for f in factors):
        return "empty factor"
    seen = set()
    for f in factors:
        m = _FACTOR.match(f)
        if not m:
            return "factor %r is not a symbol of %s with an optional signed power" % (f, "/".join(SYMBOLS))
        if m.group(1) in seen:
            return "symbol %r occurs twice" % m.group(1)
        seen.add(m.group(1))
    return None


def string_problem(tid, value_bytes_list, fixed_ok):
    """Problems of a string type (h5py TypeID) and its raw values (bytes)."""
    out = []
    if not isinstance(tid, h5py.h5t.TypeStringID):
        return out
    if not tid.is_variable_str() and not fixed_ok:
        out.append("fixed-length string (use variable-length UTF-8)")
    if tid.get_cset() != h5py.h5t.CSET_UTF8 and not fixed_ok:
        out.append("string declared ASCII, not UTF-8")
    for b in value_bytes_list:
        if isinstance(b, bytes):
            try:
                b.decode("utf-8")
            except UnicodeDecodeError:
                out.append("string value is not valid UTF-8")
                break
    return out


def raw_strings(values):
    """The string values of an attribute/dataset as a flat list of bytes or str."""
    arr = np.asarray(values, dtype=object).ravel()
    return [v for v in arr if isinstance(v, (bytes, str))]


def float_problems(arr, allow_nan):
    out = []
    if arr.size == 0:
        return out
    zero = arr == 0
    if np.any(zero & np.signbit(arr)):
        out.append("negative zero in float data (%d element(s))" % int(np.count_nonzero(zero & np.signbit(arr))))
    if not allow_nan and np.any(np.isnan(arr)):
        out.append("NaN without a `nan_means` attribute (%d element(s))" % int(np.count_nonzero(np.isnan(arr))))
    return out


def dataset_float_problems(d, allow_nan):
    """Scan a float dataset slab by slab (files may be large)."""
    if d.shape is None:
        return []
    if d.ndim == 0:
        return float_problems(np.asarray(d[()]), allow_nan)
    rows = max(1, BLOCK_ELEMENTS // max(1, int(np.prod(d.shape[1:], dtype=np.int64))))
    neg = nan = 0
    for start in range(0, d.shape[0], rows):
        a = d[start:start + rows]
        zero = a == 0
        neg += int(np.count_nonzero(zero & np.signbit(a)))
        if not allow_nan:
            nan += int(np.count_nonzero(np.isnan(a)))
    out = []
    if neg:
        out.append("negative zero in float data (%d element(s))" % neg)
    if nan:
        out.append("NaN without a `nan_means` attribute (%d element(s))" % nan)
    return out


def attribute_problems(obj_name, obj):
    out = []
    for name in obj.attrs:
        try:
            aid = h5py.h5a.open(obj.id, name.encode("utf-8"))
            tid = aid.get_type()
        except Exception as e:  # noqa: BLE001
            out.append("attribute %r: cannot open: %s" % (name, e))
            continue
        fixed_ok = any(p.match(obj_name) and a == name for p, a in H5MD_FIXED_LENGTH)
        if isinstance(tid, h5py.h5t.TypeStringID):
            try:
                value = obj.attrs[name]
            except Exception as e:  # noqa: BLE001 - undecodable strings make h5py raise
                out.append("attribute %r: cannot be read as text: %s" % (name, e))
                continue
            for p in string_problem(tid, raw_strings(value), fixed_ok):
                out.append("attribute %r: %s" % (name, p))
        elif isinstance(tid, h5py.h5t.TypeFloatID):
            for p in float_problems(np.asarray(obj.attrs[name], dtype=np.float64), True):
                out.append("attribute %r: %s" % (name, p))
    return out


def text_attribute(obj, name):
    """An attribute as str, or None when absent or not text."""
    if name not in obj.attrs:
        return None
    v = obj.attrs[name]
    if isinstance(v, bytes):
        try:
            return v.decode("utf-8")
        except UnicodeDecodeError:
            return None
    if isinstance(v, np.ndarray) and v.shape == () and isinstance(v.item(), (str, bytes)):
        v = v.item()
        return v.decode("utf-8") if isinstance(v, bytes) else v
    return v if isinstance(v, str) else None


def check_file(path, ignore=()):
    problems = []

    def report(name, message):
        n = "/" + name
        if any(n == p.rstrip("/") or n.startswith(p.rstrip("/") + "/") for p in ignore):
            return
        problems.append("%s: /%s: %s" % (path, name, message))

    with h5py.File(path, "r") as f:
        for p in attribute_problems("", f):
            report("", p)

        def visit(name, obj):
            for p in attribute_problems(name, obj):
                report(name, p)
            if not isinstance(obj, h5py.Dataset):
                return
            tid = obj.id.get_type()
            is_string = isinstance(tid, h5py.h5t.TypeStringID)
            unit = text_attribute(obj, "unit")
            if "unit" not in obj.attrs:
                if not is_string:
                    report(name, "no `unit` attribute (\"1\" if dimensionless)")
            elif unit is None:
                report(name, "`unit` is not a text attribute")
            else:
                why = unit_problem(unit)
                if why:
                    hint = LEGACY_HINTS.get(unit)
                    report(name, "unit %r not in the vocabulary: %s%s"
                           % (unit, why, "; write %r" % hint if hint else ""))
            desc = text_attribute(obj, "description")
            if desc is None or not desc.strip():
                report(name, "no (non-empty, text) `description` attribute")
            if is_string:
                try:
                    values = obj[()]
                except Exception as e:  # noqa: BLE001
                    report(name, "string dataset cannot be read: %s" % e)
                    values = []
                for p in string_problem(tid, raw_strings(values), False):
                    report(name, p)
            elif isinstance(tid, h5py.h5t.TypeFloatID):
                for p in dataset_float_problems(obj, "nan_means" in obj.attrs):
                    report(name, p)

        f.visititems(visit)
    return problems


def main(argv):
    args, ignore = list(argv[1:]), []
    while len(args) >= 2 and args[0] == "--ignore":
        ignore.append(args[1])
        args = args[2:]
    if not args or args[0].startswith("--"):
        print(__doc__, file=sys.stderr)
        return 2
    problems = []
    for path in args:
        try:
            problems += check_file(path, ignore)
        except OSError as e:
            problems.append("%s: cannot open as HDF5: %s" % (path, e))
    if problems:
        print("check_h5_conventions: %d problem(s)" % len(problems))
        for p in problems:
            print("  " + p)
        return 1
    print("check_h5_conventions: OK: " + " ".join(args)
          + "".join(" (ignoring %s)" % p for p in ignore))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
