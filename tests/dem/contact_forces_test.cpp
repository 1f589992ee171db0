// Two-particle physics of the force loop (dem/contact_forces.cpp): head-on
// collisions (driven by the production integrator, Simulation::step) against
// the analytic spring-dashpot solution, with a time-step convergence study;
// Coulomb sliding and sticking of a particle pressed on a frozen particle;
// rolling slip; Newton's third law and the Coulomb cone in a frictional
// oblique collision.
#include "dem/contact_forces.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
// Theory (Hooke spring + linear dashpot, docs/dem-model.md): for a pair of
// effective mass m_eff = m_i m_j / (m_i + m_j) the overlap is
//   delta(t) = (v0 / w) exp(-beta t) sin(w t),  w0^2 = k_n / m_eff,
//   beta = gamma / (2 m_eff),  w = sqrt(w0^2 - beta^2),
// so the contact lasts pi / w and e = exp(-beta pi / w). For two particles of
// the characteristic mass (m_eff = m_char / 2) with the case's gamma_n this is
// e = restitution and pi / w = tau_c = pi sqrt(m/(2kn) (1 + (ln e/pi)^2)).
//
// Measured accuracy of the integrator (velocity Verlet as LAMMPS nve/sphere,
// the dashpot sees the half-step velocity), averaged over 16 phases of the
// contact start relative to the time grid, equal spheres, e = 0.24:
//   dt/tau_c   mean e / 0.24 - 1   worst over phases   duration / tau_c - 1
//   0.06          -7.96 %             -23.0 %             -3.78 %
//   0.03          -3.78 %              +6.1 %             -1.79 %
//   0.015         -1.75 %              -5.7 %             -0.87 %
//   0.0075        -0.90 %              -1.44 %            -0.43 %
//   0.00375       -0.49 %              -1.43 %            -0.21 %
//   0.001875      -0.22 %              -0.36 %            -0.11 %
// So the default dt/tau_c = 0.06 is NOT within 1%: the phase-averaged e is
// ~0.221 and the contact ~3.8% short. Both errors are first order in dt (the
// dashpot lags by dt/2, and the force jumps at contact onset and end); the
// phase-dependent spread (e between 0.185 and 0.223 at 0.06) comes from the
// first sample falling at a tiny overlap, where it still carries the full
// damping force gamma v for a whole step. 2D disks give the same numbers (the
// problem is one-dimensional once m and k_n are fixed).

struct Collision {
  double e = 0;         // -v_n(after) / v_n(before)
  double duration = 0;  // contact duration, t_end interpolated
  double max_overlap = 0;
};

// Two particles of diameters d1, d2 approach along x at relative speed 1 from
// a gap of `gap_in_steps * dt`, so the contact starts at a chosen phase of the
// time grid, at exactly t_s = gap / 1 (free flight before).
Collision head_on(int dimension, double dt_over_tc, double d1, double d2, const std::string& damping,
                  double gap_in_steps) {
  const DemConfig c = test::periodic_config(
      dimension, {"contact.dt_over_tc=" + std::to_string(dt_over_tc), "contact.damping=" + damping});
  SimulationState s;
  s.box = test::periodic_box(dimension, 20.0);
  const double r1 = 0.5 * d1, r2 = 0.5 * d2;
  const double gap = gap_in_steps * c.dt;
  const double x1 = 8.0, x2 = x1 + r1 + r2 + gap;
  add_particle(s.particles, dimension, x1, 10.0, 10.0, r1, +0.5, 0, 0);
  add_particle(s.particles, dimension, x2, 10.0, 10.0, r2, -0.5, 0, 0);
  test::make_consistent(s, c);
  Simulation sim(c, std::move(s));

  auto overlap = [&]() {
    const ParticleState& p = sim.state().particles;
    return p.radius[0] + p.radius[1] - std::fabs(p.x[1] - p.x[0]);
  };
  Collision out;
  double prev = overlap(), t_end = -1;
  bool touched = false;
  for (int n = 1; n < 100000; ++n) {
    sim.step();
    const double ov = overlap();
    out.max_overlap = std::max(out.max_overlap, ov);
    if (ov > 0) {
      touched = true;
    } else if (touched) {
      // Linear interpolation of the zero crossing of the sampled overlap; its
      // error is ~ beta dt^2 / 4 ~ 0.1% of dt at dt/tau_c = 0.06 (curvature of
      // delta(t) at separation), negligible next to the errors measured.
      t_end = (n - 1) * c.dt + c.dt * prev / (prev - ov);
      break;
    }
    prev = ov;
  }
  EXPECT_GT(t_end, 0) << "the pair never separated";
  sim.step();  // separated: no force any more, the velocities are final
  const ParticleState& p = sim.state().particles;
  out.e = -(p.vx[0] - p.vx[1]) / 1.0;
  out.duration = t_end - gap / 1.0;
  return out;
}

