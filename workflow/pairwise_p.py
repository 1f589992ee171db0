#!/usr/bin/python3
"""Which geometry pulls p where: the p implied by each pair of geometries at matched I.

    pairwise_p.py [--by geometry|row|run|file] [--rheology RHEOLOGY_JSON]
                  [--I-min A] [--I-max B] -o OUT.png POINTS_CSV...

The collapse mu Theta^p = f(I) says that two flows at the same I have the
same mu Theta^p. So where two geometries A and B reach the same I, their
difference in ln mu and ln Theta fixes p on its own, without any f:

    ln mu_A + p ln Theta_A = ln mu_B + p ln Theta_B
    =>  p_AB(I) = -(ln mu_A - ln mu_B) / (ln Theta_A - ln Theta_B).

A master-curve fit (fit's chi^2 of f) and the fit-free measure both weigh
such comparisons implicitly, over every pair of runs that overlap; this
script makes them explicit, so that a family whose geometries disagree
about p shows which pair wants which p, and at which I.

Input: the points a fit kept (fit's POINTS_CSV output, e.g.
results/collapse-2d-mup0.4/rheology.points.csv: one row per plane, with I,
mu, Theta and their errors, the geometry and the source file). The points
of one group (a geometry; with --by row a table row such as S3-03, its
seeds pooled; with --by run one run, row and seed; with --by file one run
of one preset, so that a variant such as a stiffer rerun is its own group:
its pair with the original then gives, at matched I, d ln mu and d ln Theta,
the variant's bias) are taken in windows of --window decades of I. In each window
the group's ln mu and ln Theta are evaluated at one common ln I for both
groups of a pair: a group whose points span less than --narrow decades
there (a homogeneous simple shear, say) by its mean, at its mean ln I; a
wider one by a straight-line fit in ln I, evaluated at that point (or at
the window's centre when neither is narrow). Without this, the slope of
mu(I) across a window would bias p_AB by about as much as the signal.

Errors: each evaluated value carries the larger of its regression standard
error and the points' own median relative error over sqrt(n). Neighbouring
planes of one run are correlated, so both underestimate the true error; the
pair's chi^2/dof at its best p says by how much, and the reported error of
a pair's p is inflated by sqrt(chi^2/dof) where that exceeds 1. A pair's
best p minimises sum_w (d_mu + p d_T)^2 / (s_mu^2 + p^2 s_T^2) over its
shared windows. Its leverage, sum_w d_T^2 / (s_mu^2 + p^2 s_T^2), says how
strongly it constrains p: a pair whose temperatures agree at the same I
(d_T ~ 0) constrains nothing, whatever its mu.

Beside the pairs, each group against the pooled rest ("A vs rest") says
which p that group alone would pull the family to.

--I-min and --I-max keep only the points with A <= I < B, so that a pair's
p can be read from the slow windows alone (where Theta departs from its
local value and p is decided) or the fast ones alone (where the Theta
contrast between geometries is small, and a percent's offset in mu moves
the implied p a lot).

Writes OUT.png (p_AB against I; the matrix of pair p values; the Theta
contrast d_T against I; ln mu against ln Theta at fixed I, where one p is
one straight line) and OUT.json beside it (every window, pair and slice).
Needs /usr/bin/python3 with numpy and matplotlib.
"""
import argparse
import csv
import itertools
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_output import save_png  # noqa: E402

P_GRID = np.round(np.arange(-0.5, 1.0 + 1e-9, 0.001), 6)


def row_of(source):
    """'.../S3-03-2d-mup0.4-simple_shear.seed1.fields.h5' -> 'S3-03'."""
    base = os.path.basename(source)
    parts = base.split("-")
    return "-".join(parts[:2]) if len(parts) >= 2 else base


def run_of(source):
    """'.../S3-03-2d-mup0.4-simple_shear.seed1.fields.h5' -> 'S3-03.seed1'."""
    base = os.path.basename(source)
    seed = [part for part in base.split(".") if part.startswith("seed")]
    return row_of(source) + ("." + seed[0] if seed else "")


