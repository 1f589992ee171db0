#!/usr/bin/env bash
# Speed against accuracy for the time step (docs/speed-accuracy.md): runs the small 2D
# shear case at several dt/tau_c and prints, per dt, the exit code (3 =
# detected as unstable), wall-clock time, the time-averaged wall stress ratio
# mu_wall = -<tau_wall>/<P_wall> over the second half of 40 t0 of production
# (error from 8 block means), and the
# largest overlap seen at an output.
#   usage: bench/dt_sweep.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dem_run=${1:-$root/build}/dem/dem-run
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '| dt/tau_c | exit | wall s | mu_wall | max overlap/d |\n|---|---|---|---|---|\n'
for dt in 0.01 0.03 0.06 0.1 0.15 0.2 0.3 0.4 0.5; do
  start=$(date +%s.%N)
  set +e
  "$dem_run" --seed 1 "$root/cases/small/shear2d-small.ini" -q --threads 1 -o "$tmp/r$dt" \
    --set contact.dt_over_tc=$dt --set run.n_out=160 --set prepare.compaction_time=30 --set load.V_wall_ramp_time=2 \
    --set run.delta_n=$(/usr/bin/python3 -c "print(max(1, round(200 * 0.06 / $dt)))") >/dev/null 2>"$tmp/err"
  rc=$?
  set -e
  secs=$(/usr/bin/python3 -c "import time; print('%.1f' % (time.time() - $start))")
  stats=$(/usr/bin/python3 - "$tmp/r$dt.run.h5" <<'PY'
import sys
try:
    import h5py, numpy as np
    ts = h5py.File(sys.argv[1])["timeseries"]
    n = len(ts["time"])
    h = n // 2
    if n < 4:
        raise ValueError
    tau = -np.asarray(ts["wall_shear_stress"][h:]); P = np.asarray(ts["wall_normal_stress"][h:])
    mu = tau.mean() / P.mean()
    # error from 8 block means (blocks longer than the stress correlation time)
    b = np.array([t.mean() / p.mean() for t, p in zip(np.array_split(tau, 8), np.array_split(P, 8))])
    print("%.3f +- %.3f | %.4f" % (mu, b.std(ddof=1) / np.sqrt(len(b)), np.max(ts["max_overlap"][:])))
except Exception:
    print("- | -")
PY
)
  printf '| %s | %s | %s | %s |\n' "$dt" "$rc" "$secs" "$stats"
done