// Analytic restitution and duration for a pair (see above).
struct Theory {
  double e, tau;
};
Theory spring_dashpot(double m_eff, double k_n, double gamma) {
  const double beta = gamma / (2.0 * m_eff);
  const double w = std::sqrt(k_n / m_eff - beta * beta);
  return Theory{std::exp(-beta * kPi / w), kPi / w};
}

double effective_mass(int dimension, double d1, double d2) {
  const double m1 = test::sphere_mass(dimension, 0.5 * d1), m2 = test::sphere_mass(dimension, 0.5 * d2);
  return m1 * m2 / (m1 + m2);
}

struct PhaseScan {
  double mean_e_err = 0;   // (mean over phases of e) / e_theory - 1
  double worst_e_err = 0;  // max over phases of |e / e_theory - 1|
  double mean_t_err = 0;   // (mean duration) / tau - 1
  double worst_t_err = 0;
};

PhaseScan scan_phases(int dimension, double dt_over_tc, double d1, double d2, const std::string& damping,
                      const Theory& theory, int phases) {
  PhaseScan scan;
  double sum_e = 0, sum_t = 0;
  for (int k = 0; k < phases; ++k) {
    const Collision col = head_on(dimension, dt_over_tc, d1, d2, damping, 3.0 + (k + 0.5) / phases);
    sum_e += col.e;
    sum_t += col.duration;
    scan.worst_e_err = std::max(scan.worst_e_err, std::fabs(col.e / theory.e - 1.0));
    scan.worst_t_err = std::max(scan.worst_t_err, std::fabs(col.duration / theory.tau - 1.0));
  }
  scan.mean_e_err = sum_e / phases / theory.e - 1.0;
  scan.mean_t_err = sum_t / phases / theory.tau - 1.0;
  return scan;
}

TEST(HeadOnCollision, TheoryMatchesTheCaseConstants) {
  // The analytic solution above, evaluated with the config's gamma_n for two
  // particles of the characteristic mass, is the case's e and tau_c: checks
  // gamma_n and tau_c of case_config.cpp (pure formula: 1e-12 relative).
  for (int dim : {2, 3}) {
    const DemConfig c = test::periodic_config(dim);
    const Theory t = spring_dashpot(0.5 * c.m_char, c.k_n, c.gamma_n);
    EXPECT_NEAR(t.e, 0.24, 1e-12);
    EXPECT_NEAR(t.tau / c.tau_c, 1.0, 1e-12);
    EXPECT_NEAR(c.m_char, dim == 3 ? kPi / 6 : kPi / 4, 1e-15);
    EXPECT_NEAR(c.dt, 0.06 * c.tau_c, 1e-18);
  }
}

TEST(HeadOnCollision, ReproducesTheoryWithinOnePercentAtSmallTimeStep) {
  test::OmpThreads one(1);
  // dt/tau_c = 0.06/32: the worst phase is 0.36% off in e and 0.11% in the
  // duration (table above), so a 1% tolerance has a margin of
  // about 3 over the discretisation error. Eight phases cover the sawtooth.
  for (int dim : {3, 2}) {
    const DemConfig c = test::periodic_config(dim);
    const Theory theory{0.24, c.tau_c};
    for (int k = 0; k < 8; ++k) {
      const Collision col = head_on(dim, 0.001875, 1.0, 1.0, "characteristic", 3.0 + (k + 0.5) / 8);
      EXPECT_NEAR(col.e / theory.e, 1.0, 0.01) << "dim " << dim << " phase " << k;
      EXPECT_NEAR(col.duration / theory.tau, 1.0, 0.01) << "dim " << dim << " phase " << k;
      // Sanity of the set-up: a real contact, far below the overlap limit.
      EXPECT_GT(col.max_overlap, 1e-3);
      EXPECT_LT(col.max_overlap, c.overlap_limit);
    }
  }
}

