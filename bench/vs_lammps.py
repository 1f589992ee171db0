#!/usr/bin/python3
"""dem-run against LAMMPS on the same sheared states (bench/README.md, "dem-run against LAMMPS").

Run through bench/vs_lammps.sh (which builds dem-run first). For every
(dimension, N): dem-run prepares a warmed-up Lees-Edwards state (compaction
with growth, then production), bench/lammps_data_from_checkpoint.py turns the
checkpoint into a LAMMPS data file, and both codes continue it for S and 2S
steps, alternating, `--reps` times per row; the cost of S steps is the
difference of the two wall times (start-up, reading and the final write
cancel), reported as ns per particle-step, median over the repetitions.
dem-run's timed runs restart from the same state recorded with a case whose
output.dump_every is 0 (add_timed_start), so that both codes' timed steps
write scalar observables only. Physics check: the mean contact number and
contact shear stress over 2S steps, dem-run from an untimed run that keeps
its dump, LAMMPS from its first repetition.

Only /usr/bin/python3 with h5py and numpy; LAMMPS is `lmp` (GRANULAR package).
"""
import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))

# The model (bench/README.md): the same constants in both codes.
KAPPA = 1e4
MU_P = 0.4
RESTITUTION = 0.24
DT_OVER_TC = 0.06
SHEAR_RATE = 0.03
KT_OVER_KN = 2.0 / 7.0
PHI = {3: 0.59, 2: 0.80}
POLY = 0.2


def mean_volume(dim, w=POLY):
    """Mean particle volume (area in 2D) for diameters uniform in [1-w, 1+w]."""
    lo, hi = 1 - w, 1 + w
    if dim == 3:
        return math.pi / 6 * (hi ** 4 - lo ** 4) / (4 * (hi - lo))
    return math.pi / 4 * (hi ** 3 - lo ** 3) / (3 * (hi - lo))


def lammps_gamma_n(dim):
    """gamma_n (a rate) of pair_style gran/hooke/history that equals dem-run's
    contact.damping = lammps: m_eff * 2 gamma_c / m_char (dem/contact_law.hpp,
    dem/case_config.cpp)."""
    m_char = math.pi / 6 if dim == 3 else math.pi / 4
    ln_e = math.log(RESTITUTION)
    gamma_c = math.sqrt(2.0 * m_char * KAPPA / (1.0 + (math.pi / ln_e) ** 2))
    return 2.0 * gamma_c / m_char


def case_text(dim, n, delta_n, compaction_time, dem_skin, dump=True):
    side = (n * mean_volume(dim) / PHI[dim]) ** (1.0 / dim)   # cubic / square box
    lines = [
        "# bench/vs_lammps.py: dense Lees-Edwards shear, contact.damping = lammps",
        "[system]", "dimension = %d" % dim, "geometry = lees_edwards", "n_particles = %d" % n,
        "Lx = %.4f" % side]
    if dim == 3:
        lines.append("Ly = %.4f" % side)
    lines += [
        "polydispersity = %g" % POLY, "packing_fraction = %g" % PHI[dim],
        "[contact]", "kappa = %g" % KAPPA, "mu_p = %g" % MU_P, "restitution = %g" % RESTITUTION,
        "damping = lammps", "dt_over_tc = %g" % DT_OVER_TC,
        # the guard only; at phi = 0.59 the overlaps stay near 1e-3 d (bench/README.md)
        "overlap_limit = 0.1",
        "[load]", "shear_rate = %g" % SHEAR_RATE,
        "[prepare]", "compaction_time = %g" % compaction_time]
    if dim == 3:
        lines.append("insertion_packing = 0.25")
    lines += [
        "[run]", "delta_n = %d" % delta_n, "n_out = 1000000000000", "checkpoint_every = 1000000000000000",
        "skin = %g" % dem_skin,
        "[coarsegrain]", "planar = off", "lines = off",
        "[output]", "dump_every = %d" % (1 if dump else 0), ""]
    return "\n".join(lines)


def run(cmd, log=None, env=None):
    """Runs cmd; returns the wall time in seconds. Output goes to log."""
    with open(log or os.devnull, "w") as out:
        t0 = time.perf_counter()
        rc = subprocess.call(cmd, stdout=out, stderr=subprocess.STDOUT, env=env)
        t = time.perf_counter() - t0
    if rc != 0:
        tail = open(log).read()[-3000:] if log else ""
        sys.exit("vs_lammps: command failed (exit %d): %s\n%s" % (rc, " ".join(cmd), tail))
    return t


