#include "dem/case_config.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <sstream>

#include "common/errors.hpp"

namespace gr::dem {
namespace {

// Step counts stay below 2^53 so that step * dt and every counter are exact.
constexpr std::int64_t kMaxSteps = std::int64_t{1} << 53;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Bytes of memory this machine has (0 if unknown).
double physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// The values a numeric key accepts, in interval notation, so that a
// declaration reads as its range: closed(0, 90) is [0, 90], open_closed(0, 1)
// is (0, 1], above(0) is (0, inf), at_least(0) is [0, inf).
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
};
constexpr Range any_real() { return {}; }
constexpr Range at_least(double lo) { return {lo, kInf, false, false}; }
constexpr Range above(double lo) { return {lo, kInf, true, false}; }
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
constexpr Range closed_open(double lo, double hi) { return {lo, hi, false, true}; }

ParamSpec real(std::string section, std::string key, std::optional<std::string> def, std::string unit, Range range,
               std::string doc) {
  ParamSpec s;
  s.section = std::move(section);
  s.key = std::move(key);
  s.type = ParamType::Real;
  s.default_value = std::move(def);
  s.unit = std::move(unit);
  s.min = range.lo;
  s.max = range.hi;
  s.min_exclusive = range.lo_open;
  s.max_exclusive = range.hi_open;
  s.doc = std::move(doc);
  return s;
}

// Integers take a closed range.
ParamSpec integer(std::string section, std::string key, std::optional<std::string> def, double lo,
                  double hi, std::string doc) {
  ParamSpec s = real(std::move(section), std::move(key), std::move(def), "", closed(lo, hi), std::move(doc));
  s.type = ParamType::Integer;
  return s;
}

ParamSpec choice(std::string section, std::string key, std::optional<std::string> def,
                 std::vector<std::string> choices, std::string doc) {
  ParamSpec s;
  s.section = std::move(section);
  s.key = std::move(key);
  s.type = ParamType::Choice;
  s.default_value = std::move(def);
  s.choices = std::move(choices);
  s.doc = std::move(doc);
  return s;
}

Geometry parse_geometry(const std::string& g) {
  if (g == "simple_shear") return Geometry::SimpleShear;
  if (g == "shear_gravity") return Geometry::ShearGravity;
  if (g == "chute") return Geometry::Chute;
  if (g == "concave") return Geometry::Concave;
  if (g == "inclined_chute") return Geometry::InclinedChute;
  return Geometry::LeesEdwards;
}

// Quantities derived from several keys, checked before anything is allocated
// or stepped: in floating point, so that nothing overflows.
// Returns the estimated number of steps of the whole run.
// What the derived checks share: the particle region a case implies.
struct RegionEstimate {
  bool three_d, two_walls, le;  // two_walls: a bottom and a top wall
  double max_r, mean_volume, n, area, height;
};

RegionEstimate region_estimate(const DemConfig& c) {
  RegionEstimate e;
  e.three_d = c.dimension == 3;
  const double w = c.polydispersity;
  e.max_r = 0.5 * (1 + w);
  // Mean particle volume (area in 2D) for diameters uniform in [1-w, 1+w].
  const double pi = std::numbers::pi;
  e.mean_volume = e.three_d ? pi / 6.0 * (1 + w * w) : pi / 4.0 * (1 + w * w / 3.0);
  e.n = static_cast<double>(c.n_particles);
  e.area = e.three_d ? c.Lx * c.Ly : c.Lx;
  e.two_walls = c.has_top_wall();
  e.le = c.geometry == Geometry::LeesEdwards;
  // Height of the particle region: the insertion layer (walls) or the periodic box.
  e.height = e.n * e.mean_volume / (e.area * (e.le ? c.packing_fraction : c.insertion_packing));
  return e;
}

// Steps in all: compaction (given, or the automatic estimate of Simulation)
// plus production, below 2^53.
double checked_total_steps(const ParamSet& p, const DemConfig& c, const RegionEstimate& e,
                           std::int64_t production_steps) {
  const bool three_d = e.three_d, le = e.le;
  const double height = e.height;
  double compaction_time = c.compaction_time;
  const char* compaction_key = "prepare.compaction_time";
  if (compaction_time == 0) {
    if (le) {
      compaction_time = 40.0;
    } else {
      const double dense = three_d ? 0.6 : 0.8;
      compaction_time = height * (1.0 - c.insertion_packing / dense) / c.compaction_speed + c.compaction_settle_time;
      compaction_key = "prepare.insertion_packing";
    }
  }
  const double compaction_steps = std::round(compaction_time / c.dt);
  const double total = compaction_steps + static_cast<double>(production_steps);
  if (!(total < static_cast<double>(kMaxSteps))) {
    // Name the key that makes the count absurd: the time step when it is tiny.
    const bool tiny_dt = c.dt < 1e-9;
    const std::string key = tiny_dt ? (c.dt_over_tc < 1e-6 ? "contact.dt_over_tc" : "contact.kappa") : compaction_key;
    p.fail(key, "the run would take " + num(total) + " steps (compaction " + num(compaction_time) + " t0 / dt " +
                    num(c.dt) + " t0 = " + num(compaction_steps) + ", production " + std::to_string(production_steps) +
                    "), above the limit 2^53 = " + std::to_string(kMaxSteps));
  }

  return total;
}

// Memory: particles (walls included) with their pair lists, and the cell
// grids of the insertion and of the pair list over the particle region.
void check_memory(const ParamSet& p, const DemConfig& c, const RegionEstimate& e) {
  const bool three_d = e.three_d, walls = e.two_walls, le = e.le;
  const double max_r = e.max_r, n = e.n, area = e.area, height = e.height;
  const double rc = 2 * max_r + c.skin;
  const double wall_particles = walls ? 2 * std::ceil(3.0 * area) : 0.0;
  const double cells = (c.Lx / rc + 1) * (three_d ? c.Ly / rc + 1 : 1.0) * (height / rc + 2);
  const double particle_bytes = (n + wall_particles) * 1024.0;  // ~25 arrays + ~7 pairs of ~60 bytes + dump/cg scratch
  const double cell_bytes = cells * 32.0;
  const double bytes = particle_bytes + cell_bytes;
  const double memory = physical_memory();
  const double limit = memory > 0 ? 0.8 * memory : 64e9;
  if (!(bytes <= limit)) {
    std::string key = "system.n_particles";
    if (wall_particles > n || cell_bytes > particle_bytes) {
      const bool tall = height > c.Lx && height > (three_d ? c.Ly : 0.0);
      key = tall ? (le ? "system.packing_fraction" : "prepare.insertion_packing")
                 : (three_d && c.Ly > c.Lx ? "system.Ly" : "system.Lx");
    }
    p.fail(key, "the run needs about " + num(bytes / 1e9) + " GB of memory (" + num(n + wall_particles) +
                    " particles, " + num(cells) + " neighbour cells), above the limit " + num(limit / 1e9) +
                    " GB (80% of this machine's memory)");
  }

}

// The top wall's feedback is integrated explicitly: each half kick scales
// its velocity by (1 - damping dt / 2), so from damping x dt = 4 on the
// wall's speed grows without bound (NaN heights within steps), and from 2
// on it flips sign every step. Below 1 it is a plain, stable damping.
void check_wall_feedback(const ParamSet& p, const DemConfig& c) {
  if (c.has_top_wall() && !(c.top_wall_damping * c.dt < 1.0))
    p.fail("load.top_wall_damping",
           "the feedback damping " + num(c.top_wall_damping) + " t0-1 times the time step dt = " + num(c.dt) +
               " t0 is " + num(c.top_wall_damping * c.dt) +
               ": the explicit wall update overshoots and diverges from 2 (oscillates) and 4 (grows); it must be "
               "below 1, i.e. load.top_wall_damping < " + num(1.0 / c.dt) + " t0-1");

}

// A walled box needs a layer at least one particle thick at insertion:
// otherwise the top wall is placed onto the particles and the first step
// explodes, which is not a time-step problem.
void check_insertion_layer(const ParamSet& p, const DemConfig& c, const RegionEstimate& e) {
  const bool three_d = e.three_d, walls = e.two_walls;
  const double max_r = e.max_r, area = e.area, height = e.height, mean_volume = e.mean_volume;
  if (walls && height < 2 * max_r)
    p.fail("system.n_particles",
           std::to_string(c.n_particles) + " particles make an insertion layer only " + num(height) +
               " d thick (prepare.insertion_packing = " + num(c.insertion_packing) + " over a " +
               (three_d ? num(c.Lx) + " x " + num(c.Ly) + " d^2" : num(c.Lx) + " d") +
               " wall); at least one particle diameter (" + num(2 * max_r) + " d) is needed: use at least " +
               num(std::ceil(2 * max_r * area * c.insertion_packing / mean_volume)) + " particles or a smaller box");
}

double check_derived(const ParamSet& p, const DemConfig& c, std::int64_t production_steps) {
  if (!(c.tau_c > 0) || !std::isfinite(c.tau_c) || !(c.dt > 0) || !std::isfinite(c.dt))
    p.fail("contact.kappa", "the time step dt = " + num(c.dt) + " (tau_c = " + num(c.tau_c) +
                                ") is not a positive finite number");
  const RegionEstimate e = region_estimate(c);
  const double total_steps = checked_total_steps(p, c, e, production_steps);
  check_memory(p, c, e);
  check_wall_feedback(p, c);
  check_insertion_layer(p, c, e);
  return total_steps;
}

// [system]: dimension, geometry, particles, box (defaults per geometry).
void read_system(ParamSet& p, DemConfig& c) {
  c.dimension = static_cast<int>(p.integer("system.dimension"));
  c.geometry = parse_geometry(p.text("system.geometry"));
  c.n_particles = p.integer("system.n_particles");
  c.polydispersity = p.real("system.polydispersity");
  c.packing_fraction = p.real("system.packing_fraction");
  const bool three_d = c.dimension == 3;
  const bool inclined = c.geometry == Geometry::InclinedChute;
  c.Lx = p.real("system.Lx");
  if (c.Lx == 0) c.Lx = inclined ? 120 : (three_d ? 20 : 160);
  c.Ly = p.real("system.Ly");
  if (!three_d) {
    if (p.has("system.Ly") && c.Ly != 0) p.fail("system.Ly", "must be 0 or absent in 2D");
    c.Ly = 0;
  } else if (c.Ly == 0) {
    c.Ly = inclined ? 40 : 16;
  }
  if (inclined && !three_d) p.fail("system.geometry", "inclined_chute is a 3D geometry");

}

// [contact]: the pair law.
void read_contact(const ParamSet& p, DemConfig& c) {
  c.kappa = p.real("contact.kappa");
  c.restitution = p.real("contact.restitution");
  c.mu_p = p.real("contact.mu_p");
  c.kt_over_kn = p.real("contact.kt_over_kn");
  const std::string damping = p.text("contact.damping");
  c.damping = damping == "constant_restitution" ? DampingModel::ConstantRestitution
              : damping == "lammps"             ? DampingModel::Lammps
                                                : DampingModel::Characteristic;
  c.dt_over_tc = p.real("contact.dt_over_tc");
  c.overlap_limit = p.real("contact.overlap_limit");

}

// [load] and [prepare], in simulation units.
void read_load_and_preparation(const ParamSet& p, DemConfig& c) {
  const bool three_d = c.dimension == 3;
  // Units (docs/units.md): d = rho_s = P0 = 1.
  c.V0 = three_d ? 8.8 : 4.8;
  c.G0 = three_d ? 1.0 / 50.0 : 1.0 / 75.0;
  c.P_wall = p.real("load.P_wall_over_P0");
  c.V_wall = p.real("load.V_wall_over_V0") * c.V0;
  c.V_wall_ramp_time = p.real("load.V_wall_ramp_time");
  c.G = p.real("load.G_over_G0") * c.G0;
  c.theta_deg = p.real("load.theta_deg");
  c.tan_theta = p.real("load.tan_theta");
  c.shear_rate = p.real("load.shear_rate");
  c.top_wall_mass_factor = p.real("load.top_wall_mass_factor");
  c.top_wall_damping = p.real("load.top_wall_damping");

  c.insertion_packing = p.real("prepare.insertion_packing");
  c.compaction_time = p.real("prepare.compaction_time");
  c.compaction_settle_time = p.real("prepare.compaction_settle_time");
  c.compaction_speed = p.real("prepare.compaction_speed");

}

// [run], [output], [coarsegrain]; returns the production steps.
std::int64_t read_run_and_outputs(ParamSet& p, DemConfig& c) {
  c.delta_n = p.integer("run.delta_n");
  c.n_out = p.integer("run.n_out");
  c.checkpoint_every = p.integer("run.checkpoint_every");
  std::int64_t production_steps = 0;
  if (__builtin_mul_overflow(c.delta_n, c.n_out, &production_steps) || production_steps >= kMaxSteps)
    p.fail("run.n_out", "run.n_out x run.delta_n = " + num(static_cast<double>(c.n_out) * static_cast<double>(c.delta_n)) +
                            " production steps, above the limit 2^53 = " + std::to_string(kMaxSteps));
  c.skin = p.real("run.skin");
  c.sort_every = p.integer("run.sort_every");
  c.dump_every = p.integer("output.dump_every");
  const std::string planar = p.text("coarsegrain.planar");
  c.cg_planar = planar == "on" || (planar == "auto" && c.geometry != Geometry::InclinedChute);
  c.cg_plane_spacing = p.real("coarsegrain.plane_spacing");
  const std::string lines = p.text("coarsegrain.lines");
  c.cg_lines = lines == "on" || (lines == "auto" && c.geometry == Geometry::InclinedChute);
  if (c.cg_lines && c.dimension != 3) p.fail("coarsegrain.lines", "line fields need a 3D case");
  c.cg_lines_y = p.integer("coarsegrain.lines_y");
  c.cg_lines_z = p.integer("coarsegrain.lines_z");
  c.cg_series_bins = p.integer("coarsegrain.series_bins");

  return production_steps;
}

// Geometry-specific requirements: a key that the geometry needs, or one it
// would silently ignore, is an error rather than a surprise.
void check_geometry_keys(ParamSet& p, const DemConfig& c) {
  const Geometry g = c.geometry;
  const bool walls = c.has_top_wall();
  if (walls && !(c.P_wall > 0)) p.fail("load.P_wall_over_P0", "must be > 0 for " + to_string(g));
  if (!walls && p.has("load.P_wall_over_P0") && c.P_wall != 0)
    p.fail("load.P_wall_over_P0", to_string(g) + " has no top wall");
  if (!walls && p.has("load.V_wall_over_V0") && c.V_wall != 0)
    p.fail("load.V_wall_over_V0", to_string(g) + " has no top wall");
  const bool needs_g = g == Geometry::ShearGravity || g == Geometry::Chute || g == Geometry::Concave ||
                       g == Geometry::InclinedChute;
  if (needs_g && !(c.G > 0)) p.fail("load.G_over_G0", "must be > 0 for " + to_string(g));
  if (!needs_g && c.G != 0) p.fail("load.G_over_G0", to_string(g) + " has no body force");
  if (g == Geometry::Chute) {
    if (!(c.theta_deg > 0)) p.fail("load.theta_deg", "a chute needs theta_deg in (0, 90]");
    if (c.V_wall != 0) p.fail("load.V_wall_over_V0", "chute walls are fixed in x");
  } else if (p.has("load.theta_deg")) {
    p.fail("load.theta_deg", "only used by the chute geometry");
  }
  if (g == Geometry::InclinedChute) {
    if (!(c.tan_theta > 0)) p.fail("load.tan_theta", "the inclined chute needs tan_theta > 0");
  } else if (p.has("load.tan_theta")) {
    p.fail("load.tan_theta", "only used by the inclined_chute geometry");
  }
  if (g != Geometry::LeesEdwards && p.has("load.shear_rate"))
    p.fail("load.shear_rate", "only used by the lees_edwards geometry");
  if (g != Geometry::LeesEdwards && p.has("system.packing_fraction"))
    p.fail("system.packing_fraction", "only used by lees_edwards (walled boxes find their height)");

}

// Derived contact constants (docs/dem-model.md; Kim & Kamrin SM section S1).
void derive_contact_constants(DemConfig& c) {
  const bool three_d = c.dimension == 3;
  const double pi = std::numbers::pi;
  c.m_char = three_d ? pi / 6.0 : pi / 4.0;
  c.k_n = c.kappa;  // kn = kappa P0 d (3D) or kappa P0 (2D), and P0 = d = 1
  c.k_t = c.kt_over_kn * c.k_n;
  const double ln_e = std::log(c.restitution);
  if (c.restitution < 1.0) {
    c.gamma_n = std::sqrt(2.0 * c.m_char * c.k_n / (1.0 + (pi / ln_e) * (pi / ln_e)));
  } else {
    c.gamma_n = 0.0;
  }
  c.tau_c = pi * std::sqrt(c.m_char / (2.0 * c.k_n) * (1.0 + (ln_e / pi) * (ln_e / pi)));
  c.dt = c.dt_over_tc * c.tau_c;

}

// Capacity: the densest packing of the size distribution is near random
// close packing; refuse boxes that cannot hold the particles.
void check_capacity(ParamSet& p, const DemConfig& c) {
  const bool three_d = c.dimension == 3;
  const Geometry g = c.geometry;
  const double w = c.polydispersity;
  if (g == Geometry::LeesEdwards) {
    const double limit = three_d ? 0.64 : 0.84;
    if (c.packing_fraction > limit)
      p.fail("system.packing_fraction", "more particles than the box can hold: packing above random close packing (" +
                                            std::to_string(limit) + ")");
  }
  if (c.Lx < 3 * (1 + w) + 3 * c.skin) p.fail("system.Lx", "box too small: needs at least three neighbour cells");
  if (three_d && c.Ly < 3 * (1 + w) + 3 * c.skin)
    p.fail("system.Ly", "box too small: needs at least three neighbour cells");
  if (c.dump_every > 0 && c.dump_every > c.n_out)
    p.fail("output.dump_every", "larger than run.n_out: no dump would be written");

}

}  // namespace

