// The Simulation (dem/simulation.cpp) as a whole: the drawn particle sizes,
// invariants of the time step (energy without dissipation, linear momentum
// in a periodic box), the top-wall pressure feedback, determinism for any
// thread count, and restart from a stored state.
#include "dem/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "dem/thread_team.hpp"

#include "common/rng.hpp"
#include "dem/observables.hpp"
#include "dem_test_support.hpp"

namespace gr::dem {
namespace {

using test::kPi;

// A small wall-free 3D case (Lees-Edwards geometry, shear rate 0: a plain
// periodic box). 5 x 5 is the smallest cross-section with three neighbour
// cells; the height follows from N and the packing fraction.
std::string periodic_case(int n, const std::string& packing_fraction, const std::string& kappa,
                          const std::string& restitution, const std::string& mu_p,
                          const std::string& compaction_time) {
  return "[system]\n"
         "dimension = 3\n"
         "geometry = lees_edwards\n"
         "n_particles = " + std::to_string(n) + "\n"
         "Lx = 5\n"
         "Ly = 5\n"
         "packing_fraction = " + packing_fraction + "\n"
         "[contact]\n"
         "kappa = " + kappa + "\n"
         "restitution = " + restitution + "\n"
         "mu_p = " + mu_p + "\n"
         "[prepare]\n"
         "insertion_packing = 0.25\n"
         "compaction_time = " + compaction_time + "\n"
         "[run]\n"
         "delta_n = 1000000\n"
         "n_out = 1000\n";
}

// Uniform random velocities (and spins) in [-amp, amp], total momentum removed.
void randomise_velocities(SimulationState& s, double amp, std::uint64_t seed) {
  Rng rng(seed, RngStream::TestData);
  ParticleState& p = s.particles;
  double px = 0, py = 0, pz = 0, m = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.vx[k] = rng.uniform(-amp, amp);
    p.vy[k] = rng.uniform(-amp, amp);
    p.vz[k] = rng.uniform(-amp, amp);
    p.wx[k] = rng.uniform(-amp, amp);
    p.wy[k] = rng.uniform(-amp, amp);
    p.wz[k] = rng.uniform(-amp, amp);
    px += p.mass[k] * p.vx[k];
    py += p.mass[k] * p.vy[k];
    pz += p.mass[k] * p.vz[k];
    m += p.mass[k];
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.vx[k] -= px / m;
    p.vy[k] -= py / m;
    p.vz[k] -= pz / m;
  }
}

void run_compaction(Simulation& sim) {
  while (sim.state().phase == Phase::Compaction) sim.step();
}

// ---------------------------------------------------------------------------
// Particle sizes.

TEST(SimulationSizes, DiametersAreUniformInTheDocumentedRange) {
  test::OmpThreads one(1);
  // 1e5 free spheres, construction only (no step). The box is sized for the
  // insertion packing, so that the insertion needs no shrinking.
  const std::string text =
      "[system]\ndimension = 3\ngeometry = lees_edwards\nn_particles = 100000\nLx = 20\nLy = 20\n"
      "packing_fraction = 0.25\n[contact]\nkappa = 1e4\nmu_p = 0.4\n[prepare]\ninsertion_packing = 0.25\n"
      "[run]\ndelta_n = 1\nn_out = 1\n";
  const DemConfig c = test::config_from_text(text);
  const Simulation sim(c, 12345);
  const ParticleState& p = sim.state().particles;
  ASSERT_EQ(p.size(), 100000u);  // no walls in this geometry: N is every particle
  double sum = 0, sum2 = 0, lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double d = 2.0 * p.final_radius[k];
    sum += d;
    sum2 += d * d;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    // Mass and inertia of a rho_s = 1 sphere, 2/5 m r^2 (1e-14: a few roundings).
    const double r = p.final_radius[k];
    ASSERT_NEAR(p.mass[k], 4.0 / 3.0 * kPi * r * r * r, 1e-14 * p.mass[k]);
    ASSERT_NEAR(1.0 / p.inv_inertia[k], 0.4 * p.mass[k] * r * r, 1e-14 * p.mass[k] * r * r);
    ASSERT_EQ(p.radius[k], p.final_radius[k]);  // no growth needed at this packing
  }
  const double n = static_cast<double>(p.size());
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Uniform on [0.8, 1.2]: mean 1, variance w^2/12 with w = 0.4. Standard
  // errors: sqrt(var/n) = 3.7e-4 for the mean; for the variance
  // sqrt((mu4 - var^2)/n) with mu4 = w^4/80, i.e. 3.8e-5. 4 sigma.
  const double w = 0.4, var_true = w * w / 12, mu4 = w * w * w * w / 80;
  EXPECT_NEAR(mean, 1.0, 4 * std::sqrt(var_true / n));
  EXPECT_NEAR(var, var_true, 4 * std::sqrt((mu4 - var_true * var_true) / n));
  EXPECT_GE(lo, 0.8);
  EXPECT_LT(hi, 1.2);
  EXPECT_LT(lo, 0.8 + 1e-3);  // the range is filled (P(min > 0.801) = e^-250)
  EXPECT_GT(hi, 1.2 - 1e-3);

