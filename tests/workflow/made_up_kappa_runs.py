"""Made-up fields files of one case at several contact stiffnesses, whose Theta is
Theta_rigid(I) + C(I) kappa^-1/2 exactly: the input of the rigid-limit checks
(check_rigid_limit.py, check_rigid_inputs.py). Only what rigid_limit.py reads is written."""
import h5py
import numpy as np

I = np.geomspace(1e-4, 3e-2, 60)
rigid = 0.5 * I ** 0.9          # made-up rigid-limit temperature
C = 1.27 * I ** 0.2              # and soft part: at I = 1e-4, C / sqrt(1e5) is 5x rigid, at 3e-2 a tenth
rel_error = 0.1                  # each plane's; the extrapolation multiplies it


def write(path, kappa, seed=1, lx="80"):
    theta = rigid + C / np.sqrt(kappa)
    case = "system.Lx = %s\ncontact.kappa = %g\nrun.delta_n = %d\ncontact.mu_p = 0.4\n" % (
        lx, kappa, round(40000 * np.sqrt(kappa / 3.2e6)))
    with h5py.File(path, "w") as f:
        g = f.create_group("case")
        for k, v in dict(source="made-up", dem_version="test", seed=seed, dimension=2, geometry="shear_gravity",
                         mu_p=0.4, Lx=float(lx)).items():
            g.attrs[k] = v
        g.create_dataset("effective", data=case, dtype=h5py.string_dtype())
        g.create_dataset("text", data=case, dtype=h5py.string_dtype())
        p = f.create_group("fields/planar")
        p["I"] = I
        p["mu"] = 0.25 + 0.0 * I
        p["cut"] = np.zeros(len(I), dtype=np.uint8)
        for name in ("Theta", "Theta_centre", "Theta_collective"):
            p[name] = theta
            p[name + "_error"] = rel_error * theta
