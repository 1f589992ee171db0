#!/usr/bin/python3
"""Plot the planar coarse-grained profiles of a dem-run run file or a cg fields file.

Usage: workflow/plot_fields.py FILE.h5 [-o out.png] [--title T]

FILE is a dem-run run file or a cg fields file (profiles in the group
/fields/planar of either, read through workflow/fields_file.py). The figure is
one row of five panels sharing the vertical axis z/d: v_x, phi, mu, I (log) and Theta (log), each with horizontal
error bars (the NAME_error datasets). Points with cut == 0 are drawn filled;
points that are cut are drawn hollow and grey, and the z-ranges cut for each
reason (near a wall, low total shear, dilute, no pressure) are shaded with a
distinct light hatch. Dashed lines mark the wall surfaces. Planes holding no
material at all (phi == 0) are left out of every panel but phi: their fields
are undefined. The x-range of mu, I and Theta is set by the dense points (kept,
near-wall and low-shear ones); points of dilute planes far outside it are drawn
as grey triangles at the panel edge, so that one near-empty plane cannot squash
a profile.

Needs only Debian's python3-matplotlib, python3-h5py and python3-numpy; run it
with /usr/bin/python3.
"""

import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402
from figure_output import save_png  # noqa: E402
import fields_file  # noqa: E402
from fields_file import CUT_DILUTE, CUT_LOW_SHEAR, CUT_NEAR_WALL, CUT_NO_PRESSURE  # noqa: E402

# (bit, legend text, face colour, hatch); drawn in this order.
REASONS = [
    (CUT_NEAR_WALL, "near wall (< 3 d)", "0.86", None),
    (CUT_LOW_SHEAR, r"low total shear ($\dot\gamma\,t_\mathrm{avg} < 1$)", "none", "///"),
    (CUT_DILUTE, r"dilute ($\phi < 0.4$)", "none", "..."),
    (CUT_NO_PRESSURE, r"no pressure ($P \leq 0$)", "none", "xx"),
]

# (dataset, axis label, log axis, limits from every point rather than the kept ones)
PANELS = [
    ("vx", r"$v_x$  [$\sqrt{P_0/\rho_s}$]", False, True),
    ("phi", r"$\phi$", False, True),
    ("mu", r"$\mu = \tau/P$", False, False),
    ("I", r"$I$", True, False),
    ("Theta", r"$\Theta = \rho_s T_{xx}/P$", True, False),
]

KEPT_COLOUR = "C0"
CUT_COLOUR = "0.55"


def text_attr(attrs, name, default=None):
    """An attribute decoded to str or a Python scalar, or default when absent."""
    return fields_file.attrs_value(attrs, name, default)


def load(path):
    """Everything the figure needs, read from the file into plain arrays and dicts."""
    with h5py.File(path, "r") as f:
        try:
            g = fields_file.planar_group(f)
            case = fields_file.read_case(f)
        except fields_file.FieldsFileError as e:
            raise SystemExit("plot_fields: %s" % e)
        gname = fields_file.PLANAR
        if "z" not in g:
            raise SystemExit("plot_fields: %s/%s has no dataset z" % (path, gname))
        z = np.asarray(g["z"][()], dtype=float)
        n = z.size
        data = {}
        for name in ["phi"] + [p[0] for p in PANELS]:
            if name in data:
                continue
            if name in g:
                v = np.asarray(g[name][()], dtype=float)
                e = np.asarray(g[name + "_error"][()], dtype=float) if name + "_error" in g else np.zeros(n)
            else:
                v, e = np.full(n, np.nan), np.zeros(n)
            if v.shape != (n,) or e.shape != (n,):
                raise SystemExit("plot_fields: %s/%s/%s does not have the length of z" % (path, gname, name))
            data[name] = (v, np.where(np.isfinite(e), np.abs(e), 0.0))
        cut = np.asarray(g["cut"][()], dtype=np.int64) if "cut" in g else np.zeros(n, dtype=np.int64)
        if cut.shape != (n,):
            raise SystemExit("plot_fields: %s/%s/cut does not have the length of z" % (path, gname))
        ga = g.attrs
        meta = {
            "group": gname,
            "program": text_attr(f.attrs, "program", default="?"),
            "case_source": case["source"],
            "geometry": case["geometry"],
            "dimension": case["dimension"],
            "seed": case["seed"],
            "source": text_attr(f.attrs, "source"),
            "start_snapshot": text_attr(ga, "start_snapshot"),
            "snapshots_used": text_attr(ga, "snapshots_used"),
            "snapshots_total": text_attr(ga, "snapshots_total"),
            "averaging_time": text_attr(ga, "averaging_time"),
            "start_indicator": text_attr(ga, "start_indicator"),
            "statistical_inefficiency": text_attr(ga, "statistical_inefficiency"),
            "jackknife_blocks": text_attr(ga, "jackknife_blocks"),
            "wall_bottom": text_attr(ga, "wall_bottom"),
            "wall_top": text_attr(ga, "wall_top"),
            "spacing": text_attr(ga, "plane_spacing"),
            "periodic_z": 0,
        }
        if "series" in g:
            meta["periodic_z"] = text_attr(g["series"].attrs, "periodic_z", default=0) or 0
    return z, data, cut, meta


