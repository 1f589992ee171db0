#!/usr/bin/env bash
# Builds (if needed) and runs the DEM kernel benchmarks, then prints a
# markdown table: rows (kernel, dim, N), ns per particle-step at 1 and 2
# OpenMP threads, the speed-up, and pairs per particle.
#
#   bench/run_benchmarks.sh [extra Google Benchmark flags...]
#
# By default every benchmark is repeated 3 times, the repetitions of all
# benchmarks shuffled (random interleaving, so that a burst of load from
# another user of the machine hits different benchmarks' repetitions), and
# the table shows the medians. Flags given here come later and win, e.g.
# --benchmark_repetitions=1 or --benchmark_filter=BM_ForceLoop. Environment:
#   BUILD_DIR              build tree (default: <repo>/build-bench)
#   JOBS                   parallel build jobs (default 1: the machine is shared)
#   OUT                    JSON output (default: $BUILD_DIR/bench/bench_dem_kernels.json)
#   GR_BENCH_PREP_THREADS  threads for the untimed preparation (default 1)
#   OMP_WAIT_POLICY        passed through; "passive" keeps the 2-thread numbers
#                          sane while another process loads a core (README.md)
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/.." && pwd)"
build="${BUILD_DIR:-$repo/build-bench}"
jobs="${JOBS:-1}"
out="${OUT:-$build/bench/bench_dem_kernels.json}"
py=/usr/bin/python3  # the python3 first on PATH may differ; only json (stdlib) is needed

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$repo" -B "$build" -DGR_BUILD_TESTS=OFF -DGR_BUILD_BENCHMARKS=ON
fi
cmake --build "$build" -j"$jobs" --target bench_dem_kernels

echo "# load average before the run: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores" >&2
mkdir -p "$(dirname "$out")"
"$build/bench/bench_dem_kernels" --benchmark_out="$out" --benchmark_out_format=json \
  --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true \
  --benchmark_display_aggregates_only=true "$@"

"$py" - "$out" <<'EOF'
import json, os, sys

with open(sys.argv[1]) as f:
    doc = json.load(f)

KERNELS = {  # (benchmark, resort) -> row label, in table order
    ("BM_ForceLoop", None): "force loop",
    ("BM_NeighbourRebuild", "0"): "rebuild",
    ("BM_NeighbourRebuild", "1"): "rebuild + resort",
    ("BM_TimeStep", None): "step",
}
order = list(KERNELS.values())

entries = doc.get("benchmarks", [])
have_median = any(b.get("aggregate_name") == "median" for b in entries)
rows = {}  # (label, dim, n) -> {threads: entry}
for b in entries:
    if have_median:
        if b.get("aggregate_name") != "median":
            continue
    elif b.get("run_type", "iteration") != "iteration":
        continue
    parts = b.get("run_name", b["name"]).split("/")
    args = dict(p.split(":", 1) for p in parts[1:] if ":" in p)
    label = KERNELS.get((parts[0], args.get("resort")))
    if label is None:
        continue
    key = (label, int(args["dim"]), int(args["n"]))
    rows.setdefault(key, {})[int(args["threads"])] = b

def ns(b):
    if b is None:
        return None
    if b.get("error_occurred"):
        return "error"
    return b.get("ns_per_particle_step")

def fmt(v):
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    return f"{v:.1f}" if v < 1000 else f"{v:.0f}"

what = "median of repetitions" if have_median else "one run"
ctx = doc.get("context", {})
print()
print(f"ns per particle-step ({what}; wall-clock; {ctx.get('num_cpus', '?')} CPUs, load average at start "
      f"{', '.join(f'{x:.2f}' for x in ctx.get('load_avg', []))}; "
      f"OMP_WAIT_POLICY={os.environ.get('OMP_WAIT_POLICY') or 'unset'})")
print()
print("| kernel | dim | N | 1 thread | 2 threads | speed-up | pairs/particle |")
print("|---|---|---|---|---|---|---|")
notes = []
for key in sorted(rows, key=lambda k: (order.index(k[0]), k[1], k[2])):
    label, dim, n = key
    t1, t2 = rows[key].get(1), rows[key].get(2)
    a, b = ns(t1), ns(t2)
    speed = f"{a / b:.2f}" if isinstance(a, float) and isinstance(b, float) and b > 0 else "-"
    ref = t1 if t1 is not None and not t1.get("error_occurred") else t2
    ppp = ref.get("pairs_per_particle") if ref else None
    print(f"| {label} | {dim}D | {n} | {fmt(a)} | {fmt(b)} | {speed} | {ppp:.2f} |" if ppp is not None
          else f"| {label} | {dim}D | {n} | {fmt(a)} | {fmt(b)} | {speed} | - |")
    if label == "step":
        r = [f"{rows[key][t]['rebuilds_per_step']:.3f} ({t} thr)" for t in (1, 2)
             if t in rows[key] and "rebuilds_per_step" in rows[key][t]]
        if r:
            notes.append(f"step {dim}D N={n}: rebuilds per step {', '.join(r)}")
    for t, e in sorted(rows[key].items()):
        if e.get("error_occurred"):
            notes.append(f"{e['name']}: {e.get('error_message', 'error')}")
if notes:
    print()
    for s in notes:
        print(f"- {s}")
EOF
