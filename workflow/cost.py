#!/usr/bin/python3
"""The cost of a campaign preset, before running it.

    /usr/bin/python3 workflow/cost.py PRESET            # one line per run, then the totals
    /usr/bin/python3 workflow/cost.py PRESET --summary  # the totals only
    /usr/bin/python3 workflow/cost.py --all [--markdown] # one line per preset (docs/campaign.md's table)

particle-steps = N_total (free + wall particles) * total steps (compaction +
delta_n * n_out); core-hours at the ns per particle-step measured on this
machine (workflow/config/common.yaml, `ns_per_particle_step`;
workflow/measure_speed.py measures it). The model is workflow/campaign.py's;
the Snakefile prints the totals on every invocation, a dry run (-n) included.
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import campaign  # noqa: E402


def per_run(preset, out):
    cols = ("run", "N_total", "compaction", "production", "total steps", "t0 prod", "particle-steps",
            "core-h", "wall-h")
    out.write("preset %s: %s\n" % (preset.name, preset.description.strip().splitlines()[0]
                                   if preset.description.strip() else ""))
    out.write("%-44s %8s %11s %12s %12s %8s %10s %9s %8s\n" % cols)
    for r in preset.runs:
        out.write("%-44s %8d %11d %12d %12d %8.0f %10s %9.3g %8.3g\n" % (
            r.stem, r.n_total, r.compaction_steps, r.production_steps, r.total_steps, r.production_time,
            campaign.human(r.particle_steps), r.core_hours, r.wall_hours))
    summary(preset, out)


def summary(preset, out):
    t = preset.totals()
    out.write("total: %d runs, %s particle-steps, %.4g core-hours (%.3g core-days) at %s ns per particle-step "
              "(2D/3D, common.yaml); the longest run %.3g h on %d thread(s)\n" % (
                  t["runs"], campaign.human(t["particle_steps"]), t["core_hours"], t["core_hours"] / 24,
                  "/".join("%g" % preset.ns_per_particle_step[d] for d in (2, 3)),
                  t["longest_run_wall_hours"], preset.threads))


def all_presets(markdown, out):
    rows = []
    for name in campaign.list_presets():
        p = campaign.load_preset(name)
        t = p.totals()
        rows.append((name, t["runs"], campaign.human(t["particle_steps"]), t["core_hours"],
                     t["longest_run_wall_hours"], p.threads))
    if markdown:
        out.write("| preset | runs | particle-steps | core-hours | longest run (h, wall) | threads per run |\n")
        out.write("|---|---|---|---|---|---|\n")
        for r in rows:
            out.write("| `%s` | %d | %s | %.3g | %.3g | %d |\n" % r)
    else:
        for r in rows:
            out.write("%-28s %4d runs %12s particle-steps %12.4g core-hours  longest %.3g h on %d thread(s)\n" % r)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("preset", nargs="?")
    ap.add_argument("--summary", action="store_true")
    ap.add_argument("--all", action="store_true")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args(argv)
    try:
        if a.all:
            all_presets(a.markdown, sys.stdout)
            return 0
        if not a.preset:
            ap.error("a preset (one of %s) or --all" % ", ".join(campaign.list_presets()))
        p = campaign.load_preset(a.preset)
    except campaign.PresetError as e:
        print("cost.py: %s" % e, file=sys.stderr)
        return 2
    (summary if a.summary else per_run)(p, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
