#!/usr/bin/python3
"""How far a priced shortcut could move p: refit a family after undoing its measured bias.

    shortcut_sensitivity.py --family 2d-mup0.4 -o OUT \\
        --undo "kappa=S3-03:results/shortcuts/kappa/S3-03/S3-03-kappa.summary.json:10000" \\
        --undo "kappa=shear_gravity:results/shortcuts/kappa/S3-16/S3-16-kappa.summary.json:10000" \\
        --undo "box=S3-03:results/shortcuts/Lx/S3-03/S3-03-Lx.summary.json:80/160" \\
        FIELDS... [-- FIT_OPTIONS...]

A shortcut study (price_shortcuts.py) measures, on one row, the median ratio
of mu and Theta between the reduced value of a shortcut and the reference
(the paper's value, or nearest to it), at matched I and at matched planes
(there I too). This script asks what that bias does to the fitted p: each
--undo LABEL=MATCH:SUMMARY:VALUE divides mu and the three temperatures (and
with --match planes, I) of every fields file whose name contains MATCH (a
row such as S3-03, or a geometry such as shear_gravity) by the ratios of
VALUE in SUMMARY (to the study's reference, or to TARGET's), their standard
errors alike (the relative errors are kept). Undos with the same LABEL form one scenario
(on a file that several of them match, their ratios multiply); each scenario
is fitted beside the uncorrected data, with the same fit options, and one
table line per scenario is printed.

This is a first-order estimate: one median ratio per row or geometry, taken
from one row, applied to every plane. The ratios' spread over planes is in
the summary (ratio_iqr) and is not propagated.

The corrected copies are scratch files in OUT (no seal and no per-dataset
checksums, which the readers accept for files written by other programs);
the fits' JSON and logs are kept beside them. FIT_OPTIONS default to the
headline's, with the golden test's fast bootstrap:
    --theta Theta --max-I-error 0.5 --chi2-errors xy --bootstrap 20 --bootstrap-fits 3 --seed 7
Needs /usr/bin/python3 with h5py and numpy, and fit from --build.
"""
import argparse
import json
import os
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fields_file as ff  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_FIT_OPTIONS = ["--theta", "Theta", "--max-I-error", "0.5", "--chi2-errors", "xy",
                       "--bootstrap", "20", "--bootstrap-fits", "3", "--seed", "7"]
# The planar fields a shortcut's ratio rescales, each with its error (name + "_error").
SCALED = {"mu": "mu", "Theta": "Theta", "Theta_centre": "Theta_centre",
          "Theta_collective": "Theta_collective", "I": "I"}


def parse_undo(text, match_by):
    """LABEL=MATCH:SUMMARY:VALUE[/TARGET] -> (label, match, {field: ratio}).

    The ratio is VALUE's to the study's reference, or with /TARGET, VALUE's
    to TARGET's (both against the same reference: e.g. a box study whose
    reference is 320 d, undone to the paper's 160 d with 80/160).
    match_by "I": the ratios at matched I (mu and the temperatures; I itself is
    left alone); "planes": at matched planes (I too)."""
    try:
        label, rest = text.split("=", 1)
        match, summary, values = rest.split(":")
        value, _, target = values.partition("/")
        value = float(value)
        target = float(target) if target else None
    except ValueError:
        sys.exit("shortcut_sensitivity: --undo %r: expected LABEL=MATCH:SUMMARY:VALUE[/TARGET]" % text)
    with open(summary) as fh:
        rows = json.load(fh)

    def variant(v):
        hits = [r for r in rows if float(r["value"]) == v and int(r.get("seed", 1)) == 1]
        if len(hits) != 1:
            sys.exit("shortcut_sensitivity: %s: no single seed-1 variant of value %g" % (summary, v))
        return hits[0]
    row = variant(value)
    to = variant(target) if target is not None else None
    ratios = {}
    for field in SCALED:
        if match_by == "I" and field == "I":
            continue
        key = field + ("_at_I_ratio_median" if match_by == "I" else "_ratio_median")
        if key in row and (to is None or key in to):
            ratios[field] = float(row[key]) / (float(to[key]) if to is not None else 1.0)
    if not ratios:
        sys.exit("shortcut_sensitivity: %s: variant %g has no ratio medians at matched %s" % (summary, value, match_by))
    return label, match, ratios


