#include "dem/particle_state.hpp"

namespace gr::dem {
namespace {

template <class T>
void apply(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[order[k]];
  v.swap(scratch);
}

}  // namespace

void ParticleState::resize(std::size_t n) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &final_radius, &inv_mass, &inv_inertia, &mass}) {
    v->assign(n, 0.0);
  }
  id.assign(n, 0);
  kind.assign(n, Free);
}

void ParticleState::permute(const std::vector<std::uint32_t>& order) {
  std::vector<double> sd;
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &final_radius, &inv_mass, &inv_inertia, &mass}) {
    apply(*v, order, sd);
  }
  std::vector<std::int64_t> si;
  apply(id, order, si);
  std::vector<std::uint8_t> sk;
  apply(kind, order, sk);
}

std::vector<std::uint32_t> ParticleState::index_of_id() const {
  std::vector<std::uint32_t> out(size());
  for (std::size_t k = 0; k < size(); ++k) out[static_cast<std::size_t>(id[k])] = static_cast<std::uint32_t>(k);
  return out;
}

}  // namespace gr::dem