def file_of(source):
    """'results/P/fields/S3-03-...seed1.fields.h5' -> 'P/S3-03.seed1': the run and
    the preset it belongs to, so that two variants of one run (a stiffer
    rerun, say) are two groups."""
    parts = source.replace("\\", "/").split("/")
    preset = parts[-3] if len(parts) >= 3 and parts[-2] == "fields" else os.path.dirname(source)
    return preset + "/" + run_of(source)


def read_points(paths, by, I_min=0.0, I_max=math.inf):
    """Every kept point of the given CSVs with I_min <= I < I_max, as arrays per group."""
    groups = {}
    for path in paths:
        with open(path, newline="") as fh:
            lines = [line for line in fh if not line.startswith("#")]
        reader = csv.DictReader(lines)
        needed = {"I", "mu", "mu_err", "Theta", "Theta_err", "geometry", "source"}
        missing = needed - set(reader.fieldnames or [])
        if missing:
            sys.exit(f"pairwise_p: {path}: missing columns {sorted(missing)} (is it fit's POINTS_CSV?)")
        for lineno, rec in enumerate(reader, start=3):
            try:
                I, mu, T = float(rec["I"]), float(rec["mu"]), float(rec["Theta"])
                mu_err, T_err = float(rec["mu_err"]), float(rec["Theta_err"])
            except ValueError:
                sys.exit(f"pairwise_p: {path}:{lineno}: a number column does not parse")
            if not (I > 0 and mu > 0 and T > 0):
                continue  # ln undefined; fit keeps none of these under its cuts anyway
            if not (I_min <= I < I_max):
                continue
            key = {"geometry": lambda r: r["geometry"], "row": lambda r: row_of(r["source"]),
                   "run": lambda r: run_of(r["source"]), "file": lambda r: file_of(r["source"])}[by](rec)
            g = groups.setdefault(key, {"lnI": [], "lnmu": [], "lnT": [], "rmu": [], "rT": []})
            g["lnI"].append(math.log(I))
            g["lnmu"].append(math.log(mu))
            g["lnT"].append(math.log(T))
            g["rmu"].append(mu_err / mu)
            g["rT"].append(T_err / T)
    return {k: {f: np.array(v) for f, v in g.items()} for k, g in groups.items()}


def pooled(groups, names):
    return {f: np.concatenate([groups[n][f] for n in names]) for f in groups[names[0]]}


def estimate_at(g, sel, x0, narrow):
    """(ln mu, s_mu, ln T, s_T) of a group's points sel at ln I = x0."""
    x = g["lnI"][sel] - x0
    n = len(x)
    out = []
    for q, r in (("lnmu", "rmu"), ("lnT", "rT")):
        y = g[q][sel]
        floor = float(np.median(g[r][sel])) / math.sqrt(n)
        if narrow:
            value = float(np.mean(y))
            se = float(np.std(y, ddof=1)) / math.sqrt(n) if n > 1 else 0.0
        else:
            xm = x.mean()
            sxx = float(np.sum((x - xm) ** 2))
            slope = float(np.sum((x - xm) * (y - y.mean()))) / sxx
            value = float(y.mean() - slope * xm)
            resid = y - (value + slope * x)
            s2 = float(np.sum(resid ** 2)) / max(n - 2, 1)
            se = math.sqrt(s2 * (1.0 / n + xm * xm / sxx))
        out += [value, max(se, floor)]
    return out


def compare(a, b, edges, min_points, narrow_decades):
    """The windows where groups a and b both have points: d_mu, d_T and their errors."""
    windows = []
    la, lb = a["lnI"] / math.log(10), b["lnI"] / math.log(10)
    narrow = narrow_decades
    for lo, hi in zip(edges[:-1], edges[1:]):
        sa = (la >= lo) & (la < hi)
        sb = (lb >= lo) & (lb < hi)
        if sa.sum() < min_points or sb.sum() < min_points:
            continue
        na = np.ptp(la[sa]) < narrow
        nb = np.ptp(lb[sb]) < narrow
        if na and nb:
            ma, mb = la[sa].mean(), lb[sb].mean()
            if abs(ma - mb) > narrow:
                continue  # two clusters at different I: not a comparison at matched I
            x0 = 0.5 * (ma + mb)
        elif na:
            x0 = la[sa].mean()
        elif nb:
            x0 = lb[sb].mean()
        else:
            x0 = 0.5 * (lo + hi)
        x0 *= math.log(10)
        ea = estimate_at(a, sa, x0, na)
        eb = estimate_at(b, sb, x0, nb)
        d_mu, d_T = ea[0] - eb[0], ea[2] - eb[2]
        s_mu, s_T = math.hypot(ea[1], eb[1]), math.hypot(ea[3], eb[3])
        p_w = -d_mu / d_T if d_T != 0 else float("nan")
        s_p = math.sqrt(s_mu ** 2 + p_w ** 2 * s_T ** 2) / abs(d_T) if d_T != 0 else float("inf")
        windows.append({"I": math.exp(x0), "n_a": int(sa.sum()), "n_b": int(sb.sum()),
                        "d_ln_mu": d_mu, "s_ln_mu": s_mu, "d_ln_Theta": d_T, "s_ln_Theta": s_T,
                        "p": p_w, "p_error": s_p})
    return windows


