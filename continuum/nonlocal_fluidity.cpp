#include "continuum/nonlocal_fluidity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "continuum/chute_energy.hpp"
#include "continuum/cross_section_operator.hpp"
#include "continuum/fluidity_operator.hpp"
#include "continuum/solve_clock.hpp"
#include "continuum/spd_solver.hpp"
#include "continuum/vector_norms.hpp"

namespace gr::continuum {

void check_parameters(const NonlocalParameters& p) {
  if (!(p.A >= 0) || !std::isfinite(p.A)) throw std::invalid_argument("nonlocal amplitude A must be >= 0");
  if (!(p.mu_s > 0) || !std::isfinite(p.mu_s)) throw std::invalid_argument("mu_s must be > 0");
  if (!(p.b > 0) || !std::isfinite(p.b)) throw std::invalid_argument("b must be > 0");
  if (!(p.delta_mu > 0) || !std::isfinite(p.delta_mu)) throw std::invalid_argument("delta_mu must be > 0");
}

double local_fluidity(double mu, double P, const NonlocalParameters& p) {
  if (!(mu > p.mu_s) || !(P > 0)) return 0.0;
  return std::sqrt(P) * (mu - p.mu_s) / (p.b * mu);
}

double inverse_xi_squared(double mu, const NonlocalParameters& p) {
  return std::max(std::fabs(mu - p.mu_s), p.delta_mu) / (p.A * p.A);
}

double cooperativity_length(double mu, const NonlocalParameters& p) {
  return p.A / std::sqrt(std::max(std::fabs(mu - p.mu_s), p.delta_mu));
}

namespace {

// The largest entry, or 0 when none is above 0.
double max_or_zero(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, x);
  return m;
}

// The fluidity the momentum balance sees: g, floored at floor max(g) so that
// eta = P / g stays finite where g has decayed (far below mu_s).
std::vector<double> floored(const std::vector<double>& g, double floor) {
  const double lo = std::max(floor * max_or_zero(g), std::numeric_limits<double>::min());
  std::vector<double> out(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) out[i] = std::max(g[i], lo);
  return out;
}

// Anderson acceleration (type II, "Anderson mixing") of the fixed point g =
// G(g): from the last m residuals f = G(g) - g and iterates, the combination
// whose residual is least in the 2-norm, then a relaxed step from it. The
// small least-squares problem is solved through its normal equations with a
// relative Tikhonov term (m <= 10, the columns nearly dependent near the
// solution); g is kept >= 0 (the fluidity equation's solution is, for
// g_loc >= 0: its matrix is an M-matrix).
class AndersonMixer {
 public:
  AndersonMixer(std::size_t depth, double beta) : m_(depth), beta_(beta) {}
  std::vector<double> next(const std::vector<double>& g, const std::vector<double>& G) {
    const std::size_t n = g.size();
    std::vector<double> f(n);
    for (std::size_t i = 0; i < n; ++i) f[i] = G[i] - g[i];
    if (!g_prev_.empty() && m_ > 0) {
      std::vector<double> dg(n), df(n);
      for (std::size_t i = 0; i < n; ++i) {
        dg[i] = g[i] - g_prev_[i];
        df[i] = f[i] - f_prev_[i];
      }
      dG_.push_back(std::move(dg));
      dF_.push_back(std::move(df));
      if (dF_.size() > m_) {
        dG_.erase(dG_.begin());
        dF_.erase(dF_.begin());
      }
    }
    g_prev_ = g;
    f_prev_ = f;
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = g[i] + beta_ * f[i];
    const std::size_t k = dF_.size();
    if (k > 0) {
      // Normal equations (dF^T dF + lambda I) gamma = dF^T f.
      std::vector<double> M(k * k), r(k), gamma(k);
      double trace = 0;
      for (std::size_t a = 0; a < k; ++a) {
        for (std::size_t c = 0; c < k; ++c) M[a * k + c] = dot(dF_[a], dF_[c]);
        r[a] = dot(dF_[a], f);
        trace += M[a * k + a];
      }
      for (std::size_t a = 0; a < k; ++a) M[a * k + a] += 1e-12 * trace / static_cast<double>(k);
      if (solve_small(M, r, k, gamma))
        for (std::size_t a = 0; a < k; ++a)
          for (std::size_t i = 0; i < n; ++i) out[i] -= gamma[a] * (dG_[a][i] + beta_ * dF_[a][i]);
    }
    for (double& x : out) x = std::max(x, 0.0);
    return out;
  }

