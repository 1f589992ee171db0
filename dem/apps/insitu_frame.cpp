#include "insitu_frame.hpp"

namespace gr::dem {

constexpr int as_int(std::uint8_t kind) { return kind; }
static_assert(as_int(coarsegrain::kFreeParticle) == as_int(Free) &&
                  as_int(coarsegrain::kBottomWallParticle) == as_int(BottomWall) &&
                  as_int(coarsegrain::kTopWallParticle) == as_int(TopWall),
              "a frame's kinds are the state's");

coarsegrain::ParticleFrame frame_of(const Simulation& sim, const std::vector<double>& contact_stress) {
  const SimulationState& s = sim.state();
  const ParticleState& p = s.particles;
  coarsegrain::ParticleFrame f;
  f.dimension = s.box.dimension;
  f.Lx = s.box.Lx;
  f.Ly = s.box.Ly;
  f.periodic_z = s.box.periodic_z;
  f.Lz = s.box.Lz;
  f.le_velocity = s.box.le_velocity();
  f.n = p.size();
  f.x = p.x.data();
  f.y = p.y.data();
  f.z = p.z.data();
  f.vx = p.vx.data();
  f.vy = p.vy.data();
  f.vz = p.vz.data();
  f.radius = p.radius.data();
  f.kind = p.kind.data();
  f.contact_stress = contact_stress.data();
  f.time = sim.production_time();
  return f;
}

}  // namespace gr::dem
