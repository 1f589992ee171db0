// The pure contact-law functions (dem/contact_law.hpp): damping conventions,
// the Hooke normal force, and the tangential history (rotation into the
// tangent plane, accumulation, Coulomb truncation).
#include "dem/contact_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "common/rng.hpp"

namespace gr::dem {
namespace {

double norm(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

TEST(PairDamping, CharacteristicIgnoresMasses) {
  const ContactParams p{1e4, 2e4 / 7, 0.4, 12.5, DampingModel::Characteristic, 0.5};
  EXPECT_EQ(pair_damping(p, 1.0, 1.0), 12.5);
  EXPECT_EQ(pair_damping(p, 3.0, 0.0), 12.5);
}

TEST(PairDamping, ConstantRestitutionScalesWithSqrtOfEffectiveMass) {
  const double m_char = 0.5;
  const ContactParams p{1e4, 2e4 / 7, 0.4, 12.5, DampingModel::ConstantRestitution, m_char};
  // Two characteristic masses: m_eff = m_char / 2, so gamma = gamma_char
  // (1e-15: one sqrt of a value that rounds to 1).
  EXPECT_NEAR(pair_damping(p, 1 / m_char, 1 / m_char), 12.5, 1e-13);
  // A free particle of mass m on a frozen one (inverse mass 0): m_eff = m.
  const double m = 0.3;
  EXPECT_NEAR(pair_damping(p, 1 / m, 0.0), 12.5 * std::sqrt(2 * m / m_char), 1e-13);
  // Unequal pair.
  const double m1 = 0.2, m2 = 0.9, me = m1 * m2 / (m1 + m2);
  EXPECT_NEAR(pair_damping(p, 1 / m1, 1 / m2), 12.5 * std::sqrt(2 * me / m_char), 1e-13);
}

TEST(PairDamping, LammpsIsEffectiveMassTimesOneRate) {
  const double m_char = 0.5;
  const ContactParams p{1e4, 2e4 / 7, 0.4, 12.5, DampingModel::Lammps, m_char};
  // One rate gamma_n = 2 * 12.5 / m_char = 50 for every pair, times m_eff.
  EXPECT_NEAR(pair_damping(p, 1 / m_char, 1 / m_char), 12.5, 1e-13);  // m_eff = m_char / 2
  const double m1 = 0.2, m2 = 0.9, me = m1 * m2 / (m1 + m2);
  EXPECT_NEAR(pair_damping(p, 1 / m1, 1 / m2), 50.0 * me, 1e-13);
  EXPECT_NEAR(pair_damping(p, 1 / m1, 0.0), 50.0 * m1, 1e-13);  // on a frozen (wall) particle
}

TEST(FloorPlate, PushesOnlyParticlesThatReachTheFloorLevel) {
  const ContactParams p{1e4, 2e4 / 7, 0.4, 12.5, DampingModel::Characteristic, 0.5};
  EXPECT_EQ(floor_plate_force(p, 0.5, 0.5, -3.0, 2.0), 0.0);   // touching: no overlap yet
  EXPECT_EQ(floor_plate_force(p, 0.5, 10.0, -3.0, 2.0), 0.0);  // far above
  // Overlap 0.01 falling at 1: spring 100 plus dashpot 12.5.
  EXPECT_NEAR(floor_plate_force(p, 0.5, 0.49, -1.0, 2.0), 100.0 + 12.5, 1e-9);
  // At rest, the overlap that carries a weight W is W / k_n.
  const double W = 0.5 * 1.28;
  EXPECT_NEAR(floor_plate_force(p, 0.5, 0.5 - W / 1e4, 0.0, 2.0), W, 1e-12);
}

TEST(CeilingPlate, PushesDownOnlyParticlesThatReachThePlateRelativeToItsMotion) {
  const ContactParams p{1e4, 2e4 / 7, 0.4, 12.5, DampingModel::Characteristic, 0.5};
  // Plate at z = 40 moving up at 0.2.
  EXPECT_EQ(ceiling_plate_force(p, 0.5, 39.5, 3.0, 40.0, 0.2, 2.0), 0.0);  // touching: no overlap yet
  EXPECT_EQ(ceiling_plate_force(p, 0.5, 30.0, 3.0, 40.0, 0.2, 2.0), 0.0);  // far below
  // Overlap 0.01, rising at 1.2 against a plate rising at 0.2: spring 100 plus dashpot 12.5.
  EXPECT_NEAR(ceiling_plate_force(p, 0.5, 39.51, 1.2, 40.0, 0.2, 2.0), 100.0 + 12.5, 1e-9);
  // Moving with the plate: the spring only.
  EXPECT_NEAR(ceiling_plate_force(p, 0.5, 39.51, 0.2, 40.0, 0.2, 2.0), 100.0, 1e-9);
  // The floor plate's law mirrored: the same force for the same overlap and
  // approach (here both exact in binary: overlap 1/4, approach 1/2).
  EXPECT_EQ(ceiling_plate_force(p, 0.5, 39.75, 0.7, 40.0, 0.2, 2.0), floor_plate_force(p, 0.5, 0.25, -0.5, 2.0));
}

TEST(HookeNormal, SpringPlusDashpot) {
  EXPECT_EQ(hooke_normal(100.0, 2.0, 0.01, 0.0), 1.0);
  EXPECT_EQ(hooke_normal(100.0, 2.0, 0.01, 0.5), 2.0);    // approaching: more repulsion
  EXPECT_EQ(hooke_normal(100.0, 2.0, 0.01, -1.0), -1.0);  // separating fast: attractive, as LAMMPS
}

const Vec3 kZ{0, 0, 1};

TEST(TangentialHistory, AccumulatesSlipBelowTheCone) {
  Vec3 xi{0, 0, 0};
  const double kt = 10, mu = 0.5, fn = 4, dt = 0.01;
  const Vec3 vt{1.0, -2.0, 0.0};
  Vec3 ft{};
  for (int n = 1; n <= 5; ++n) ft = tangential_history_force(kt, mu, fn, kZ, vt, dt, xi);
  // xi = 5 vt dt; F = -kt xi; |F| = 10 * 0.05 * sqrt(5) = 1.118 < mu fn = 2.
  EXPECT_NEAR(xi.x, 0.05, 1e-15);
  EXPECT_NEAR(xi.y, -0.10, 1e-15);
  EXPECT_NEAR(ft.x, -0.5, 1e-14);
  EXPECT_NEAR(ft.y, 1.0, 1e-14);
  EXPECT_EQ(ft.z, 0.0);
  EXPECT_LT(norm(ft), mu * fn);
}

TEST(TangentialHistory, CapsAtTheConeAndTruncatesTheSpring) {
  Vec3 xi{0, 0, 0};
  const double kt = 10, mu = 0.5, dt = 0.01;
  const Vec3 vt{30.0, 40.0, 0.0};  // |vt| dt kt = 5 > mu |fn|
  for (double fn : {4.0, -4.0}) {   // the cap uses |F_n| (attractive end of a contact too)
    xi = Vec3{0, 0, 0};
    const Vec3 ft = tangential_history_force(kt, mu, fn, kZ, vt, dt, xi);
    EXPECT_NEAR(norm(ft), mu * std::fabs(fn), 1e-15);
    // Antiparallel to the slip.
    EXPECT_NEAR(dot(ft, vt) / (norm(ft) * norm(vt)), -1.0, 1e-15);
    // The history holds exactly the stretch of the capped force.
    EXPECT_NEAR(xi.x, -ft.x / kt, 1e-16);
    EXPECT_NEAR(xi.y, -ft.y / kt, 1e-16);
  }
}

TEST(TangentialHistory, ZeroFrictionGivesNoForceAndNoHistory) {
  Vec3 xi{0.1, 0.2, 0.0};
  const Vec3 ft = tangential_history_force(10, 0.0, 4.0, kZ, Vec3{1, 1, 0}, 0.01, xi);
  EXPECT_EQ(norm(ft), 0.0);
  EXPECT_EQ(norm(xi), 0.0);
}

TEST(TangentialHistory, RotatesIntoTheNewTangentPlaneKeepingItsLength) {
  // The contact normal turned: the old stretch has a component along the new
  // normal, which is removed and the length restored (rotation, not projection).
  Vec3 xi{0.03, 0.0, 0.04};  // length 0.05
  const Vec3 ft = tangential_history_force(10, 10.0, 4.0, kZ, Vec3{0, 0, 0}, 0.01, xi);
  EXPECT_NEAR(norm(xi), 0.05, 1e-16);
  EXPECT_EQ(xi.z, 0.0);
  EXPECT_NEAR(xi.x, 0.05, 1e-16);
  EXPECT_NEAR(ft.x, -0.5, 1e-15);
  // An oblique normal: result orthogonal to n to round-off.
  const double s = 1 / std::sqrt(3.0);
  const Vec3 n{s, s, s};
  Vec3 h{0.1, -0.02, 0.03};
  const double len = norm(h);
  tangential_history_force(10, 10.0, 4.0, n, Vec3{0, 0, 0}, 0.01, h);
  EXPECT_NEAR(dot(h, n), 0.0, 1e-16);
  EXPECT_NEAR(norm(h), len, 1e-16);
}

TEST(TangentialHistory, HistoryAlongTheNormalIsDropped) {
  Vec3 xi{0.0, 0.0, 0.05};
  tangential_history_force(10, 0.5, 4.0, kZ, Vec3{0, 0, 0}, 0.01, xi);
  EXPECT_EQ(norm(xi), 0.0);
}

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The planar law is the 3D law with every y component at +0, bit for bit
// (the 2D force loop relies on it), and with xi_y = -0 value for value:
// random contacts in the x-z plane that
// stick and slide, with and without history, slip or friction, and with
// exact zeros where signed zeros could differ.
TEST(TangentialHistoryPlanar, EqualsThe3DLawWithYAtPlusZeroBitForBit) {
  Rng rng(7, RngStream::TestData);
  int sliding = 0, sticking = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double angle = 2 * 3.141592653589793 * rng.uniform();
    double nx = std::cos(angle), nz = std::sin(angle);
    if (trial % 7 == 0) nx = 0.0, nz = trial % 2 ? 1.0 : -1.0;   // axis-aligned normal: exact zeros
    auto maybe_zero = [&](double v, int every) { return trial % every == 0 ? 0.0 : v; };
    double xix = maybe_zero(rng.uniform(-0.02, 0.02), 5), xiz = maybe_zero(rng.uniform(-0.02, 0.02), 5);
    if (trial % 11 == 0) xix = nx * 0.01, xiz = nz * 0.01;            // history along the normal: dropped
    const double vtx = maybe_zero(rng.uniform(-1, 1), 3), vtz = maybe_zero(rng.uniform(-1, 1), 3);
    const double fn = maybe_zero(rng.uniform(-5, 50), 13), mu_p = maybe_zero(0.4, 17);
    const double k_t = 2857.0, dt = 1e-3;

    Vec3 xi3{xix, 0.0, xiz};
    const Vec3 ft3 = tangential_history_force(k_t, mu_p, fn, Vec3{nx, 0.0, nz}, Vec3{vtx, 0.0, vtz}, dt, xi3);
    double px = xix, pz = xiz, ftx, ftz;
    tangential_history_force_planar(k_t, mu_p, fn, nx, nz, vtx, vtz, dt, px, pz, ftx, ftz);
    ASSERT_EQ(bits(px), bits(xi3.x)) << "trial " << trial;
    ASSERT_EQ(bits(pz), bits(xi3.z)) << "trial " << trial;
    ASSERT_EQ(bits(ftx), bits(ft3.x)) << "trial " << trial;
    ASSERT_EQ(bits(ftz), bits(ft3.z)) << "trial " << trial;
    ASSERT_EQ(bits(xi3.y), 0u) << "trial " << trial << ": the 3D history left the plane";
    // A history reversed with its pair carries xi_y = -0: the same values
    // (a zero result may come out with the other sign).
    Vec3 xm{xix, -0.0, xiz};
    const Vec3 fm = tangential_history_force(k_t, mu_p, fn, Vec3{nx, 0.0, nz}, Vec3{vtx, 0.0, vtz}, dt, xm);
    ASSERT_TRUE(xm.x == px && xm.z == pz && fm.x == ftx && fm.z == ftz) << "trial " << trial;
    ASSERT_EQ(xm.y, 0.0) << "trial " << trial;
    const double f2 = ftx * ftx + ftz * ftz, cap = mu_p * std::fabs(fn);
    (f2 > 0 && std::fabs(std::sqrt(f2) - cap) < 1e-12 * (1 + cap) ? sliding : sticking)++;
  }
  EXPECT_GT(sliding, 1000);   // both branches of the cone were exercised
  EXPECT_GT(sticking, 1000);
}

}  // namespace
}  // namespace gr::dem