def short_case(source):
    """cases/... when the path runs through a cases folder, else the path as given."""
    if not isinstance(source, str):
        return str(source)
    parts = source.replace("\\", "/").split("/")
    if "cases" in parts:
        return "/".join(parts[parts.index("cases"):])
    return source


def fmt_num(v, spec):
    try:
        return format(float(v), spec)
    except (TypeError, ValueError):
        return "?"


def make_title(meta, title):
    if title is None:
        dim = meta["dimension"]
        title = "%s  |  %s, %sD, seed %s" % (
            short_case(meta["case_source"]), meta["geometry"], dim if dim is not None else "?", meta["seed"])
    s0, used, total = meta["start_snapshot"], meta["snapshots_used"], meta["snapshots_total"]
    if s0 is not None and used is not None:
        window = "snapshots %d-%d (%d used" % (int(s0), int(s0) + int(used) - 1, int(used))
        window += " of %d)" % int(total) if total is not None else ")"
    else:
        window = "snapshots ?"
    line2 = "averaging window: start snapshot %s, %s, averaging time %s $t_0$" % (
        s0 if s0 is not None else "?", window, fmt_num(meta["averaging_time"], ".4g"))
    extra = []
    if meta["start_indicator"]:
        extra.append("start set by: %s" % meta["start_indicator"])
    if meta["statistical_inefficiency"] is not None:
        extra.append("statistical inefficiency %s" % fmt_num(meta["statistical_inefficiency"], ".3g"))
    if meta["jackknife_blocks"] is not None:
        extra.append("%s jackknife blocks" % meta["jackknife_blocks"])
    prog = meta["program"]
    if prog == "dem-run":
        extra.append("profiles of dem-run (in situ)")
    elif prog == "cg":
        extra.append("profiles of cg" + (" from " + os.path.basename(meta["source"]) if meta["source"] else ""))
    else:
        extra.append("profiles of %s (%s)" % (prog, meta["group"]))
    return title + "\n" + line2 + "\n" + ", ".join(extra)


def runs(mask):
    """(first, last) index pairs of the contiguous True stretches of mask."""
    out, start = [], None
    for k, m in enumerate(mask):
        if m and start is None:
            start = k
        if not m and start is not None:
            out.append((start, k - 1))
            start = None
    if start is not None:
        out.append((start, len(mask) - 1))
    return out


def plane_edges(z):
    """Edges of the slab each plane stands for: halfway to its neighbours."""
    if z.size == 1:
        return np.array([z[0] - 0.25, z[0] + 0.25])
    mid = 0.5 * (z[1:] + z[:-1])
    return np.concatenate([[z[0] - (mid[0] - z[0])], mid, [z[-1] + (z[-1] - mid[-1])]])


def widen(lo, hi, values, reach):
    """[lo, hi] widened to take in the values that lie at most `reach` beyond it."""
    below = values[(values < lo) & (values >= lo - reach)]
    above = values[(values > hi) & (values <= hi + reach)]
    return (below.min() if below.size else lo), (above.max() if above.size else hi)


def axis_limits(v, e, kept, dense, log, full_range, shown):
    """x-limits: the kept and the dense cut points, with their error bars.

    Dense means neither dilute nor without pressure: near-wall and low-shear
    points are real data and set the range too. Points of dilute planes widen
    it by at most half its span (linear) or one decade (log); those further
    out are drawn as edge markers. Full-range panels (v_x, phi) show every point.
    """
    if not shown.any():
        return None
    if full_range or not dense.any():
        base = shown
    else:
        base = dense
    err = e[base]
    lo_v, hi_v = v[base] - err, v[base] + err
    if log:
        lo_v = np.where(lo_v > 0, lo_v, v[base])
        lo, hi = np.log10(lo_v.min()), np.log10(hi_v.max())
        if not full_range:
            lo, hi = widen(lo, hi, np.log10(v[shown]), 1.0)
        pad = 0.04 * max(hi - lo, 0.3)
        return 10 ** (lo - pad), 10 ** (hi + pad)
    lo, hi = lo_v.min(), hi_v.max()
    span = hi - lo
    if span <= 0:
        span = max(abs(hi), 1e-3) * 0.2
    if not full_range:
        lo, hi = widen(lo, hi, v[shown], 0.5 * span)
    pad = 0.05 * (hi - lo if hi > lo else span)
    return lo - pad, hi + pad


