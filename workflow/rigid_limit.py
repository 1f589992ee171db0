#!/usr/bin/python3
"""The temperature of a run extrapolated to rigid contacts, from two runs of
the same row at two stiffnesses, and the family's fit on it.

    rigid_limit.py --family 2d-mup0.4 -o OUT [--b 0.5] \\
        --pair SOFT.fields.h5=STIFF.fields.h5 [--pair ...] [FIELDS...] [-- FIT_OPTIONS...]

Where a flow creeps, part of the measured Theta is the contacts' own: in the
kappa series of S3-18 (1e4, 1e5, 3e5, 1e6; results/shortcuts/kappa/S3-18/,
price_shortcuts.py --study kappa) Theta at each fixed I from 3e-4 to 3e-2
follows Theta_rigid + C kappa^-1/2 to 3%, the kappa^-1/2 of the contact time
sqrt(m / kappa); with b free the four values give b = 0.35-0.8 from one I to
the next. Assuming that form (b = 1/2 unless --b says otherwise),

    Theta(kappa) = Theta_rigid + C kappa^-b
    =>  Theta_rigid = (Theta_2 - a Theta_1) / (1 - a),  a = (kappa_1 / kappa_2)^b,

with Theta_1 the soft run's and Theta_2 the stiff run's at the same I. For
each --pair this evaluates Theta_1 at every kept plane of the stiff run (the
soft run's planes binned by 0.1 decade of I, bin medians interpolated in
log I: price_shortcuts.reference_at_I) and writes a scratch copy of the
stiff run's fields file in OUT whose three temperatures are their rigid-limit
values; mu, I and the rest are the stiff run's. The error of Theta_rigid
assumes both runs have the stiff plane's relative error:
    s_rigid = Theta_2 sqrt(e^2 + (a e Theta_1 / Theta_2)^2) / (1 - a).
A plane's rigid temperature is stored as 0, which the fit leaves out (the
readers accept only cg's cut flags, so those stay as they were), where the
soft run has no bins at its I, and where Theta_rigid is not at least twice
its error: there nearly all of Theta is the contacts', and its rigid value
is not measured. Each temperature is decided on its own; --theta (default
Theta) names the one the table, the figure and the fits use.

Both files of a pair must be one case and seed at two kappas (the effective
cases compared key by key, only contact.kappa, run.delta_n and
run.checkpoint_every may differ, and coarsegrain.series_bins may be missing
from a run older than it), else exit 2. Files given without a pair
(FIELDS) enter the fit unchanged. The family is fitted twice, with the stiff
runs as they are and with their rigid-limit copies, with the same options
(default: the headline's with the fast bootstrap; shortcut_sensitivity.py),
and one line per fit is printed. The copies have no seal and no checksums,
like shortcut_sensitivity.py's (their root attribute rigid_limit says what
was changed, from which two runs); most are scratch, but the headline's are
committed (workflow/rigid_inputs.sh, results/rigid-inputs-FAMILY/).

Needs /usr/bin/python3 with h5py and numpy, and fit from --build.
"""
import argparse
import math
import os
import re
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fields_file as ff  # noqa: E402
from price_shortcuts import reference_at_I  # noqa: E402
from shortcut_sensitivity import DEFAULT_FIT_OPTIONS, fmt, run_fit, split_fit_options  # noqa: E402

ROOT = os.path.dirname(HERE)
TEMPERATURES = ("Theta", "Theta_centre", "Theta_collective")
MAY_DIFFER = {"contact.kappa", "run.delta_n", "run.checkpoint_every"}
# Keys newer than some committed runs: absent from an older run's effective
# case, they are not compared (how the in-situ series is binned changes its
# errors' resolution, not the physics).
ADDED_LATER = {"coarsegrain.series_bins"}
RESOLVED, NO_SOFT_BINS, NOT_RESOLVED, CUT = 0, 1, 2, 3   # a plane's status in the extrapolation


def refuse(message):
    """Bad input: the message on stderr and exit 2, before anything is written."""
    sys.stderr.write("rigid_limit: %s\n" % message)
    sys.exit(2)


def effective_case(path):
    with h5py.File(path, "r") as f:
        return ff.effective_keys(f), int(ff.read_case(f)["seed"])