TEST(HeadOnCollision, DefaultTimeStepAccuracy) {
  test::OmpThreads one(1);
  // At the paper's dt/tau_c = 0.06 the measured accuracy (table above) is
  // -8% in the phase-averaged e and -3.8% in the duration. The bounds below
  // (10% and 5%) document that scale; a regression of the integrator or of
  // gamma_n/tau_c would move these by far more.
  for (int dim : {3, 2}) {
    const DemConfig c = test::periodic_config(dim);
    const PhaseScan s = scan_phases(dim, 0.06, 1.0, 1.0, "characteristic", Theory{0.24, c.tau_c}, 16);
    EXPECT_LT(std::fabs(s.mean_e_err), 0.10) << "dim " << dim;
    EXPECT_LT(std::fabs(s.mean_t_err), 0.05) << "dim " << dim;
    // Signs: averaged over phases, the lagged dashpot dissipates more (single
    // phases can give e above 0.24) and stiffens the contact (shorter).
    EXPECT_LT(s.mean_e_err, 0.0);
    EXPECT_LT(s.mean_t_err, 0.0);
  }
}

TEST(HeadOnCollision, ErrorConvergesFirstOrderInTimeStep) {
  test::OmpThreads one(1);
  // Halving dt from 0.06 to 0.001875: the phase-averaged errors of e and of
  // the duration must shrink by about 2 per halving (first order; measured
  // ratios 1.8-2.2 for e, 2.0-2.1 for the duration). Bounds [1.5, 2.8] admit
  // the residual sawtooth of a 16-phase average but reject zeroth order
  // (ratio 1) and would flag an unexpected change of order.
  const DemConfig c = test::periodic_config(3);
  const Theory theory{0.24, c.tau_c};
  std::vector<PhaseScan> scans;
  for (double dt : {0.06, 0.03, 0.015, 0.0075, 0.00375, 0.001875}) {
    scans.push_back(scan_phases(3, dt, 1.0, 1.0, "characteristic", theory, 16));
    std::printf("[collision] dt/tau_c %.6f: e mean %+.3f%% worst %.3f%%, duration mean %+.3f%% worst %.3f%%\n", dt,
                100 * scans.back().mean_e_err, 100 * scans.back().worst_e_err, 100 * scans.back().mean_t_err,
                100 * scans.back().worst_t_err);
  }
  for (std::size_t k = 1; k < scans.size(); ++k) {
    const double re = std::fabs(scans[k - 1].mean_e_err) / std::fabs(scans[k].mean_e_err);
    const double rt = std::fabs(scans[k - 1].mean_t_err) / std::fabs(scans[k].mean_t_err);
    EXPECT_GT(re, 1.5) << "halving " << k;
    EXPECT_LT(re, 2.8) << "halving " << k;
    EXPECT_GT(rt, 1.5) << "halving " << k;
    EXPECT_LT(rt, 2.8) << "halving " << k;
  }
  EXPECT_LT(std::fabs(scans.back().mean_e_err), 0.005);
  EXPECT_LT(std::fabs(scans.back().mean_t_err), 0.002);
}

