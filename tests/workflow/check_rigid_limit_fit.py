#!/usr/bin/python3
"""price_shortcuts.py's rigid-limit fit (docs/speed-accuracy.md, "Shortcuts"):
q = q_rigid + C kappa^-b made up at four stiffnesses gives q_rigid and C back
at b = 1/2, and the free-b grid picks the b it was made with (0.8); a q that
does not depend on kappa has no soft part.

Usage: check_rigid_limit_fit.py WORKFLOW_DIR
"""
import math
import sys

sys.path.insert(0, sys.argv[1])
import price_shortcuts as ps

kappas = [1e4, 1e5, 3e5, 1e6]
failures = []

fit = ps.rigid_limit_fit(kappas, [3e-5 + 4e-3 * k ** -0.5 for k in kappas], 0.5)
if not (math.isclose(fit["rigid"], 3e-5, rel_tol=1e-9) and math.isclose(fit["C"], 4e-3, rel_tol=1e-9)):
    failures.append("b = 1/2: %r" % fit)
if not math.isclose(fit["soft_fraction"][0], 4e-5 / (3e-5 + 4e-5), rel_tol=1e-9):
    failures.append("soft fraction at 1e4: %r" % fit["soft_fraction"][0])

q = [1e-4 + 0.5 * k ** -0.8 for k in kappas]
best = min((ps.rigid_limit_fit(kappas, q, b) for b in [0.05 * i for i in range(1, 41)]), key=lambda f: f["rms"])
if abs(best["b"] - 0.8) > 1e-9 or best["rms"] > 1e-9:
    failures.append("free b: %r" % best)

flat = ps.rigid_limit_fit(kappas, [2e-4] * 4, 0.5)
if abs(flat["C"]) > 1e-12 or not math.isclose(flat["rigid"], 2e-4, rel_tol=1e-12):
    failures.append("flat: %r" % flat)

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("ok: q_rigid and C at b = 1/2, b = 0.8 from the grid, no soft part when q is flat")
