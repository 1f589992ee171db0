#pragma once
// The DEM case: every key of a case file is declared in case_config.cpp (the
// one place keys are documented; `dem-run --print-params` prints them), parsed
// and validated into a DemConfig of plain values in simulation units
// (d = 1, rho_s = 1, P0 = 1; docs/units.md). Physics only ever sees DemConfig.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "common/ini_file.hpp"
#include "common/params.hpp"
#include "dem/contact_law.hpp"

namespace gr::dem {

enum class Geometry { SimpleShear, ShearGravity, Chute, Concave, InclinedChute, LeesEdwards };

std::string to_string(Geometry g);
std::string to_string(DampingModel m);

struct DemConfig {
  std::string source;               // case file name, for error messages
  // Where each key's value came from (FILE:LINE, --set, or for a default the
  // line of its section): the errors found after parsing (the insertion)
  // locate it like the parser's do.
  std::map<std::string, ParamOrigin> origins;
  InputError input_error(const std::string& key, const std::string& what) const;
  // [system]
  int dimension = 3;
  Geometry geometry = Geometry::SimpleShear;
  std::int64_t n_particles = 0;     // free particles (walls excluded, as in the paper's N)
  double Lx = 0, Ly = 0;            // periodic lengths, d (Ly = 0 in 2D)
  double polydispersity = 0.2;      // diameters uniform in [(1-w)d, (1+w)d]
  double packing_fraction = 0.6;    // Lees-Edwards only: sets the box height
  // [contact]
  double kappa = 3.2e6;             // kn/(P0 d) (3D) or kn/P0 (2D)
  double restitution = 0.24;
  double mu_p = 0.4;
  double kt_over_kn = 2.0 / 7.0;
  DampingModel damping = DampingModel::Characteristic;
  double dt_over_tc = 0.06;
  double overlap_limit = 0.05;      // instability threshold, in d
  // [load], converted to simulation units
  double P_wall = 0;                // P0
  double V_wall = 0;                // sqrt(P0/rho_s)
  double V_wall_ramp_time = 10;     // t0
  double G = 0;                     // P0/(rho_s d)
  double theta_deg = 0;             // chute: gravity angle from -z
  double tan_theta = 0;             // inclined chute slope
  double shear_rate = 0;            // Lees-Edwards, 1/t0
  double top_wall_mass_factor = 1;  // M_wall = factor * sum of its particles' masses
  double top_wall_damping = 0;      // 1/t0: feedback damping rate
  // [prepare]
  double insertion_packing = 0.25;
  double compaction_time = 0;       // t0; 0: automatic (see the key's doc)
  double compaction_settle_time = 20; // t0
  double compaction_speed = 1;      // sqrt(P0/rho_s): speed cap while compacting
  // [run]
  std::int64_t delta_n = 0;         // steps between outputs
  std::int64_t n_out = 0;           // number of outputs
  std::int64_t checkpoint_every = 0;// steps between checkpoints (0: none)
  double skin = 0.2;                // Verlet skin, d
  std::int64_t sort_every = 20;     // neighbour rebuilds between spatial re-sorts
  // [coarsegrain]
  bool cg_planar = true;            // in-situ planar fields
  double cg_plane_spacing = 0.25;   // d
  bool cg_lines = false;            // in-situ line (y, z) fields
  std::int64_t cg_lines_y = 50, cg_lines_z = 60;
  std::int64_t cg_series_bins = 100; // most bins of consecutive snapshots the in-situ series keeps
  // [output]
  std::int64_t dump_every = 0;      // outputs between particle dumps (0: none)

  // Derived at validation (docs/dem-model.md).
  double k_n = 0, k_t = 0;          // spring constants
  double m_char = 0;                // characteristic mass
  double gamma_n = 0;               // normal damping with m_char
  double tau_c = 0;                 // binary collision time
  double dt = 0;                    // time step
  double V0 = 0, G0 = 0;            // paper's derived units in simulation units

  // Every geometry but Lees-Edwards has a bottom wall (the inclined chute's
  // floor); every one but the inclined chute and Lees-Edwards also a top wall.
  bool has_top_wall() const {
    return geometry != Geometry::LeesEdwards && geometry != Geometry::InclinedChute;
  }
  bool has_bottom_wall() const { return geometry != Geometry::LeesEdwards; }
};

// The declarations of every case-file key.
std::vector<ParamSpec> dem_param_specs();

// A parsed case: the effective values, the original text, and the config.
struct DemCase {
  std::string source;      // file name
  std::string text;        // the case file verbatim
  std::string effective;   // every key with its effective value
  std::vector<std::string> defaulted;  // the keys neither the file nor an override sets
  DemConfig config;
};

// True when a run whose effective case was `earlier` (a checkpoint's) is this
// case: every key has the same value, except keys that `earlier` lacks (added
// to dem-run since) and this case leaves at their defaults.
bool same_effective_case(const std::string& earlier, const DemCase& now);

// Parses, applies overrides ("section.key=value") and validates. Throws
// InputError with FILE:LINE: key: message on any problem.
DemCase load_case(const IniDocument& doc, const std::vector<std::string>& overrides);
DemCase load_case_file(const std::string& path, const std::vector<std::string>& overrides);

// The contact law of a validated config (the one place it is assembled).
ContactParams contact_params(const DemConfig& c);

}  // namespace gr::dem
