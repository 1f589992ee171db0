#!/usr/bin/python3
"""The campaign's presets: which runs, with which overrides, and what they cost.

One module shared by workflow/Snakefile, workflow/cost.py and workflow/status,
so the three always agree on the run list. A preset is a YAML file in
workflow/config/ (docs/campaign.md), merged over workflow/config/common.yaml.

    import campaign
    preset = campaign.load_preset("reduced-2d-mup0.4")
    for run in preset.runs: print(run.name, run.particle_steps, run.core_hours)

Cost model (docs/campaign.md, "Cost"): particle-steps = N_total * total steps,
where N_total = free + wall particles and total steps = compaction + delta_n *
n_out. The compaction length is dem-run's own rule (dem/simulation.cpp) taken
at the expected particle volume; the wall particles are the measured rough-wall
density (per unit floor area per wall) times the floor area. Core-hours =
particle-steps * ns_per_particle_step (measured on this machine per dimension,
common.yaml) / 3.6e12.

Needs only the standard library and Debian's python3-yaml (a dependency of
snakemake); run with /usr/bin/python3.
"""

import configparser
import csv
import math
import os
import subprocess
from fractions import Fraction
from pathlib import Path

import yaml

WORKFLOW = Path(__file__).resolve().parent
REPO = WORKFLOW.parent
CONFIG_DIR = WORKFLOW / "config"
PAPER_TABLE = REPO / "cases" / "paper-runs.csv"

# family name -> (table of the SM, dimension, mu_p)
FAMILIES = {
    "3d-mup0.4": ("S1", 3, "0.4"),
    "3d-mup0.1": ("S2", 3, "0.1"),
    "2d-mup0.4": ("S3", 2, "0.4"),
    "2d-mup0.1": ("S4", 2, "0.1"),
    "inclined": ("S5", 3, "0.4"),
}
TABLE_FAMILY = {v[0]: k for k, v in FAMILIES.items()}
PLANAR_GEOMETRIES = ("simple_shear", "shear_gravity", "chute", "concave", "lees_edwards")

# dem-run's defaults for the keys the cost model reads (dem/case_config.cpp;
# `dem-run --print-params`). Checked against the binary when it is there
# (defaults_from_binary).
DEFAULTS = {
    "system.Lx": "0", "system.Ly": "0", "system.polydispersity": "0.2",
    "contact.kappa": "3.2e6", "contact.restitution": "0.24", "contact.dt_over_tc": "0.06",
    "prepare.insertion_packing": "0.25", "prepare.compaction_time": "0",
    "prepare.compaction_settle_time": "20", "prepare.compaction_speed": "1",
    "run.checkpoint_every": "0",
    "coarsegrain.plane_spacing": "0.25", "coarsegrain.lines_y": "50", "coarsegrain.lines_z": "60",
    "coarsegrain.series_bins": "100",
}


class PresetError(Exception):
    pass


def number(text):
    """A case value as float; fractions such as 2/3 are accepted, as dem-run does."""
    text = str(text).strip()
    if "/" in text:
        return float(Fraction(text))
    return float(text)


def read_case(path, overrides=()):
    """{section.key: value} of an INI case file with --set overrides applied."""
    cp = configparser.ConfigParser(inline_comment_prefixes=("#",), interpolation=None)
    cp.optionxform = str
    with open(path) as fh:
        cp.read_file(fh)
    values = {"%s.%s" % (s, k): v.strip() for s in cp.sections() for k, v in cp.items(s)}
    for o in overrides:
        key, _, value = o.partition("=")
        values[key.strip()] = value.strip()
    return values


def paper_table():
    """{(table, row): csv row dict} of cases/paper-runs.csv."""
    with open(PAPER_TABLE) as fh:
        return {(r["table"], int(r["row"])): r for r in csv.DictReader(fh)}