  // The sizes are the documented draw: particle id k gets the k-th number of
  // the ParticleDiameters stream, d = (1 - w) + 2 w u (simulation.cpp), exactly.
  Rng rng(12345, RngStream::ParticleDiameters);
  const std::vector<std::uint32_t> at = p.index_of_id();
  for (std::size_t id = 0; id < 1000; ++id) {
    const double r = 0.5 * (1.0 - 0.2 + 2.0 * 0.2 * rng.uniform());
    ASSERT_EQ(p.final_radius[at[id]], r) << "id " << id;
  }
}

TEST(SimulationSizes, DisksHaveAreaMassAndHalfMr2Inertia) {
  test::OmpThreads one(1);
  const std::string text =
      "[system]\ndimension = 2\ngeometry = lees_edwards\nn_particles = 2000\nLx = 40\npacking_fraction = 0.25\n"
      "[contact]\nkappa = 1e4\nmu_p = 0.4\n[prepare]\ninsertion_packing = 0.25\n[run]\ndelta_n = 1\nn_out = 1\n";
  const Simulation sim(test::config_from_text(text), 7);
  const ParticleState& p = sim.state().particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double r = p.final_radius[k];
    ASSERT_GE(2 * r, 0.8);
    ASSERT_LT(2 * r, 1.2);
    ASSERT_NEAR(p.mass[k], kPi * r * r, 1e-14 * p.mass[k]);
    ASSERT_NEAR(1.0 / p.inv_inertia[k], 0.5 * p.mass[k] * r * r, 1e-14 * p.mass[k] * r * r);
    ASSERT_EQ(p.y[k], 0.0);
  }
}

// ---------------------------------------------------------------------------
// Energy conservation without dissipation (e = 1, mu_p = 0): 150 spheres in
// a periodic box, grown to packing fraction 0.5 (a dense fluid, many
// simultaneous contacts), then given random velocities and spins (amplitude
// 0.5), run for 1e5 steps. E = translational + rotational kinetic energy +
// k_n delta^2 / 2 per contact (the elastic part reaches 16-18% of E). kappa =
// 1e3: soft contacts, overlaps up to ~0.02 d at these speeds (limit 0.05);
// the cost is the 1e5 steps whatever kappa.
//
// Measured max |E(t)/E(0) - 1| over 1e5 steps, 11 runs (seeds 1-6, and
// seeds 1-5 with insertion at packing 0.3):
//   dt/tau_c = 0.06:   0.7% - 3.8%; where followed, an energy GAIN growing
//                      roughly linearly in time
//   dt/tau_c = 0.015:  2.4e-4 - 9.0e-4, either sign
// Velocity Verlet is symplectic, but the Hooke force has a kink at contact
// onset, which leaves a small positive bias per collision (a binary-collision
// study of the same scheme gives mean dE/E = +2.3e-5 at 0.06, falling as dt^4,
// on top of a zero-mean scatter of 0.5% rms, falling as dt^2). The bias
// accumulates over the ~1e5 collisions of this run; at the paper's dt it is a
// few percent per 300 t0, negligible against the dissipation of e = 0.24.