TEST(HeadOnCollision, ConstantRestitutionDampingGivesTheSameRestitutionForUnequalMasses) {
  test::OmpThreads one(1);
  // Diameters 0.8 and 1.2 (the extremes of the size distribution): with the
  // constant-restitution convention gamma = gamma_n sqrt(2 m_eff / m_char), so that
  // beta / w0 and hence e are those of the characteristic pair, while the
  // duration scales with sqrt(m_eff). The characteristic convention gives
  // this pair a different e (0.192 in theory), which the same code must also
  // reproduce. Tolerance 1% at dt/tau_c = 0.001875 as above (worst measured
  // 0.6% in e for this pair).
  const DemConfig c = test::periodic_config(3, {"contact.damping=constant_restitution"});
  const double m_eff = effective_mass(3, 0.8, 1.2);
  const Theory pair_mass = spring_dashpot(m_eff, c.k_n, c.gamma_n * std::sqrt(2.0 * m_eff / c.m_char));
  ASSERT_NEAR(pair_mass.e, 0.24, 1e-12);  // the convention's promise, analytically
  const Theory characteristic = spring_dashpot(m_eff, c.k_n, c.gamma_n);
  ASSERT_LT(characteristic.e, 0.22);  // 20% below 0.24: far outside the 1% tolerance

  const PhaseScan pm = scan_phases(3, 0.001875, 0.8, 1.2, "constant_restitution", pair_mass, 8);
  EXPECT_LT(pm.worst_e_err, 0.01);
  EXPECT_LT(pm.worst_t_err, 0.01);
  const PhaseScan ch = scan_phases(3, 0.001875, 0.8, 1.2, "characteristic", characteristic, 8);
  std::printf("[collision] d 0.8/1.2 at dt/tau_c 0.001875: constant_restitution e worst %.3f%% duration worst %.3f%%; "
              "characteristic (e_theory %.4f) e worst %.3f%% duration worst %.3f%%\n",
              100 * pm.worst_e_err, 100 * pm.worst_t_err, characteristic.e, 100 * ch.worst_e_err, 100 * ch.worst_t_err);
  EXPECT_LT(ch.worst_e_err, 0.01);
  EXPECT_LT(ch.worst_t_err, 0.01);
  // And in 2D (disk masses): same restitution with constant-restitution damping.
  const DemConfig c2 = test::periodic_config(2, {"contact.damping=constant_restitution"});
  const double m2 = effective_mass(2, 0.8, 1.2);
  const Theory pm2 = spring_dashpot(m2, c2.k_n, c2.gamma_n * std::sqrt(2.0 * m2 / c2.m_char));
  const PhaseScan s2 = scan_phases(2, 0.001875, 0.8, 1.2, "constant_restitution", pm2, 4);
  EXPECT_LT(s2.worst_e_err, 0.01);
  EXPECT_LT(s2.worst_t_err, 0.01);
}

// LAMMPS's pair gran/hooke/history damps with m_eff gamma_n v_n, one rate
// gamma_n (1/time) for every pair, so its restitution depends on the pair:
// m_eff x'' + m_eff gamma_n x' + k_n x = 0 gives
//   e(m_eff) = exp(-(gamma_n / 2) pi / sqrt(k_n / m_eff - gamma_n^2 / 4)),
// written here in LAMMPS's own terms (gamma_n per unit mass), independently
// of pair_damping(). Our `lammps` option sets gamma_n = 2 gamma_c / m_char
// so that the characteristic pair keeps e = 0.24; the smallest pair of the
// distribution then bounces more and the largest less, and a free particle
// on a frozen wall particle (m_eff = m) differs again.
double lammps_restitution(double gamma_n, double k_n, double m_eff) {
  return std::exp(-0.5 * gamma_n * kPi / std::sqrt(k_n / m_eff - 0.25 * gamma_n * gamma_n));
}

TEST(HeadOnCollision, LammpsDampingMatchesLammpsRestitutionForUnequalPairs) {
  test::OmpThreads one(1);
  for (int dim : {3, 2}) {
    const DemConfig c = test::periodic_config(dim, {"contact.damping=lammps"});
    const double gamma_n = 2.0 * c.gamma_n / c.m_char;  // LAMMPS's per-mass rate
    double e_small = 0, e_large = 0;
    for (const auto& [d1, d2] : std::vector<std::pair<double, double>>{{0.8, 0.8}, {0.8, 1.2}, {1.2, 1.2}, {1.0, 1.0}}) {
      const double m_eff = effective_mass(dim, d1, d2);
      const double e = lammps_restitution(gamma_n, c.k_n, m_eff);
      const double tau = kPi / std::sqrt(c.k_n / m_eff - 0.25 * gamma_n * gamma_n);
      const PhaseScan s = scan_phases(dim, 0.001875, d1, d2, "lammps", Theory{e, tau}, 4);
      std::printf("[collision] lammps damping, %dD, d %.1f/%.1f: e_theory %.4f, e worst %.3f%%, duration worst %.3f%%\n",
                  dim, d1, d2, e, 100 * s.worst_e_err, 100 * s.worst_t_err);
      EXPECT_LT(s.worst_e_err, 0.01) << dim << "D " << d1 << "/" << d2;
      EXPECT_LT(s.worst_t_err, 0.01) << dim << "D " << d1 << "/" << d2;
      if (d1 == 1.0) {
        EXPECT_NEAR(e, 0.24, 1e-12);  // the characteristic pair keeps the case's e
      }
      if (d1 == 0.8 && d2 == 0.8) e_small = e;
      if (d1 == 1.2) e_large = e;
    }
    // The point of the option: restitution varies across the size range.
    EXPECT_GT(e_small, 0.24 + 0.05);
    EXPECT_LT(e_large, 0.24 - 0.05);
  }
}