InputError DemConfig::input_error(const std::string& key, const std::string& what) const {
  const auto it = origins.find(key);
  if (it == origins.end()) return InputError(source, 0, key, what);
  return InputError(it->second.source, it->second.line, key, what);
}

std::string to_string(Geometry g) {
  switch (g) {
    case Geometry::SimpleShear: return "simple_shear";
    case Geometry::ShearGravity: return "shear_gravity";
    case Geometry::Chute: return "chute";
    case Geometry::Concave: return "concave";
    case Geometry::InclinedChute: return "inclined_chute";
    case Geometry::LeesEdwards: return "lees_edwards";
  }
  return "?";
}

std::string to_string(DampingModel m) {
  switch (m) {
    case DampingModel::Characteristic: return "characteristic";
    case DampingModel::ConstantRestitution: return "constant_restitution";
    case DampingModel::Lammps: return "lammps";
  }
  return "?";
}

ContactParams contact_params(const DemConfig& c) {
  ContactParams p;
  p.k_n = c.k_n;
  p.k_t = c.k_t;
  p.mu_p = c.mu_p;
  p.gamma_n_char = c.gamma_n;
  p.damping = c.damping;
  p.m_char = c.m_char;
  return p;
}

std::vector<ParamSpec> dem_param_specs() {
  return {
      // [system]
      integer("system", "dimension", std::nullopt, 2, 3, "2 for disks, 3 for spheres"),
      choice("system", "geometry", std::nullopt,
             {"simple_shear", "shear_gravity", "chute", "concave", "inclined_chute", "lees_edwards"},
             "flow geometry (docs/dem-model.md; paper Fig. 1, Table S5; lees_edwards: wall-free homogeneous shear)"),
      integer("system", "n_particles", std::nullopt, 2, 5e7,
              "number of free particles; wall particles are not counted (the paper's N)"),
      real("system", "Lx", "0", "d", at_least(0),
           "periodic length in x; 0 picks the paper's (20 in 3D, 160 in 2D, 120 for the inclined chute)"),
      real("system", "Ly", "0", "d", at_least(0),
           "periodic length in y (3D only); 0 picks the paper's (16, or 40 for the inclined chute)"),
      real("system", "polydispersity", "0.2", "", closed_open(0, 1),
           "w: diameters uniform in [(1-w)d, (1+w)d] (paper: 0.2)"),
      real("system", "packing_fraction", "0.6", "", open(0, 1),
           "lees_edwards only: solid fraction that sets the box height Lz"),
      // [contact]
      real("contact", "kappa", "3.2e6", "P0 d (3D), P0 (2D)", above(0),
           "normal stiffness kn/(P0 d) in 3D, kn/P0 in 2D (paper: 1/3.1e-7 = 3.2e6)"),
      real("contact", "restitution", "0.24", "", open_closed(0, 1),
           "normal coefficient of restitution e of two particles of the characteristic mass"),
      real("contact", "mu_p", std::nullopt, "", at_least(0), "particle surface (Coulomb) friction"),
      real("contact", "kt_over_kn", "0.2857142857142857", "", above(0),
           "tangential over normal stiffness (paper: 2/7)"),
      choice("contact", "damping", "characteristic", {"characteristic", "constant_restitution", "lammps"},
             "normal dashpot of a pair: characteristic = one coefficient from the characteristic mass "
             "(paper; e varies with the pair's sizes); constant_restitution = scaled by sqrt(2 m_eff/m) "
             "so every pair has e; lammps = m_eff gamma_n with one rate gamma_n, as LAMMPS "
             "gran/hooke/history (e varies). All give e to a pair of characteristic-mass particles"),
      real("contact", "dt_over_tc", "0.06", "", open_closed(0, 0.5),
           "time step as a fraction of the binary collision time tau_c (paper: 0.06)"),
      real("contact", "overlap_limit", "0.05", "d", open_closed(0, 1),
           "an overlap above this stops the run as unstable (exit code 3)"),
      // [load]
      real("load", "P_wall_over_P0", "0", "P0", at_least(0),
           "normal stress the top wall holds (geometries with walls)"),
      real("load", "V_wall_over_V0", "0", "V0", any_real(),
           "top-wall velocity in x (V0 = 8.8 sqrt(P0/rho_s) in 3D, 4.8 in 2D)"),
      real("load", "V_wall_ramp_time", "10", "t0", at_least(0),
           "the top wall's x velocity rises linearly from 0 to V_wall over this time at the start of "
           "production (a sudden start hits the first layer hard enough to fail the overlap limit "
           "with soft particles); the transient is discarded by the coarse-graining"),
      real("load", "G_over_G0", "0", "G0", at_least(0),
           "body-force strength G (G0 = P0/(50 rho_s d) in 3D, P0/(75 rho_s d) in 2D)"),
      real("load", "theta_deg", "0", "degree", closed(0, 90),
           "chute: gravity G(sin(theta) x - cos(theta) z); 90 is the vertical chute"),
      real("load", "tan_theta", "0", "", at_least(0), "inclined_chute: slope tan(theta)"),
      real("load", "shear_rate", "0", "1/t0", any_real(),
           "lees_edwards: imposed shear rate dv_x/dz"),
      real("load", "top_wall_mass_factor", "1", "", above(0),
           "feedback mass of the top wall, in units of the summed mass of its particles"),
      real("load", "top_wall_damping", "0", "1/t0", at_least(0),
           "damping rate c/M of the top-wall feedback M dVz/dt = Fz - P_wall A - c Vz"),
      // [prepare]
      real("prepare", "insertion_packing", "0.25", "", open_closed(0, 0.5),
           "solid fraction of the random sequential insertion (below its jamming limit)"),
      real("prepare", "compaction_time", "0", "t0", at_least(0),
           "duration of compaction under the case's load before production; 0 picks it from the "
           "insertion gap: gap / compaction_speed + compaction_settle_time; 40 t0 for lees_edwards"),
      real("prepare", "compaction_settle_time", "20", "t0", at_least(0),
           "with compaction_time = 0: time added after the estimated travel to let the packing settle"),
      real("prepare", "compaction_speed", "1", "sqrt(P0/rho_s)", above(0),
           "cap on the speed of every particle and of the top wall during compaction, so that "
           "settling and pushing never hit hard enough to overlap much"),
      // [run]
      integer("run", "delta_n", std::nullopt, 1, 9e15, "steps between outputs (the paper's Delta n)"),
      integer("run", "n_out", std::nullopt, 1, 9e15, "number of outputs (the paper's N_out)"),
      integer("run", "checkpoint_every", "0", 0, 9e15,
              "steps between checkpoints (counted from step 0, compaction included); 0 picks the multiple of "
              "delta_n nearest below 1/20 of the estimated run length (at least delta_n)"),
      real("run", "skin", "0.2", "d", open_closed(0, 2), "Verlet-list skin"),
      integer("run", "sort_every", "20", 0, 1e9,
              "neighbour rebuilds between spatial re-sorts of the particle arrays (0: never)"),
      // [coarsegrain]
      choice("coarsegrain", "planar", "auto", {"auto", "on", "off"},
             "in-situ planar coarse-graining at every output (auto: on for every planar geometry)"),
      real("coarsegrain", "plane_spacing", "0.25", "d", open_closed(0, 0.5),
           "spacing of the coarse-graining planes z_k (docs/coarse-graining.md: at most 0.5 d)"),
      choice("coarsegrain", "lines", "auto", {"auto", "on", "off"},
             "in-situ two-dimensional fields on lines along x (auto: on for the inclined chute; 3D only)"),
      integer("coarsegrain", "lines_y", "50", 2, 100000, "number of line positions across y (paper: 50)"),
      integer("coarsegrain", "lines_z", "60", 2, 100000, "number of line positions across z (paper: 60)"),
      integer("coarsegrain", "series_bins", "100", 2, 1e9,
              "most rows the in-situ series keeps: outputs are averaged in bins of ceil(n_out / series_bins) "
              "consecutive snapshots (n_out <= series_bins keeps every snapshot; docs/coarse-graining.md, "
              "\"Snapshot bins\")"),
      // [output]
      integer("output", "dump_every", "0", 0, 9e15,
              "outputs between H5MD particle dumps (0: no dumps)"),
  };
}