double max_energy_deviation(double dt_over_tc, std::uint64_t seed, int steps) {
  const DemConfig c = test::config_from_text(periodic_case(150, "0.5", "1e3", "1", "0", "2"),
                                             {"contact.dt_over_tc=" + std::to_string(dt_over_tc)});
  EXPECT_EQ(c.gamma_n, 0.0);
  Simulation sim(c, seed);
  run_compaction(sim);
  // Forces depend on positions only here (no damping, no friction), so new
  // velocities leave the stored forces consistent.
  randomise_velocities(sim.mutable_state(), 0.5, seed);
  auto energy = [&]() {
    const SimulationState& s = sim.state();
    return test::kinetic_energy(s.particles) + test::elastic_energy(s.particles, s.box, s.pairs, c.k_n);
  };
  const double e0 = energy();
  double dev = 0, elastic_max = 0;
  for (int n = 1; n <= steps; ++n) {
    sim.step();
    if (n % 10 == 0) {
      dev = std::max(dev, std::fabs(energy() / e0 - 1.0));
      const SimulationState& s = sim.state();
      elastic_max = std::max(elastic_max, test::elastic_energy(s.particles, s.box, s.pairs, c.k_n) / e0);
    }
  }
  std::printf("[energy] largest elastic share of E: %.3f\n", elastic_max);
  // A real packing: the springs hold a sizeable share of the energy.
  EXPECT_GT(elastic_max, 0.05);
  return dev;
}

TEST(SimulationEnergy, BoundedDriftWithoutDissipationAtSmallTimeStep) {
  test::OmpThreads one(1);
  // Bound 2e-3: 2.2 x the largest of the 11 runs (9.0e-4; this one 6.7e-4).
  const double dev = max_energy_deviation(0.015, 1, 100000);
  std::printf("[energy] dt/tau_c 0.015: max |E/E0 - 1| over 1e5 steps = %.2e\n", dev);
  EXPECT_LT(dev, 2e-3);
}

TEST(SimulationEnergy, BoundedDriftWithoutDissipationAtPaperTimeStep) {
  test::OmpThreads one(1);
  // Bound 6%: 1.6 x the largest of the 11 runs (3.8%; this one 1.05%).
  const double dev = max_energy_deviation(0.06, 1, 100000);
  std::printf("[energy] dt/tau_c 0.06: max |E/E0 - 1| over 1e5 steps = %.2e\n", dev);
  EXPECT_LT(dev, 0.06);
}

// ---------------------------------------------------------------------------
// Linear momentum in a periodic box with friction and damping.

TEST(SimulationMomentum, ConservedToRoundOffInAPeriodicBox) {
  test::OmpThreads one(1);
  // 300 spheres grown to packing 0.58 (a dense collisional fluid),
  // mu_p = 0.4, e = 0.24. Compaction caps speeds (not momentum conserving),
  // so the check starts in production, after a Galilean boost of the whole
  // packing, which gives a nonzero total momentum to conserve.
  const DemConfig c = test::config_from_text(periodic_case(300, "0.58", "1e4", "0.24", "0.4", "4"));
  Simulation sim(c, 3);
  run_compaction(sim);
  randomise_velocities(sim.mutable_state(), 0.2, 4);
  SimulationState& s = sim.mutable_state();
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    s.particles.vx[k] += 0.3;
    s.particles.vy[k] -= 0.2;
    s.particles.vz[k] += 0.1;
  }
  auto momentum = [&](double out[4]) {
    const ParticleState& p = sim.state().particles;
    out[0] = out[1] = out[2] = out[3] = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      out[0] += p.mass[k] * p.vx[k];
      out[1] += p.mass[k] * p.vy[k];
      out[2] += p.mass[k] * p.vz[k];
      out[3] += p.mass[k] * std::sqrt(p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k] + p.vz[k] * p.vz[k]);
    }
  };
  double p0[4], p1[4];
  momentum(p0);
  double worst = 0;
  long contacts = 0;
  for (int n = 1; n <= 3000; ++n) {
    sim.step();
    if (n % 10 == 0) {
      momentum(p1);
      for (int a = 0; a < 3; ++a) worst = std::max(worst, std::fabs(p1[a] - p0[a]) / p0[3]);
      for (auto t : sim.pair_forces().touching) contacts += t;
    }
  }
  // Below jamming (0.58 < ~0.64) the packing is collisional: measured 0.39
  // touching contacts per particle on average over the run. Require 0.1, so
  // that the check is made on frictional, damped contacts throughout.
  std::printf("[momentum] mean touching contacts per particle %.2f\n", 2.0 * contacts / 300.0 / 300.0);
  EXPECT_GT(2.0 * contacts / 300.0 / 300.0, 0.1);
  // Each pair force enters its two particles with opposite signs, exactly,
  // so only the rounding of the sums and of m * (dt/m) f remains: ~1e-16 per
  // particle and step, a random walk; measured 1.2e-15 relative to sum m|v|.
  // Bound 1e-12.
  EXPECT_LT(worst, 1e-12);
  std::printf("[momentum] max |dP| / sum m|v| over 3000 steps: %.2e\n", worst);
}

