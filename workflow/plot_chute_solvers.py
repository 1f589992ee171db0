#!/usr/bin/python3
"""Speed against accuracy of the chute solvers: discretisation error (against
the finest converged Newton solution) against CPU seconds (wall-clock seconds
for a CSV without cpu_seconds), one marker per grid, one line per method;
unconverged solves drawn hollow. --before OLD.csv adds an earlier run's
Newton rows in grey, to show the change.

usage: workflow/plot_chute_solvers.py bench/chute_solvers.csv [--before OLD.csv] [-o figures/chute-speed-accuracy.png]
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from figure_output import save_png  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv")
    ap.add_argument("--before", help="an earlier bench CSV, its Newton rows drawn in grey")
    ap.add_argument("-o", "--output", default="chute-speed-accuracy.png")
    a = ap.parse_args()

    def read(path):
        with open(path) as f:
            return list(csv.DictReader(line for line in f if not line.startswith("#")))  # skip the units line

    def seconds(r):
        return float(r["cpu_seconds"]) if "cpu_seconds" in r else float(r["seconds"])

    rows = read(a.csv)
    before = read(a.before) if a.before else []
    unit = "CPU seconds" if rows and "cpu_seconds" in rows[0] else "wall-clock seconds (1 core)"
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=False)
    styles = {"newton": ("tab:red", "o"), "picard": ("tab:blue", "s")}
    for ax, law in zip(axes, ("local", "theta")):
        for seq in (False, True):
            old = [r for r in before if r["law"] == law and r["method"].startswith("newton")
                   and ("sequencing" in r["method"]) == seq and float(r["error_vs_finest"]) > 1e-10]
            if old:
                x = [seconds(r) for r in old]  # CPU seconds where the old CSV has them, like the new rows
                y = [float(r["error_vs_finest"]) for r in old]
                ax.plot(x, y, "o" + ("-" if seq else "--"), color="0.6", mfc="white", alpha=0.8,
                        label="before: newton" + (" + grid sequencing" if seq else "") + " (%s, %s)" % ("CPU s" if "cpu_seconds" in old[0] else "wall s", a.before.split("/")[-1]))
        for method in ("newton", "picard"):
            for seq in (False, True):
                sel = [r for r in rows if r["law"] == law and r["method"].startswith(method)
                       and ("sequencing" in r["method"]) == seq]
                sel = [r for r in sel if float(r["error_vs_finest"]) > 1e-10]  # the reference itself
                if not sel:
                    continue
                colour, marker = styles[method]
                x = [seconds(r) for r in sel]
                y = [float(r["error_vs_finest"]) for r in sel]
                label = method + (" + grid sequencing" if seq else "")
                ax.plot(x, y, "-" if seq else "--", color=colour, alpha=0.6)
                for r, xi, yi in zip(sel, x, y):
                    done = r["converged"] == "1"
                    ax.plot(xi, yi, marker, color=colour, mfc=colour if done else "white", ms=7)
                    ax.annotate("%sx%s" % (r["ny"], r["nz"]), (xi, yi), fontsize=7, xytext=(4, 3),
                                textcoords="offset points")
                ax.plot([], [], marker + ("-" if seq else "--"), color=colour, label=label)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(unit)
        ax.set_ylabel("relative L2 error against the finest Newton solution")
        ax.set_title("%s law, tan theta = 0.5 (hollow: not converged within the time limit;\nat 400 x 500 the error is the iteration's alone, the reference being that grid)" %
                     ("mu_loc(I)" if law == "local" else "mu(I, Theta)"), fontsize=9)
        ax.legend(fontsize=8)
    fig.tight_layout()
    save_png(fig, a.output)
    print("wrote", a.output)


if __name__ == "__main__":
    main()
