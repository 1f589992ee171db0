#!/usr/bin/python3
"""Prices the shortcuts of the reduced preset (docs/speed-accuracy.md, "Shortcuts"):
one paper row run at several values of one shortcut, each coarse-grained in
situ, then a chart of what the shortcut does to mu, Theta and I at matched
planes against what it saves (CPU seconds per unit strain).

    price_shortcuts.py run  --study kappa --row S3-16 [--values 1e4,3e4,1e5] [--threads 1]
    price_shortcuts.py plot --study kappa --row S3-16
    price_shortcuts.py keep --study kappa --row S3-16   # unfinished variants' checkpoints into results/
    price_shortcuts.py adopt --study kappa --row S3-18 --values 1e5 --n-out 3600 \
        --fields results/reduced-2d-mup0.4-stiff/fields/S3-18-2d-mup0.4-shear_gravity.seed1.fields.h5
    price_shortcuts.py run  --study Lx --row S3-03 --n-out 1200   # a slow row: more outputs than the case file's 200

Studies (the reduced case file of the row is the base; docs/speed-accuracy.md):
  kappa  contact.kappa, with delta_n scaled so that every output spans the
         paper's simulated time (delta_n = round(paper delta_n sqrt(kappa / 3.2e6)));
         values above --short-above run only --short-outputs outputs.
  Lx     system.Lx, with n_particles scaled so that the layer keeps its height
         (n = round(paper n Lx / paper Lx)).
  n_out  run.n_out, the number of outputs delta_n apart: the simulated time
         of production (the paper's N_out is the reference; the reduced case
         files cap it at 200). The cost panel shows the run's CPU seconds,
         since every output costs the same.

--seed N (N > 1) puts a variant under ROW/seedN/; `plot` draws every
seed's variants against seed 1's reference (the largest value), so that a
value's scatter over seeds shows how much of its departure is noise.

`run` is resumable: a variant whose run file says finished is skipped, one
with a checkpoint is continued (dem-run --restart). Each finished variant
leaves, under results/shortcuts/STUDY/ROW/: VALUE.fields.h5 (cg --in-situ
--no-series, the small fields file), VALUE.json (steps, particles, CPU
seconds, production time). Run files and checkpoints stay in
runs/shortcuts/ (scratch); `keep` copies the checkpoint of every unfinished
variant to results/shortcuts/STUDY/ROW/checkpoints/ (commit it), and `run`
on a fresh clone continues from there. `plot` reads only the committed
results.

`adopt` takes a finished campaign run as a variant instead of running it
again: a run of a preset that is the study's variant (the same reduced case
file, seed and every key the study sets; only run.checkpoint_every may
differ) already measured what the variant would. Its fields file
(results/PRESET/fields/STEM.fields.h5) is copied, and its run record
(results/PRESET/runs/STEM.json, beside it) gives the steps and time step.
The campaign does not time its runs, so an adopted variant's cpu_seconds is
null and the cost panel leaves it out; the study's own runs price the value.
Any other difference in the effective case is refused (exit 2, naming the
key).

Needs /usr/bin/python3 with h5py, numpy, matplotlib; dem-run and cg from --build.
"""
import argparse
import configparser
import glob
import json
import math
import os
import resource
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

PAPER_KAPPA = 3.2e6
RESULTS = os.path.join(ROOT, "results", "shortcuts")   # --results moves it (the tests write elsewhere)
DEFAULT_VALUES = {"kappa": "1e4,3e4,1e5,3.2e6", "Lx": "20,40,80,160", "n_out": "50,200,800,3600"}


def case_file(kind, row):
    hits = sorted(glob.glob(os.path.join(ROOT, "cases", kind, row + "-*.ini")))
    if len(hits) != 1:
        sys.exit("price_shortcuts: no single %s case for row %s (found %d)" % (kind, row, len(hits)))
    return hits[0]


def ini(path):
    c = configparser.ConfigParser(inline_comment_prefixes=("#",))
    c.read(path)
    return c


def value_name(v):
    return ("%g" % v).replace("+", "")


