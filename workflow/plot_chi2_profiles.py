#!/usr/bin/python3
"""The chi^2 profile of f against p for several fits of one or more families,
each relative to its own minimum, so that their depths compare.

usage: workflow/plot_chi2_profiles.py -o OUT.png LABEL=rheology.json [LABEL=rheology.json ...]

A label "FAMILY: variant" (for example "2d-mup0.4: y errors") puts every fit
of one family in one panel. Each curve is chi^2/dof of f(I) over the scanned
p divided by its minimum (a flat curve: p not determined by this measure);
the dashed line is the fit-free measure of the same fit, also relative, and
the vertical marks are the minima with their bootstrap errors.
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from figure_output import save_png  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fits", nargs="+", help="LABEL=rheology.json")
    ap.add_argument("-o", "--output", required=True)
    args = ap.parse_args()
    panels = {}
    for spec in args.fits:
        label, _, path = spec.partition("=")
        if not path:
            ap.error("expected LABEL=rheology.json, got " + spec)
        family, _, variant = label.partition(":")
        panels.setdefault(family.strip(), []).append((variant.strip() or label, json.load(open(path))))
    fig, axes = plt.subplots(1, len(panels), figsize=(5.5 * len(panels), 4.2), squeeze=False)
    for ax, (family, fits) in zip(axes[0], panels.items()):
        for k, (variant, rep) in enumerate(fits):
            colour = "C{}".format(k)
            c = rep["collapse"]
            p = np.array(c["profile"]["p"])
            chi = np.array(c["profile"]["chi2_per_dof"])
            ok = chi < 1e299
            best = c["p_best_chi2"]
            ax.plot(p[ok], chi[ok] / chi[ok].min(), "-", color=colour,
                    label=r"{}: $\chi^2/\nu$ (min {:.3g}), p = {:.3f} $\pm$ {:.3f}".format(
                        variant, chi[ok].min(), best["value"], best["error"]))
            ax.axvspan(best["value"] - best["error"], best["value"] + best["error"], color=colour, alpha=0.12)
            if k == 0:
                free = np.array(c["profile"]["fit_free"])
                fb = c["p_best_fit_free"]
                ax.plot(p, free / free.min(), "k--", lw=1,
                        label=r"fit-free measure, p = {:.3f} $\pm$ {:.3f}".format(fb["value"], fb["error"]))
        ax.axvline(1 / 8, color="grey", lw=0.8, ls=":")
        ax.text(1 / 8, 1.0, " 1/8", color="grey", fontsize=8, va="bottom")
        ax.set(xlabel="exponent $p$", ylabel="measure / its minimum", xlim=(-0.1, 0.4),
               ylim=(0.95, 3.0), title=family)
        ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    save_png(fig, args.output)
    print(args.output)


if __name__ == "__main__":
    main()
