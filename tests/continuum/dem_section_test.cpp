// The DEM inclined-chute fields on the continuum section: the four images of
// the half-width section (two flowing +x, two -x) agree for a field with the
// DEM's symmetry, interpolation is exact for a bilinear field, and cells above
// the DEM surface borrow the nearest usable Theta in their column.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "continuum/dem_section.hpp"
#include "continuum/relative_l2.hpp"
#include "common/errors.hpp"

namespace {

using namespace gr::continuum;

// A DEM cell Ly = 40 with lines every 0.8 d in y and 0.5 d in z from floor 1:
// v = sin(2 pi (y - Ly/4) / Ly) (z - floor): zero on y = Ly/4, 3 Ly/4, +x in
// the middle half, -x outside; Theta = 0.01 (1 + z).
DemLineFields synthetic() {
  DemLineFields d;
  d.path = "synthetic";
  d.ny = 50;
  d.nz = 40;
  d.Ly = 40;
  d.floor = 1;
  for (std::size_t j = 0; j < d.ny; ++j) d.y.push_back((j + 0.5) * d.Ly / d.ny);
  for (std::size_t k = 0; k < d.nz; ++k) d.z.push_back(d.floor + (k + 0.5) * 0.5);
  for (std::size_t j = 0; j < d.ny; ++j) {
    for (std::size_t k = 0; k < d.nz; ++k) {
      d.vx.push_back(std::sin(2 * std::numbers::pi * (d.y[j] - d.Ly / 4) / d.Ly) * (d.z[k] - d.floor));
      d.vx_error.push_back(0.01);
      d.theta.push_back(0.01 * (1 + d.z[k]));
      d.usable.push_back(k < 30);  // the surface at 15 d above the floor
    }
  }
  return d;
}

TEST(DemSection, ImagesAgreeForAFieldWithTheDemSymmetry) {
  const DemLineFields d = synthetic();
  for (double y_c : {2.0, 5.3, 10.0, 17.1}) {
    const double z_c = 6.1;
    const double exact = std::sin(std::numbers::pi * y_c / 20.0) * z_c;
    const auto v = section_value(d, d.vx, y_c, z_c, true);
    ASSERT_TRUE(v.has_value());
    // Bilinear interpolation of a sine sampled every 0.8 d: (0.8 pi / 20)^2 / 8 = 0.2%.
    EXPECT_NEAR(*v, exact, 2.5e-3 * std::fabs(exact) + 1e-12) << "y_c = " << y_c;
  }
  // Without the sign flip the +x and -x images cancel.
  EXPECT_NEAR(*section_value(d, d.vx, 5.0, 6.0, false), 0.0, 1e-12);
}

TEST(DemSection, ThetaAboveTheSurfaceTakesTheNearestUsableValue) {
  const DemLineFields d = synthetic();
  const ChuteGrid g(11, 21, 20.0, 20.0);
  const std::vector<double> theta = theta_at_cells(d, g);
  const double top_usable = 0.01 * (1 + d.z[29]);
  for (std::size_t k = 0; k < g.cells_z(); ++k) {
    const double zc = g.z(k) + 0.5 * g.hz();
    const double t = theta[g.cell(3, k)];
    if (zc < 14.0) {
      EXPECT_NEAR(t, 0.01 * (1 + zc + d.floor), 1e-12) << zc;  // linear in z: exact
    }
    if (zc > 15.5) {
      EXPECT_NEAR(t, top_usable, 0.03 * top_usable) << zc;
    }
  }
}

TEST(DemSection, RelativeErrorSkipsNodesWithoutData) {
  const double nan = std::nan("");
  EXPECT_NEAR(relative_l2_error({1.1, 2.0, 5.0}, {1.0, 2.0, nan}), 0.1 / std::sqrt(5.0), 1e-12);
}

}  // namespace

namespace {

// The mass-equivalent depth of a layer of phi = 0.6 up to 15 d above the
// floor (lines every 0.5 d) and empty above: 15 d at the continuum's 0.6,
// 18 d at 0.5; a line grid that ends inside the layer is refused.
TEST(DemSection, MassEquivalentDepthOfAUniformLayer) {
  DemLineFields d = synthetic();
  for (std::size_t j = 0; j < d.ny; ++j)
    for (std::size_t k = 0; k < d.nz; ++k) d.phi.push_back(k < 30 ? 0.6 : 0.0);
  EXPECT_NEAR(mass_equivalent_depth(d, 0.6, "--compare"), 15.0, 1e-12);
  EXPECT_NEAR(mass_equivalent_depth(d, 0.5, "--compare"), 18.0, 1e-12);
  for (std::size_t j = 0; j < d.ny; ++j) d.phi[j * d.nz + d.nz - 1] = 0.55;
  try {
    mass_equivalent_depth(d, 0.6, "--compare");
    ADD_FAILURE() << "a layer reaching the top line row was accepted";
  } catch (const gr::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--H"), std::string::npos) << e.what();
  }
}

}  // namespace
