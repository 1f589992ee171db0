#!/usr/bin/python3
"""price_shortcuts.py adopt: a campaign run is taken as a study variant only
when it is that variant (docs/speed-accuracy.md, "Shortcuts").

A made-up fields file whose effective case is the reduced S3-18 case file
with the kappa study's overrides for 1e5 (3600 outputs) is adopted: its
fields are copied and its record has the run's steps and no measured cost.
The same file offered as the 3e4 variant, or under another seed, is refused
with exit 2 naming the key, and nothing is written.

Usage: check_shortcut_adopt.py PRICE_SHORTCUTS.py OUT_DIR
"""
import configparser
import json
import math
import os
import shutil
import subprocess
import sys

import h5py

script, out = sys.argv[1], os.path.abspath(sys.argv[2])
root = os.path.dirname(os.path.dirname(os.path.abspath(script)))
shutil.rmtree(out, ignore_errors=True)
campaign = os.path.join(out, "campaign")
os.makedirs(os.path.join(campaign, "fields"))
os.makedirs(os.path.join(campaign, "runs"))

case = os.path.join(root, "cases", "reduced", "S3-18-2d-mup0.4-shear_gravity.ini")
c = configparser.ConfigParser(inline_comment_prefixes=("#",))
c.optionxform = str   # dem-run's effective case spells keys as the case file does
c.read(case)
paper = configparser.ConfigParser(inline_comment_prefixes=("#",))
paper.read(os.path.join(root, "cases", "paper", "S3-18-2d-mup0.4-shear_gravity.ini"))
delta_n = round(int(paper["run"]["delta_n"]) * math.sqrt(1e5 / 3.2e6))
effective = {"%s.%s" % (s, k): v for s in c.sections() for k, v in c[s].items()}
effective.update({"contact.kappa": "100000", "run.delta_n": str(delta_n), "run.n_out": "3600",
                  "run.checkpoint_every": "141420", "output.dump_every": "0"})
stem = "S3-18-2d-mup0.4-shear_gravity.seed1"
fields = os.path.join(campaign, "fields", stem + ".fields.h5")
with h5py.File(fields, "w") as f:
    g = f.create_group("case")
    for k, v in dict(source="made-up", dem_version="test", seed=1, dimension=2, geometry="shear_gravity",
                     mu_p=0.4, Lx=80.0).items():
        g.attrs[k] = v
    text = "\n".join("%s = %s" % kv for kv in effective.items()) + "\n"
    g.create_dataset("effective", data=text, dtype=h5py.string_dtype())
    g.create_dataset("text", data=text, dtype=h5py.string_dtype())
    f.create_group("fields/planar").create_dataset("z", data=[1.0, 2.0])
with open(os.path.join(campaign, "runs", stem + ".json"), "w") as fh:
    json.dump(dict(steps=26162865, dt=0.00041, delta_n=delta_n, outputs=3600, fingerprint="abc"), fh)

results = os.path.join(out, "shortcuts")


def adopt(value, seed="1"):
    return subprocess.run(["/usr/bin/python3", script, "adopt", "--study", "kappa", "--row", "S3-18",
                           "--values", value, "--n-out", "3600", "--seed", seed, "--fields", fields,
                           "--results", results], capture_output=True, text=True)


failures = []
wrong = adopt("3e4")
if wrong.returncode != 2 or "contact.kappa" not in wrong.stderr:
    failures.append("3e4: exit %d, stderr %r" % (wrong.returncode, wrong.stderr))
other_seed = adopt("1e5", seed="2")
if other_seed.returncode != 2 or "seed" not in other_seed.stderr:
    failures.append("seed 2: exit %d, stderr %r" % (other_seed.returncode, other_seed.stderr))
if os.path.exists(results):
    failures.append("a refused adoption wrote %s" % results)

right = adopt("1e5")
record_path = os.path.join(results, "kappa", "S3-18", "100000.json")
if right.returncode != 0 or not os.path.exists(record_path):
    failures.append("1e5: exit %d, stderr %r" % (right.returncode, right.stderr))
else:
    record = json.load(open(record_path))
    if record["cpu_seconds"] is not None or record["steps"] != 26162865 or record["particles"] != int(c["system"]["n_particles"]):
        failures.append("record %r" % record)
    if abs(record["production_time"] - 3600 * delta_n * 0.00041) > 1e-9:
        failures.append("production_time %r" % record["production_time"])
    with h5py.File(os.path.join(results, "kappa", "S3-18", "100000.fields.h5"), "r") as f:
        if list(f["fields/planar/z"][:]) != [1.0, 2.0]:
            failures.append("the fields file was not copied")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("ok: adopted 1e5; refused 3e4 (kappa) and seed 2")