// ---------------------------------------------------------------------------
// Coulomb friction: a free sphere pressed onto a frozen (wall) sphere at a
// fixed overlap, dragged tangentially at a prescribed velocity. Positions and
// velocities are held fixed (kinematic driving), so F_n = k_n delta exactly
// (no normal velocity, hence no damping) and the tangential spring history
// alone evolves: xi grows by v_t dt per evaluation until |F_t| reaches
// mu_p |F_n|, then the force is capped and xi truncated.

struct Pressed {
  DemConfig c;
  SimulationState s;
  PairForces pf;
  double overlap;
  void evaluate() { compute_contact_forces(s.particles, s.box, s.pairs, test::law_of(c), c.dt, pf); }
  double fn() const { return s.particles.fz[1]; }   // normal (+z) force on the free sphere
  double ft() const { return s.particles.fx[1]; }   // tangential (x) force on the free sphere
};

Pressed pressed_pair(double vx, double wy = 0.0) {
  Pressed p;
  p.c = test::periodic_config(3, {"contact.mu_p=0.4"});
  p.s.box = test::periodic_box(3, 20.0);
  p.overlap = 2e-3;
  add_particle(p.s.particles, 3, 10.0, 10.0, 10.0, 0.5, 0, 0, 0, BottomWall);
  add_particle(p.s.particles, 3, 10.0, 10.0, 11.0 - p.overlap, 0.5, vx, 0, 0);
  p.s.particles.wy[1] = wy;
  rebuild_pair_list(p.s.particles, p.s.box, p.s.pairs, test::neighbour_of(p.c), false);
  EXPECT_EQ(p.s.pairs.size(), 1u);
  return p;
}

TEST(CoulombFriction, SticksElasticallyThenSlidesAtMuTimesNormalForce) {
  const double v = 0.03;
  Pressed p = pressed_pair(v);
  const double kt = p.c.k_t, kn = p.c.k_n, mu = p.c.mu_p, dt = p.c.dt;
  // Steps to reach the cone: kt v dt n = mu kn delta.
  const double n_slip = mu * kn * p.overlap / (kt * v * dt);
  ASSERT_GT(n_slip, 20.0);  // a resolved stick phase
  int stick = 0, slide = 0;
  for (int n = 1; n <= static_cast<int>(3 * n_slip); ++n) {
    p.evaluate();
    // F_n = k_n delta to round-off of the overlap (1 - |dz| loses ~1e-16/2e-3).
    EXPECT_NEAR(p.fn() / (kn * p.overlap), 1.0, 1e-11);
    EXPECT_LT(p.ft(), 0.0);  // friction opposes the sliding velocity (+x)
    if (n < n_slip - 1) {
      // Stick: the spring stretch is the accumulated slip, F_t = -k_t v t,
      // and below the cone. Sum of n equal increments: ~n ulp, 1e-12.
      ++stick;
      EXPECT_NEAR(-p.ft() / (kt * v * dt * n), 1.0, 1e-12) << n;
      EXPECT_LT(std::fabs(p.ft()), mu * std::fabs(p.fn())) << n;
    } else if (n > n_slip + 1) {
      // Slide: |F_t| = mu |F_n| to round-off (one rescaling, a few ulp).
      ++slide;
      EXPECT_NEAR(std::fabs(p.ft()) / std::fabs(p.fn()), mu, 1e-14) << n;
      // The stored stretch is truncated to the cone: |xi| = mu F_n / k_t.
      EXPECT_NEAR(std::fabs(p.s.pairs.xi_x[0]) * kt / (mu * p.fn()), 1.0, 1e-13);
    }
    // Torque on the free sphere: r n x F_t with n = -z from its centre to
    // the contact: (-r z) x (F_t x) = -r F_t y.
    EXPECT_NEAR(p.s.particles.ty[1], -0.5 * p.ft(), 1e-14 * std::fabs(p.ft()));
    EXPECT_EQ(p.s.particles.tx[1], 0.0);
    EXPECT_EQ(p.s.particles.tz[1], 0.0);
  }
  EXPECT_GT(stick, 10);
  EXPECT_GT(slide, 10);
  const double cap = mu * p.fn();

  // Stop dragging: no tangential damping, the capped spring holds its force.
  p.s.particles.vx[1] = 0.0;
  for (int n = 0; n < 10; ++n) {
    p.evaluate();
    EXPECT_NEAR(-p.ft() / cap, 1.0, 1e-14);
  }
  // Reverse: the truncated spring unloads elastically at once, by k_t v dt
  // per step (an untruncated history would stay at the cap for a while).
  p.s.particles.vx[1] = -v;
  for (int n = 1; n <= 5; ++n) {
    p.evaluate();
    EXPECT_NEAR(-p.ft(), cap - kt * v * dt * n, 1e-12 * cap) << n;
    EXPECT_LT(std::fabs(p.ft()), mu * p.fn());
  }
  // ... through zero to sliding the other way at the cone.
  for (int n = 0; n < static_cast<int>(3 * n_slip); ++n) p.evaluate();
  EXPECT_NEAR(p.ft() / cap, 1.0, 1e-14);
}

