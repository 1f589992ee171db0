#!/usr/bin/python3
"""What a stiffer rerun changes at matched I: Theta and mu of the stiff run over the soft one.

    plot_stiffness_bias.py VARIANTS_BY_FILE_JSON... -o OUT.png [--title T] [--label ROW=TEXT]...

Each input is a `pairwise_p.py --by file` report (its groups are PRESET/ROW.seedN,
and its slices hold every group's ln Theta and ln mu at a common I). A group whose
preset ends in "-stiff" is the stiff variant of the same ROW.seedN in any other
preset of the same report. For every such pair this prints, and draws against I,

    Theta_stiff / Theta_soft and mu_stiff / mu_soft

with the error from the two groups' standard errors. Panel (a) is the Theta ratio
on a log axis (1 = no bias), panel (b) the mu ratio. The table goes to stdout.
Needs only Debian's python3-matplotlib and python3-numpy.
"""

import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_output import save_png  # noqa: E402

STIFF_SUFFIX = "-stiff"


def stiff_soft_pairs(groups):
    """[(row, stiff group, soft group)] for every ROW.seedN present stiff and soft."""
    by_row = {}
    for g in groups:
        preset, _, row = g.rpartition("/")
        by_row.setdefault(row, []).append((preset, g))
    pairs = []
    for row, members in sorted(by_row.items()):
        stiff = [g for p, g in members if p.endswith(STIFF_SUFFIX)]
        soft = [g for p, g in members if not p.endswith(STIFF_SUFFIX)]
        if len(stiff) == 1 and len(soft) == 1:
            pairs.append((row, stiff[0], soft[0]))
        elif stiff and soft:
            raise ValueError("row %s: more than one stiff or soft group (%s)" % (row, ", ".join(g for _, g in members)))
    return pairs


def ratios(report):
    """{row: [(I, Theta ratio, its error, mu ratio, its error)]} of one report."""
    out = {}
    for row, stiff, soft in stiff_soft_pairs(report["groups"]):
        series = []
        for s in report["slices"]:
            a, b = s["groups"].get(stiff), s["groups"].get(soft)
            if a is None or b is None:
                continue
            dt = a["ln_Theta"] - b["ln_Theta"]
            dm = a["ln_mu"] - b["ln_mu"]
            st = math.hypot(a["s_ln_Theta"], b["s_ln_Theta"])
            sm = math.hypot(a["s_ln_mu"], b["s_ln_mu"])
            series.append((s["I"], math.exp(dt), math.exp(dt) * st, math.exp(dm), math.exp(dm) * sm))
        if series:
            out[row] = series
    return out


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("reports", nargs="+", help="pairwise_p.py --by file JSON reports")
    ap.add_argument("-o", "--output", required=True, help="the PNG to write")
    ap.add_argument("--title", default="stiff (kappa 1e5) over soft (kappa 1e4) at matched I")
    ap.add_argument("--label", action="append", default=[], metavar="ROW=TEXT",
                    help="legend text for a row (ROW as in the table, e.g. S3-18.seed1); repeatable")
    a = ap.parse_args(argv)
    labels = {}
    for item in a.label:
        row, sep, text = item.partition("=")
        if not sep:
            ap.error("--label %s: expected ROW=TEXT" % item)
        labels[row] = text
    table = {}
    for path in a.reports:
        try:
            with open(path) as fh:
                report = json.load(fh)
            got = ratios(report)
        except (OSError, ValueError, KeyError) as e:
            print("plot_stiffness_bias.py: %s: %s" % (path, e), file=sys.stderr)
            return 2
        for row, series in got.items():
            table[row] = series
    if not table:
        print("plot_stiffness_bias.py: no row present both stiff (preset *%s) and soft" % STIFF_SUFFIX,
              file=sys.stderr)
        return 2
    print("%-12s %10s %13s %8s %10s %8s" % ("row", "I", "Theta ratio", "+-", "mu ratio", "+-"))
    for row, series in table.items():
        for I, tr, ts, mr, ms in series:
            print("%-12s %10.3g %13.3f %8.3f %10.3f %8.3f" % (row, I, tr, ts, mr, ms))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax_t, ax_m) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    markers = "osD^vP*X"
    for k, (row, series) in enumerate(table.items()):
        I = [s[0] for s in series]
        kw = dict(marker=markers[k % len(markers)], ms=4, capsize=2, lw=1.2, label=labels.get(row, row))
        ax_t.errorbar(I, [s[1] for s in series], yerr=[s[2] for s in series], **kw)
        ax_m.errorbar(I, [s[3] for s in series], yerr=[s[4] for s in series], **kw)
    for ax in (ax_t, ax_m):
        ax.set_xscale("log")
        ax.axhline(1.0, color="0.4", lw=0.8, ls="--")
        ax.set_xlabel("I (matched)")
        ax.grid(True, which="both", alpha=0.25)
    ax_t.set_yscale("log")
    ax_t.set_ylabel(r"$\Theta_\mathrm{stiff} / \Theta_\mathrm{soft}$")
    ax_t.set_title("(a) temperature at matched I")
    ax_m.set_ylabel(r"$\mu_\mathrm{stiff} / \mu_\mathrm{soft}$")
    ax_m.set_title("(b) friction at matched I")
    ax_t.legend(fontsize=8, loc="lower right")
    fig.suptitle(a.title, fontsize=10)
    save_png(fig, a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