def slices(groups, names, edges, min_points, narrow_decades):
    """Every window where three or more groups spread over I: each one's ln mu and
    ln Theta at the window's centre. Under mu Theta^p = f(I) with one p, the
    groups of a slice lie on one straight line of slope -p in (ln Theta, ln mu).
    Homogeneous clusters are left out: their own I is not the centre."""
    out = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        x0 = 0.5 * (lo + hi) * math.log(10)
        members = {}
        for name in names:
            g = groups[name]
            l10 = g["lnI"] / math.log(10)
            sel = (l10 >= lo) & (l10 < hi)
            if sel.sum() < min_points or np.ptp(l10[sel]) < narrow_decades:
                continue
            ln_mu, s_mu, ln_T, s_T = estimate_at(g, sel, x0, False)
            members[name] = {"ln_mu": ln_mu, "s_ln_mu": s_mu, "ln_Theta": ln_T, "s_ln_Theta": s_T}
        if len(members) >= 3:
            out.append({"I": math.exp(x0), "groups": members})
    return out


def best_p(windows):
    """The pair's p: minimum of sum (d_mu + p d_T)^2 / (s_mu^2 + p^2 s_T^2) on P_GRID."""
    if not windows:
        return None
    d_mu = np.array([w["d_ln_mu"] for w in windows])
    d_T = np.array([w["d_ln_Theta"] for w in windows])
    s_mu = np.array([w["s_ln_mu"] for w in windows])
    s_T = np.array([w["s_ln_Theta"] for w in windows])
    var = s_mu[None, :] ** 2 + P_GRID[:, None] ** 2 * s_T[None, :] ** 2
    chi2 = np.sum((d_mu[None, :] + P_GRID[:, None] * d_T[None, :]) ** 2 / var, axis=1)
    def chi2_of(p):
        var = s_mu[None, :] ** 2 + p[:, None] ** 2 * s_T[None, :] ** 2
        return np.sum((d_mu[None, :] + p[:, None] * d_T[None, :]) ** 2 / var, axis=1), var

    chi2, _ = chi2_of(P_GRID)
    k = int(np.argmin(chi2))
    at_edge = k == 0 or k == len(P_GRID) - 1
    # Refine on a 1e-5 grid around the coarse minimum: a pair with many points
    # can have an error below the coarse step.
    fine = np.round(np.arange(P_GRID[max(k - 20, 0)], P_GRID[min(k + 20, len(P_GRID) - 1)] + 1e-12, 1e-5), 8)
    chi2_f, var_f = chi2_of(fine)
    j = int(np.argmin(chi2_f))
    dof = max(len(windows) - 1, 1)
    scale = max(chi2_f[j] / dof, 1.0)
    threshold = chi2_f[j] + scale  # Delta chi^2 = 1, inflated by chi^2/dof
    inside_f = fine[chi2_f <= threshold]
    if inside_f[0] > fine[0] and inside_f[-1] < fine[-1]:
        lo, hi = inside_f[0], inside_f[-1]
    else:  # wider than the fine window: the coarse grid's interval
        inside = P_GRID[chi2 <= threshold]
        lo, hi = inside[0], inside[-1]
    at_edge = at_edge or lo <= P_GRID[0] or hi >= P_GRID[-1]
    leverage = float(np.sum(d_T ** 2 / var_f[j]))
    return {"p": float(fine[j]), "p_error": float(0.5 * (hi - lo)), "chi2_per_dof": float(chi2_f[j] / dof),
            "windows": len(windows), "leverage": leverage, "at_edge_of_scan": bool(at_edge)}