 private:
  // Gaussian elimination with partial pivoting; false when singular.
  static bool solve_small(std::vector<double> M, std::vector<double> r, std::size_t k, std::vector<double>& x) {
    for (std::size_t c = 0; c < k; ++c) {
      std::size_t p = c;
      for (std::size_t a = c + 1; a < k; ++a)
        if (std::fabs(M[a * k + c]) > std::fabs(M[p * k + c])) p = a;
      if (!(std::fabs(M[p * k + c]) > 0)) return false;
      for (std::size_t e = 0; e < k; ++e) std::swap(M[c * k + e], M[p * k + e]);
      std::swap(r[c], r[p]);
      for (std::size_t a = c + 1; a < k; ++a) {
        const double l = M[a * k + c] / M[c * k + c];
        for (std::size_t e = c; e < k; ++e) M[a * k + e] -= l * M[c * k + e];
        r[a] -= l * r[c];
      }
    }
    x.assign(k, 0.0);
    for (std::size_t c = k; c-- > 0;) {
      double s = r[c];
      for (std::size_t e = c + 1; e < k; ++e) s -= M[c * k + e] * x[e];
      x[c] = s / M[c * k + c];
    }
    for (double v : x)
      if (!std::isfinite(v)) return false;
    return true;
  }
  std::size_t m_;
  double beta_;
  std::vector<double> g_prev_, f_prev_;
  std::vector<std::vector<double>> dG_, dF_;
};

// A u for a symmetric A stored as its lower triangle.
std::vector<double> symmetric_product(const SpdMatrix& A, const std::vector<double>& u) {
  std::vector<double> r(u.size());
  const auto n = static_cast<Eigen::Index>(u.size());
  Eigen::Map<Eigen::VectorXd>(r.data(), n) =
      A.selfadjointView<Eigen::Lower>() * Eigen::Map<const Eigen::VectorXd>(u.data(), n);
  return r;
}

// The splitting's two linear problems on one grid (v at fixed g, g at fixed
// v, each on its own analysed CHOLMOD pattern) and the residuals of the
// coupled pair.
class NonlocalSplitting {
 public:
  NonlocalSplitting(const ChuteProblem& pr, const std::vector<double>& P, const NonlocalParameters& np,
                    double fluidity_floor)
      : grid_(pr.grid),
        P_(P),
        np_(np),
        floor_(fluidity_floor),
        local_limit_(np.A == 0),
        vop_(grid_),
        gop_(grid_),
        b_(vop_.rhs(body_force(pr))),
        b_norm_(norm(b_)),
        shear_(grid_, newtonian_law(1.0), P, body_force(pr), 1e-10),
        vsolver_(vop_.pattern()),
        gsolver_(gop_.pattern()) {}

  // The velocity unknowns of the momentum balance with eta = P / g.
  std::vector<double> solve_velocity(const std::vector<double>& gv) {
    vsolver_.factorize(vop_.matrix(viscosities(gv)));
    return vsolver_.solve(b_);
  }
  // The fluidity equation's solution for the friction of (u, g).
  std::vector<double> solve_fluidity(const std::vector<double>& u, const std::vector<double>& gv) {
    const FluiditySystem fs = fluidity_system(friction(u, gv));
    if (local_limit_) return fs.g_loc;
    gsolver_.factorize(gop_.matrix(fs.c));
    return gsolver_.solve(fs.rhs);
  }
  // mu = gamma_dot / g per cell.
  std::vector<double> friction(const std::vector<double>& u, const std::vector<double>& gv) const {
    const std::vector<double> ge = floored(gv, floor_);
    const std::vector<double> gamma = shear_.shear_rates(u);
    std::vector<double> mu(grid_.cells());
    for (std::size_t i = 0; i < grid_.cells(); ++i) mu[i] = gamma[i] / ge[i];
    return mu;
  }
  // Relative residuals of both equations at (u, g).
  double momentum_residual(const std::vector<double>& u, const std::vector<double>& gv) const {
    std::vector<double> r = symmetric_product(vop_.matrix(viscosities(gv)), u);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] -= b_[i];
    return norm(r) / b_norm_;
  }
  double fluidity_residual(const std::vector<double>& u, const std::vector<double>& gv) const {
    const std::size_t nc = grid_.cells();
    const FluiditySystem fs = fluidity_system(friction(u, gv));
    // The local limit's equation is g = g_loc, integrated over the cells as
    // the load is (load(g) - load(g_loc)); subtracting g_loc here as well
    // counted it twice and left a residual near 1 however g settled.
    std::vector<double> r = local_limit_ ? gop_.load(gv) : gop_.apply(fs.c, gv);
    const double scale = std::max(norm(fs.rhs), norm(gop_.load(gv)) * (local_limit_ ? 1.0 : 0.0));
    for (std::size_t i = 0; i < nc; ++i) r[i] -= fs.rhs[i];
    return scale > 0 ? norm(r) / scale : norm(r);
  }