def variant_sets(study, value, row, a):
    """The --set overrides of one variant, and its output count."""
    paper = ini(case_file("paper", row))
    reduced = ini(case_file("reduced", row))
    # The reduced case files cap the outputs at 200; --n-out restores more,
    # which a slow row needs (S3-03 shears by 0.9 strain units in 200 outputs,
    # short of the coarse-graining's "total shear >= 1" cut).
    n_out = a.n_out if a.n_out else int(reduced["run"]["n_out"])
    sets = ["run.checkpoint_every=0"]   # 0: about 20 checkpoints over the run (dem-run --print-params)
    if study == "kappa":
        delta_n = max(1, round(int(paper["run"]["delta_n"]) * math.sqrt(value / PAPER_KAPPA)))
        sets += ["contact.kappa=%g" % value, "run.delta_n=%d" % delta_n]
        if value > a.short_above:
            n_out = min(n_out, a.short_outputs)
    elif study == "Lx":
        n = round(int(paper["system"]["n_particles"]) * value / float(paper["system"]["Lx"]))
        sets += ["system.Lx=%g" % value, "system.n_particles=%d" % n]
    elif study == "n_out":
        n_out = int(value)
    else:
        sys.exit("price_shortcuts: unknown study %s" % study)
    sets.append("run.n_out=%d" % n_out)
    return sets


def run_finished(path):
    import h5py
    try:
        with h5py.File(path, "r") as f:
            return bool(f["run"].attrs.get("finished", 0))
    except (OSError, KeyError):
        return False


def study_dirs(study, row, seed):
    """(results folder, scratch folder) of a study's variants: ROW/ for seed 1, ROW/seedN/ for another seed."""
    tail = [study, row] + ([] if seed == 1 else ["seed%d" % seed])
    return os.path.join(RESULTS, *tail), os.path.join(ROOT, "runs", "shortcuts", *tail)


def run_variant(study, row, value, a):
    out_dir, work = study_dirs(study, row, a.seed)
    os.makedirs(out_dir, exist_ok=True)
    os.makedirs(work, exist_ok=True)
    name = value_name(value)
    prefix = os.path.join(work, name)
    record = os.path.join(out_dir, name + ".json")
    if os.path.exists(record):
        print("price_shortcuts: %s %s = %s done already" % (row, study, name), flush=True)
        return
    sets = variant_sets(study, value, row, a)
    cmd = [os.path.join(a.build, "dem", "dem-run"), case_file("reduced", row), "--seed", str(a.seed), "-q",
           "--threads", str(a.threads), "-o", prefix]
    for s in sets:
        cmd += ["--set", s]
    kept = os.path.join(out_dir, "checkpoints", name + ".ckpt.h5")
    if not os.path.exists(prefix + ".ckpt.h5") and os.path.exists(kept):
        shutil.copyfile(kept, prefix + ".ckpt.h5")   # a run started elsewhere: continue it
        if os.path.exists(kept[:-8] + ".cpu_seconds"):
            shutil.copyfile(kept[:-8] + ".cpu_seconds", prefix + ".cpu_seconds")
    spent = 0.0
    spent_file = prefix + ".cpu_seconds"
    if os.path.exists(spent_file):
        spent = float(open(spent_file).read())
    if not run_finished(prefix + ".run.h5"):
        cmd += ["--restart"] if os.path.exists(prefix + ".ckpt.h5") else ["--overwrite"]
        print("price_shortcuts: " + " ".join(cmd), flush=True)
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        rc = subprocess.call(cmd)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        spent += (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        with open(spent_file, "w") as fh:
            fh.write("%.3f\n" % spent)
        if rc != 0:
            sys.exit("price_shortcuts: dem-run failed (exit %d)" % rc)
    fields = os.path.join(out_dir, name + ".fields.h5")
    subprocess.check_call([os.path.join(a.build, "coarsegrain", "cg"), "--in-situ", "--no-series",
                           prefix + ".run.h5", "-o", fields], stdout=subprocess.DEVNULL)
    import h5py
    with h5py.File(prefix + ".run.h5", "r") as f:
        r = f["run"].attrs
        dt, delta_n, outputs = float(r["dt"]), int(r["delta_n"]), int(r["outputs_written"])
        steps = int(f["timeseries/step"][-1])
        fingerprint = r["fingerprint"]
        fingerprint = fingerprint.decode() if isinstance(fingerprint, bytes) else str(fingerprint)
    with h5py.File(prefix + ".ckpt.h5", "r") as f:
        particles = int(f["particles/x"].shape[0])
    info = dict(row=row, study=study, value=value, sets=sets, seed=a.seed, threads=a.threads,
                cpu_seconds=round(spent, 2), steps=steps, particles=particles, dt=dt, delta_n=delta_n,
                outputs=outputs, production_time=outputs * delta_n * dt, fingerprint=fingerprint,
                case=os.path.relpath(case_file("reduced", row), ROOT))
    tmp = record + ".part"
    with open(tmp, "w") as fh:
        json.dump(info, fh, indent=1)
    os.replace(tmp, record)
    for stale in (kept, kept[:-8] + ".cpu_seconds"):
        if os.path.exists(stale):
            os.remove(stale)
    print("price_shortcuts: %s %s = %s: %.0f CPU s, %d steps, %d particles" % (
        row, study, name, spent, steps, particles), flush=True)


def effective_case(fields_path):
    """The fields file's effective case with lower-case keys (as configparser reads the case
    file's), and its seed."""
    import h5py
    import fields_file as ff
    with h5py.File(fields_path, "r") as f:
        return {k.lower(): v for k, v in ff.effective_keys(f).items()}, int(ff.read_case(f)["seed"])


def same_value(a, b):
    try:
        return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=0.0)
    except ValueError:
        return a == b