// ---------------------------------------------------------------------------
// The top wall holds P_wall.

// 2D simple shear, 300 disks, Lx = 20, P_wall = 1, V_wall = 0.05 V0.
const char* kShear2D =
    "[system]\ndimension = 2\ngeometry = simple_shear\nn_particles = 300\nLx = 20\n"
    "[contact]\nkappa = 1e4\nmu_p = 0.4\n"
    "[load]\nP_wall_over_P0 = 1\nV_wall_over_V0 = 0.05\n"
    "[run]\ndelta_n = 10\nn_out = 2000\n";

// Standard error of the mean of a correlated series by block averaging: the
// largest estimate over block lengths 10..200 samples with at least 10
// blocks (conservative: the estimate rises to a plateau once the blocks are
// longer than the correlation time; here that is the period of the wall's
// oscillation on the packing, ~0.4 t0 ~ 30 samples by estimate).
double block_standard_error(const std::vector<double>& x) {
  double best = 0;
  for (std::size_t b : {10, 20, 50, 100, 200}) {
    const std::size_t nb = x.size() / b;
    if (nb < 10) break;
    std::vector<double> m(nb, 0.0);
    for (std::size_t k = 0; k < nb * b; ++k) m[k / b] += x[k] / static_cast<double>(b);
    double mean = 0, var = 0;
    for (double v : m) mean += v / static_cast<double>(nb);
    for (double v : m) var += (v - mean) * (v - mean) / static_cast<double>(nb - 1);
    best = std::max(best, std::sqrt(var / static_cast<double>(nb)));
  }
  return best;
}

TEST(SimulationTopWall, TimeAveragedWallStressEqualsPWall) {
  test::OmpThreads one(1);
  const DemConfig c = test::config_from_text(kShear2D);
  Simulation sim(c, 1);
  run_compaction(sim);
  const double area = sim.state().box.area();
  const TopWallBody w0 = sim.state().top_wall;
  std::vector<double> samples;
  // Trapezoidal sum of the wall force over every step (see below).
  double trapezoid = 0.5 * w0.force_z;
  std::int64_t steps = 0;
  while (!sim.done()) {
    sim.step();
    ++steps;
    trapezoid += sim.state().top_wall.force_z;
    if (sim.state().phase_step % 10 == 0) samples.push_back(measure(sim)[4]);  // wall_normal_stress
  }
  trapezoid -= 0.5 * sim.state().top_wall.force_z;
  ASSERT_EQ(samples.size(), 2000u);
  double mean = 0;
  for (double x : samples) mean += x / static_cast<double>(samples.size());
  const double se = block_standard_error(samples);
  std::printf("[top wall] <wall_normal_stress> = %.5f +- %.5f (P_wall = %.1f, %lld steps)\n", mean, se, c.P_wall,
              static_cast<long long>(steps));
  // Within 3 standard errors (measured: 0.99944 +- 0.0049).
  EXPECT_NEAR(mean, c.P_wall, 3 * se);
  EXPECT_GT(se, 0.0);
  EXPECT_LT(se, 0.02);  // the run is long enough for a meaningful check

  // The feedback scheme exactly: with no wall damping, velocity Verlet on
  // M dVz/dt = Fz - P A gives, over the run,
  //   M (Vz_end - Vz_start) = dt [ sum_trapezoid Fz - n P A ],
  // so the time average of Fz/A differs from P_wall only by M dVz / (A T).
  // Round-off only: 1e-9 of P_wall.
  const TopWallBody& w1 = sim.state().top_wall;
  const double lhs = w1.mass * (w1.vz - w0.vz) / (area * static_cast<double>(steps) * c.dt);
  const double rhs = trapezoid / (area * static_cast<double>(steps)) - c.P_wall;
  EXPECT_NEAR(lhs, rhs, 1e-9 * c.P_wall);
  // The wall moves at V_wall in x during production.
  EXPECT_EQ(w1.vx, c.V_wall);
}

