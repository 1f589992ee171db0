#!/usr/bin/env bash
# Every preset loads, its case files exist, and its cost is printed: by
# workflow/cost.py, and by a dry run of the Snakefile (quick, a reduced
# family, the paper). The reduced presets keep the paper's simulated time
# (production time within 0.1% of the paper case's, as delta_n is rounded).
#   usage: tests/campaign/presets.sh OUT_DIR BUILD_DIR
source "$(dirname "$0")/campaign_lib.sh"
out=$1 BUILD=$2
rm -rf "$out"
mkdir -p "$out"
/usr/bin/python3 "$ROOT/workflow/cost.py" --all | tee "$out/all.txt"
for p in $(/usr/bin/python3 -c 'import sys; sys.path.insert(0, sys.argv[1]); import campaign; print(*campaign.list_presets())' "$ROOT/workflow"); do
  /usr/bin/python3 "$ROOT/workflow/cost.py" "$p" >"$out/$p.txt"
  grep -q '^total: ' "$out/$p.txt" || { echo "FAIL: cost.py $p printed no total" >&2; exit 1; }
done
for p in quick reduced-2d-mup0.4 paper; do
  snakemake -n -s "$ROOT/workflow/Snakefile" -d "$out/dry-$p" --profile "$ROOT/workflow/profiles/local" \
    --config preset=$p build="$BUILD" >"$out/dry-$p.txt" 2>&1
  grep -q "^campaign $p: .* core-hours" "$out/dry-$p.txt" || { echo "FAIL: the dry run of $p printed no cost" >&2; exit 1; }
  grep "^campaign $p:" "$out/dry-$p.txt"
done
/usr/bin/python3 - "$ROOT/workflow" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import campaign
table = campaign.paper_table()
worst = 0.0
for name in campaign.list_presets():
    if not name.startswith("reduced"):
        continue
    preset = campaign.load_preset(name)
    for r in preset.runs:
        t, row = r.name.split("-")[0], int(r.name.split("-")[1])
        paper = campaign.Run(r.name, campaign.REPO / "cases" / "paper" / r.case.name, 1, [], r.family, preset)
        rel = abs(r.production_time / paper.production_time - 1)
        worst = max(worst, rel)
        if rel > 1e-3:
            sys.exit("FAIL: %s %s: production %.6g t0, paper %.6g t0" % (name, r.name, r.production_time,
                                                                         paper.production_time))
        if r.n_out != int(table[(t, row)]["N_out"]):
            sys.exit("FAIL: %s %s: n_out %d, paper %s" % (name, r.name, r.n_out, table[(t, row)]["N_out"]))
print("reduced presets: the paper's simulated time to within %.2g%% in every run" % (100 * worst))
PY
