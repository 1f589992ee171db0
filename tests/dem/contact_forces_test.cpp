// Two-particle physics of the force loop (dem/contact_forces.cpp) driven by
// the library's own integrator: head-on collisions against the analytic
// damped-oscillator solution, Coulomb sliding and sticking, rolling slip, and
// Newton's third law in the per-pair gather.
#include "dem/contact_forces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dem_test_support.hpp"

namespace gr::dem {
namespace {

using test::add_particle;
using test::kPi;

// ---------------------------------------------------------------------------
// Head-on collisions.
//
// Theory (Hooke spring + linear dashpot, SPEC section 3): for a pair of
// effective mass m_eff = m_i m_j / (m_i + m_j) the overlap is
//   delta(t) = (v0 / w) exp(-beta t) sin(w t),  w0^2 = k_n / m_eff,
//   beta = gamma / (2 m_eff),  w = sqrt(w0^2 - beta^2),
// so the contact lasts pi / w and e = exp(-beta pi / w). With two particles
// of the characteristic mass (m_eff = m_char / 2) and gamma_n from the case,
// e is the case's restitution and pi / w = tau_c.

struct Collision {
  double e = 0;           // -v_n(after) / v_n(before)
  double duration = 0;    // interpolated contact duration
  double max_overlap = 0;
  int contact_steps = 0;
};

// Two particles of diameters d1, d2 approach along x at relative speed 1,
// starting a gap `gap_in_steps * dt` apart (so the contact starts at a
// controllable phase of the time grid, known exactly: t_s = gap / 1). The run
// uses Simulation::step(), i.e. the production integrator.
Collision head_on(int dimension, double dt_over_tc, double d1, double d2, const std::string& damping,
                  double gap_in_steps) {
  const DemConfig c = test::periodic_config(
      dimension, {"contact.dt_over_tc=" + std::to_string(dt_over_tc), "contact.damping=" + damping});
  SimulationState s;
  s.box = test::periodic_box(dimension, 20.0);
  const double r1 = 0.5 * d1, r2 = 0.5 * d2;
  const double gap = gap_in_steps * c.dt;
  const double x1 = 8.0, x2 = x1 + r1 + r2 + gap;
  // Zero total momentum is not needed; the relative speed is what matters.
  add_particle(s.particles, dimension, x1, 10.0, 10.0, r1, +0.5, 0, 0);
  add_particle(s.particles, dimension, x2, 10.0, 10.0, r2, -0.5, 0, 0);
  test::make_consistent(s, c);
  Simulation sim(c, std::move(s));

  auto overlap = [&]() {
    const ParticleState& p = sim.state().particles;
    return p.radius[0] + p.radius[1] - std::fabs(p.x[1] - p.x[0]);
  };
  Collision out;
  const double t_start = gap / 1.0;  // free flight at relative speed 1 until touching
  double prev = overlap(), t_end = -1;
  bool touched = false;
  for (int n = 1; n < 200000; ++n) {
    sim.step();
    const double ov = overlap();
    out.max_overlap = std::max(out.max_overlap, ov);
    if (ov > 0) {
      touched = true;
      ++out.contact_steps;
    } else if (touched) {
      // Linear interpolation of the zero crossing between the last two
      // samples (the overlap is nearly linear in t near separation).
      t_end = (n - 1) * c.dt + c.dt * prev / (prev - ov);
      break;
    }
    prev = ov;
  }
  // One more step: the separated pair exerts no force, so the velocities are final.
  sim.step();
  const ParticleState& p = sim.state().particles;
  const double vn_after = p.vx[0] - p.vx[1];  // approach speed (> 0 closing)
  out.e = -vn_after / 1.0;
  out.duration = t_end - t_start;
  return out;
}

// tau for a pair of effective mass m_eff with e from the case (see above).
double contact_time(double m_eff, double k_n, double e) {
  const double le = std::log(e);
  return kPi * std::sqrt(m_eff / k_n * (1.0 + (le / kPi) * (le / kPi)));
}

struct CollisionError {
  double e_err = 0;    // worst |e / e_theory - 1| over the start phases
  double t_err = 0;    // worst |duration / tau - 1|
};

// Worst relative error over several phases of the contact start relative to
// the time grid (the contact onset is a force discontinuity, so the error of a
// single collision depends on where it falls between steps).
CollisionError worst_error(int dimension, double dt_over_tc, double d1, double d2, const std::string& damping,
                           double e_theory) {
  const DemConfig c = test::periodic_config(dimension, {"contact.dt_over_tc=" + std::to_string(dt_over_tc)});
  const double m1 = test::sphere_mass(dimension, 0.5 * d1), m2 = test::sphere_mass(dimension, 0.5 * d2);
  const double tau = contact_time(m1 * m2 / (m1 + m2), c.k_n, e_theory);
  CollisionError worst;
  for (double phase : {0.05, 0.3, 0.55, 0.8}) {
    const Collision col = head_on(dimension, dt_over_tc, d1, d2, damping, 3.0 + phase);
    worst.e_err = std::max(worst.e_err, std::fabs(col.e / e_theory - 1.0));
    worst.t_err = std::max(worst.t_err, std::fabs(col.duration / tau - 1.0));
    std::printf("dim %d dt/tc %.5f d %.2f/%.2f %s phase %.2f: e = %.6f (theory %.4f)  duration/tau = %.6f  steps %d\n",
                dimension, dt_over_tc, d1, d2, damping.c_str(), phase, col.e, e_theory, col.duration / tau,
                col.contact_steps);
  }
  return worst;
}

TEST(HeadOnCollision, Explore) {
  for (int dim : {3, 2}) {
    for (double dt : {0.06, 0.03, 0.015, 0.0075, 0.00375}) {
      const CollisionError err = worst_error(dim, dt, 1.0, 1.0, "characteristic", 0.24);
      std::printf("==> dim %d dt %.5f: worst e err %.3e  worst t err %.3e\n", dim, dt, err.e_err, err.t_err);
    }
  }
  const CollisionError pm = worst_error(3, 0.06, 0.8, 1.2, "pair_mass", 0.24);
  std::printf("==> pair mass: worst e err %.3e  worst t err %.3e\n", pm.e_err, pm.t_err);
  const CollisionError ch = worst_error(3, 0.06, 0.8, 1.2, "characteristic", 0.24);
  std::printf("==> char unequal: worst e err %.3e  worst t err %.3e\n", ch.e_err, ch.t_err);
}

}  // namespace
}  // namespace gr::dem