def adoption_mismatches(study, row, value, fields_path, a):
    """Why a campaign run's fields file is not the study's variant VALUE (empty: it is).

    The variant is the reduced case file with the study's --set overrides;
    every key the case file or the overrides name must match the run's
    effective case, except run.checkpoint_every (when a run checkpoints
    does not change what it computes: dem-run's restart tests)."""
    effective, seed = effective_case(fields_path)
    expected = {}
    for section in ini(case_file("reduced", row)).items():
        name, keys = section
        for k, v in keys.items():
            expected["%s.%s" % (name, k)] = v
    for s in variant_sets(study, value, row, a):
        k, v = s.split("=", 1)
        expected[k.lower()] = v
    expected.pop("run.checkpoint_every", None)
    problems = []
    if seed != a.seed:
        problems.append("seed is %d, the study's is %d" % (seed, a.seed))
    for k in sorted(expected):
        if k not in effective:
            problems.append("%s is not in the run's effective case" % k)
        elif not same_value(effective[k], expected[k]):
            problems.append("%s = %s, the variant's is %s" % (k, effective[k], expected[k]))
    return problems


def adopt(study, row, value, fields_path, a):
    out_dir, _ = study_dirs(study, row, a.seed)
    name = value_name(value)
    problems = adoption_mismatches(study, row, value, fields_path, a)
    if problems:
        sys.stderr.write("price_shortcuts: %s is not the %s = %s variant of %s:\n  %s\n" % (
            fields_path, study, name, row, "\n  ".join(problems)))
        sys.exit(2)
    record_path = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(fields_path))), "runs",
                               os.path.basename(fields_path)[:-len(".fields.h5")] + ".json")
    if not os.path.exists(record_path):
        sys.exit("price_shortcuts: %s: no run record %s beside it" % (fields_path, record_path))
    run = json.load(open(record_path))
    effective, _ = effective_case(fields_path)
    os.makedirs(out_dir, exist_ok=True)
    fields = os.path.join(out_dir, name + ".fields.h5")
    shutil.copyfile(fields_path, fields + ".part")
    os.replace(fields + ".part", fields)
    info = dict(row=row, study=study, value=value, sets=variant_sets(study, value, row, a), seed=a.seed,
                threads=None, cpu_seconds=None, steps=int(run["steps"]),
                particles=int(effective["system.n_particles"]), dt=float(run["dt"]),
                delta_n=int(run["delta_n"]), outputs=int(run["outputs"]),
                production_time=int(run["outputs"]) * int(run["delta_n"]) * float(run["dt"]),
                fingerprint=run["fingerprint"], case=os.path.relpath(case_file("reduced", row), ROOT),
                adopted_from=os.path.relpath(os.path.abspath(fields_path), ROOT))
    record = os.path.join(out_dir, name + ".json")
    with open(record + ".part", "w") as fh:
        json.dump(info, fh, indent=1)
    os.replace(record + ".part", record)
    print("price_shortcuts: %s %s = %s adopted from %s" % (row, study, name, info["adopted_from"]), flush=True)


