#include "dem/observables.hpp"

#include <algorithm>
#include <cmath>

namespace gr::dem {

const std::vector<SeriesColumn>& series_columns() {
  static const std::vector<SeriesColumn> columns = {
      {"time", "t0", "production time since the end of compaction", nullptr},
      {"step", "1", "time step index, counted over all phases (compaction included)", nullptr},
      {"top_wall_z", "d", "height of the top wall's rigid-body reference (walled geometries; 0 without a top wall)",
       nullptr},
      {"top_wall_vz", "d t0-1", "top wall feedback velocity along z (0 without a top wall)", nullptr},
      {"wall_normal_stress", "P0",
       "force of the particles on the top wall along z, per area (per length Lx in 2D); the feedback holds its time "
       "average at P_wall",
       nullptr},
      {"wall_shear_stress", "P0", "force of the particles on the top wall along x, per area (per length Lx in 2D)",
       nullptr},
      {"bottom_normal_stress", "P0", "force of the particles on the bottom wall along -z, per area (per length Lx in 2D)",
       nullptr},
      {"bottom_shear_stress", "P0", "force of the particles on the bottom wall along -x, per area (per length Lx in 2D)",
       nullptr},
      {"kinetic_energy", "P0 d+3", "translational kinetic energy per free particle (0 without free particles)",
       "P0 d+2"},
      {"rotational_energy", "P0 d+3", "rotational kinetic energy per free particle (0 without free particles)",
       "P0 d+2"},
      {"mean_contact_number", "1", "touching contacts per free particle (wall contacts included)", nullptr},
      {"top_layer_velocity", "d t0-1",
       "mean v_x of the free particles within 2 d of the top wall surface (or of the highest free particle); 0 when "
       "there is none",
       nullptr},
      {"max_overlap", "d", "largest overlap of the last force evaluation", nullptr},
  };
  return columns;
}

std::vector<double> measure(const Simulation& sim) {
  const SimulationState& s = sim.state();
  const ParticleState& p = s.particles;
  const DemConfig& c = sim.config();
  const double area = s.box.area();
  const std::vector<std::uint32_t> z = contacts_per_particle(p, s.pairs, sim.pair_forces());

  double ke = 0, re = 0, contacts = 0, n_free = 0, z_max = -1e300;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.kind[k] != Free) continue;
    n_free += 1;
    const double m = p.mass[k];
    ke += 0.5 * m * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k] + p.vz[k] * p.vz[k]);
    const double inertia = 1.0 / p.inv_inertia[k];
    re += 0.5 * inertia * (p.wx[k] * p.wx[k] + p.wy[k] * p.wy[k] + p.wz[k] * p.wz[k]);
    contacts += z[k];
    z_max = std::max(z_max, p.z[k]);
  }
  const double surface = c.has_top_wall() ? s.top_wall.z + s.top_wall.surface_offset : z_max;
  double v_sum = 0, v_n = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.kind[k] == Free && p.z[k] > surface - 2.0) {
      v_sum += p.vx[k];
      v_n += 1;
    }
  }
  std::vector<double> row = {
      sim.production_time(),
      static_cast<double>(s.step),
      c.has_top_wall() ? s.top_wall.z : 0.0,
      c.has_top_wall() ? s.top_wall.vz : 0.0,
      s.top_wall.force_z / area,
      s.top_wall.force_x / area,
      -s.bottom_force_z / area,
      -s.bottom_force_x / area,
      n_free > 0 ? ke / n_free : 0.0,
      n_free > 0 ? re / n_free : 0.0,
      n_free > 0 ? contacts / n_free : 0.0,
      v_n > 0 ? v_sum / v_n : 0.0,
      sim.last_max_overlap(),
  };
  // x + 0 turns -0 (e.g. -bottom_force_z of a wall no particle touches) into 0
  // and leaves every other value as it is: the series carries no -0, also in
  // the checkpoint, which stores it bit for bit.
  for (double& x : row) x += 0.0;
  return row;
}

Fingerprint state_fingerprint(const SimulationState& s) {
  const ParticleState& p = s.particles;
  const std::vector<std::uint32_t> at = p.index_of_id();
  Fingerprint f;
  for (std::size_t id = 0; id < at.size(); ++id) {
    const std::uint32_t k = at[id];
    const double v[9] = {p.x[k], p.y[k], p.z[k], p.vx[k], p.vy[k], p.vz[k], p.wx[k], p.wy[k], p.wz[k]};
    f.add_bytes(v, sizeof v);
  }
  f.add_value(s.top_wall.z);
  f.add_value(s.top_wall.vz);
  f.add_value(s.box.le_shift);
  f.add_value(s.step);
  return f;
}

}  // namespace gr::dem