def scalar(f, path):
    """A scalar dataset of a checkpoint (stored with shape () or (1,))."""
    return float(np.asarray(f[path][()]).ravel()[0])


def copy_prefix(src, dst):
    for ext in (".ckpt.h5", ".dump.h5.part", ".run.h5"):
        if ext != ".ckpt.h5" and not os.path.exists(src + ext):
            continue   # the timed start has no dump
        shutil.copyfile(src + ext, dst + ext)


def add_timed_start(a, info, work):
    """The start state of the timed runs: the same state, recorded with the case
    whose output.dump_every is 0 (start_state_from_checkpoint --without-dump).
    LAMMPS's timed runs write thermo lines (Z and the virial every K steps);
    dem-run's then write their series rows (the same observables and more)
    and no particle frames. The dump's frames were inside dem-run's timed
    steps before 2026-12-24 (a frame every K steps: 7% of a one-thread run at
    N = 8000, and serial). The physics check keeps the dump (physics_run)."""
    name = "%dd_n%d" % (info["dim"], info["n"])
    case = os.path.join(work, name + ".timed.ini")
    start = os.path.join(work, name + ".timed.start")
    text = case_text(info["dim"], info["n"], info["K"], a.compaction_time, a.dem_skin, dump=False)
    open(case, "w").write(text)
    run([a.start_state_tool, info["start"] + ".ckpt.h5", start + ".ckpt.h5", "--without-dump"],
        os.path.join(work, name + ".timed.start.log"))
    shutil.copyfile(info["start"] + ".run.h5", start + ".run.h5")
    info["timed_case_file"], info["timed_start"] = case, start


def physics_run(a, info, work, nt):
    """An untimed 2S-step run from the start state with its dump, for the
    physics check (dem_physics reads the dump's contact stress)."""
    name = "%dd_n%d" % (info["dim"], info["n"])
    pre = os.path.join(work, "%s.physics.t%d" % (name, nt))
    copy_prefix(info["start"], pre)
    run([a.dem_run, info["case_file"], "--seed", "1", "-q", "--restart", "--threads", str(nt),
         "--max-steps", str(2 * info["S"]), "-o", pre], pre + ".log")
    return dem_physics(pre, info)


class Row:
    pass


