#include "continuum/planar_predictor.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gr::continuum {
namespace {

constexpr double kLogIMin = -14.0 * std::numbers::ln10;  // I = 1e-14, as fit::Rheology::inertial_number
constexpr double kLogIMax = 3.0 * std::numbers::ln10;    // I = 1e3

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("planar predictor: " + what);
}

// sqrt(sum over uncut planes of (v - v_dem)^2 / sum of v_dem^2). When the DEM
// velocity vanishes on every uncut plane the relative norm is undefined and
// the absolute RMS difference is returned instead (never NaN).
double relative_l2(const std::vector<double>& v, const PlanarInput& in) {
  double num = 0, den = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (in.cut[k] != 0) continue;
    const double e = v[k] - in.v_dem[k];
    num += e * e;
    den += in.v_dem[k] * in.v_dem[k];
    ++n;
  }
  if (n == 0) return 0;
  return den > 0 ? std::sqrt(num / den) : std::sqrt(num / static_cast<double>(n));
}

double sign_of(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

// One law, plane by plane: `inverse(k, mu, &I)` gives the plane's status.
template <class Inverse>
LawPrediction predict_law(const PlanarInput& in, std::size_t anchor, Inverse&& inverse) {
  const std::size_t n = in.z.size();
  LawPrediction out;
  out.available = true;
  out.I.assign(n, 0.0);
  out.gamma_dot.assign(n, 0.0);
  out.status.assign(n, kPlaneNoStress);
  for (std::size_t k = 0; k < n; ++k) {
    const double P = in.P[k], th = in.theta[k];
    if (!(P > 0) || !(th > 0) || !std::isfinite(in.sigma_xz[k])) {
      out.status[k] = kPlaneNoStress;
      continue;
    }
    const double mu = std::fabs(in.sigma_xz[k]) / P;
    double I = 0;
    const PlaneStatus s = inverse(k, mu, &I);
    out.status[k] = s;
    if (s == kPlaneFlowing) {
      out.I[k] = I;
      out.gamma_dot[k] = sign_of(in.sigma_xz[k]) * shear_rate_from_inertial(I, P, in.dimension);
    } else if (s == kPlaneBelowRange) {
      ++out.below_range;
    } else if (s == kPlaneAboveRange) {
      ++out.above_range;
      if (in.cut[k] == 0) ++out.above_range_uncut;
    }
  }
  out.v = integrate_velocity(in.z, out.gamma_dot, anchor, in.v_dem[anchor]);
  out.relative_l2_error = relative_l2(out.v, in);
  return out;
}

}  // namespace

LocalInverse::LocalInverse(const fit::LocalRheology& law) : law_(law) {
  // The first maximum of mu_loc on a fine log scan: mu_loc(I) = mu_s + c
  // I^(beta - gamma I^delta) rises from mu_s and, for gamma > 0, turns over at
  // large I; only the rising branch is a law (bisection needs monotonicity).
  const int steps = 1700;  // 0.01 decade
  double best_lg = kLogIMin, best = law_(std::exp(kLogIMin));
  for (int i = 1; i <= steps; ++i) {
    const double lg = kLogIMin + (kLogIMax - kLogIMin) * i / steps;
    const double m = law_(std::exp(lg));
    if (!(m >= best)) break;  // also stops at a NaN
    best = m;
    best_lg = lg;
  }
  I_peak_ = std::exp(best_lg);
  mu_peak_ = best;
}

PlaneStatus LocalInverse::solve(double mu, double* I) const {
  *I = 0;
  if (!std::isfinite(mu)) return kPlaneNoStress;
  if (mu <= law_(std::exp(kLogIMin))) return kPlaneBelowRange;  // includes mu < mu_s: no flow
  if (mu > mu_peak_) return kPlaneAboveRange;
  double lo = kLogIMin, hi = std::log(I_peak_);
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (law_(std::exp(mid)) < mu ? lo : hi) = mid;
  }
  *I = std::exp(0.5 * (lo + hi));
  return kPlaneFlowing;
}

