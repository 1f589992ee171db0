#pragma once
// The algebraic predictor of planar flows (docs/continuum.md, last paragraph).
// In a steady planar flow (simple shear, shear with gravity, vertical chute,
// concave; fields depend on z only) the stress is statically determined, so
// the coarse-grained P(z), sigma_xz(z) and Theta(z) of a DEM run give, plane
// by plane, without any PDE:
//   theta law   mu Theta^p = f(I)  ->  I(z) = f^-1(mu Theta^p),
//   local law   mu = mu_loc(I)     ->  I(z) = mu_loc^-1(mu), 0 below mu_s,
// then gamma_dot(z) = sign(sigma_xz) I sqrt(P/m_I) with m_I = rho_s d^2 = 1 in
// 3D (I = gamma_dot d / sqrt(P/rho_s)) and the disk mass m_I = pi/4 in 2D
// (I = gamma_dot / sqrt(P/m)), the conventions of coarsegrain/planar_profiles
// and continuum/chute_flow; and v(z) by trapezoidal integration from an
// anchor plane, compared with the DEM's <v_x>(z). Physics only: no I/O.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fit/rheology.hpp"

namespace gr::continuum {

// What the law said at one plane.
enum PlaneStatus : std::uint8_t {
  kPlaneFlowing = 0,     // I found on the law's monotone branch
  kPlaneNoStress = 1,    // P <= 0 or Theta <= 0 (no material): gamma_dot = 0
  kPlaneBelowRange = 2,  // the stress ratio is below what the law can shear at (local:
                         // mu < mu_s; theta: mu Theta^p < f(1e-14)): no flow, gamma_dot = 0
  kPlaneAboveRange = 3,  // above the law's largest value (no steady state at this stress):
                         // no I exists; gamma_dot is set to 0 and the plane is counted
};

struct PlanarInput {
  int dimension = 3;                 // 2 or 3 (sets the inertial-number convention)
  std::vector<double> z;             // plane positions, increasing (d)
  std::vector<double> P;             // pressure -sigma_zz (P0)
  std::vector<double> sigma_xz;      // SIGNED shear stress; its sign is the sign of d<v_x>/dz
  std::vector<double> theta;         // rho_s T_xx / P
  std::vector<double> v_dem;         // DEM <v_x>(z), for the anchor and the error
  std::vector<std::uint8_t> cut;     // coarsegrain CutFlag bits; 0 = trusted plane
};

struct PlanarOptions {
  // Index of the plane at which v_pred = v_dem (the integration constant).
  // Default: the lowest uncut plane.
  std::optional<std::size_t> anchor;
};

struct LawPrediction {
  bool available = false;
  std::string unavailable_reason;      // set when !available (e.g. no mu_loc in the rheology)
  std::vector<double> I;               // >= 0; 0 where the plane does not flow or has no I
  std::vector<double> gamma_dot;       // signed like sigma_xz
  std::vector<double> v;               // integrated, v[anchor] = v_dem[anchor]
  std::vector<std::uint8_t> status;    // PlaneStatus
  std::size_t below_range = 0, above_range = 0;  // over all planes
  std::size_t above_range_uncut = 0;             // of which uncut: the prediction there is not the law's
  double relative_l2_error = 0;  // sqrt(sum (v - v_dem)^2 / sum v_dem^2) over the uncut planes
};

struct PlanarPrediction {
  std::size_t anchor = 0;  // plane index of the integration constant
  std::size_t uncut = 0;   // number of planes the errors are taken over
  LawPrediction theta;     // mu Theta^p = f(I)
  LawPrediction local;     // mu = mu_loc(I); unavailable when the rheology has none
};

// Inverse of the local law on its increasing branch: the I in [1e-14, I_peak]
// with mu_loc(I) = mu, I_peak the first maximum of mu_loc (on a 0.01-decade
// scan of [1e-14, 1e3]). status kPlaneBelowRange (I = 0) when mu <= mu_loc(1e-14)
// (in particular mu < mu_s), kPlaneAboveRange when mu > mu_loc(I_peak).
class LocalInverse {
 public:
  explicit LocalInverse(const fit::LocalRheology& law);
  PlaneStatus solve(double mu, double* I) const;
  double peak_inertial_number() const { return I_peak_; }
  double peak_friction() const { return mu_peak_; }

 private:
  fit::LocalRheology law_;
  double I_peak_ = 0, mu_peak_ = 0;
};

// Inverse of the theta law, f(I) = mu Theta^p, through fit::Rheology::inertial_number,
// with the two sides of f's range told apart.
PlaneStatus theta_inverse(const fit::Rheology& rheology, double mu, double theta, double* I);

// gamma_dot = I sqrt(P) (3D) or I sqrt(P / (pi/4)) (2D); P > 0.
double shear_rate_from_inertial(double I, double P, int dimension);

// Trapezoidal integral of gamma_dot over z with v[anchor] = v_anchor.
std::vector<double> integrate_velocity(const std::vector<double>& z, const std::vector<double>& gamma_dot,
                                       std::size_t anchor, double v_anchor);

// The prediction of both laws. Throws std::invalid_argument on inconsistent
// lengths, z not increasing, a dimension other than 2 or 3, or no uncut plane
// (with no anchor given).
PlanarPrediction predict_planar(const PlanarInput& input, const fit::Rheology& rheology,
                                const PlanarOptions& options = {});

}  // namespace gr::continuum