def prepare(a, dim, n, work):
    """dem-run prepares the state; returns a dict describing it."""
    K = max(1, int(round(a.particle_steps / n / 5)))   # output interval: 5 samples per S steps
    S = 5 * K
    name = "%dd_n%d" % (dim, n)
    case = os.path.join(work, name + ".ini")
    text = case_text(dim, n, K, a.compaction_time, a.dem_skin)
    prep = os.path.join(work, name + ".prep")
    start = os.path.join(work, name + ".start")
    data = os.path.join(work, name + ".data")
    stamp = os.path.join(work, name + ".json")
    info = None
    if os.path.exists(stamp) and not a.fresh:
        info = json.load(open(stamp))
        if info.get("case") != text or not os.path.exists(data) or not os.path.exists(start + ".ckpt.h5"):
            info = None
    if info is not None:
        print("# %s: reusing the prepared state in %s (--fresh to redo)" % (name, work), flush=True)
        return info
    open(case, "w").write(text)
    dem = [a.dem_run, case, "--seed", "1", "-q", "--threads", str(a.prep_threads), "-o", prep]
    t0 = time.perf_counter()
    # One step first: its (empty) dump is the dump every timed run restarts
    # from, and the checkpoint tells the compaction length.
    run(dem + ["--overwrite", "--max-steps", "1"], prep + ".log")
    shutil.copyfile(prep + ".dump.h5.part", start + ".dump.h5.part")
    with h5py.File(prep + ".ckpt.h5", "r") as f:
        compaction = int(f["scalars/integers"][7])
    with h5py.File(prep + ".run.h5", "r") as f:
        dt = float(f["run"].attrs["dt"])
    warm = K * max(1, int(round(a.warm_time / dt / K)))
    run(dem + ["--restart", "--max-steps", str(compaction + warm - 1)], prep + ".log")
    prep_seconds = time.perf_counter() - t0
    shutil.copyfile(prep + ".run.h5", start + ".run.h5")
    # The start state for dem-run: the prepared checkpoint with no tangential
    # history (a LAMMPS data file cannot carry it, so both codes start from
    # the same springs: none) and no dump frames (the empty dump above).
    # (through the checkpoint code, so that the copy is checksummed and sealed)
    run([a.start_state_tool, prep + ".ckpt.h5", start + ".ckpt.h5"], os.path.join(work, name + ".start.log"))
    with h5py.File(start + ".ckpt.h5", "r") as f:
        v = f["scalars/integers"][:]
        start_step = int(v[4])
        builds = int(v[2])
        Lx, Ly, Lz = (scalar(f, "scalars/" + c) for c in ("Lx", "Ly", "Lz"))
        mass = float(np.sum(f["particles/mass"][:]))
    with h5py.File(prep + ".run.h5", "r") as f:
        ts = f["timeseries"]
        z_start = float(ts["mean_contact_number"][-1])
        last_step = int(ts["step"][-1])
    if last_step != start_step:
        sys.exit("vs_lammps: the prepared state does not end on an output step")
    run(["/usr/bin/python3", os.path.join(HERE, "lammps_data_from_checkpoint.py"), start + ".ckpt.h5", data,
         "--tilt-lead-time", repr(dt)], os.path.join(work, name + ".convert.log"))
    # The conversion itself, checked without the lead: LAMMPS's contacts at
    # step 0 must be dem-run's at the checkpoint, pair for pair.
    exact = os.path.join(work, name + ".nolead.data")
    run(["/usr/bin/python3", os.path.join(HERE, "lammps_data_from_checkpoint.py"), start + ".ckpt.h5", exact],
        os.path.join(work, name + ".convert.log"))
    log0 = os.path.join(work, name + ".step0.lammps.log")
    run(lammps_command(a, 1, exact, dim, a.newton.split(",")[0], dt, 1, 0, log0), log0 + ".out",
        env=dict(os.environ, OMP_NUM_THREADS="1"))
    z_start_lmp = read_lammps_log(log0, dim)["z_start"]
    info = dict(case=text, case_file=case, dim=dim, n=n, K=K, S=S, dt=dt, start=start, data=data,
                start_step=start_step, start_builds=builds, compaction_steps=compaction, warm_steps=warm,
                prep_seconds=prep_seconds, z_start_dem=z_start, z_start_lammps=z_start_lmp, mass=mass,
                box=[Lx, Ly if dim == 3 else Lz, Lz if dim == 3 else 0.0])
    json.dump(info, open(stamp, "w"), indent=1)
    print("# %s: prepared in %.0f s (compaction %d + production %d steps, dt = %.6g), box %s, "
          "S = %d steps, output every %d" % (name, prep_seconds, compaction, warm, dt,
                                             " x ".join("%.3f" % v for v in info["box"] if v), S, K), flush=True)
    return info


def dem_physics(prefix, info):
    """Contact number and contact stress of the outputs after the start step."""
    dim = info["dim"]
    with h5py.File(prefix + ".run.h5", "r") as f:
        ts = f["timeseries"]
        step = np.asarray(ts["step"][:])
        zc = np.asarray(ts["mean_contact_number"][:])[step > info["start_step"]]
    with h5py.File(prefix + ".dump.h5.part", "r") as f:   # a --max-steps stop leaves the dump open
        g = f["particles/all"]
        fstep = np.asarray(g["contact_stress/step"][:])
        sel = np.nonzero(fstep > info["start_step"])[0]
        value = g["contact_stress/value"]
        sig = np.asarray(value[sel[0]:sel[-1] + 1])        # frames x N x D*D
        names = [c.decode() if isinstance(c, bytes) else str(c) for c in value.attrs["components"]]
        r = np.asarray(g["radius"][:])
    vol_p = 4.0 / 3.0 * math.pi * r ** 3 if dim == 3 else math.pi * r ** 2
    Lx, Lb, Lc = info["box"]
    vbox = Lx * Lb * Lc if dim == 3 else Lx * Lb
    s = np.einsum("fnc,n->fc", sig, vol_p) / vbox              # box contact stress, frames x D*D
    # Components by name (a 2D dump stores xx xz zx zz, a 3D one all nine).
    tau = s[:, names.index("zx")]                              # sigma_zx = (1/V) sum f_z (x_c - x_i)
    p = -sum(s[:, names.index(c + c)] for c in ("xyz" if dim == 3 else "xz")) / dim
    return dict(z=zc, tau=tau, p=p, z_start=info["z_start_dem"])