  // The cell shear rates and node velocities of the unknowns u.
  std::vector<double> shear_rates(const std::vector<double>& u) const { return shear_.shear_rates(u); }
  std::vector<double> to_nodes(const std::vector<double>& u) const { return vop_.to_nodes(u); }
  std::size_t factorizations() const { return vsolver_.numeric_factorizations() + gsolver_.numeric_factorizations(); }

 private:
  // The fluidity equation c (g - g_loc) = div grad g for the friction mu, its
  // load integrated over the cells; with xi -> 0 (A = 0) the fluidity is
  // g_loc itself and c = 1.
  struct FluiditySystem {
    std::vector<double> c, rhs, g_loc;
  };
  FluiditySystem fluidity_system(const std::vector<double>& mu) const {
    const std::size_t nc = grid_.cells();
    FluiditySystem fs;
    fs.c.resize(nc);
    fs.g_loc.resize(nc);
    std::vector<double> source(nc);
    for (std::size_t i = 0; i < nc; ++i) {
      fs.g_loc[i] = local_fluidity(mu[i], P_[i], np_);
      fs.c[i] = local_limit_ ? 1.0 : inverse_xi_squared(mu[i], np_);
      source[i] = fs.c[i] * fs.g_loc[i];
    }
    fs.rhs = gop_.load(source);
    return fs;
  }
  // eta = P / g, g floored.
  std::vector<double> viscosities(const std::vector<double>& gv) const {
    const std::vector<double> ge = floored(gv, floor_);
    std::vector<double> eta(grid_.cells());
    for (std::size_t i = 0; i < grid_.cells(); ++i) eta[i] = P_[i] / ge[i];
    return eta;
  }

  const ChuteGrid& grid_;
  const std::vector<double>& P_;
  const NonlocalParameters& np_;
  const double floor_;
  const bool local_limit_;
  const CrossSectionOperator vop_;
  const FluidityOperator gop_;
  const std::vector<double> b_;
  const double b_norm_;
  // The cell shear rate is the energy's (the one place it is defined); the
  // law given to it is never evaluated here.
  const ChuteEnergy shear_;
  SpdSolver vsolver_, gsolver_;
};

// The given fluidity, or the planar chute's where none is given or the given
// one is at rest.
std::vector<double> starting_fluidity(const ChuteProblem& pr, const std::vector<double>& P,
                                      const NonlocalParameters& np, std::vector<double> gf) {
  const std::size_t nc = pr.grid.cells();
  // A start at rest (g = 0, e.g. the previous slope of a sweep below mu_s)
  // carries no shape to start from: the planar start instead.
  if (!gf.empty() && !(*std::max_element(gf.begin(), gf.end()) > 0)) gf.clear();
  if (gf.empty()) {
    // The planar chute's fluidity: mu = tan theta everywhere (or just above mu_s
    // on a slope below it, so that the start flows somewhere).
    const double mu0 = std::max(pr.tan_theta, np.mu_s + 0.01);
    gf.resize(nc);
    for (std::size_t i = 0; i < nc; ++i) gf[i] = local_fluidity(mu0, P[i], np);
  }
  if (gf.size() != nc) throw std::invalid_argument("initial_g needs one value per cell");
  return gf;
}

// The relaxation of the fluidity update. Near mu_s the iterates can settle
// into an oscillation at the default relaxation; when 100 iterations have not
// halved the change of g, the relaxation is halved (down to 1/64 of the given
// one) and Anderson mixing given up for plain relaxation (its extrapolation,
// clipped at g = 0, is what oscillates near rest).
class FluidityRelaxation {
 public:
  explicit FluidityRelaxation(const NonlocalOptions& o)
      : given_(o.relaxation), relaxation_(o.relaxation),
        mixer_(std::make_unique<AndersonMixer>(o.anderson_depth, relaxation_)) {}
  double value() const { return relaxation_; }
  // The next fluidity from g and the fluidity equation's solution for it.
  std::vector<double> next(const std::vector<double>& g, const std::vector<double>& g_new) {
    return mixer_->next(g, g_new);
  }
  // After iteration it, whose change of g was g_change; changes: every
  // iteration's so far.
  void back_off_if_stalled(std::size_t it, double g_change, const std::vector<double>& changes) {
    if (it % kWindow == 0 && relaxation_ > given_ / 64 && g_change > 0.5 * changes[it - kWindow]) {
      relaxation_ *= 0.5;
      mixer_ = std::make_unique<AndersonMixer>(0, relaxation_);  // plain relaxation from here on
    }
  }

