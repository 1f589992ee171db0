#!/usr/bin/python3
"""Plot fv-planar's prediction of a planar flow against the DEM profile.

Usage: workflow/plot_planar_prediction.py PLANAR.h5 [-o out.png] [--title T]

PLANAR.h5 is the output of `fv-planar` (continuum/apps/fv_planar.cpp). Two
panels share the vertical axis z/d:
  left:  the DEM velocity <v_x>(z) with its standard error (horizontal error
         bars), the prediction of mu Theta^p = f(I) (v_theta) and, when the
         rheology has a local law, that of mu_loc(I) (v_local);
  right: the inertial number I(z) of the DEM and of each law (log axis).
Planes cut by the coarse-graining (near a wall, low total shear, dilute, no
pressure; `cut` != 0) are shaded grey: the laws are predicted there too, but
the relative L2 errors quoted in the legend are taken over the uncut planes
only. The anchor plane (v_pred = v_dem) is marked with a dotted line.

Needs only Debian's python3-matplotlib, python3-h5py and python3-numpy; run it
with /usr/bin/python3. Default output: PLANAR.png next to the input.
"""

import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from figure_output import save_png  # noqa: E402

DEM_COLOUR, THETA_COLOUR, LOCAL_COLOUR = "k", "C3", "C0"


def attr(f, name, default=None):
    v = f.attrs.get(name, default)
    return v.decode() if isinstance(v, bytes) else v


def cut_spans(z, cut):
    """Contiguous z-ranges of cut planes, each widened by half a spacing."""
    h = 0.5 * (z[1] - z[0]) if len(z) > 1 else 0.5
    spans, start = [], None
    for k, c in enumerate(cut):
        if c and start is None:
            start = k
        if (not c or k == len(cut) - 1) and start is not None:
            end = k if c else k - 1
            spans.append((z[start] - h, z[end] + h))
            start = None
    return spans


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("planar", help="fv-planar output (planar.h5)")
    ap.add_argument("-o", "--output", help="PNG to write (default: PLANAR.png)")
    ap.add_argument("--title", help="figure title (default: the source file's name)")
    a = ap.parse_args(argv)
    out = a.output or os.path.splitext(a.planar)[0] + ".png"

    with h5py.File(a.planar, "r") as f:
        z = f["z"][:]
        cut = f["cut"][:].astype(int)
        v_dem, v_err = f["v_dem"][:], f["v_dem_error"][:]
        laws = []
        for tag, label, colour in (("theta", r"$\mu\Theta^p = f(I)$", THETA_COLOUR),
                                   ("local", r"$\mu = \mu_\mathrm{loc}(I)$", LOCAL_COLOUR)):
            if "v_" + tag in f:
                laws.append((tag, label, colour, f["v_" + tag][:], f["I_" + tag][:],
                             float(attr(f, tag + "_relative_l2_error"))))
        I_dem = f["I_dem"][:] if "I_dem" in f else None
        rheology = attr(f, "rheology", "?")
        source = attr(f, "source", a.planar)
        anchor_z = float(attr(f, "anchor_z", np.nan))
        local_note = attr(f, "local_law", "")
        uncut = int(attr(f, "uncut_planes", np.count_nonzero(cut == 0)))

    # Planes with no material at all (no pressure and nothing in them) carry no
    # profile: leave them out of the velocity lines but keep the shading.
    material = (cut & 8) == 0
    kept = cut == 0

    fig, (ax_v, ax_i) = plt.subplots(1, 2, figsize=(10, 6.5), sharey=True,
                                     gridspec_kw={"width_ratios": [1.4, 1]})
    for ax in (ax_v, ax_i):
        for lo, hi in cut_spans(z, cut != 0):
            ax.axhspan(lo, hi, color="0.9", zorder=0, lw=0)
        if np.isfinite(anchor_z):
            ax.axhline(anchor_z, color="0.4", ls=":", lw=1, zorder=1)

    ax_v.errorbar(v_dem[kept], z[kept], xerr=v_err[kept], fmt="o", ms=2.5, color=DEM_COLOUR,
                  ecolor="0.5", elinewidth=0.8, label="DEM (uncut planes)", zorder=3)
    cut_mat = ~kept & material
    ax_v.plot(v_dem[cut_mat], z[cut_mat], "o", ms=2.5, mfc="none", mec="0.55", zorder=2,
              label="DEM (cut planes)")
    for tag, label, colour, v, I, err in laws:
        ax_v.plot(np.where(material, v, np.nan), z, "-", color=colour, lw=1.6, zorder=4,
                  label=f"{label}: rel. L2 error {err:.3g}")
    ax_v.set_xlabel(r"$v_x$  [$\sqrt{P_0/\rho_s}$]")
    ax_v.set_ylabel(r"$z / d$")
    handles, labels = ax_v.get_legend_handles_labels()
    handles.append(Patch(facecolor="0.9", edgecolor="none"))
    labels.append("cut planes (errors over the %d uncut only)" % uncut)
    if np.isfinite(anchor_z):
        handles.append(plt.Line2D([], [], color="0.4", ls=":", lw=1))
        labels.append(r"anchor: $v = v_\mathrm{DEM}$ at $z = %.4g$" % anchor_z)
    ax_v.legend(handles, labels, fontsize=8, loc="best", framealpha=0.9)

    # Inertial numbers (log): zeros (no flow) are not drawn.
    if I_dem is not None:
        ok = kept & (I_dem > 0)
        ax_i.plot(I_dem[ok], z[ok], "o", ms=2.5, color=DEM_COLOUR, label="DEM")
    for tag, label, colour, v, I, err in laws:
        # Markers, not a line: where the law says "no flow" (I = 0) a line would
        # flash between planes.
        flows = material & (I > 0)
        ax_i.plot(I[flows], z[flows], ".", ms=3, color=colour, label=label)
    ax_i.set_xscale("log")
    ax_i.set_xlabel(r"$I$")
    ax_i.legend(fontsize=8, loc="best")
    positive = [x[x > 0] for x in ([I_dem[kept]] if I_dem is not None else []) + [l[4][kept] for l in laws]]
    positive = np.concatenate(positive) if positive else np.array([])
    if positive.size:
        ax_i.set_xlim(positive.min() / 3, positive.max() * 3)
    ax_v.set_ylim(z[0], z[-1])

    title = a.title or f"{os.path.basename(source)}\nrheology {rheology}"
    if local_note and local_note != "available":
        title += f"\n(local law {local_note})"
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    save_png(fig, out)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