TEST(CoulombFriction, RollingSlipActsLikeTranslation) {
  // Slip at the contact is v_i - v_j + (r_i w_i + r_j w_j) x n: a sphere spinning
  // at w_y on the wall slips like one translating at v_x = -r w_y. The two
  // paths differ only by the rounding of n_z = dz * (1/|dz|) (1 ulp), so the
  // forces agree to 1e-14 relative.
  const double w = 0.8;
  Pressed spin = pressed_pair(0.0, w);
  Pressed slide = pressed_pair(-0.5 * w, 0.0);
  for (int n = 0; n < 200; ++n) {
    spin.evaluate();
    slide.evaluate();
    ASSERT_NEAR(spin.ft(), slide.ft(), 1e-14 * std::fabs(slide.ft())) << n;
    ASSERT_NEAR(spin.s.particles.ty[1], slide.s.particles.ty[1], 1e-14 * std::fabs(slide.s.particles.ty[1]))
        << n;
  }
  // The friction torque opposes the spin.
  EXPECT_LT(spin.s.particles.ty[1] * w, 0.0);
  EXPECT_NEAR(std::fabs(spin.ft()), spin.c.mu_p * spin.fn(), 1e-14 * spin.fn());
}

TEST(CoulombFriction, FrozenPartnerReceivesTheExactReaction) {
  // The wall particle receives the opposite force (Newton's third law in the
  // gather), exactly: f_j = -f_i bit for bit.
  Pressed p = pressed_pair(0.3);
  for (int n = 0; n < 50; ++n) p.evaluate();
  const ParticleState& s = p.s.particles;
  EXPECT_EQ(s.fx[0], -s.fx[1]);
  EXPECT_EQ(s.fy[0], -s.fy[1]);
  EXPECT_EQ(s.fz[0], -s.fz[1]);
  EXPECT_NE(s.fx[0], 0.0);
}

