#pragma once
// Time-averaged planar profiles with correlation-aware errors, the derived
// rheological quantities and the paper's cut-offs (kept as flags, not
// deletions). docs/coarse-graining.md:
//   P = -sigma_zz, tau = |sym(sigma)_xz|, gamma_dot = |d<v_x>/dz|, mu = tau/P,
//   Theta = rho_s T_xx / P, I = gamma_dot d / sqrt(P/rho_s) (3D),
//   I = gamma_dot / sqrt(P/m) (2D, m = rho_s pi d^2 / 4).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "coarsegrain/planar_series.hpp"

namespace gr::coarsegrain {

// Cut flags (bits), after the paper: a point is kept only where none is set.
enum CutFlag : std::uint8_t {
  kCutLowShear = 1,    // total local shear gamma_dot * (averaging time) < 1
  kCutDilute = 2,      // phi < 0.4
  kCutNearWall = 4,    // closer than 3 d to a wall surface
  kCutNoPressure = 8,  // P <= 0: mu, Theta and I undefined (reported as 0)
};

struct ProfileOptions {
  double min_total_shear = 1.0;
  double min_phi = 0.4;
  double wall_distance = 3.0;
  // First snapshot of the average; npos: detected (Chodera 2016).
  std::size_t start = static_cast<std::size_t>(-1);
  std::size_t max_blocks = 20;  // jackknife blocks
};

struct Profile {
  std::string name, unit, description;
  std::vector<double> value, error;
};

struct PlanarProfiles {
  std::vector<double> z;
  std::vector<Profile> fields;         // see planar_profiles.cpp for the list
  std::vector<std::uint8_t> cut;       // CutFlag bits per plane
  std::size_t start = 0;               // first snapshot averaged
  std::string start_indicator;         // which indicator set the start
  bool steady_state_doubtful = false;  // the start sits at the search limit: the run is too short
  std::size_t snapshots_used = 0;
  std::size_t blocks = 0;              // jackknife blocks
  double inefficiency = 1;             // largest g among the indicators (steady part)
  double averaging_time = 0;           // t0
  double wall_bottom = 0, wall_top = 0;
  const Profile& field(const std::string& name) const;
};

PlanarProfiles planar_profiles(const PlanarSeries& series, const ProfileOptions& options = {});

}  // namespace gr::coarsegrain
