#pragma once
// Time-averaged two-dimensional fields on the line grid, in the local
// shearing-plane basis of Depken et al. (Europhys. Lett. 78, 58001, 2007):
// flow direction x, gradient direction n = grad<v_x>/|grad<v_x>| in the
// (y, z) plane; gamma_dot = |grad<v_x>|, P = -n.sigma.n, tau = |x.sigma.n|,
// T = T_xx, then mu, I (3D) and Theta as for planar flows. Errors by block
// jackknife; the paper's cut-offs as flags (CutFlag of planar_profiles.hpp;
// "near wall" means near the rough floor).
#include <cstdint>
#include <vector>

#include "coarsegrain/line_series.hpp"
#include "coarsegrain/planar_profiles.hpp"

namespace gr::coarsegrain {

struct LineFields {
  LineGrid grid;
  std::vector<Profile> fields;     // values indexed j * nz + k
  std::vector<std::uint8_t> cut;
  std::size_t start = 0, snapshots_used = 0, blocks = 0;
  std::string start_indicator;
  double inefficiency = 1, averaging_time = 0, floor = 0;
  const Profile& field(const std::string& name) const;
};

LineFields line_fields(const LineSeries& series, const ProfileOptions& options = {});

}  // namespace gr::coarsegrain
