#!/usr/bin/python3
"""Smoke check of a figure: the PNG exists, is a valid PNG of sensible size and
is not blank.

usage: tests/workflow/check_png.py FIG.png [FIG2.png ...]
       tests/workflow/check_png.py --fresh DIR --expect NAME.png [--expect ...] -- COMMAND [ARG ...]

The first form only checks. The second empties DIR (creating it), runs COMMAND
in it with MPLBACKEND=Agg, fails if COMMAND exits non-zero, then checks every
--expect PNG (relative to DIR) and that no temporary file of the atomic writer
(workflow/figure_output.py: .NAME.*.part) was left behind.

A PNG passes when it starts with the PNG signature and an IHDR chunk giving a
width and a height above 200 px, matplotlib decodes all of it, and its pixels
have more than one distinct colour and are not all white. Exit status 0 when
everything passes, 1 otherwise (with the reason on stderr).
"""
import argparse
import os
import shutil
import struct
import subprocess
import sys

MIN_PIXELS = 200
SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_problem(path):
    """None when path is a sensible, non-blank PNG; else what is wrong."""
    if not os.path.isfile(path):
        return "no such file"
    with open(path, "rb") as fh:
        head = fh.read(24)
    if len(head) < 24 or head[:8] != SIGNATURE:
        return "not a PNG (bad signature)"
    if head[12:16] != b"IHDR":
        return "not a PNG (first chunk is not IHDR)"
    width, height = struct.unpack(">II", head[16:24])
    if width <= MIN_PIXELS or height <= MIN_PIXELS:
        return "%d x %d px: not above %d px" % (width, height, MIN_PIXELS)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import numpy as np

    try:
        img = mpimg.imread(path)
    except Exception as err:  # a truncated or corrupt stream
        return "cannot be decoded: %s" % err
    if img.shape[0] != height or img.shape[1] != width:
        return "decoded %s, header says %d x %d" % (img.shape, width, height)
    pixels = img.reshape(-1, img.shape[2]) if img.ndim == 3 else img.reshape(-1, 1)
    differs = np.any(pixels != pixels[0], axis=1)  # cheaper than counting the colours
    if not differs.any():
        return "blank: a single colour %s" % pixels[0]
    rgb = pixels[:, :3] if pixels.shape[1] >= 3 else pixels
    non_white = np.count_nonzero(np.any(rgb < 1.0, axis=1))
    if non_white == 0:
        return "blank: every pixel is white"
    print("%s: %d x %d px, %.1f%% of the pixels not white" % (path, width, height, 100.0 * non_white / len(rgb)))
    return None


def main(argv):
    if "--" in argv:
        split = argv.index("--")
        argv, command = argv[:split], argv[split + 1:]
    else:
        command = None
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("pngs", nargs="*", help="PNGs to check")
    ap.add_argument("--fresh", metavar="DIR", help="empty DIR, run the command after -- in it")
    ap.add_argument("--expect", action="append", default=[], metavar="NAME",
                    help="PNG the command must write (relative to DIR)")
    a = ap.parse_args(argv)
    pngs = list(a.pngs)
    if a.fresh is not None:
        if not command:
            ap.error("--fresh needs a command after --")
        shutil.rmtree(a.fresh, ignore_errors=True)
        os.makedirs(a.fresh)
        pngs += [os.path.join(a.fresh, name) for name in a.expect]
        env = dict(os.environ, MPLBACKEND="Agg")
        print("+", " ".join(command), flush=True)
        rc = subprocess.call(command, cwd=a.fresh, env=env)
        if rc != 0:
            print("check_png: the command exited with status %d" % rc, file=sys.stderr)
            return 1
        leftovers = [n for n in os.listdir(a.fresh) if n.endswith(".part")]
        if leftovers:
            print("check_png: temporary files left in %s: %s" % (a.fresh, ", ".join(leftovers)), file=sys.stderr)
            return 1
    elif command is not None:
        ap.error("a command after -- needs --fresh DIR")
    if not pngs:
        ap.error("no PNG to check")
    failed = 0
    for path in pngs:
        problem = png_problem(path)
        if problem:
            print("check_png: %s: %s" % (path, problem), file=sys.stderr)
            failed += 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