def pair_kappas(soft, stiff):
    """(kappa_soft, kappa_stiff) of a pair that is one case and seed at two stiffnesses; exit 2 otherwise."""
    (a, seed_a), (b, seed_b) = effective_case(soft), effective_case(stiff)
    problems = [] if seed_a == seed_b else ["seeds %d and %d" % (seed_a, seed_b)]
    for k in sorted(set(a) | set(b)):
        if k in ADDED_LATER and (k not in a or k not in b):
            continue
        if k not in MAY_DIFFER and a.get(k) != b.get(k):
            problems.append("%s: %s against %s" % (k, a.get(k), b.get(k)))
    k1, k2 = float(a["contact.kappa"]), float(b["contact.kappa"])
    if not k2 > k1:
        problems.append("contact.kappa %g is not above %g" % (k2, k1))
    if problems:
        sys.stderr.write("rigid_limit: %s and %s are not one run at two stiffnesses:\n  %s\n" % (
            soft, stiff, "\n  ".join(problems)))
        sys.exit(2)
    return k1, k2


def load_planar(path):
    with h5py.File(path, "r") as f:
        g = f["fields/planar"]
        return {k: np.asarray(g[k][:]) for k in g if isinstance(g[k], h5py.Dataset)}


def rigid_temperatures(soft, stiff, k1, k2, b):
    """The rigid-limit temperatures at the stiff run's planes: {name: (values, errors, extrapolated,
    status)}. values and errors are what the copy stores: the extrapolation where it is resolved,
    0 elsewhere (the fit leaves out points whose temperature is not positive; cg's cut flags are
    left alone, since the readers accept only cg's). extrapolated is the raw value at every kept
    plane (NaN where the soft run has no bins), status per plane: RESOLVED, NO_SOFT_BINS,
    NOT_RESOLVED, or CUT (cut by cg already)."""
    a = (k1 / k2) ** b
    out = {}
    for name in TEMPERATURES:
        if name not in stiff or name not in soft:
            continue
        values, errors = stiff[name].copy(), stiff[name + "_error"].copy()
        extrapolated = np.full(len(values), np.nan)
        status = np.full(len(values), CUT, dtype=np.int8)
        soft_at = reference_at_I(soft, stiff, name)   # the soft run's value at each stiff plane's I
        for k in np.flatnonzero(stiff["cut"] == 0):
            if not np.isfinite(soft_at[k]):
                status[k] = NO_SOFT_BINS
                values[k] = errors[k] = 0.0
                continue
            t2 = stiff[name][k]
            r = t2 / soft_at[k]
            e = stiff[name + "_error"][k] / t2 if t2 > 0 else float("inf")
            rigid = t2 * (1 - a / r) / (1 - a)
            err = t2 * math.sqrt(e * e + (a * e / r) ** 2) / (1 - a)
            extrapolated[k] = rigid
            if rigid >= 2 * err:
                status[k] = RESOLVED
                values[k], errors[k] = rigid, err
            else:
                status[k] = NOT_RESOLVED
                values[k] = errors[k] = 0.0
        out[name] = (values, errors, extrapolated, status)
    return out


def rigid_copy(stiff_path, dst, temperatures, note):
    """A scratch copy of stiff_path at dst with the temperatures replaced."""
    values = {}
    for name, (v, e, _, _) in temperatures.items():
        values[name], values[name + "_error"] = v, e
    ff.write_scratch_copy(stiff_path, dst, "rigid_limit", note, values)


def run_label(path):
    """'S3-16 seed 2' from .../S3-16-2d-mup0.4-shear_gravity.seed2.fields.h5: a row can be paired
    once per seed, so the legend names both."""
    name = os.path.basename(path)
    row = re.match(r"S\d-\d+", name)
    seed = re.search(r"\.seed(\d+)\.", name)
    return "%s seed %s" % (row.group(0), seed.group(1)) if row and seed else name


