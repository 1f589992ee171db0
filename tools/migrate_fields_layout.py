#!/usr/bin/python3
"""One-off: rewrite committed cg fields files of the old layout into the current one.

    tools/migrate_fields_layout.py [--dem-run BUILD/dem/dem-run] [--set section.key=value ...] FILE.h5 [...]

Old layout (cg before the fields-layout change): root attributes run_case_text,
run_case_source, run_seed, run_version, ... and the fields at /planar or /lines.
Current layout (docs/file-formats.md, "Fields"): /case (text, effective and typed
attributes) and /fields/planar or /fields/lines.  Each FILE is rewritten in place
(through FILE.part and a rename):

  * /case: the typed values come from the parsed case itself, not from parsing the
    text here: the stored case text is given to dem-run (--max-steps 1, in a
    scratch folder) and the /case it writes is copied, with `source`, `seed` and
    `dem_version` set to the original run's (run_case_source, run_seed,
    run_version).  Old files did not store the effective case, so --set must
    repeat any override the run was made with (results/inclined-chute/tan0.6 was
    run with --set load.tan_theta=0.6); the script refuses a file whose stored
    seed or text dem-run does not reproduce.
  * the fields: every dataset copied with its values unchanged, bit for bit, except
    that a negative zero is written as 0 (the project's convention since a80ef77);
    `unit`, `description` and the cut flags' `flag_masks` / `flag_meanings` taken
    from a file the current programs wrote (--template-planar / --template-lines,
    by default golden/dem/shear2d.run.h5 and golden/dem/inclined3d.run.h5); the
    group's attributes kept, plus its `units`.
  * the root keeps program, version, source and units, loses the run_* attributes
    (now in /case) and gains `layout_migrated`, saying what was done.

Prints, per file, the datasets copied and the negative zeros cleared.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OLD_GROUPS = {"planar": "fields/planar", "lines": "fields/lines"}
KEEP_ROOT = ("program", "version", "source", "units")
STR = h5py.string_dtype("utf-8")


def plain(v):
    if isinstance(v, bytes):
        return v.decode("utf-8")
    if isinstance(v, np.ndarray) and v.shape == ():
        v = v[()]
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, np.ndarray) and v.dtype.kind in "OS":
        return [x.decode("utf-8") if isinstance(x, bytes) else str(x) for x in v]
    return v


def put_attr(obj, name, value):
    """Strings as variable-length UTF-8 (the project's convention), numbers as they are."""
    value = plain(value)
    if isinstance(value, str):
        obj.attrs.create(name, value, dtype=STR)
    elif isinstance(value, list) and all(isinstance(x, str) for x in value):
        obj.attrs.create(name, value, dtype=STR)
    else:
        obj.attrs[name] = value


def case_from_dem_run(dem_run, text, seed, overrides, scratch):
    """The /case dem-run writes for this case text, seed and overrides (an open h5py.File)."""
    ini = os.path.join(scratch, "case.ini")
    with open(ini, "w", encoding="utf-8") as f:
        f.write(text)
    argv = [dem_run, ini, "--seed", str(seed), "--max-steps", "1", "--threads", "1", "-q",
            "-o", os.path.join(scratch, "case")]
    for o in overrides:
        argv += ["--set", o]
    r = subprocess.run(argv, cwd=scratch, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("migrate: dem-run failed on the stored case (exit %d):\n%s" % (r.returncode, r.stderr))
    return h5py.File(os.path.join(scratch, "case.run.h5"), "r")


def copy_case(src, dst, source, seed, dem_version):
    g = dst.create_group("case")
    for name in ("text", "effective"):
        d = g.create_dataset(name, data=plain(src["case"][name][()]), dtype=STR)
        for k, v in src["case"][name].attrs.items():
            put_attr(d, k, v)
    for k, v in src["case"].attrs.items():
        put_attr(g, k, v)
    put_attr(g, "source", source)
    g.attrs["seed"] = np.int64(seed)
    put_attr(g, "dem_version", dem_version)


def migrate(path, dem_run, overrides, templates):
    with h5py.File(path, "r") as old:
        groups = [g for g in OLD_GROUPS if g in old]
        if "fields" in old or "case" in old or not groups or "run_case_text" not in old.attrs:
            raise SystemExit("migrate: %s is not a cg output of the old layout (/planar or /lines with "
                             "run_case_text)" % path)
        text = plain(old.attrs["run_case_text"])
        seed = int(plain(old.attrs["run_seed"]))
        tmp = path + ".part"
        cleared = {}
        with tempfile.TemporaryDirectory() as scratch, h5py.File(tmp, "w") as new:
            with case_from_dem_run(dem_run, text, seed, overrides, scratch) as ref:
                if plain(ref["case"]["text"][()]) != text or int(plain(ref["case"].attrs["seed"])) != seed:
                    raise SystemExit("migrate: %s: dem-run did not reproduce the stored case text and seed" % path)
                copy_case(ref, new, plain(old.attrs["run_case_source"]), seed, plain(old.attrs["run_version"]))
            for k in KEEP_ROOT:
                if k in old.attrs:
                    put_attr(new, k, old.attrs[k])
            put_attr(new, "layout_migrated",
                     "rewritten from the /planar-/lines layout by tools/migrate_fields_layout.py%s: field values "
                     "unchanged (-0 written as 0); /case from dem-run on the stored case text and seed"
                     % ("".join(" --set " + o for o in overrides)))
            for og in groups:
                ng_path = OLD_GROUPS[og]
                src = old[og]
                with h5py.File(templates[og], "r") as tf:
                    tg = tf[ng_path]
                    if "series" in src:
                        raise SystemExit("migrate: %s/%s has a snapshot series: regenerate it with cg instead"
                                         % (path, og))
                    ng = new.create_group(ng_path)
                    for k, v in src.attrs.items():
                        put_attr(ng, k, v)
                    put_attr(ng, "units", tg.attrs["units"])
                    for name, d in src.items():
                        if name not in tg:
                            raise SystemExit("migrate: %s/%s/%s has no counterpart in the template %s"
                                             % (path, og, name, templates[og]))
                        a = d[()]
                        if a.dtype.kind == "f":
                            neg = int(np.count_nonzero((a == 0) & np.signbit(a)))
                            if neg:
                                cleared[ng_path + "/" + name] = neg
                                a = np.where(a == 0, 0.0, a).astype(a.dtype)
                        nd = ng.create_dataset(name, data=a, dtype=d.dtype)
                        for k in ("unit", "description", "flag_masks", "flag_meanings", "nan_means"):
                            if k in tg[name].attrs:
                                put_attr(nd, k, tg[name].attrs[k])
                    missing = sorted(set(tg) - set(src) - {"series"})
                    if missing:
                        raise SystemExit("migrate: %s/%s lacks datasets the current writer has: %s"
                                         % (path, og, ", ".join(missing)))
        os.replace(tmp, path)
    print("%s: %s -> %s; negative zeros written as 0: %s"
          % (path, ", ".join("/" + g for g in groups), ", ".join("/" + OLD_GROUPS[g] for g in groups),
             ", ".join("%s (%d)" % kv for kv in sorted(cleared.items())) or "none"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--dem-run", default=os.path.join(ROOT, "build", "dem", "dem-run"))
    ap.add_argument("--set", action="append", default=[], help="an override the original run was made with")
    ap.add_argument("--template-planar", default=os.path.join(ROOT, "golden", "dem", "shear2d.run.h5"))
    ap.add_argument("--template-lines", default=os.path.join(ROOT, "golden", "dem", "inclined3d.run.h5"))
    a = ap.parse_args()
    if not shutil.which(a.dem_run):
        raise SystemExit("migrate: no dem-run at %s (--dem-run)" % a.dem_run)
    templates = {"planar": a.template_planar, "lines": a.template_lines}
    for path in a.files:
        migrate(path, a.dem_run, a.set, templates)
    return 0


if __name__ == "__main__":
    sys.exit(main())
