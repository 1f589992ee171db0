#!/usr/bin/python3
"""Convergence histories of fv-chute solves, side by side.

usage: workflow/plot_convergence.py A.h5 [B.h5 ...] [-o convergence.png]

Each input is an fv-chute output; its /history (relative velocity change and
relative residual per iteration) is drawn against the iteration number, one
colour per file, labelled by method and law.
"""
import argparse

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from figure_output import save_png  # noqa: E402


def attr(f, name):
    v = f.attrs[name]
    return v.decode() if isinstance(v, bytes) else str(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("inputs", nargs="+")
    ap.add_argument("-o", "--output", default="convergence.png")
    a = ap.parse_args()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    for path in a.inputs:
        with h5py.File(path, "r") as f:
            change, residual = f["history/change"][()], f["history/residual"][()]
            label = "%s, %s (%d x %d, %.2f s)" % (attr(f, "method"), attr(f, "mu_model"), f["y"].shape[0],
                                                  f["z"].shape[0], float(f.attrs["solve_seconds"]))
        it = np.arange(1, len(change) + 1)
        ax1.semilogy(it, change, label=label)
        ax2.semilogy(it, residual, label=label)
    ax1.set_xscale("log")
    ax2.set_xscale("log")
    ax1.set_xlabel("iteration")
    ax2.set_xlabel("iteration")
    ax1.set_ylabel("relative velocity change")
    ax2.set_ylabel("relative residual ||grad E|| / ||b||")
    ax1.legend(fontsize=8)
    fig.tight_layout()
    save_png(fig, a.output)
    print("wrote", a.output)


if __name__ == "__main__":
    main()