def plot_ratios(curves, a, png):
    """Theta_rigid / Theta_stiff against I, one colour per pair; open circles: the planes the
    extrapolation leaves out as not resolved, at the ratio they would have had (at the bottom edge
    where it is not positive); planes outside the soft run's I range are not drawn."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from figure_output import save_png
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for j, (name, k1, k2, I, ratio, kept, dropped) in enumerate(curves):
        ax.plot(I[kept], ratio[kept], ".", ms=4, color="C%d" % j, label="%s (%g -> %g)" % (name, k1, k2))
        shown = dropped & np.isfinite(ratio)
        ax.plot(I[shown], np.clip(ratio[shown], 0.02, None), "o", ms=4, mfc="none", color="C%d" % j)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xlabel("I (the stiff run's)")
    ax.set_ylabel("%s_rigid / %s of the stiff run" % (a.theta, a.theta))
    ax.set_title("Rigid-limit extrapolation, %s - %s_rigid ~ kappa^-%g (open: not resolved, left out)" % (
        a.theta, a.theta, a.b), fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    save_png(fig, png)


def main():
    argv, fit_options = split_fit_options(sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--family", required=True)
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--b", type=float, default=0.5, help="the exponent of the soft part, Theta - Theta_rigid ~ kappa^-b")
    ap.add_argument("--pair", action="append", default=[], help="SOFT.fields.h5=STIFF.fields.h5")
    ap.add_argument("--theta", default="Theta", choices=TEMPERATURES,
                    help="the temperature of the table, the figure and the fits")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--no-fit", action="store_true", help="write the copies and their table only")
    ap.add_argument("--rigid-fit-only", action="store_true",
                    help="fit only the rigid-limit copies (another --b on the same runs: the stiff fit is the same)")
    ap.add_argument("fields", nargs="*")
    a = ap.parse_args(argv)
    if not a.pair:
        refuse("no --pair SOFT=STIFF")
    pairs = []
    for spec in a.pair:
        soft_path, _, stiff_path = spec.partition("=")
        if not soft_path or not stiff_path:
            refuse("--pair %s: expected SOFT=STIFF" % spec)
        pairs.append((soft_path, stiff_path))
    missing = [p for pair in pairs for p in pair if not os.path.isfile(p)] + [p for p in a.fields if not os.path.isfile(p)]
    if missing:
        refuse("no such fields file: %s" % ", ".join(missing))
    os.makedirs(a.out, exist_ok=True)
    stiff_files, rigid_files, curves = [], [], []
    print("pair | kappa | planes kept: stiff, rigid limit | %s_rigid / %s_stiff, median (planes) at I < 1e-3, "
          "1e-3 to 1e-2, > 1e-2" % (a.theta, a.theta))
    for soft_path, stiff_path in pairs:
        k1, k2 = pair_kappas(soft_path, stiff_path)
        soft, stiff = load_planar(soft_path), load_planar(stiff_path)
        temps = rigid_temperatures(soft, stiff, k1, k2, a.b)
        dst = os.path.join(a.out, os.path.basename(stiff_path)[:-len(".fields.h5")] + ".rigid.fields.h5")
        note = "scratch copy of %s: Theta, Theta_centre, Theta_collective extrapolated to rigid contacts from %s " \
               "(kappa %g) and this run (kappa %g), Theta - Theta_rigid ~ kappa^-%g (workflow/rigid_limit.py)" % (
                   os.path.basename(stiff_path), os.path.basename(soft_path), k1, k2, a.b)
        rigid_copy(stiff_path, dst, temps, note)
        stiff_files.append(stiff_path)
        rigid_files.append(dst)
        _, _, extrapolated, status = temps[a.theta]
        both = status == RESOLVED
        ratio_all = extrapolated / stiff[a.theta]
        curves.append((run_label(stiff_path), k1, k2, stiff["I"], ratio_all,
                       both, status == NOT_RESOLVED))
        ratio = ratio_all[both]
        I = stiff["I"][both]
        cells = []
        for lo, hi in ((0, 1e-3), (1e-3, 1e-2), (1e-2, np.inf)):
            sel = (I >= lo) & (I < hi)
            cells.append("%.2f (%d)" % (np.median(ratio[sel]), sel.sum()) if sel.any() else "-")
        print("%s | %g -> %g | %d, %d | %s" % (os.path.basename(stiff_path), k1, k2, int(np.sum(stiff["cut"] == 0)),
                                               int(both.sum()), " | ".join(cells)))
    plot_ratios(curves, a, os.path.join(a.out, "rigid-over-stiff.png"))
    if a.no_fit:
        return
    if fit_options is DEFAULT_FIT_OPTIONS:   # the defaults fit the paper's Theta: fit the one extrapolated
        fit_options = [a.theta if prev == "--theta" else o for prev, o in zip([None] + fit_options, fit_options)]
    if not a.rigid_fit_only:
        p_as_is = run_fit(a.build, a.family, a.fields + stiff_files, fit_options, os.path.join(a.out, "stiff.json"))
    p_rigid = run_fit(a.build, a.family, a.fields + rigid_files, fit_options, os.path.join(a.out, "rigid.json"))
    print("fit | p, chi^2 of f | p, fit-free")
    if not a.rigid_fit_only:
        print("stiff runs as they are | %s | %s" % (fmt(p_as_is[0]), fmt(p_as_is[1])))
    print("stiff runs in the rigid limit (b = %g) | %s | %s" % (a.b, fmt(p_rigid[0]), fmt(p_rigid[1])))


if __name__ == "__main__":
    main()