PlaneStatus theta_inverse(const fit::Rheology& r, double mu, double theta, double* I) {
  *I = 0;
  if (!(theta > 0) || !std::isfinite(mu)) return kPlaneNoStress;
  if (const auto root = r.inertial_number(mu, theta)) {
    *I = *root;
    return kPlaneFlowing;
  }
  // inertial_number brackets I in [1e-14, 1e3]: tell the two sides apart.
  return mu * std::pow(theta, r.p) < r.f(std::exp(kLogIMin)) ? kPlaneBelowRange : kPlaneAboveRange;
}

double shear_rate_from_inertial(double I, double P, int dimension) {
  // 3D: I = gamma_dot d / sqrt(P / rho_s); 2D: I = gamma_dot / sqrt(P / m), m = rho_s pi d^2 / 4.
  return dimension == 3 ? I * std::sqrt(P) : I * std::sqrt(P / (std::numbers::pi / 4.0));
}

std::vector<double> integrate_velocity(const std::vector<double>& z, const std::vector<double>& gd, std::size_t anchor,
                                       double v_anchor) {
  require(z.size() == gd.size() && anchor < z.size(), "integrate_velocity: bad sizes or anchor");
  std::vector<double> v(z.size(), 0.0);
  v[anchor] = v_anchor;
  for (std::size_t k = anchor + 1; k < z.size(); ++k) v[k] = v[k - 1] + 0.5 * (gd[k] + gd[k - 1]) * (z[k] - z[k - 1]);
  for (std::size_t k = anchor; k-- > 0;) v[k] = v[k + 1] - 0.5 * (gd[k] + gd[k + 1]) * (z[k + 1] - z[k]);
  return v;
}

PlanarPrediction predict_planar(const PlanarInput& in, const fit::Rheology& r, const PlanarOptions& o) {
  const std::size_t n = in.z.size();
  require(in.dimension == 2 || in.dimension == 3, "dimension must be 2 or 3");
  require(n >= 2, "needs at least two planes");
  require(in.P.size() == n && in.sigma_xz.size() == n && in.theta.size() == n && in.v_dem.size() == n &&
              in.cut.size() == n,
          "profiles of different lengths");
  for (std::size_t k = 1; k < n; ++k) require(in.z[k] > in.z[k - 1], "z must increase");

  PlanarPrediction out;
  for (std::size_t k = 0; k < n; ++k) out.uncut += in.cut[k] == 0 ? 1 : 0;
  if (o.anchor) {
    require(*o.anchor < n, "anchor plane out of range");
    out.anchor = *o.anchor;
  } else {
    // The integration constant: v_pred = v_dem at the lowest uncut plane. The
    // planes below it (within 3 d of the wall, or not sheared) are where the
    // coarse-grained stress and Theta are not trusted, so integrating up from
    // the wall's velocity would fold any wall slip and near-wall error into
    // every plane above; anchored at the first trusted plane, the comparison
    // tests only the shape the law predicts across the trusted region (and,
    // in a vertical chute, the jump across the plug between its two kept
    // bands).
    require(out.uncut > 0, "every plane is cut: no anchor and nothing to compare with");
    for (std::size_t k = 0; k < n; ++k)
      if (in.cut[k] == 0) {
        out.anchor = k;
        break;
      }
  }

  out.theta = predict_law(in, out.anchor, [&](std::size_t k, double mu, double* I) {
    return theta_inverse(r, mu, in.theta[k], I);
  });
  if (r.mu_loc) {
    const LocalInverse inv(*r.mu_loc);
    out.local = predict_law(in, out.anchor, [&](std::size_t, double mu, double* I) { return inv.solve(mu, I); });
  } else {
    out.local.available = false;
    out.local.unavailable_reason = r.name + " has no local law mu_loc(I)";
  }
  return out;
}

}  // namespace gr::continuum