def corrected_copy(src, dst, ratios):
    """A copy of fields file src at dst with each field divided by its ratio (the error too)."""
    with h5py.File(src, "r") as fin:
        planar = fin["fields/planar"]
        values = {name: planar[name][...] / ratio for field, ratio in ratios.items()
                  for name in (field, field + "_error") if name in planar}
    ff.write_scratch_copy(src, dst, "shortcut_sensitivity", "scratch copy of %s, divided by %s" % (
        os.path.basename(src), json.dumps(ratios, sort_keys=True)), values)


def run_fit(build, family, files, fit_options, out_json):
    cmd = [os.path.join(build, "fit", "fit"), "--family", family] + fit_options + ["-o", out_json] + files
    with open(out_json[:-5] + ".log", "w") as log:
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
    if rc != 0:
        sys.exit("shortcut_sensitivity: fit failed (exit %d), see %s" % (rc, out_json[:-5] + ".log"))
    with open(out_json) as fh:
        c = json.load(fh)["collapse"]
    return c["p_best_chi2"], c["p_best_fit_free"]


def fmt(best):
    return "%.3f +- %.3f" % (best["value"], best.get("error", float("nan")))


def split_fit_options(argv):
    """(the script's own arguments, the fit's options): those after a "--", else the defaults."""
    if "--" in argv:
        i = argv.index("--")
        return argv[:i], argv[i + 1:]
    return argv, DEFAULT_FIT_OPTIONS


def main():
    argv, fit_options = split_fit_options(sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--family", required=True)
    ap.add_argument("-o", "--out", required=True, help="scratch folder for the corrected copies and the fits")
    ap.add_argument("--undo", action="append", default=[], help="LABEL=MATCH:SUMMARY:VALUE[/TARGET] (repeatable)")
    ap.add_argument("--match", choices=["I", "planes"], default="I",
                    help="undo the ratios at matched I (default: moves points off the curve, not along it) "
                         "or at matched planes (also rescales I)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("fields", nargs="+")
    a = ap.parse_args(argv)
    scenarios = {}
    for text in a.undo:
        label, match, ratios = parse_undo(text, a.match)
        scenarios.setdefault(label, []).append((match, ratios))
    os.makedirs(a.out, exist_ok=True)
    print("| scenario | files corrected | p, chi^2 of f | p, fit-free |")
    print("|---|---|---|---|")
    chi2, free = run_fit(a.build, a.family, a.fields, fit_options, os.path.join(a.out, "as-measured.json"))
    print("| as measured | 0 | %s | %s |" % (fmt(chi2), fmt(free)), flush=True)
    for label, undos in scenarios.items():
        folder = os.path.join(a.out, label)
        os.makedirs(folder, exist_ok=True)
        files, corrected = [], 0
        for src in a.fields:
            hits = [r for m, r in undos if m in os.path.basename(src)]
            if hits:
                # Several undos on one file (two shortcuts, say) are independent
                # biases: their ratios multiply.
                combined = {}
                for ratios in hits:
                    for field, ratio in ratios.items():
                        combined[field] = combined.get(field, 1.0) * ratio
                dst = os.path.join(folder, os.path.basename(src))
                corrected_copy(src, dst, combined)
                files.append(dst)
                corrected += 1
            else:
                files.append(src)
        chi2, free = run_fit(a.build, a.family, files, fit_options, os.path.join(folder, "fit.json"))
        print("| %s | %d | %s | %s |" % (label, corrected, fmt(chi2), fmt(free)), flush=True)


if __name__ == "__main__":
    main()