def keep(study, row, seed):
    """Copies the checkpoint of every unfinished variant into results/ (to commit)."""
    results, work = study_dirs(study, row, seed)
    out_dir = os.path.join(results, "checkpoints")
    for ckpt in sorted(glob.glob(os.path.join(work, "*.ckpt.h5"))):
        name = os.path.basename(ckpt)[:-len(".ckpt.h5")]
        if name.endswith(".prev") or os.path.exists(os.path.join(os.path.dirname(out_dir), name + ".json")):
            continue
        os.makedirs(out_dir, exist_ok=True)
        shutil.copyfile(ckpt, os.path.join(out_dir, name + ".ckpt.h5.part"))
        os.replace(os.path.join(out_dir, name + ".ckpt.h5.part"), os.path.join(out_dir, name + ".ckpt.h5"))
        spent = os.path.join(work, name + ".cpu_seconds")
        if os.path.exists(spent):
            shutil.copyfile(spent, os.path.join(out_dir, name + ".cpu_seconds"))
        print("price_shortcuts: kept %s" % os.path.join(out_dir, name + ".ckpt.h5"))


def load_variant(out_dir, name):
    import numpy as np
    import fields_file as ff
    import h5py
    info = json.load(open(os.path.join(out_dir, name + ".json")))
    with h5py.File(os.path.join(out_dir, name + ".fields.h5"), "r") as f:
        g = ff.planar_group(f)
        keys = ("z", "mu", "I", "Theta", "Theta_centre", "Theta_collective", "gamma_dot", "cut", "mu_error",
                "I_error", "Theta_error")
        d = {k: np.asarray(g[k][:]) for k in keys if k in g}
    return info, d


def reference_at_I(ref, d, key, bin_decades=0.1, min_per_bin=3):
    """The reference's key at the I of each of d's planes (NaN where d's plane
    is not kept or lies outside the reference's binned I range).

    Matched planes compare the same height, which in a slow, wandering flow
    (S3-03's shear rate moves across the layer from run to run) mixes the
    shortcut's effect with where the shear happened to sit. What the collapse
    sees is q against I, so this compares there: the reference's kept planes
    binned in log I (bin_decades wide; bins with at least min_per_bin
    planes), the median log q of each bin interpolated linearly in log I
    (when all planes fall in one bin: its median, over the reference's
    interquartile range of I)."""
    import numpy as np
    def kept(v):
        return (v["cut"] == 0) & np.isfinite(v[key]) & (v[key] > 0) & np.isfinite(v["I"]) & (v["I"] > 0)
    out = np.full(len(d["I"]), np.nan)
    r, m = kept(ref), kept(d)
    if r.sum() < 2 * min_per_bin or m.sum() == 0:
        return out
    lx, lq = np.log10(ref["I"][r]), np.log10(ref[key][r])
    edges = np.arange(lx.min(), lx.max() + bin_decades, bin_decades)
    which = np.digitize(lx, edges)
    centres, values = [], []
    for b in np.unique(which):
        sel = which == b
        if sel.sum() >= min_per_bin:
            centres.append(np.median(lx[sel]))
            values.append(np.median(lq[sel]))
    idx = np.flatnonzero(m)
    x = np.log10(d["I"][idx])
    if len(centres) < 2:
        # A homogeneous flow (fast simple shear) whose planes all share one
        # I within a bin: compare with the reference's median over its
        # interquartile range of I.
        lo, hi = np.percentile(lx, [25, 75])
        inside = (x >= lo) & (x <= hi)
        out[idx[inside]] = 10.0 ** np.median(lq)
        return out
    inside = (x >= centres[0]) & (x <= centres[-1])
    out[idx[inside]] = 10.0 ** np.interp(x[inside], centres, values)
    return out


def ratios_at_matched_I(ref, d, key, bin_decades=0.1, min_per_bin=3):
    """q / q_ref at the same I (reference_at_I), over d's kept planes inside
    the reference's I range. Returns (I, ratio) over those planes (empty
    arrays when there is nothing to compare)."""
    import numpy as np
    at = reference_at_I(ref, d, key, bin_decades, min_per_bin)
    ok = np.isfinite(at)
    return d["I"][ok], d[key][ok] / at[ok]