class Run:
    """One dem-run of a preset: case file, seed, overrides, and its cost estimate."""

    def __init__(self, name, case, seed, overrides, family, preset):
        self.name = name                  # file stem: runs/<preset>/<name>.seed<seed>.run.h5
        self.case = Path(case)            # absolute
        self.seed = int(seed)
        self.overrides = list(overrides)  # ["section.key=value", ...]
        self.family = family
        self.preset = preset
        v = dict(DEFAULTS)
        v.update(read_case(self.case, self.overrides))
        self.values = v
        self.dimension = int(v["system.dimension"])
        self.geometry = v["system.geometry"]
        self.mu_p = v["contact.mu_p"]
        self.n_free = int(v["system.n_particles"])
        self.delta_n = int(v["run.delta_n"])
        self.n_out = int(v["run.n_out"])
        self._estimate(preset)

    @property
    def stem(self):
        return "%s.seed%d" % (self.name, self.seed)

    @property
    def planar(self):
        return self.geometry in PLANAR_GEOMETRIES

    @property
    def lines(self):
        return self.geometry == "inclined_chute"

    def _estimate(self, preset):
        v, d, g = self.values, self.dimension, self.geometry
        Lx, Ly = number(v["system.Lx"]), number(v["system.Ly"])
        if Lx == 0:
            Lx = 120 if g == "inclined_chute" else (20 if d == 3 else 160)
        if d == 3 and Ly == 0:
            Ly = 40 if g == "inclined_chute" else 16
        area = Lx * Ly if d == 3 else Lx
        walls = 0 if g == "lees_edwards" else (1 if g == "inclined_chute" else 2)
        self.n_wall = round(walls * area * preset.wall_density[d])
        self.n_total = self.n_free + self.n_wall
        # dt (dem/case_config.cpp): tau_c = pi sqrt(m/(2 kn) (1 + (ln e/pi)^2)), m of a mean particle.
        kappa, e = number(v["contact.kappa"]), number(v["contact.restitution"])
        m_char = math.pi / 6 if d == 3 else math.pi / 4
        tau_c = math.pi * math.sqrt(m_char / (2 * kappa) * (1 + (math.log(e) / math.pi) ** 2))
        self.dt = number(v["contact.dt_over_tc"]) * tau_c
        # Compaction (dem/simulation.cpp) at the expected volume of the free particles.
        w = number(v["system.polydispersity"])
        a, b = 0.5 * (1 - w), 0.5 * (1 + w)
        if d == 3:
            mean_mass = 4 / 3 * math.pi * ((b ** 4 - a ** 4) / (4 * (b - a)) if w > 0 else a ** 3)
        else:
            mean_mass = math.pi * ((b ** 3 - a ** 3) / (3 * (b - a)) if w > 0 else a ** 2)
        t_c = number(v["prepare.compaction_time"])
        if t_c == 0:
            if g == "lees_edwards":
                t_c = 40.0
            else:
                ip = number(v["prepare.insertion_packing"])
                height = self.n_free * mean_mass / (area * ip)
                gap = height * (1 - ip / (0.6 if d == 3 else 0.8))
                t_c = gap / number(v["prepare.compaction_speed"]) + number(v["prepare.compaction_settle_time"])
        self.compaction_steps = round(t_c / self.dt)
        self.production_steps = self.delta_n * self.n_out
        self.total_steps = self.compaction_steps + self.production_steps
        self.production_time = self.production_steps * self.dt      # t0
        self.particle_steps = self.n_total * self.total_steps
        self.ns_per_particle_step = preset.ns_per_particle_step[d]
        self.core_hours = self.particle_steps * self.ns_per_particle_step * 1e-9 / 3600
        self.threads = preset.threads
        eff = preset.thread_efficiency.get(self.threads, preset.thread_efficiency.get(str(self.threads), 1.0)) \
            if self.threads > 1 else 1.0
        self.wall_hours = self.core_hours / (self.threads * eff)
        # Memory: a fixed base, bytes per particle, and the in-situ snapshot series that dem-run keeps
        # (one record per output per plane or line; measured on run files, common.yaml).
        if g == "inclined_chute":
            self.n_bins = int(v["coarsegrain.lines_y"]) * int(v["coarsegrain.lines_z"])
        else:
            dense_height = self.n_free * mean_mass / (area * (0.6 if d == 3 else 0.8))
            self.n_bins = int(dense_height / number(v["coarsegrain.plane_spacing"])) + 16
        # dem-run keeps at most coarsegrain.series_bins bins of outputs, plus the open bin's raw rows
        # (docs/coarse-graining.md, "Snapshot bins").
        max_bins = int(v["coarsegrain.series_bins"])
        bin_length = -(-self.n_out // max_bins)
        records = min(self.n_out, max_bins) + bin_length
        series_mb = records * self.n_bins * preset.series_bytes_per_bin_output / 2 ** 20
        self.mem_mb = int(math.ceil(preset.mem_base_mb + self.n_total * preset.mem_kb_per_particle / 1024
                                    + 2 * series_mb))

    def dem_args(self, relative_to=None):
        """dem-run arguments (without -o, --threads, --restart, --max-steps)."""
        case = str(self.case)
        if relative_to is not None:
            try:
                case = os.path.relpath(self.case, relative_to)
            except ValueError:
                pass
        args = ["--seed", str(self.seed), case]
        for o in self.overrides:
            args += ["--set", o]
        return args


class Preset:
    def __init__(self, name, cfg, source):
        self.name = name
        self.cfg = cfg
        self.source = source
        self.description = cfg.get("description", "")
        self.seed = int(cfg.get("seed", 1))
        self.threads = int(cfg.get("threads", 1))
        self.ns_per_particle_step = {int(k): float(v) for k, v in cfg["ns_per_particle_step"].items()}
        self.thread_efficiency = {int(k): float(v) for k, v in cfg.get("thread_efficiency", {}).items()}
        self.wall_density = {int(k): float(v) for k, v in cfg["wall_particles_per_area"].items()}
        self.mem_base_mb = float(cfg.get("mem_base_mb", 200))
        self.mem_kb_per_particle = float(cfg.get("mem_kb_per_particle", 4))
        self.series_bytes_per_bin_output = float(cfg.get("series_bytes_per_bin_output", 200))
        self.fit_options = [str(x) for x in cfg.get("fit_options", [])]
        self.predictions = cfg.get("predictions_rheology", "fitted")
        if self.predictions not in ("fitted", "builtin"):
            raise PresetError("%s: predictions_rheology must be fitted or builtin" % source)
        self.figures = cfg.get("figures", {})
        self.runs = self._runs()
        names = [r.stem for r in self.runs]
        if len(set(names)) != len(names):
            raise PresetError("%s: two runs share a name" % source)

    def _runs(self):
        cfg, out = self.cfg, []
        extra = [str(s) for s in cfg.get("set", [])]
        case_set = cfg.get("case_set")
        if case_set in ("reduced", "paper"):
            table = paper_table()
            rows = cfg.get("rows", {}) or {}
            fams = cfg.get("families") or list(FAMILIES)
            for fam in fams:
                if fam not in FAMILIES:
                    raise PresetError("%s: unknown family %s (one of %s)" % (self.source, fam, ", ".join(FAMILIES)))
                tab = FAMILIES[fam][0]
                wanted = rows.get(tab)
                for (t, r), row in sorted(table.items()):
                    if t != tab or (wanted is not None and r not in wanted):
                        continue
                    stem = "%s-%02d-%sd-mup%s-%s" % (t, r, row["dimension"], row["mu_p"], row["geometry"])
                    if row["geometry"] == "chute":
                        stem += "-theta" + row["theta_deg"]
                    case = REPO / "cases" / case_set / (stem + ".ini")
                    sets = list(extra)
                    if case_set == "reduced" and cfg.get("paper_time", False):
                        # cases/reduced/ keeps the paper's time per output (delta_n scaled by
                        # sqrt(kappa/3.2e6)) but caps n_out at 200; the paper's N_out restores
                        # the paper's simulated time. checkpoint_every (20 delta_n) is unchanged.
                        sets.append("run.n_out=%s" % row["N_out"])
                    out.append(Run(stem, case, self.seed, sets, fam, self))
                if wanted is not None:
                    missing = set(wanted) - {r for (t, r) in table if t == tab}
                    if missing:
                        raise PresetError("%s: %s has no rows %s" % (self.source, tab, sorted(missing)))
        elif case_set is None and self.name == "common":
            pass
        elif case_set == "explicit":
            for item in cfg.get("runs", []):
                case = (REPO / item["case"]).resolve()
                fam = item["family"]
                out.append(Run(item["name"], case, item.get("seed", self.seed),
                               [str(s) for s in item.get("set", [])] + extra, fam, self))
        else:
            raise PresetError("%s: case_set must be reduced, paper or explicit" % self.source)
        return out

    # -- groups used by the Snakefile
    def families(self):
        """{family: [runs]} of the planar families that a fit is made for (two runs at least)."""
        fams = {}
        for r in self.runs:
            if r.planar and r.family != "inclined" and r.geometry != "lees_edwards":
                fams.setdefault(r.family, []).append(r)
        return {k: v for k, v in fams.items() if len(v) >= 2}

    def run(self, stem):
        for r in self.runs:
            if r.stem == stem:
                return r
        raise KeyError(stem)

    # -- totals
    def totals(self):
        ps = sum(r.particle_steps for r in self.runs)
        ch = sum(r.core_hours for r in self.runs)
        return {"runs": len(self.runs), "particle_steps": ps, "core_hours": ch,
                "longest_run_wall_hours": max((r.wall_hours for r in self.runs), default=0)}


def preset_path(name):
    p = Path(name)
    if p.suffix in (".yaml", ".yml") and p.exists():
        return p.resolve()
    p = CONFIG_DIR / (name + ".yaml")
    if not p.exists():
        raise PresetError("no preset %s (workflow/config/%s.yaml); presets: %s" % (name, name, ", ".join(list_presets())))
    return p


def list_presets():
    return sorted(p.stem for p in CONFIG_DIR.glob("*.yaml") if p.stem != "common")


def load_preset(name, overrides=None):
    """The preset NAME (workflow/config/NAME.yaml, or a path to a YAML file) over common.yaml."""
    path = preset_path(name)
    with open(CONFIG_DIR / "common.yaml") as fh:
        cfg = yaml.safe_load(fh) or {}
    with open(path) as fh:
        own = yaml.safe_load(fh) or {}
    cfg.update(own)
    if overrides:
        cfg.update(overrides)
    return Preset(path.stem, cfg, str(path))


def load_common():
    """common.yaml alone: a preset without runs (for costing a single case)."""
    with open(CONFIG_DIR / "common.yaml") as fh:
        cfg = yaml.safe_load(fh) or {}
    return Preset("common", cfg, str(CONFIG_DIR / "common.yaml"))


def defaults_from_binary(dem_run):
    """The defaults that `dem-run --print-params` documents for the keys of DEFAULTS (None if no binary)."""
    try:
        text = subprocess.run([str(dem_run), "--print-params"], capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    out, section = {}, ""
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("[") and line.endswith("]"):
            section = line[1:-1]
        elif line and not line.startswith("#") and "=" in line:
            k, _, val = line.partition("=")
            out["%s.%s" % (section, k.strip())] = val.strip()
    return {k: out.get(k) for k in DEFAULTS}


def human(x):
    for unit, f in (("e15", 1e15), ("e12", 1e12), ("e9", 1e9), ("e6", 1e6)):
        if x >= f:
            return "%.3g%s" % (x / f, unit)
    return "%.3g" % x
