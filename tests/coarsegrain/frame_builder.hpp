#pragma once
// Hand-made particle frames for the coarse-graining tests: particles held in
// plain vectors, viewed as a ParticleFrame.
#include <array>
#include <cstdint>
#include <vector>

#include "coarsegrain/particle_frame.hpp"

namespace gr::coarsegrain::testing {

struct Particles {
  int dimension = 3;
  double Lx = 0, Ly = 0, Lz = 0, le_velocity = 0;
  bool periodic_z = false;
  std::vector<double> x, y, z, vx, vy, vz, radius, stress;
  std::vector<std::uint8_t> kind;

  void add(double px, double py, double pz, double r, std::array<double, 3> v = {0, 0, 0},
           std::uint8_t k = 0, std::array<double, 9> sigma = {}) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    vx.push_back(v[0]);
    vy.push_back(v[1]);
    vz.push_back(v[2]);
    radius.push_back(r);
    kind.push_back(k);
    stress.insert(stress.end(), sigma.begin(), sigma.end());
  }
  ParticleFrame frame(bool with_stress = true, double time = 0) const {
    ParticleFrame f;
    f.dimension = dimension;
    f.Lx = Lx;
    f.Ly = Ly;
    f.Lz = Lz;
    f.periodic_z = periodic_z;
    f.le_velocity = le_velocity;
    f.n = x.size();
    f.x = x.data();
    f.y = y.data();
    f.z = z.data();
    f.vx = vx.data();
    f.vy = vy.data();
    f.vz = vz.data();
    f.radius = radius.data();
    f.kind = kind.data();
    f.contact_stress = with_stress ? stress.data() : nullptr;
    f.time = time;
    return f;
  }
};

}  // namespace gr::coarsegrain::testing