DemCase load_case(const IniDocument& doc, const std::vector<std::string>& overrides) {
  ParamSet p(dem_param_specs());
  p.load(doc);
  for (const auto& o : overrides) p.apply_override(o);
  p.require_all();

  DemConfig c;
  c.source = doc.source;
  for (const auto& spec : p.specs()) c.origins[spec.full_name()] = p.origin(spec.full_name());
  read_system(p, c);
  read_contact(p, c);
  read_load_and_preparation(p, c);
  const std::int64_t production_steps = read_run_and_outputs(p, c);
  check_geometry_keys(p, c);
  derive_contact_constants(c);
  check_capacity(p, c);
  const double total_steps = check_derived(p, c, production_steps);
  // The automatic interval spreads about 20 checkpoints over the whole run,
  // compaction included, on output steps. (Over the production alone, a
  // small case with a long compaction wrote a checkpoint every output: 540
  // of them, a fifth of its CPU time, in cases/small/shear3d-small.)
  if (c.checkpoint_every == 0) {
    const double outputs = std::floor(total_steps / 20.0 / static_cast<double>(c.delta_n));
    c.checkpoint_every = c.delta_n * static_cast<std::int64_t>(std::max(1.0, outputs));
  }


  DemCase out;
  out.source = doc.source;
  out.text = doc.text;
  out.effective = p.effective_text();
  for (const auto& spec : p.specs())
    if (!p.has(spec.full_name())) out.defaulted.push_back(spec.full_name());
  out.config = c;
  return out;
}

namespace {

// "key = value" lines (ParamSet::effective_text) as a map.
std::map<std::string, std::string> effective_values(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    out[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return out;
}

}  // namespace

bool same_effective_case(const std::string& earlier, const DemCase& now) {
  if (earlier == now.effective) return true;
  const auto then = effective_values(earlier), current = effective_values(now.effective);
  for (const auto& [key, value] : then) {
    const auto it = current.find(key);
    if (it == current.end() || it->second != value) return false;
  }
  for (const auto& [key, value] : current) {
    if (then.count(key)) continue;
    if (std::find(now.defaulted.begin(), now.defaulted.end(), key) == now.defaulted.end()) return false;
  }
  return true;
}

DemCase load_case_file(const std::string& path, const std::vector<std::string>& overrides) {
  return load_case(read_ini_file(path), overrides);
}

}  // namespace gr::dem