def lammps_command(a, ranks, data, dim, newton, dt, nevery, nsteps, log):
    mpi = [a.mpirun] + (["--allow-run-as-root"] if os.geteuid() == 0 else []) + ["--oversubscribe", "-np", str(ranks)]
    return ([] if ranks == 1 else mpi) + [
        a.lmp, "-in", os.path.join(HERE, "vs_lammps.in"), "-log", log, "-screen", "none",
        "-var", "data", data, "-var", "dim", str(dim), "-var", "newton", newton,
        "-var", "kn", repr(KAPPA), "-var", "kt", repr(KT_OVER_KN * KAPPA),
        "-var", "gn", repr(lammps_gamma_n(dim)), "-var", "mu", repr(MU_P), "-var", "dt", repr(dt),
        "-var", "rate", repr(SHEAR_RATE), "-var", "skin", repr(a.lammps_skin),
        "-var", "nevery", str(nevery), "-var", "nsteps", str(nsteps)]


def read_lammps_log(log, dim):
    text = open(log).read()
    loop = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps", text)
    builds = re.search(r"Neighbor list builds = (\d+)", text)
    rows = []
    lines = text.splitlines()
    for k, line in enumerate(lines):
        if line.split()[:2] == ["Step", "c_z"]:
            for row in lines[k + 1:]:
                parts = row.split()
                if not parts or not re.match(r"^-?\d+$", parts[0]):
                    break
                rows.append([float(v) for v in parts])
            break
    rows = np.array(rows)
    out = dict(loop=float(loop.group(1)), builds=int(builds.group(1)), steps=int(loop.group(3)))
    if len(rows):
        step, zc, pxx, pyy, pzz, pxy, pxz = (rows[:, c] for c in range(7))
        mtot = rows[:, 8]
        later = step > 0
        shear = -(pxz if dim == 3 else pxy)                  # sigma_zx of dem-run's frame
        press = (pxx + pyy + pzz) / 3 if dim == 3 else (pxx + pyy) / 2
        out.update(z=zc[later], tau=shear[later], p=press[later], z_start=float(zc[0]), mass=float(mtot[0]))
    return out


def mean_err(v):
    v = np.asarray(v, dtype=float)
    if len(v) < 2:
        return float(np.mean(v)), float("nan")
    return float(np.mean(v)), float(np.std(v, ddof=1) / math.sqrt(len(v)))


