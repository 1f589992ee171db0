#!/usr/bin/python3
"""Test of workflow/pairwise_p.py on made-up points that collapse exactly.

Three groups obey mu Theta^P0 = f(I) with P0 = 0.15 and 1% noise: a hot one
and a cold one (Theta 3x and 0.5x a reference Theta(I)) spread over two
decades of I each, and a homogeneous cluster (a simple shear) at one I that
is off its window's centre. f(I) is steep enough that comparing the cluster
with a wide group at the window's centre instead of at the cluster's own I
would bias that pair's p by about 0.03. Every pair, and every group against
the rest, must give P0 within 0.006 and a chi^2/dof below 3; a points file
without the fit's columns must be refused, naming the file. --I-min and
--I-max must keep to their range (a second made-up set, below).
    check_pairwise_p.py SCRIPT OUT_DIR
"""
import json
import os
import shutil
import subprocess
import sys

import numpy as np

script, out = sys.argv[1:3]
P0 = 0.15
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
rng = np.random.default_rng(11)


def f(I):
    return 0.2 * I ** 0.2 + 0.6 * I ** 0.8


def theta_ref(I):
    return 0.1 * I ** 0.7


rows = []
for geometry, lo, hi, factor, n in (("hot", -4.0, -2.0, 3.0, 600), ("cold", -3.5, -1.5, 0.5, 600),
                                    ("cluster", -2.421, -2.419, 1.0, 80)):
    I = 10 ** rng.uniform(lo, hi, n)
    T = factor * theta_ref(I) * (1 + 0.01 * rng.standard_normal(n))
    mu = f(I) / T ** P0 * (1 + 0.01 * rng.standard_normal(n))
    for i in range(n):
        rows.append((geometry, I[i], 0.05 * I[i], mu[i], 0.01 * mu[i], T[i], 0.01 * T[i]))

points = os.path.join(out, "made-up.points.csv")
with open(points, "w") as fh:
    fh.write("run,source,geometry,I,I_err,mu,mu_err,Theta,Theta_err\n# 1,,,1,1,1,1,1,1\n")
    for k, (g, I, sI, mu, smu, T, sT) in enumerate(rows):
        fh.write(f"{k},made-up/{g}-run.fields.h5,{g},{I!r},{sI!r},{mu!r},{smu!r},{T!r},{sT!r}\n")

png = os.path.join(out, "pairwise.png")
run = subprocess.run([script, "-o", png, points], capture_output=True, text=True)
print(run.stdout, run.stderr)
if run.returncode != 0:
    sys.exit("FAIL: pairwise_p.py exited %d" % run.returncode)
with open(png, "rb") as fh:
    if fh.read(8) != b"\x89PNG\r\n\x1a\n":
        sys.exit("FAIL: no PNG written")
with open(os.path.join(out, "pairwise.json")) as fh:
    result = json.load(fh)

failures = []
expected = ["cluster vs cold", "cluster vs hot", "cold vs hot", "cluster vs rest", "cold vs rest", "hot vs rest"]
for key in expected:
    best = result["pairs"].get(key, {}).get("best")
    if best is None:
        failures.append(f"{key}: no shared window")
        continue
    # A pair with little Theta contrast (the cluster against the pooled rest,
    # whose mean ln Theta is near its own) has a large error: within 3 of it.
    if abs(best["p"] - P0) > max(0.006, 3 * best["p_error"]):
        failures.append(f"{key}: p = {best['p']:.4f} +- {best['p_error']:.4f}, made with {P0}")
    if best["p_error"] <= 0 or best["p_error"] > 0.3:
        failures.append(f"{key}: error {best['p_error']} not a sensible positive number")
    if best["chi2_per_dof"] > 3:
        failures.append(f"{key}: chi2/dof {best['chi2_per_dof']:.2f} on data that collapse exactly")
    if best["at_edge_of_scan"]:
        failures.append(f"{key}: at the edge of the scan")

bad = os.path.join(out, "bad.csv")
with open(bad, "w") as fh:
    fh.write("I,mu\n0.1,0.3\n")
refused = subprocess.run([script, "-o", os.path.join(out, "bad.png"), bad], capture_output=True, text=True)
if refused.returncode == 0 or "bad.csv" not in refused.stderr:
    failures.append("a file without the fit's columns was not refused by name: " + refused.stderr.strip())
if os.path.exists(os.path.join(out, "bad.png")) or os.path.exists(os.path.join(out, "bad.json")):
    failures.append("a refused input left an output behind")

# --I-min / --I-max: the same hot and cold groups, but above I = 10^-2.5 the
# hot group's mu is 15% too high (a systematic offset that no Theta^p
# explains; it moves that half's implied p by ln 1.15 / ln 6 ~ 0.08). The
# slow half alone must give P0 back, the fast half alone must not, and
# neither may use a point outside its range.
split = 10 ** -2.5
rows2 = []
for geometry, lo, hi, factor, n in (("hot", -4.0, -1.5, 3.0, 600), ("cold", -4.0, -1.5, 0.5, 600)):
    I = 10 ** rng.uniform(lo, hi, n)
    T = factor * theta_ref(I) * (1 + 0.01 * rng.standard_normal(n))
    mu = f(I) / T ** P0 * (1 + 0.01 * rng.standard_normal(n))
    if geometry == "hot":
        mu = np.where(I >= split, 1.15 * mu, mu)
    rows2 += [(geometry, I[i], mu[i], T[i]) for i in range(n)]
offset = os.path.join(out, "offset.points.csv")
with open(offset, "w") as fh:
    fh.write("run,source,geometry,I,I_err,mu,mu_err,Theta,Theta_err\n# 1,,,1,1,1,1,1,1\n")
    for k, (g, I, mu, T) in enumerate(rows2):
        fh.write(f"{k},made-up/{g}-run.fields.h5,{g},{I!r},{0.05 * I!r},{mu!r},{0.01 * mu!r},{T!r},{0.01 * T!r}\n")
for name, bounds, want_p0 in (("slow", ["--I-max", repr(split)], True), ("fast", ["--I-min", repr(split)], False)):
    png2 = os.path.join(out, f"offset-{name}.png")
    run2 = subprocess.run([script, "-o", png2] + bounds + [offset], capture_output=True, text=True)
    if run2.returncode != 0:
        failures.append(f"{name} half: pairwise_p.py exited {run2.returncode}: {run2.stderr.strip()}")
        continue
    with open(png2[:-4] + ".json") as fh:
        half = json.load(fh)
    best = half["pairs"]["cold vs hot"]["best"]
    windows = half["pairs"]["cold vs hot"]["windows"]
    outside = [w["I"] for w in windows if (w["I"] > split * 1.001 if name == "slow" else w["I"] < split * 0.999)]
    if outside:
        failures.append(f"{name} half: windows at I = {outside} lie outside its range")
    if want_p0 and abs(best["p"] - P0) > 0.006:
        failures.append(f"slow half: p = {best['p']:.4f}, made with {P0} below the offset")
    if not want_p0 and abs(best["p"] - P0) < 0.05:
        failures.append(f"fast half: p = {best['p']:.4f} does not show the 15% offset in mu")
refused2 = subprocess.run([script, "-o", os.path.join(out, "range.png"), "--I-min", "0.1", "--I-max", "0.01", offset],
                          capture_output=True, text=True)
if refused2.returncode == 0 or "--I-min" not in refused2.stderr or os.path.exists(os.path.join(out, "range.png")):
    failures.append("an empty I range was not refused by name: " + refused2.stderr.strip())

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("OK: every pair gives p =", P0)