def value_at_I(d, key, I_centre, half_width_decades=0.25, min_planes=4):
    """q at I = I_centre from d's kept planes within half_width_decades of it:
    a straight line through log q against log I there, evaluated at the
    centre (a median would depend on how the planes spread over the window,
    which differs between variants). NaN with fewer than min_planes planes
    or when they span under a fifth of the window."""
    import numpy as np
    m = (d["cut"] == 0) & np.isfinite(d[key]) & (d[key] > 0) & np.isfinite(d["I"]) & (d["I"] > 0)
    x = np.log10(d["I"][m]) - math.log10(I_centre)
    y = np.log10(d[key][m])
    inside = np.abs(x) <= half_width_decades
    if inside.sum() < min_planes or np.ptp(x[inside]) < 0.4 * half_width_decades:
        return float("nan")
    slope, intercept = np.polyfit(x[inside], y[inside], 1)
    return float(10.0 ** intercept)


CONVERGENCE_I = (1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1)


def convergence_figure(study, row, variants, out_dir):
    """Theta and mu at fixed I against the shortcut's value, seed 1's variants
    joined by lines and other seeds as crosses: whether a quantity stops
    moving as the shortcut is removed (the rigid limit, for kappa), which the
    ratios to the reference cannot show. Returns {I: {key: [value per variant]}}."""
    import matplotlib.pyplot as plt
    import numpy as np
    from figure_output import save_png
    keys = [k for k in ("Theta", "Theta_collective", "mu") if all(k in d for _, d in variants)]
    fig, axes = plt.subplots(1, len(keys), figsize=(5.2 * len(keys), 4.2), squeeze=False)
    table = {}
    values = np.array([info["value"] for info, _ in variants])
    seeds = np.array([info.get("seed", 1) for info, _ in variants])
    for axis, key in zip(axes[0], keys):
        for j, I in enumerate(CONVERGENCE_I):
            q = np.array([value_at_I(d, key, I) for _, d in variants])
            table.setdefault("%g" % I, {})[key] = [None if not np.isfinite(v) else v for v in q]
            first = (seeds == 1) & np.isfinite(q)
            if first.sum() == 0:
                continue
            order = np.argsort(values[first])
            axis.plot(values[first][order], q[first][order], "o-", color="C%d" % j, label="I = %g" % I)
            other = (seeds != 1) & np.isfinite(q)
            if other.any():
                axis.plot(values[other], q[other], "x", color="C%d" % j)
        axis.set_xscale("log")
        axis.set_yscale("log" if key != "mu" else "linear")
        axis.set_xlabel(study)
        axis.set_ylabel(key + " at fixed I")
        axis.set_title({"Theta": "Theta (the paper's) at fixed I", "Theta_collective": "Theta + collective part at fixed I",
                        "mu": "mu at fixed I"}[key], fontsize=10)
    if axes[0][0].get_legend_handles_labels()[0]:   # nothing drawn when no I window has planes (a homogeneous flow)
        axes[0][0].legend(fontsize=7)
    fig.suptitle("%s: does the %s shortcut's effect stop? (lines: seed 1; crosses: other seeds; from a line fit of "
                 "log q against log I over +-0.25 decade)" % (row, study), fontsize=9)
    fig.tight_layout()
    save_png(fig, os.path.join(out_dir, "%s-%s-convergence.png" % (row, study)))
    # The same as a table: seed 1's values at each I, and between neighbouring
    # values the local exponent d ln q / d ln value (0: the quantity no longer
    # moves; -0.5 for Theta: it falls as the contact time sqrt(m / kappa)).
    first = np.flatnonzero(seeds == 1)
    first = first[np.argsort(values[first])]
    print("%s %s at fixed I (seed 1; in brackets the local exponent d ln q / d ln %s to the next value)" % (row, study, study))
    for key in keys:
        print("  %s: I | %s" % (key, " | ".join("%s = %g" % (study, values[k]) for k in first)))
        for I in CONVERGENCE_I:
            q = table["%g" % I][key]
            cells = []
            for j, k in enumerate(first):
                cell = "-" if q[k] is None else "%.4g" % q[k]
                if j + 1 < len(first) and q[k] is not None and q[first[j + 1]] is not None:
                    slope = math.log(q[first[j + 1]] / q[k]) / math.log(values[first[j + 1]] / values[k])
                    cell += " (%+.2f)" % slope
                cells.append(cell)
            print("    %g | %s" % (I, " | ".join(cells)))
    if study == "kappa" and len(first) >= 3:
        print("%s: the soft-contact part, q = q_rigid + C kappa^-b at each I over seed 1's values "
              "(b = 1/2: the contact time; b free when there are four or more values)" % row)
        for key in keys:
            if key == "mu":
                continue
            for I in CONVERGENCE_I:
                q = table["%g" % I][key]
                have = [k for k in first if q[k] is not None]
                if len(have) < 3:
                    continue
                fits = [rigid_limit_fit([values[k] for k in have], [q[k] for k in have], 0.5)]
                if len(have) >= 4:
                    fits.append(min((rigid_limit_fit([values[k] for k in have], [q[k] for k in have], b)
                                     for b in np.arange(0.05, 2.001, 0.05)), key=lambda f: f["rms"]))
                print("  %s at I = %g: %s" % (key, I, "; ".join(
                    "b = %.2f: q_rigid = %.3g, soft part at kappa = %g: %.0f%%, rms %.1f%%" % (
                        f["b"], f["rigid"], values[have[0]], 100 * f["soft_fraction"][0], 100 * f["rms"]) for f in fits)))
    return table


