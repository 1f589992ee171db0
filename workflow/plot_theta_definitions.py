#!/usr/bin/python3
"""The temperature definitions against the exact Lees-Edwards reference.

Usage: workflow/plot_theta_definitions.py lees-edwards-2d.csv [-o out.png]

The CSV is the one workflow/theta_definitions.sh writes (rows of
theta-check, docs/file-formats.md). Left: Theta against I under each
definition (the paper's, about the mean flow at the particle's centre, that
plus the collective variance) and the fluctuation about the imposed profile.
Right: each definition's relative difference from the imposed-profile
reference (jackknifed as a ratio), with the paper's expected value,
centre + gamma_dot^2 <dz^2> / P. Error bars are block-jackknife standard
errors. Solid, filled: the longer box; dashed, hollow: the shorter.

Needs only Debian's python3-matplotlib and python3-numpy.
"""

import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_output import save_png  # noqa: E402

SERIES = [
    ("Theta_paper", "paper's (plane's own velocity)", "tab:red", "o"),
    ("Theta_centre", "about the flow at the centre", "tab:blue", "s"),
    ("Theta_collective", "centre + plane-velocity variance", "tab:green", "^"),
]


REL = {"Theta_paper": "rel_paper", "Theta_centre": "rel_centre", "Theta_collective": "rel_collective"}


def read_rows(path):
    with open(path, newline="") as fh:
        lines = [line for line in fh if not line.startswith("#")]
    rows = list(csv.DictReader(lines))
    if not rows:
        sys.exit("%s: no rows" % path)
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "source"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("-o", "--output", default="lees-edwards-2d.png")
    args = ap.parse_args()
    all_rows = read_rows(args.csv)
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 6.2))
    lengths = sorted(set(all_rows["Lx"]), reverse=True)
    for n, Lx in enumerate(lengths):
        # The longest box solid and filled, shorter ones dashed and hollow.
        ls, face = ("-", None) if n == 0 else ("--", "none")
        pick = all_rows["Lx"] == Lx
        d = {k: v[pick] for k, v in all_rows.items()}
        order = np.argsort(d["I"])
        d = {k: v[order] for k, v in d.items()}
        ref, ref_err = d["Theta_imposed"], d["Theta_imposed_err"]
        tag = " (Lx = %g d)" % Lx
        left.errorbar(d["I"], ref, yerr=ref_err, color="k", marker="*", ms=9, lw=1.5, ls=ls, mfc=face,
                      label="about the imposed profile (reference)" + tag)
        for key, label, colour, marker in SERIES:
            left.errorbar(d["I"], d[key], yerr=d[key + "_err"], color=colour, marker=marker, lw=1, ls=ls, mfc=face,
                          label=label + tag if n == 0 else None)
            # Relative difference, jackknifed as a ratio by theta-check; a CSV
            # without those columns gets the two errors combined as independent
            # (an overestimate: the definitions share their particles).
            if REL[key] in d:
                rel, err = d[REL[key]], d[REL[key] + "_err"]
            else:
                rel = d[key] / ref - 1
                err = np.hypot(d[key + "_err"] / ref, d[key] * ref_err / ref**2)
            right.errorbar(d["I"], 100 * rel, yerr=100 * err, color=colour, marker=marker, lw=1, ls=ls, mfc=face,
                           capsize=2, label=label + tag)
        if n == 0:
            predicted = (d["Theta_centre"] + d["predicted_paper_excess"]) / ref - 1
            right.plot(d["I"], 100 * predicted, color="grey", ls=":", lw=1.5,
                       label=r"centre + $\dot\gamma^2\langle dz^2\rangle/P$" + tag)
    right.axhline(0, color="k", lw=0.8)
    left.set_xscale("log")
    left.set_yscale("log")
    left.set_xlabel("I")
    left.set_ylabel(r"$\Theta = \rho_s T_{xx} / P$")
    left.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    right.set_xscale("log")
    right.set_xlabel("I")
    right.set_ylabel(r"$\Theta / \Theta_{imposed} - 1$ (%)")
    right.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    fig.suptitle("2D Lees-Edwards shear, 500 disks, mu_p = 0.4: Theta definitions against the imposed profile",
                 fontsize=10)
    fig.tight_layout()
    save_png(fig, args.output)
    print("figure:", args.output)


if __name__ == "__main__":
    main()
