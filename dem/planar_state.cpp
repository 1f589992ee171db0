#include "dem/planar_state.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

namespace gr::dem {

namespace {

bool is_plus_zero(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits == 0;
}

std::string first_nonzero(const std::vector<double>& v, const char* name, bool either_zero) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (is_plus_zero(v[k]) || (either_zero && v[k] == 0.0)) continue;
    char buf[120];
    std::snprintf(buf, sizeof buf, "%s at index %zu is %.17g", name, k, v[k]);
    return buf;
  }
  return {};
}

}  // namespace

std::string planar_state_violation(const ParticleState& p, const PairList& pairs) {
  const std::pair<const std::vector<double>*, const char*> arrays[] = {
      {&p.y, "particles/y"},   {&p.vy, "particles/vy"}, {&p.wx, "particles/wx"}, {&p.wz, "particles/wz"},
      {&p.fy, "particles/fy"}, {&p.tx, "particles/tx"}, {&p.tz, "particles/tz"}, {&pairs.y0, "pairs/y0"}};
  for (const auto& [v, name] : arrays) {
    std::string bad = first_nonzero(*v, name, false);
    if (!bad.empty()) return bad;
  }
  return first_nonzero(pairs.xi_y, "pairs/xi_y", true);
}

}  // namespace gr::dem