def family_p(path):
    """(p of the chi^2 of f, p fit-free) of a fit's rheology JSON, for the reference lines."""
    with open(path) as fh:
        collapse = json.load(fh)["collapse"]
    return collapse["p_best_chi2"]["value"], collapse["p_best_fit_free"]["value"]


def plot(result, out, p_lines):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = result["groups"]
    pairs = result["pairs"]
    fig, axes = plt.subplots(2, 2, figsize=(16, 14))
    axes = axes.ravel()
    ax = axes[0]
    # Up to 28 pairs with rows as groups: 20 colours times 4 markers keep them
    # apart; with few groups, the ten strongest colours.
    n_entries = max(len(pairs), 1)
    colours = ([plt.get_cmap("tab10")(i) for i in range(10)] if n_entries <= 10
               else [plt.get_cmap("tab20")(i) for i in range(20)])
    markers = "osD^"
    shown = [k for k in pairs if not k.endswith(" vs rest") and pairs[k]["best"] is not None
             and pairs[k]["best"]["p_error"] < 0.2]
    for i, key in enumerate(shown):
        ws = [w for w in pairs[key]["windows"] if w["p_error"] < 0.5]
        if not ws:
            continue
        c = colours[i % len(colours)]
        b = pairs[key]["best"]
        ax.errorbar([w["I"] for w in ws], [w["p"] for w in ws], yerr=[w["p_error"] for w in ws],
                    fmt=markers[(i // len(colours)) % len(markers)], ms=4, color=c, capsize=2, alpha=0.85,
                    label=f"{key}: {b['p']:.3f} +- {b['p_error']:.3f}")
    for value, label, style in p_lines:
        ax.axhline(value, color="k", ls=style, lw=1, label=label)
    ax.set_xscale("log")
    ax.set_ylim(-0.4, 0.8)
    ax.set_xlabel("I (matched)")
    ax.set_ylabel("p_AB = -d ln mu / d ln Theta")
    ax.set_title("(a) p implied by each pair at matched I\n(windows with error < 0.5; pairs with error < 0.2)")
    # Below the axes: with rows as groups there are up to 28 pairs; with runs
    # as groups too many to name (the matrix and the JSON have them).
    if len(shown) <= 30:
        ax.legend(fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)

    ax = axes[1]
    n = len(names)
    matrix = np.full((n, n), np.nan)
    for i, j in itertools.combinations(range(n), 2):
        best = pairs[f"{names[i]} vs {names[j]}"]["best"]
        if best is not None:
            matrix[i, j] = matrix[j, i] = best["p"]
    im = ax.imshow(matrix, cmap="coolwarm", vmin=-0.1, vmax=0.4)
    for i, j in itertools.combinations(range(n), 2):
        best = pairs[f"{names[i]} vs {names[j]}"]["best"]
        text = "-" if best is None else f"{best['p']:.2f}\n+-{best['p_error']:.2f}\n({best['windows']})"
        if n > 10:  # runs as groups: the value alone fits a cell
            text = "" if best is None else f"{best['p']:.2f}"
        for (r, c) in ((i, j), (j, i)):
            ax.text(c, r, text, ha="center", va="center", fontsize=7 if n <= 10 else 4.5)
    for i, name in enumerate(names):
        rest = pairs.get(f"{name} vs rest", {}).get("best")
        text = "-" if rest is None else f"vs rest\n{rest['p']:.2f}\n+-{rest['p_error']:.2f}"
        if n > 10:
            text = "" if rest is None else f"{rest['p']:.2f}"
        ax.text(i, i, text, ha="center", va="center", fontsize=7 if n <= 10 else 4.5, fontweight="bold")
    ax.set_xticks(range(n))
    ax.set_xticklabels(names, rotation=35, ha="right", fontsize=8)
    ax.set_yticks(range(n))
    ax.set_yticklabels(names, fontsize=8)
    ax.set_title("(b) each pair's p (shared windows);\ndiagonal: the group against the pooled rest")
    fig.colorbar(im, ax=ax, fraction=0.046, pad=0.04, label="p")

    ax = axes[2]
    for i, key in enumerate(k for k in pairs if k.endswith(" vs rest")):
        ws = pairs[key]["windows"]
        if ws:
            ax.errorbar([w["I"] for w in ws], [w["d_ln_Theta"] for w in ws],
                        yerr=[w["s_ln_Theta"] for w in ws], fmt="o-", ms=4, capsize=2,
                        color=colours[i % len(colours)], label=key)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("I (matched)")
    ax.set_ylabel("d ln Theta (group - rest)")
    ax.set_title("(c) the temperature contrast that fixes p:\nd ln Theta near 0 constrains nothing")
    ax.legend(fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)
    ax = axes[3]
    # Every other slice, so that their lines stay apart; offset upwards with I.
    shown_slices = result["slices"][::2]
    for k, sl in enumerate(shown_slices):
        # Groups whose mu is known to better than 10% here (a chute's centre,
        # where mu -> 0, is not), centred on their medians.
        members = {n: m for n, m in sl["groups"].items() if m["s_ln_mu"] < 0.1}
        if len(members) < 2:
            continue
        xs = np.array([m["ln_Theta"] for m in members.values()])
        ys = np.array([m["ln_mu"] for m in members.values()])
        order = np.argsort(xs)
        xm, ym = np.median(xs), np.median(ys)
        offset = 0.25 * k
        c = plt.get_cmap("viridis")(0.9 * k / max(len(shown_slices) - 1, 1))  # dark to light with I
        ax.errorbar(xs[order] - xm, ys[order] - ym + offset,
                    xerr=[list(members.values())[i]["s_ln_Theta"] for i in order],
                    yerr=[list(members.values())[i]["s_ln_mu"] for i in order], fmt="o-", ms=4, color=c,
                    capsize=2, label=f"I = {sl['I']:.1e}")
        for i in order:
            ax.annotate(list(members)[i], (xs[i] - xm, ys[i] - ym + offset), fontsize=6,
                        xytext=(3, 3), textcoords="offset points")
        span = np.array([xs.min() - xm, xs.max() - xm])
        for value, _, style in p_lines:
            ax.plot(span, -value * span + offset, color="k", ls=style, lw=0.8)
    ax.set_xlabel("ln Theta - its median over the slice's groups")
    ax.set_ylabel("ln mu - its median, offset by 0.25 per slice")
    ax.set_title("(d) mu against Theta at fixed I (spread groups with mu to 10%, every other window):\n"
                 "one p puts each slice on one straight line (black: the reference p's slopes)")
    ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(result["title"], fontsize=10)
    fig.tight_layout()
    save_png(fig, out)


def write_json(obj, path):
    tmp = path + ".part"
    with open(tmp, "w") as fh:
        json.dump(obj, fh, indent=1)
        fh.write("\n")
    os.replace(tmp, path)


def print_seed_spread(pairs):
    """With runs as groups: each pair of rows' p over its runs' seed combinations.

    The errors above neglect the correlation between neighbouring planes; the
    spread of a pair's p over independent realisations (seeds) does not."""
    by_rows = {}
    for key, entry in pairs.items():
        a, b = key.split(" vs ")
        if b == "rest" or entry["best"] is None or entry["best"]["at_edge_of_scan"]:
            continue
        ra, rb = a.rsplit(".seed", 1)[0], b.rsplit(".seed", 1)[0]
        if ra == rb:
            continue  # two seeds of one row: the same flow, no temperature contrast to speak of
        by_rows.setdefault(tuple(sorted((ra, rb))), []).append(entry["best"]["p"])
    print(f"{'rows':24s} {'seed pairs':>10s} {'p min':>7s} {'p max':>7s}")
    for (ra, rb), values in sorted(by_rows.items()):
        print(f"{ra + ' vs ' + rb:24s} {len(values):10d} {min(values):7.3f} {max(values):7.3f}")
    print()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("points", nargs="+", help="fit's POINTS_CSV file(s)")
    ap.add_argument("-o", "--output", required=True, help="OUT.png; OUT.json is written beside it")
    ap.add_argument("--by", choices=["geometry", "row", "run", "file"], default="geometry",
                    help="group by geometry, by table row (seeds pooled), by run (row and seed) or by file "
                         "(run and preset: a variant of a run is a group of its own)")
    ap.add_argument("--window", type=float, default=0.2, help="width of an I window, decades (default 0.2)")
    ap.add_argument("--narrow", type=float, default=0.05,
                    help="a group spanning less than this many decades in a window is a cluster (default 0.05)")
    ap.add_argument("--min-points", type=int, default=4, help="points per group and window (default 4)")
    ap.add_argument("--rheology", help="the family's rheology JSON, for its two p as reference lines")
    ap.add_argument("--I-min", dest="I_min", type=float, default=0.0,
                    help="keep only the points with I >= this (default: all)")
    ap.add_argument("--I-max", dest="I_max", type=float, default=math.inf,
                    help="keep only the points with I < this (default: all)")
    ap.add_argument("--title", default=None)
    args = ap.parse_args()
    if args.window <= 0 or args.narrow <= 0 or args.min_points < 3:
        sys.exit("pairwise_p: --window and --narrow must be positive and --min-points at least 3")
    if not (0 <= args.I_min < args.I_max):
        sys.exit(f"pairwise_p: need 0 <= --I-min < --I-max; got {args.I_min} and {args.I_max}")
    if not args.output.endswith(".png"):
        sys.exit("pairwise_p: -o must name a .png file")

    groups = read_points(args.points, args.by, args.I_min, args.I_max)
    names = sorted(groups)
    if len(names) < 2:
        sys.exit(f"pairwise_p: need at least two groups by {args.by}; found {names}")
    all_l = np.concatenate([g["lnI"] for g in groups.values()]) / math.log(10)
    # Windows on a grid of --window decades; with an I range, the grid is
    # anchored on its bound, so that no window's centre lies outside it.
    if args.I_min > 0:
        lo = math.log10(args.I_min)
    elif math.isfinite(args.I_max):
        hi = math.log10(args.I_max)
        lo = hi - math.ceil((hi - all_l.min()) / args.window) * args.window
    else:
        lo = math.floor(all_l.min() / args.window) * args.window
    edges = np.arange(lo, all_l.max() + args.window, args.window)

    pairs = {}
    for a, b in itertools.combinations(names, 2):
        ws = compare(groups[a], groups[b], edges, args.min_points, args.narrow)
        pairs[f"{a} vs {b}"] = {"windows": ws, "best": best_p(ws)}
    for a in names:
        rest = pooled(groups, [n for n in names if n != a])
        ws = compare(groups[a], rest, edges, args.min_points, args.narrow)
        pairs[f"{a} vs rest"] = {"windows": ws, "best": best_p(ws)}

    p_lines = [(0.125, "1/8 (the paper, disks)", ":")]
    if args.rheology:
        chi2_p, free_p = family_p(args.rheology)
        p_lines += [(chi2_p, f"family, chi^2 of f: {chi2_p:.3f}", "--"),
                    (free_p, f"family, fit-free: {free_p:.3f}", "-.")]
    title = args.title or f"p implied at matched I, by {args.by}: " + ", ".join(args.points)
    result = {"title": title, "by": args.by, "window_decades": args.window, "narrow_decades": args.narrow,
              "min_points": args.min_points, "I_range": [args.I_min, None if math.isinf(args.I_max) else args.I_max], "inputs": args.points, "groups": names,
              "slices": slices(groups, names, edges, args.min_points, args.narrow),
              "points_per_group": {n: int(len(groups[n]["lnI"])) for n in names}, "pairs": pairs,
              "reference_p": {label: value for value, label, _ in p_lines}}
    write_json(result, args.output[:-4] + ".json")
    plot(result, args.output, p_lines)

    if args.by == "run":
        print_seed_spread(pairs)
    print(f"{'pair':42s} {'p':>7s} {'error':>7s} {'windows':>7s} {'chi2/dof':>9s} {'leverage':>9s}")
    for key, entry in pairs.items():
        b = entry["best"]
        if b is None:
            print(f"{key:42s}   (no shared window)")
        else:
            edge = " (edge)" if b["at_edge_of_scan"] else ""
            print(f"{key:42s} {b['p']:7.3f} {b['p_error']:7.4f} {b['windows']:7d} "
                  f"{b['chi2_per_dof']:9.2f} {b['leverage']:9.1f}{edge}")


if __name__ == "__main__":
    main()
