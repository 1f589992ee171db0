#!/usr/bin/python3
"""Figures of a rheology fit, after Kim & Kamrin (2020) Figs. 2 and 4.

usage: workflow/plot_rheology.py rheology.json [-o rheology.png]

Reads rheology.json and its rheology.points.csv (written by `fit`) and draws
six panels coloured by geometry: mu vs I and Theta vs I (uncollapsed, with
mu_loc and Theta_loc), mu Theta^p vs I with f(I), the collapse quality
against the exponent (for rescaling mu, and the rejected rescaling of I),
phi vs mu with phi(mu), and the fluidity g~ = I/(mu sqrt(3 Theta)) vs phi.
"""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from figure_output import save_png  # noqa: E402
import rheology_laws  # noqa: E402

COLOURS = {"simple_shear": "tab:blue", "lees_edwards": "tab:cyan", "shear_gravity": "tab:orange",
           "chute": "tab:green", "concave": "tab:red", "inclined_chute": "tab:purple"}


def read_points(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))  # skip the units line
    cols = {k: np.array([float(r[k]) for r in rows]) for k in
            ("I", "I_err", "mu", "mu_err", "Theta", "Theta_err", "phi", "phi_err", "mu_Theta_p", "g_tilde")}
    cols["geometry"] = np.array([r["geometry"] for r in rows])
    return cols


def scatter_by_geometry(ax, pts, x, y, xerr=None, yerr=None):
    for g in sorted(set(pts["geometry"])):
        s = pts["geometry"] == g
        ax.errorbar(x[s], y[s], xerr=None if xerr is None else xerr[s], yerr=None if yerr is None else yerr[s],
                    fmt="o", ms=3, lw=0.6, alpha=0.8, color=COLOURS.get(g, "k"), label=g.replace("_", " "))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rheology")
    ap.add_argument("-o", "--output")
    args = ap.parse_args()
    rep = json.load(open(args.rheology))
    pts = read_points(os.path.splitext(args.rheology)[0] + ".points.csv")
    law = rep["rheology"]
    p = law["p"]
    out = args.output or os.path.splitext(args.rheology)[0] + ".png"

    fig, axes = plt.subplots(2, 3, figsize=(15, 9))
    I = pts["I"]
    Igrid = np.logspace(np.log10(max(I.min() / 2, 1e-6)), np.log10(I.max() * 2), 200)

    ax = axes[0, 0]
    scatter_by_geometry(ax, pts, I, pts["mu"], yerr=pts["mu_err"])
    if law.get("mu_loc"):
        ax.plot(Igrid, rheology_laws.mu_loc(law, Igrid), "k--", lw=1, label=r"$\mu_{loc}(I)$ fit")
    ax.set(xscale="log", xlabel="$I$", ylabel=r"$\mu$", title=r"(a) $\mu$ vs $I$: no collapse")
    ax.legend(fontsize=7)

    ax = axes[0, 1]
    scatter_by_geometry(ax, pts, I, pts["Theta"], yerr=pts["Theta_err"])
    if law.get("mu_loc") and p > 0:
        ax.plot(Igrid, rheology_laws.theta_loc(law, Igrid), "k--", lw=1,
                label=r"$\Theta_{loc}=(f/\mu_{loc})^{1/p}$")
        ax.legend(fontsize=7)
    ax.set(xscale="log", yscale="log", xlabel="$I$", ylabel=r"$\Theta$", title=r"(b) $\Theta$ vs $I$")
    # The data set the scale: with a small p, (f/mu_loc)^(1/p) spans tens of decades.
    theta = pts["Theta"][pts["Theta"] > 0]
    if theta.size:
        ax.set_ylim(theta.min() / 10, theta.max() * 10)

    ax = axes[0, 2]
    yerr = np.hypot(pts["Theta"] ** p * pts["mu_err"], pts["mu"] * p * pts["Theta"] ** (p - 1) * pts["Theta_err"])
    scatter_by_geometry(ax, pts, I, pts["mu_Theta_p"], yerr=yerr)
    fr = rep["f"]["parameters"]
    ax.plot(Igrid, rheology_laws.f(law, Igrid), "k-", lw=1.2,
            label=r"$f(I)={:.3g}I^{{{:.3g}}}+{:.3g}I^{{{:.3g}}}$".format(fr["a"]["value"], fr["alpha"]["value"],
                                                                       fr["b"]["value"], fr["beta"]["value"]))
    c = rep["collapse"]
    title = r"(c) collapse at $p = {:.3f} \pm {:.3f}$".format(c["p_best_chi2"]["value"], c["p_best_chi2"]["error"])
    if c.get("minimum_at_edge_of_scan"):
        title += "\n(minimum on the scan edge: p not determined)"
    ax.set(xscale="log", yscale="log", xlabel="$I$", ylabel=r"$\mu\Theta^{p}$", title=title)
    ax.legend(fontsize=7)

    ax = axes[1, 0]
    prof = c["profile"]
    pp = np.array(prof["p"])
    chi = np.array(prof["chi2_per_dof"])
    ok = chi < 1e299
    ax.plot(pp[ok], chi[ok] / chi[ok].min(), "k-", label=r"$\chi^2/\nu$ of $f(I)$ (rescaling $\mu$), relative")
    free = np.array(prof["fit_free"])
    ax.plot(pp, free / free.min(), "b-", label="fit-free (Bhattacharjee-Seno), rescaling $\\mu$")
    alt = c["profile_rescaled_I"]
    altq = np.array(alt["fit_free"])
    ax.plot(alt["q"], altq / free.min(), "r--", label="fit-free, rescaling $I$ instead (vs $q$)")
    ax.axvline(c["p_best_fit_free"]["value"], color="b", lw=0.5)
    ax.set(xlabel="exponent $p$ (or $q$)", ylabel="quality / best (lower is better)", yscale="log",
           title="(d) collapse quality against the exponent")
    ax.legend(fontsize=7)

    ax = axes[1, 1]
    scatter_by_geometry(ax, pts, pts["mu"], pts["phi"], xerr=pts["mu_err"], yerr=pts["phi_err"])
    if rep.get("phi_of_mu"):
        m = np.linspace(pts["mu"].min(), pts["mu"].max(), 50)
        ph = rep["phi_of_mu"]["parameters"]
        ax.plot(m, ph["phi0"]["value"] - ph["a"]["value"] * m, "k-",
                label=r"$\phi={:.3f}-{:.3f}\mu$ ({})".format(ph["phi0"]["value"], ph["a"]["value"],
                                                             rep["phi_of_mu"]["range"]))
        ax.legend(fontsize=7)
    ax.set(xlabel=r"$\mu$", ylabel=r"$\phi$", title=r"(e) $\phi$ vs $\mu$")

    ax = axes[1, 2]
    scatter_by_geometry(ax, pts, pts["phi"], pts["g_tilde"])
    ax.set(yscale="log", xlabel=r"$\phi$", ylabel=r"$\tilde g = I/(\mu\sqrt{3\Theta})$", title=r"(f) fluidity vs $\phi$")

    fig.suptitle("{}: {} runs, {} points  (rheology.json: {})".format(rep["data"]["family"], len(rep["data"]["runs"]),
                                                                      rep["data"]["points"], args.rheology))
    fig.tight_layout()
    save_png(fig, out)
    print(out)


if __name__ == "__main__":
    main()