def note_in_emptiest_corner(ax, x, y, log, xlim, text):
    """Write a boxed note where it covers the fewest of the points (x, y)."""
    fx = (np.log10(x) - np.log10(xlim[0])) / (np.log10(xlim[1]) - np.log10(xlim[0])) if log \
        else (x - xlim[0]) / (xlim[1] - xlim[0])
    ylim = ax.get_ylim()
    fy = (y - ylim[0]) / (ylim[1] - ylim[0])
    best = None
    for cy in (0.97, 0.5, 0.03):
        for cx in (0.5, 0.25, 0.75):
            inside = (np.abs(fx - cx) < 0.3) & (np.abs(fy - cy) < 0.05)
            score = int(inside.sum())
            if best is None or score < best[0]:
                best = (score, cx, cy)
    _, cx, cy = best
    va = "top" if cy > 0.7 else "bottom" if cy < 0.3 else "center"
    ax.text(cx, cy + (0.015 if va == "top" else -0.015 if va == "bottom" else 0.0), text,
            transform=ax.transAxes, ha="center", va=va, fontsize=8.5, color="0.2", zorder=6,
            bbox=dict(boxstyle="round,pad=0.25", fc="white", ec="0.6", alpha=0.92))


def log_ticks(ax, lo, hi):
    """Readable ticks on a log axis: no minor labels; under about a decade, ticks at 1, 1.5, 2, 3, 5, 7."""
    ax.xaxis.set_minor_formatter(NullFormatter())
    if np.log10(hi / lo) < 1.3:
        ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 1.5, 2.0, 3.0, 5.0, 7.0)))
        ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _pos: "%g" % float("%.2g" % x)))


def draw_panel(ax, z, v, e, cut, phi, log, full_range, name):
    """One profile; returns True if some cut point was drawn as an off-scale marker."""
    finite = np.isfinite(v)
    has_material = phi > 0 if name != "phi" else np.ones_like(finite)
    shown = finite & has_material
    if log:
        shown &= v > 0
    kept = shown & (cut == 0)
    dense = shown & ((cut & (CUT_DILUTE | CUT_NO_PRESSURE)) == 0)
    limits = axis_limits(v, e, kept, dense, log, full_range, shown)
    if limits is None:
        if not (finite & has_material).any():
            why = "no finite values" if not finite.any() else "no plane holds material"
        else:
            why = "no positive values"
        ax.text(0.5, 0.5, why + "\nto show",
                transform=ax.transAxes, ha="center", va="center", fontsize=9, color="0.3",
                bbox=dict(boxstyle="round", fc="white", ec="0.7"))
        if log:
            ax.set_xscale("log")
        return False
    lo, hi = limits
    if log:
        ax.set_xscale("log")
        # Lower error bars that would cross zero are drawn to the axis edge.
        lower = np.where(v - e > 0, e, v - lo * 0.999)
        lower = np.clip(lower, 0, None)
    else:
        lower = e
    inside = (v >= lo) & (v <= hi)
    off = shown & (cut != 0) & ~inside
    cut_in = shown & (cut != 0) & inside
    if cut_in.any():
        ax.errorbar(v[cut_in], z[cut_in], xerr=[lower[cut_in], e[cut_in]], fmt="o", ms=3.2, mfc="white",
                    mec=CUT_COLOUR, mew=0.8, ecolor=CUT_COLOUR, elinewidth=0.7, capsize=0, zorder=3)
    if kept.any():
        ax.errorbar(v[kept], z[kept], xerr=[lower[kept], e[kept]], fmt="o", ms=3.2, color=KEPT_COLOUR,
                    ecolor=KEPT_COLOUR, elinewidth=0.8, capsize=1.5, zorder=4)
    if off.any():
        left = off & (v < lo)
        right = off & (v > hi)
        for m, x, mk in ((left, lo, "<"), (right, hi, ">")):
            if m.any():
                ax.plot(np.full(m.sum(), x), z[m], linestyle="none", marker=mk, ms=5, mfc="white",
                        mec=CUT_COLOUR, mew=0.8, clip_on=False, zorder=5)
    ax.set_xlim(lo, hi)
    if log:
        log_ticks(ax, lo, hi)
    if not kept.any():
        note_in_emptiest_corner(ax, v[shown], z[shown], log, (lo, hi), "all points cut")
    return bool(off.any())


