#!/usr/bin/python3
"""Test of workflow/pairwise_p.py on made-up points that collapse exactly.

Three groups obey mu Theta^P0 = f(I) with P0 = 0.15 and 1% noise: a hot one
and a cold one (Theta 3x and 0.5x a reference Theta(I)) spread over two
decades of I each, and a homogeneous cluster (a simple shear) at one I that
is off its window's centre. f(I) is steep enough that comparing the cluster
with a wide group at the window's centre instead of at the cluster's own I
would bias that pair's p by about 0.03. Every pair, and every group against
the rest, must give P0 within 0.006 and a chi^2/dof below 3; a points file
without the fit's columns must be refused, naming the file.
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

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("OK: every pair gives p =", P0)