def rigid_limit_fit(kappas, q, b):
    """Least squares of q = q_rigid + C kappa^-b in relative terms (each point
    weighted by 1/q^2): q_rigid, C, the soft part's share C kappa^-b / q at
    each kappa, and the rms relative residual."""
    import numpy as np
    k, y = np.asarray(kappas, float), np.asarray(q, float)
    A = np.vstack([np.ones_like(k), k ** -b]).T / y[:, None]
    (rigid, C), *_ = np.linalg.lstsq(A, np.ones_like(y), rcond=None)
    model = rigid + C * k ** -b
    return dict(b=b, rigid=float(rigid), C=float(C), soft_fraction=list(C * k ** -b / y),
                rms=float(np.sqrt(np.mean((model / y - 1) ** 2))))


def label_narrow_log_axis(axis, ticks=4):
    """Plain labels at a few log-spaced ticks on a log x axis spanning under a
    decade (a simple shear's I), where matplotlib's minor labels overlap."""
    import numpy as np
    from matplotlib.ticker import FixedLocator, NullFormatter, NullLocator
    lo, hi = axis.get_xlim()
    if lo <= 0 or hi / lo >= 10:
        return
    axis.xaxis.set_major_locator(FixedLocator(np.geomspace(lo, hi, ticks + 2)[1:-1]))
    axis.xaxis.set_major_formatter(lambda v, _pos: "%.3g" % v)
    axis.xaxis.set_minor_locator(NullLocator())
    axis.xaxis.set_minor_formatter(NullFormatter())