 private:
  static constexpr std::size_t kWindow = 100;
  double given_, relaxation_;
  std::unique_ptr<AndersonMixer> mixer_;
};

// One iteration's entries in the history.
void record_iteration(ChuteSolution& s, std::size_t it, double residual, double v_change, double relaxation,
                      double fluidity_residual, double g_change) {
  s.history.push_back({it, residual, v_change, std::numeric_limits<double>::quiet_NaN(), relaxation, 0});
  s.fluidity_residual.push_back(fluidity_residual);
  s.fluidity_change.push_back(g_change);
}

// The unknowns: velocities u and fluidity g.
struct SplittingIterate {
  std::vector<double> u, g;
};

// Alternates the fluidity update and the velocity solve from x.g until
// converged, at rest, out of iterations or out of time.
void iterate_splitting(NonlocalSplitting& split, const NonlocalOptions& o, SplittingIterate& x, ChuteSolution& s) {
  const WallClockLimit time_limit(o.time_limit_seconds);
  const double residual_tolerance = std::max(o.tolerance, o.residual_tolerance);
  x.u = split.solve_velocity(x.g);
  FluidityRelaxation relaxation(o);
  for (std::size_t it = 1; it <= o.max_iterations; ++it) {
    const double residual = split.momentum_residual(x.u, x.g);
    const std::vector<double> g_new = split.solve_fluidity(x.u, x.g);
    if (!(max_or_zero(g_new) > 0)) {
      // No cell above mu_s feeds the fluidity: g decays to 0 and the layer is at rest.
      x.g.assign(x.g.size(), 0.0);
      x.u.assign(x.u.size(), 0.0);
      record_iteration(s, it, residual, 0.0, o.relaxation, 0.0, 1.0);
      s.converged = true;
      break;
    }
    const double g_change = norm_difference(g_new, x.g) / norm(g_new);
    x.g = relaxation.next(x.g, g_new);
    const std::vector<double> u_prev = std::move(x.u);
    x.u = split.solve_velocity(x.g);
    const double v_change = norm_difference(x.u, u_prev) / std::max(norm(x.u), 1e-300);
    const double r_g = split.fluidity_residual(x.u, x.g);
    record_iteration(s, it, residual, v_change, relaxation.value(), r_g, g_change);
    relaxation.back_off_if_stalled(it, g_change, s.fluidity_change);
    // u was just solved with this g, so the momentum residual is its solve's
    // round-off; the fluidity residual measures the coupling.
    if (g_change < o.tolerance && v_change < o.tolerance && r_g < residual_tolerance) {
      s.converged = true;
      break;
    }
    if (time_limit.exceeded()) break;
  }
}

// The solution's fields at x: v, gamma_dot, eta = P / g (infinite at rest),
// g, and g_loc and xi of the friction there.
void pack_nonlocal_solution(const NonlocalSplitting& split, const NonlocalParameters& np, double fluidity_floor,
                            const SplittingIterate& x, ChuteSolution& s) {
  const std::vector<double>& P = s.pressure;
  const std::size_t nc = P.size();
  s.v = split.to_nodes(x.u);
  s.gamma_dot = split.shear_rates(x.u);
  const std::vector<double> ge = floored(x.g, fluidity_floor);
  const std::vector<double> mu = split.friction(x.u, x.g);
  s.eta.resize(nc);
  s.local_fluidity.resize(nc);
  s.cooperativity_length.resize(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    s.eta[i] = x.g[i] > 0 ? P[i] / ge[i] : std::numeric_limits<double>::infinity();
    s.local_fluidity[i] = local_fluidity(mu[i], P[i], np);
    s.cooperativity_length[i] = cooperativity_length(mu[i], np);
  }
  s.fluidity = x.g;
  require_finite_velocity(s.v, "the nonlocal chute solver");
}

}  // namespace

ChuteSolution solve_nonlocal_chute(const ChuteProblem& pr, const NonlocalParameters& np, const NonlocalOptions& o) {
  check_parameters(np);
  ChuteSolution s;
  const double cpu_started = cpu_seconds();
  s.pressure = cell_pressure(pr);
  NonlocalSplitting split(pr, s.pressure, np, o.fluidity_floor);
  SplittingIterate x;
  x.g = starting_fluidity(pr, s.pressure, np, o.initial_g);
  iterate_splitting(split, o, x, s);
  s.factorizations = split.factorizations();
  pack_nonlocal_solution(split, np, o.fluidity_floor, x, s);
  s.timing.total = cpu_seconds() - cpu_started;
  return s;
}

}  // namespace gr::continuum