def shade_cuts(ax, edges, cut):
    present = []
    for bit, label, face, hatch in REASONS:
        stretches = runs((cut & bit) != 0)
        if not stretches:
            continue
        present.append(bit)
        for a, b in stretches:
            ax.axhspan(edges[a], edges[b + 1], facecolor=face, edgecolor="0.6" if hatch else "none",
                       hatch=hatch, linewidth=0, zorder=0)
    return present


def plot(path, out, title):
    z, data, cut, meta = load(path)
    phi = data["phi"][0]
    edges = plane_edges(z)
    walls = []
    if not meta["periodic_z"]:
        for w in ("wall_bottom", "wall_top"):
            if isinstance(meta[w], (int, float)) and np.isfinite(meta[w]):
                walls.append(float(meta[w]))

    plt.rcParams.update({"font.size": 9, "hatch.linewidth": 0.6})
    fig, axes = plt.subplots(1, len(PANELS), sharey=True, figsize=(14, 6.2))
    ylo, yhi = min([edges[0]] + walls), max([edges[-1]] + walls)
    axes[0].set_ylim(ylo - 0.02 * (yhi - ylo) * (ylo < edges[0]), yhi + 0.02 * (yhi - ylo) * (yhi > edges[-1]))
    any_off = False
    present = []
    for ax, (name, label, log, full_range) in zip(axes, PANELS):
        v, e = data[name]
        present = shade_cuts(ax, edges, cut)
        for w in walls:
            ax.axhline(w, color="k", linestyle="--", linewidth=0.9, zorder=2)
        any_off |= draw_panel(ax, z, v, e, cut, phi, log, full_range, name)
        ax.set_xlabel(label)
        ax.grid(True, which="major", color="0.92", linewidth=0.6, zorder=1)
        ax.set_axisbelow(True)
        ax.tick_params(direction="in", top=True, right=True, which="both")
    axes[0].set_ylabel(r"$z/d$")

    n_kept = int((cut == 0).sum())
    handles = [
        Line2D([], [], marker="o", ms=4, color=KEPT_COLOUR, linestyle="none",
               label="kept (cut = 0): %d of %d planes" % (n_kept, z.size)),
        Line2D([], [], marker="o", ms=4, mfc="white", mec=CUT_COLOUR, linestyle="none", label="cut"),
    ]
    if any_off:
        handles.append(Line2D([], [], marker=">", ms=5, mfc="white", mec=CUT_COLOUR, linestyle="none",
                              label="cut, off scale"))
    if walls:
        handles.append(Line2D([], [], color="k", linestyle="--", linewidth=0.9, label="wall surface"))
    for bit, label, face, hatch in REASONS:
        if bit in present:
            k = int(((cut & bit) != 0).sum())
            handles.append(Patch(facecolor=face, edgecolor="0.6" if hatch else "0.75", hatch=hatch,
                                 linewidth=0.5, label="cut: %s, %d planes" % (label, k)))
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 4), frameon=False,
               fontsize=8.5, handlelength=1.8, columnspacing=1.6)
    fig.suptitle(make_title(meta, title), fontsize=9.5, linespacing=1.5)
    rows = (len(handles) + 3) // 4
    fig.subplots_adjust(left=0.05, right=0.985, top=0.85, bottom=0.11 + 0.035 * rows, wspace=0.08)

    try:
        save_png(fig, out, dpi=150)
    finally:
        plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(
        description="Plot the planar profiles (v_x, phi, mu, I, Theta versus z/d) of a dem-run run file "
                    "or a cg fields file (/fields/planar of either).")
    ap.add_argument("file", help="FILE.h5: a dem-run run file or a cg fields file")
    ap.add_argument("-o", "--output", help="PNG to write (default: FILE with .png in place of .h5)")
    ap.add_argument("--title", help="first title line (default: case source, geometry, dimension, seed); "
                                    "the averaging window is always shown below it")
    a = ap.parse_args(argv)
    out = a.output or os.path.splitext(a.file)[0] + ".png"
    try:
        plot(a.file, out, a.title)
    except (OSError, KeyError) as exc:
        print("plot_fields: %s: %s" % (a.file, exc), file=sys.stderr)
        return 1
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