// ---------------------------------------------------------------------------
// A frictional oblique collision of two free spheres under the production
// integrator: the pair force always lies in the Coulomb cone, touches its
// surface while sliding, and Newton's third law holds exactly.
TEST(CoulombFriction, ObliqueCollisionStaysInTheConeAndSlides) {
  test::OmpThreads one(1);
  const DemConfig c = test::periodic_config(3, {"contact.mu_p=0.4"});
  SimulationState s;
  s.box = test::periodic_box(3, 20.0);
  // Impact parameter 0.5 d, approach speed 1 along x, plus spin: a large
  // tangential slip at first contact (sliding), later a sticking phase.
  add_particle(s.particles, 3, 8.0, 10.0, 10.0, 0.5, +0.5, 0, 0);
  add_particle(s.particles, 3, 8.0 + std::sqrt(1.0 - 0.25) + 3 * c.dt, 10.0, 10.5, 0.5, -0.5, 0, 0);
  s.particles.wy[0] = 2.0;
  test::make_consistent(s, c);
  Simulation sim(c, std::move(s));
  int sliding = 0, sticking = 0, touching = 0;
  for (int n = 0; n < 200; ++n) {
    sim.step();
    const ParticleState& p = sim.state().particles;
    EXPECT_EQ(p.fx[0], -p.fx[1]);
    EXPECT_EQ(p.fy[0], -p.fy[1]);
    EXPECT_EQ(p.fz[0], -p.fz[1]);
    const PairForces& pf = sim.pair_forces();
    const PairList& list = sim.state().pairs;
    for_each_contact(pf, p.size(), [&](std::size_t q, std::size_t k) {
      ASSERT_TRUE(pf.touching[k]);
      ++touching;
      const test::Sep d = test::pair_separation(p, sim.state().box, list, k);
      const double n_[3] = {d.dx / d.r, d.dy / d.r, d.dz / d.r};
      const std::array<double, 3> f = pf.force(q, sim.state().box.dimension);
      const double fnorm = f[0] * n_[0] + f[1] * n_[1] + f[2] * n_[2];  // = -F_n
      double ft2 = 0;
      for (int a = 0; a < 3; ++a) ft2 += (f[a] - fnorm * n_[a]) * (f[a] - fnorm * n_[a]);
      const double ratio = std::sqrt(ft2) / std::fabs(fnorm);
      // Inside the cone up to the round-off of the decomposition (1e-12).
      EXPECT_LE(ratio, c.mu_p * (1 + 1e-12)) << "step " << n;
      if (std::fabs(ratio - c.mu_p) < 1e-12 * c.mu_p) ++sliding;
      else if (ratio < c.mu_p * (1 - 1e-6)) ++sticking;
    });
  }
  EXPECT_GT(touching, 10);
  EXPECT_GT(sliding, 3);   // the spin makes the first part of the contact slide
  EXPECT_GT(sticking, 0);  // and the spring sticks below the cone at some point
}

// ---------------------------------------------------------------------------
// The particle records the passes read (copy_particle_records): every field
// a copy of the state's, in the documented place, for a range that starts
// and ends off the groups of eight the vector copy uses; particles outside
// the range untouched.
TEST(ParticleRecords, CopyEveryFieldInPlaceForAnyRange) {
  for (const int dimension : {3, 2}) {
    ParticleState s;
    const std::size_t n = 37;
    s.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double u = static_cast<double>(k);
      s.x[k] = 1 + u, s.z[k] = 3 + u, s.vx[k] = 4 + u, s.vz[k] = 6 + u, s.wy[k] = 8 + u;
      s.radius[k] = 10 + u, s.inv_mass[k] = 11 + u;
      if (dimension == 3) s.y[k] = 2 + u, s.vy[k] = 5 + u, s.wx[k] = 7 + u, s.wz[k] = 9 + u;
    }
    PairForces pf;
    pf.prepare(0, n, 1);
    std::fill(pf.records.begin(), pf.records.end(), -1.0);
    const std::size_t b = 3, e = 30;
    copy_particle_records(s, dimension, pf, b, e);
    const std::size_t stride = dimension == 3 ? kParticleRecord : kPlanarParticleRecord;
    for (std::size_t k = 0; k < n; ++k) {
      const double* r = pf.records.data() + stride * k;
      if (k < b || k >= e) {
        for (std::size_t q = 0; q < stride; ++q) EXPECT_EQ(r[q], -1.0) << "particle " << k;
        continue;
      }
      std::vector<double> want;
      if (dimension == 3)
        want = {s.x[k], s.y[k], s.z[k], s.radius[k], s.vx[k], s.vy[k], s.vz[k], s.inv_mass[k], s.wx[k], s.wy[k], s.wz[k], 0.0};
      else
        want = {s.x[k], s.z[k], s.radius[k], s.inv_mass[k], s.vx[k], s.vz[k], s.wy[k], 0.0};
      for (std::size_t q = 0; q < stride; ++q) EXPECT_EQ(r[q], want[q]) << "dimension " << dimension << " particle " << k << " field " << q;
    }
  }
}

}  // namespace
}  // namespace gr::dem