// The plate over the top rough wall (dem/simulation.cpp, wall_pass): a free
// particle pushed up through the wall layer is sent back by it, and one found
// far above it stops the run.
TEST(SimulationTopWall, APlateOverTheTopWallSendsBackAParticleThatGetsThrough) {
  test::OmpThreads one(1);
  const DemConfig c = test::config_from_text(kShear2D);
  Simulation sim(c, 1);
  run_compaction(sim);
  SimulationState& s = sim.mutable_state();
  ParticleState& p = s.particles;
  // The smallest free disk, placed just under the plate (its top 0.02 d
  // into it) in a gap made in the wall, as if it had slipped through one:
  // the wall's disks within 1.5 d of the gap's x are lifted 5 d out of reach
  // (they still move with the wall), at the x where the free disks below
  // reach least high, so that it touches nothing but the plate.
  const double plate = sim.top_plate_z();
  std::size_t k = p.size();
  for (std::size_t w = 0; w < p.size(); ++w)
    if (p.kind[w] == Free && (k == p.size() || p.radius[w] < p.radius[k])) k = w;
  const double r = p.radius[k], z = plate - 2.0 * r + 0.02 + r;
  auto dx_to = [&](std::size_t w, double x) {
    double dx = p.x[w] - x;
    return dx - c.Lx * std::nearbyint(dx / c.Lx);
  };
  double x_gap = 0, best = 1e300;
  for (double x = 0; x < c.Lx; x += 0.25) {
    double top = -1e300;
    for (std::size_t w = 0; w < p.size(); ++w)
      if (w != k && p.kind[w] == Free && std::fabs(dx_to(w, x)) < r + 0.6) top = std::max(top, p.z[w] + p.radius[w]);
    if (top < best) best = top, x_gap = x;
  }
  for (std::size_t w = 0; w < p.size(); ++w)
    if (p.kind[w] == TopWall && std::fabs(dx_to(w, x_gap)) < 1.5) p.z[w] += 5.0;
  p.x[k] = x_gap;
  p.z[k] = z;
  p.vx[k] = s.top_wall.vx;
  for (std::size_t w = 0; w < p.size(); ++w) {
    if (w == k) continue;
    const double dx = dx_to(w, p.x[k]), dz = p.z[w] - z;
    ASSERT_GT(std::sqrt(dx * dx + dz * dz), p.radius[w] + r) << "the test disk overlaps disk " << w;
  }
  p.vz[k] = s.top_wall.vz + 2.0;
  double highest = p.z[k];
  for (int n = 0; n < 400; ++n) {
    sim.step();
    highest = std::max(highest, sim.state().particles.z[k]);
  }
  const ParticleState& q = sim.state().particles;
  const double plate_now = sim.top_plate_z();
  EXPECT_LT(highest, plate + q.radius[k]) << "went through the plate";
  EXPECT_LT(q.z[k], plate_now) << "did not come back below the plate";

  // Far above the plate: the run stops, naming the particle.
  Simulation lost(c, 1);
  run_compaction(lost);
  SimulationState& t = lost.mutable_state();
  t.particles.z[k] = t.top_wall.z + 50.0;
  try {
    for (int n = 0; n < 5; ++n) lost.step();
    FAIL() << "no InstabilityError";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("above the top wall's plate"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------
// Concave flow: the outward force m G (z - z0) is held by the walls only when
// the layer is dense. Here (800 disks, Lx = 40, P_wall = 16 P0, G = 15 G0 =
// 0.2) its stress at a wall, rho_s phi G (H/2)^2 / 2, is about 8 P0 on the
// dense layer (H ~ 20 d) but 26 P0 on the insertion layer (phi 0.25, H ~ 64
// d): applied while compacting, it pushed the wall out at the speed cap for
// the whole compaction and never let the layer pack (the reduced S3-25 run
// reached phi = 0.15 and then flew apart). Compaction under the wall alone
// packs the layer; production then holds it.
TEST(SimulationConcave, TheLayerPacksUnderTheWallAndStaysPackedUnderTheOutwardForce) {
  test::OmpThreads one(1);
  const DemConfig c = test::config_from_text(
      "[system]\ndimension = 2\ngeometry = concave\nn_particles = 800\nLx = 40\n"
      "[contact]\nkappa = 1e4\nmu_p = 0.4\n"
      "[load]\nP_wall_over_P0 = 16\nV_wall_over_V0 = 0.2\nG_over_G0 = 15\n"
      "[run]\ndelta_n = 100\nn_out = 150\n");
  Simulation sim(c, 1);
  auto packing = [&]() {
    const SimulationState& s = sim.state();
    const double H = s.top_wall.z + s.top_wall.surface_offset - s.bottom_surface;
    double area = 0;
    for (std::size_t k = 0; k < s.particles.size(); ++k)
      if (s.particles.kind[k] == Free) area += 3.141592653589793 * s.particles.radius[k] * s.particles.radius[k];
    return area / (c.Lx * H);
  };
  run_compaction(sim);
  const double packed = packing();
  EXPECT_GT(packed, 0.7) << "the layer did not pack";
  while (!sim.done()) sim.step();  // 20 t0 of production under the outward force
  EXPECT_GT(packing(), 0.9 * packed) << "the walls gave way";
}

// ---------------------------------------------------------------------------
// Determinism: same case and seed -> bitwise the same state for any number of
// threads (docs/dem-model.md). The runs cross the compaction -> production
// switch, neighbour rebuilds and re-sorts.

std::string run_fingerprint(const DemConfig& c, std::uint64_t seed, int threads, int steps) {
  test::OmpThreads t(threads);
  std::size_t team = 0;
  run_in_team([&](const TeamMember& me) {
    if (me.t == 0) team = me.nt;
  });
  EXPECT_EQ(team, static_cast<std::size_t>(threads));  // the step's regions really run on that many threads
  Simulation sim(c, seed);
  for (int n = 0; n < steps && !sim.done(); ++n) sim.step();
  EXPECT_EQ(sim.state().phase, Phase::Production);  // the run crossed the switch
  EXPECT_GT(sim.state().pairs.builds, 2);           // and rebuilt its list
  return state_fingerprint(sim.state()).hex();
}

TEST(SimulationDeterminism, SameFingerprintForOneAndTwoThreads) {
  // A walled 2D shear (compaction 0.2 t0 = 154 steps, then shearing) and a
  // 3D Lees-Edwards box, grown from packing 0.25 to 0.35 during 0.1 t0 (94
  // steps, half the compaction) then sheared; short skins so that the lists
  // are rebuilt, and re-sorted at every rebuild in the 3D case.
  const DemConfig shear = test::config_from_text(kShear2D, {"prepare.compaction_time=0.2", "run.skin=0.02"});
  const DemConfig le = test::config_from_text(periodic_case(200, "0.35", "1e4", "0.24", "0.4", "0.2"),
                                              {"load.shear_rate=0.5", "run.skin=0.05", "run.sort_every=1"});
  for (const DemConfig* c : {&shear, &le}) {
    const std::string one = run_fingerprint(*c, 5, 1, 250);
    const std::string two = run_fingerprint(*c, 5, 2, 250);
    const std::string again = run_fingerprint(*c, 5, 1, 250);
    EXPECT_EQ(one, two) << to_string(c->geometry);
    EXPECT_EQ(one, again) << to_string(c->geometry);
    // The fingerprint does see the state: another seed gives another one.
    EXPECT_NE(one, run_fingerprint(*c, 6, 1, 250)) << to_string(c->geometry);
  }
}

TEST(SimulationDeterminism, SkewedThreadSharesGiveTheSameFingerprint) {
  // The team's shares follow the threads' clocks (dem/work_split.hpp), which
  // is allowed only because no value depends on which thread computes it:
  // very uneven fixed shares, on two and three threads, reproduce the
  // one-thread run bit for bit (walls, gravity-free shear and a resorting
  // Lees-Edwards box).
  const DemConfig shear = test::config_from_text(kShear2D, {"prepare.compaction_time=0.2", "run.skin=0.02"});
  const DemConfig le = test::config_from_text(periodic_case(200, "0.35", "1e4", "0.24", "0.4", "0.2"),
                                              {"load.shear_rate=0.5", "run.skin=0.05", "run.sort_every=1"});
  auto run = [](const DemConfig& c, int threads, const std::vector<double>& particles,
                const std::vector<double>& pairs) {
    test::OmpThreads t(threads);
    Simulation sim(c, 5);
    if (!particles.empty()) sim.fix_thread_shares(particles, pairs);
    for (int n = 0; n < 250 && !sim.done(); ++n) sim.step();
    return state_fingerprint(sim.state()).hex();
  };
  for (const DemConfig* c : {&shear, &le}) {
    const std::string one = run(*c, 1, {}, {});
    EXPECT_EQ(one, run(*c, 2, {0.9, 0.1}, {0.15, 0.85})) << to_string(c->geometry);
    EXPECT_EQ(one, run(*c, 2, {0.05, 0.95}, {0.97, 0.03})) << to_string(c->geometry);
    EXPECT_EQ(one, run(*c, 3, {0.2, 0.7, 0.1}, {0.6, 0.05, 0.35})) << to_string(c->geometry);
  }
}

TEST(SimulationDeterminism, BothFormsOfTheForcePassesGiveTheSameFingerprint) {
  // Passes 1 and 2 one after the other (the small lists of these cases) or
  // interleaved through the pending contacts (large lists): the same bits
  // on one and two threads, walls, rebuilds and re-sorts included.
  const DemConfig shear = test::config_from_text(kShear2D, {"prepare.compaction_time=0.2", "run.skin=0.02"});
  const DemConfig le = test::config_from_text(periodic_case(200, "0.35", "1e4", "0.24", "0.4", "0.2"),
                                              {"load.shear_rate=0.5", "run.skin=0.05", "run.sort_every=1"});
  // (The small walled shear has no contact in these 250 steps, the
  // Lees-Edwards box from about step 100 on.)
  std::size_t contact_steps = 0;  // so that the passes had contacts to evaluate
  auto run = [&contact_steps](const DemConfig& c, int threads, ForcePasses passes) {
    test::OmpThreads t(threads);
    Simulation sim(c, 5);
    sim.fix_force_passes(passes);
    for (int n = 0; n < 250 && !sim.done(); ++n) {
      sim.step();
      contact_steps += sim.pair_forces().contacts();
    }
    return state_fingerprint(sim.state()).hex();
  };
  for (const DemConfig* c : {&shear, &le}) {
    const std::string in_passes = run(*c, 1, ForcePasses::InPasses);
    EXPECT_EQ(in_passes, run(*c, 1, ForcePasses::Interleaved)) << to_string(c->geometry);
    EXPECT_EQ(in_passes, run(*c, 2, ForcePasses::Interleaved)) << to_string(c->geometry);
    EXPECT_EQ(in_passes, run(*c, 2, ForcePasses::InPasses)) << to_string(c->geometry);
    EXPECT_EQ(in_passes, run(*c, 1, ForcePasses::BySize)) << to_string(c->geometry);
  }
  EXPECT_GT(contact_steps, 1000u);
}

TEST(SimulationRestart, ContinuingFromACopiedStateIsBitwiseIdentical) {
  test::OmpThreads one(1);
  // The state constructor continues exactly as the uninterrupted run (what a
  // checkpoint restart relies on), here across the compaction -> production
  // switch of the 2D shear case.
  const DemConfig c = test::config_from_text(kShear2D, {"prepare.compaction_time=0.2"});
  Simulation a(c, 9);
  for (int n = 0; n < 100; ++n) a.step();
  Simulation b(c, SimulationState(a.state()));
  for (int n = 0; n < 200; ++n) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.state().phase, Phase::Production);
  EXPECT_EQ(state_fingerprint(a.state()).hex(), state_fingerprint(b.state()).hex());
  EXPECT_EQ(a.state().particles.fx, b.state().particles.fx);
  EXPECT_EQ(a.state().pairs.xi_x, b.state().pairs.xi_x);
}

}  // namespace
}  // namespace gr::dem