def plot(study, row, a):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from figure_output import save_png
    out_dir = os.path.join(RESULTS, study, row)
    def is_value(name):
        try:
            float(name)
            return True
        except ValueError:   # the summary file
            return False
    names = sorted((n for n in (os.path.basename(p)[:-5] for p in glob.glob(os.path.join(out_dir, "*.json")))
                    if is_value(n)), key=float)
    if len(names) < 2:
        sys.exit("price_shortcuts: fewer than two finished variants in %s" % out_dir)
    variants = [load_variant(out_dir, n) for n in names]
    ref_info, ref = variants[-1]   # the reference: the largest value (the paper's, or nearest to it)
    ref_name = names[-1]
    labels = ["%s = %s" % (study, n) for n in names]
    # Other seeds (ROW/seedN/, `run --seed N`), against the same reference: a
    # value's scatter over seeds says how much of its departure is noise.
    for seed_dir in sorted(glob.glob(os.path.join(out_dir, "seed[0-9]*"))):
        for n in sorted((os.path.basename(p)[:-5] for p in glob.glob(os.path.join(seed_dir, "*.json"))), key=float):
            variants.append(load_variant(seed_dir, n))
            names.append(n)
            labels.append("%s = %s, %s" % (study, n, os.path.basename(seed_dir).replace("seed", "seed ")))
    # Three temperatures (docs/coarse-graining.md, "Theta definitions"): the
    # paper's (about the plane mean), about the mean at each particle's own
    # centre, and with the plane mean's own variance over snapshots added.
    fig, axes = plt.subplots(2, 4, figsize=(18, 7.5))
    panels = [(key, axis) for key, axis in (("mu", axes[0, 0]), ("Theta", axes[0, 1]), ("Theta_centre", axes[0, 2]),
                                            ("I", axes[1, 0]), ("Theta_collective", axes[1, 1]))
              if key in ref]
    at_I_panels = (("Theta", axes[0, 3]), ("mu", axes[1, 2]))   # at matched I, not matched planes
    cost_axis = axes[1, 3]
    for key, axis in (("Theta_centre", axes[0, 2]), ("Theta_collective", axes[1, 1])):
        if key not in ref:   # a fields file written before that definition existed
            axis.set_visible(False)
    rows = []
    for (info, d), name, label in zip(variants, names, labels):
        # Matched planes: the same z (the same layer height in every variant), kept in both.
        zr = np.round(ref["z"], 6)
        idx = {z: k for k, z in enumerate(zr)}
        m = [(k, idx[z]) for k, z in enumerate(np.round(d["z"], 6)) if z in idx]
        k = np.array([p for p, q in m if d["cut"][p] == 0 and ref["cut"][q] == 0], dtype=int)
        q = np.array([q for p, q in m if d["cut"][p] == 0 and ref["cut"][q] == 0], dtype=int)
        strain = info["production_time"] * float(np.median(d["gamma_dot"][d["cut"] == 0])) if np.any(d["cut"] == 0) else float("nan")
        # An adopted variant (a campaign run) has no measured cost: NaN, left out of the cost panel.
        cost = info["cpu_seconds"] / strain if info["cpu_seconds"] and strain > 0 else float("nan")
        row_out = dict(value=info["value"], seed=info.get("seed", 1), planes_kept=int(np.sum(d["cut"] == 0)), matched=int(len(k)),
                       cpu_seconds=info["cpu_seconds"], strain=strain, cpu_per_strain=cost)
        for key, axis in panels:
            if len(k) == 0 or key not in d:
                continue
            ratio = d[key][k] / ref[key][q]
            axis.plot(ref["I"][q], ratio, ".", ms=3, label=label)
            row_out[key + "_ratio_median"] = float(np.median(ratio))
            row_out[key + "_ratio_iqr"] = [float(np.percentile(ratio, 25)), float(np.percentile(ratio, 75))]
        # The same quantities at matched I (ratios_at_matched_I): what moves a
        # point off the collapse's curve rather than along it.
        for key in ("mu", "Theta", "Theta_centre", "Theta_collective"):
            if key in d and key in ref:
                I_at, at_I = ratios_at_matched_I(ref, d, key)
                for panel_key, axis in at_I_panels:
                    if panel_key == key and len(at_I):
                        axis.plot(I_at, at_I, ".", ms=3, label=label)
                if len(at_I):
                    row_out[key + "_at_I_ratio_median"] = float(np.median(at_I))
                    row_out[key + "_at_I_ratio_iqr"] = [float(np.percentile(at_I, 25)), float(np.percentile(at_I, 75))]
                    row_out["matched_I"] = int(len(at_I))
        rows.append(row_out)
    for key, axis in panels:
        axis.set_xscale("log")
        label_narrow_log_axis(axis)
        axis.axhline(1.0, color="k", lw=0.8)
        axis.set_xlabel("I (reference, %s = %s)" % (study, ref_name))
        axis.set_ylabel("%s / %s at %s = %s" % (key, key, study, ref_name))
        axis.set_title("%s at matched planes" % {"Theta": "Theta (the paper's)", "Theta_centre": "Theta (own-centre mean)",
                                                 "Theta_collective": "Theta + collective part"}.get(key, key), fontsize=10)
        axis.legend(fontsize=7)
    for key, axis in at_I_panels:
        axis.set_xscale("log")
        label_narrow_log_axis(axis)
        axis.axhline(1.0, color="k", lw=0.8)
        axis.set_xlabel("I (the variant's own)")
        axis.set_ylabel("%s / %s at %s = %s, same I" % (key, key, study, ref_name))
        axis.set_title("%s at matched I" % ("Theta (the paper's)" if key == "Theta" else key), fontsize=10)
        axis.legend(fontsize=7)
    first = [r for r in rows if r["seed"] == ref_info.get("seed", 1)]
    cost_key = "cpu_seconds" if study == "n_out" else "cpu_per_strain"
    def cost_of(r):
        return float("nan") if r[cost_key] is None else r[cost_key]
    cost_axis.plot([r["value"] for r in first], [cost_of(r) for r in first], "o-")
    others = [r for r in rows if r["seed"] != ref_info.get("seed", 1)]
    if others:
        cost_axis.plot([r["value"] for r in others], [cost_of(r) for r in others], "x", color="C0",
                       label="cost, other seeds")
        cost_axis.legend(fontsize=7)
    cost_axis.set_xscale("log")
    if any(math.isfinite(cost_of(r)) and cost_of(r) > 0 for r in rows):
        cost_axis.set_yscale("log")
    else:   # every variant adopted: nothing measured to draw
        cost_axis.text(0.5, 0.5, "no measured cost\n(adopted campaign runs)", transform=cost_axis.transAxes,
                       ha="center", va="center", fontsize=9)
    cost_axis.set_xlabel(study)
    cost_axis.set_ylabel("CPU s of the run (1 core)" if study == "n_out" else "CPU s per unit strain (1 core)")
    cost_axis.set_title("cost, and planes kept (right axis, open squares)")
    kept_axis = cost_axis.twinx()
    kept_axis.plot([r["value"] for r in first], [r["planes_kept"] for r in first], "s--", mfc="none", color="C1")
    kept_axis.set_ylabel("planes kept by the paper's cuts", color="C1")
    fig.suptitle("%s: the %s shortcut (reduced case otherwise; %s)" % (row, study, ref_info["case"]))
    fig.tight_layout()
    png = os.path.join(out_dir, "%s-%s.png" % (row, study))
    save_png(fig, png)
    at_I = convergence_figure(study, row, variants, out_dir)
    for k, r in enumerate(rows):   # rows[k] is variants[k]'s
        r["at_fixed_I"] = {I: {key: v[k] for key, v in by_key.items()} for I, by_key in at_I.items()}
    table = os.path.join(out_dir, "%s-%s.summary.json" % (row, study))
    with open(table + ".part", "w") as fh:
        json.dump(rows, fh, indent=1)
    os.replace(table + ".part", table)
    for r in rows:
        print(json.dumps(r))
    print("price_shortcuts: wrote %s and %s" % (png, table))