def main(argv=None):
    ap = argparse.ArgumentParser(description="dem-run against LAMMPS gran/hooke/history, same states, same steps")
    ap.add_argument("--dem-run", required=True, help="the dem-run binary")
    ap.add_argument("--start-state-tool", required=True,
                    help="bench/start_state_from_checkpoint (zeroes the contact histories of the start state)")
    ap.add_argument("--lmp", default="lmp", help="LAMMPS binary (default lmp)")
    ap.add_argument("--mpirun", default="mpirun", help="MPI launcher for 2 ranks (default mpirun)")
    ap.add_argument("--work", default=None, help="work folder (default: build/vs_lammps next to bench/)")
    ap.add_argument("--dims", default="3,2")
    ap.add_argument("--sizes", default="2000,8000")
    ap.add_argument("--large", action="store_true", help="also N = 50000")
    ap.add_argument("--threads", default="1,2", help="dem-run threads = LAMMPS MPI ranks")
    ap.add_argument("--reps", type=int, default=3, help="alternations per row (median reported)")
    ap.add_argument("--particle-steps", type=float, default=1e7,
                    help="N * S, the work of one S-step run (default 1e7: S = 5000 at N = 2000)")
    ap.add_argument("--newton", default="off,on", help="LAMMPS newton settings to time")
    ap.add_argument("--lammps-skin", type=float, default=0.15)
    ap.add_argument("--dem-skin", type=float, default=0.2, help="dem-run run.skin (default: its own default 0.2)")
    ap.add_argument("--compaction-time", type=float, default=20.0, help="t0 (growth in the first half)")
    ap.add_argument("--warm-time", type=float, default=5.0, help="t0 of sheared production before the start state")
    ap.add_argument("--prep-threads", type=int, default=1)
    ap.add_argument("--fresh", action="store_true", help="redo the prepared states")
    ap.add_argument("--json", default=None, help="also write the results here")
    a = ap.parse_args(argv)

    t_begin = time.perf_counter()
    work = a.work or os.path.join(os.path.dirname(HERE), "build", "vs_lammps")
    os.makedirs(work, exist_ok=True)
    dims = [int(v) for v in a.dims.split(",")]
    sizes = [int(v) for v in a.sizes.split(",")] + ([50000] if a.large else [])
    threads = [int(v) for v in a.threads.split(",")]
    newtons = a.newton.split(",")
    lmp_env = dict(os.environ, OMP_NUM_THREADS="1")
    load0 = os.getloadavg()
    uname = os.uname()
    print("# vs_lammps: %s, %d CPUs, load average %.2f %.2f %.2f; OMP_WAIT_POLICY=%s; LAMMPS %s"
          % (uname.nodename, os.cpu_count(), *load0, os.environ.get("OMP_WAIT_POLICY", "unset"), a.lmp), flush=True)

    rows, physics = [], []
    for dim in dims:
        for n in sizes:
            info = prepare(a, dim, n, work)
            add_timed_start(a, info, work)
            name = "%dd_n%d" % (dim, n)
            S, N = info["S"], n
            phys_dem = physics_run(a, info, work, threads[0])
            for nt in threads:
                load = os.getloadavg()
                times = {"dem": [], **{"lmp_" + nw: [] for nw in newtons}}
                loops = {"lmp_" + nw: [] for nw in newtons}
                builds = {}
                for rep in range(a.reps):
                    codes = ["dem"] + ["lmp_" + nw for nw in newtons]
                    if rep % 2 == 1:
                        codes.reverse()
                    for code in codes:
                        wall = {}
                        for steps in (S, 2 * S):
                            tag = "%s.%s.t%d.r%d.s%d" % (name, code, nt, rep, steps)
                            pre = os.path.join(work, tag)
                            if code == "dem":
                                copy_prefix(info["timed_start"], pre)
                                wall[steps] = run([a.dem_run, info["timed_case_file"], "--seed", "1", "-q", "--restart",
                                                   "--threads", str(nt), "--max-steps", str(steps), "-o", pre],
                                                  pre + ".log")
                                with h5py.File(pre + ".ckpt.h5", "r") as f:
                                    b = int(f["scalars/integers"][2]) - info["start_builds"]
                                os.remove(pre + ".ckpt.h5")
                                if os.path.exists(pre + ".ckpt.prev.h5"):
                                    os.remove(pre + ".ckpt.prev.h5")
                                if steps == 2 * S:
                                    builds.setdefault("dem", []).append(b)
                            else:
                                nw = code[4:]
                                cmd = lammps_command(a, nt, info["data"], dim, nw, info["dt"], info["K"], steps,
                                                     pre + ".lammps.log")
                                wall[steps] = run(cmd, pre + ".out", env=lmp_env)
                                lg = read_lammps_log(pre + ".lammps.log", dim)
                                if abs(lg["mass"] / info["mass"] - 1) > 1e-12:
                                    sys.exit("vs_lammps: LAMMPS total mass %.17g differs from dem-run's %.17g"
                                             % (lg["mass"], info["mass"]))
                                loops[code].append((steps, lg["loop"]))
                                if steps == 2 * S:
                                    builds.setdefault(code, []).append(lg["builds"])
                                    if rep == 0 and nt == threads[0]:
                                        if code == "lmp_" + newtons[0]:
                                            phys_lmp = lg
                        times[code].append((wall[2 * S] - wall[S]) / (S * N) * 1e9)
                r = dict(dim=dim, n=n, threads=nt, S=S, load=load,
                         ns={c: statistics.median(v) for c, v in times.items()},
                         ns_all={c: v for c, v in times.items()},
                         loop_ns={c: statistics.median([t / (s * N) * 1e9 for s, t in v if s == 2 * S])
                                  for c, v in loops.items()},
                         rebuilds_per_1000={c: 1000.0 * statistics.median(v) / (2 * S) for c, v in builds.items()})
                best = min(newtons, key=lambda nw: r["ns"]["lmp_" + nw])
                r["lammps_best"] = best
                r["ratio"] = r["ns"]["lmp_" + best] / r["ns"]["dem"]
                rows.append(r)
                print("# %dD N=%d %d thr/ranks: dem-run %.1f ns, LAMMPS %s ns (load %.2f)"
                      % (dim, n, nt, r["ns"]["dem"],
                         ", ".join("newton %s %.1f" % (nw, r["ns"]["lmp_" + nw]) for nw in newtons), load[0]),
                      flush=True)
            pd, pl = phys_dem, phys_lmp
            physics.append(dict(dim=dim, n=n, S=S, samples=[len(pd["z"]), len(pl["z"])],
                                z_start=[info["z_start_dem"], info["z_start_lammps"]],
                                z=[mean_err(pd["z"]), mean_err(pl["z"])],
                                tau=[mean_err(pd["tau"]), mean_err(pl["tau"])],
                                p=[mean_err(pd["p"]), mean_err(pl["p"])],
                                tau_series=[list(map(float, pd["tau"])), list(map(float, pl["tau"]))]))

    minutes = (time.perf_counter() - t_begin) / 60
    mpi_note = "MPI ranks (%s -np 2)" % a.mpirun
    print()
    print("ns per particle-step (wall-clock of S and 2S steps, difference; median of %d alternations, their "
          "range beside: a negative value means the 2S run was faster than the S run, i.e. load noise); "
          "dem-run threads = LAMMPS %s; OMP_WAIT_POLICY=%s; load average (1 min) at the start of each row"
          % (a.reps, mpi_note, os.environ.get("OMP_WAIT_POLICY", "unset")))
    print()
    head = "| dim | N | S | threads/ranks | dem-run | " + " | ".join("LAMMPS newton %s" % nw for nw in newtons) + \
           " | LAMMPS / dem-run | LAMMPS Loop time | range dem-run; LAMMPS | rebuilds/1000 steps dem-run, LAMMPS | load |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for r in rows:
        c = "lmp_" + r["lammps_best"]
        rng = lambda v: "%.0f-%.0f" % (min(v), max(v))
        print("| %dD | %d | %d | %d | %.1f | %s | %.2f (newton %s) | %.1f | %s; %s | %.1f, %.1f | %.2f |" % (
            r["dim"], r["n"], r["S"], r["threads"], r["ns"]["dem"],
            " | ".join("%.1f" % r["ns"]["lmp_" + nw] for nw in newtons), r["ratio"], r["lammps_best"],
            r["loop_ns"][c], rng(r["ns_all"]["dem"]), rng(r["ns_all"][c]),
            r["rebuilds_per_1000"]["dem"], r["rebuilds_per_1000"][c], r["load"][0]))
    print()
    print("Physics over 2S steps (dem-run: an untimed run with its dump; LAMMPS: the first alternation; "
          "%d thread/rank; LAMMPS newton %s): mean +- "
          "standard error of the samples (every S/5 steps; correlated, so the error is a lower bound)"
          % (threads[0], newtons[0]))
    print()
    print("| dim | N | steps | Z at start dem-run, LAMMPS | Z dem-run | Z LAMMPS | tau_xz dem-run | tau_xz LAMMPS "
          "| p dem-run | p LAMMPS | tau_xz after S/5 steps dem-run, LAMMPS |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for q in physics:
        f = lambda m: "%.4g +- %.2g" % m
        print("| %dD | %d | %d | %.3f, %.3f | %s | %s | %s | %s | %s | %s | %.4g, %.4g |" % (
            q["dim"], q["n"], 2 * q["S"], q["z_start"][0], q["z_start"][1], f(q["z"][0]), f(q["z"][1]),
            f(q["tau"][0]), f(q["tau"][1]), f(q["p"][0]), f(q["p"][1]),
            q["tau_series"][0][0], q["tau_series"][1][0]))
    print()
    print("whole run: %.1f min; load average at the start %.2f %.2f %.2f, at the end %.2f %.2f %.2f"
          % (minutes, *load0, *os.getloadavg()))
    if a.json:
        json.dump(dict(rows=rows, physics=physics, minutes=minutes, load_start=load0, load_end=os.getloadavg()),
                  open(a.json, "w"), indent=1)


if __name__ == "__main__":
    main()