def main():
    global RESULTS
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("command", choices=["run", "plot", "keep", "adopt"])
    ap.add_argument("--study", required=True, choices=sorted(DEFAULT_VALUES))
    ap.add_argument("--row", required=True, help="paper row, e.g. S3-16")
    ap.add_argument("--values", default=None, help="comma list (default: %s)" % DEFAULT_VALUES)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--short-above", type=float, default=1e5, help="kappa above which the run is short")
    ap.add_argument("--short-outputs", type=int, default=25, help="outputs of a short run")
    ap.add_argument("--n-out", type=int, default=0,
                    help="outputs of every variant of a kappa or Lx study (default: the reduced case file's)")
    ap.add_argument("--fields", default=None, help="adopt: the campaign run's fields file")
    ap.add_argument("--results", default=RESULTS, help="where the studies' results go (default: results/shortcuts)")
    a = ap.parse_args()
    RESULTS = os.path.abspath(a.results)
    if a.command == "adopt":
        if not a.fields or not a.values or "," in a.values:
            sys.exit("price_shortcuts: adopt needs --fields FILE and one --values VALUE")
        adopt(a.study, a.row, float(a.values), a.fields, a)
    elif a.command == "run":
        for v in (a.values or DEFAULT_VALUES[a.study]).split(","):
            run_variant(a.study, a.row, float(v), a)
    elif a.command == "keep":
        keep(a.study, a.row, a.seed)
    else:
        plot(a.study, a.row, a)


if __name__ == "__main__":
    main()
