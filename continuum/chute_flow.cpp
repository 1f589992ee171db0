#include "continuum/chute_flow.hpp"

#include <memory>
#include <time.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "continuum/chute_energy.hpp"
#include "continuum/cross_section_operator.hpp"
#include "continuum/spd_solver.hpp"
#include "continuum/vector_norms.hpp"

namespace gr::continuum {
namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Adds the CPU time of its scope to a counter.
class CpuTimer {
 public:
  explicit CpuTimer(double& sum) : sum_(sum), start_(cpu_seconds()) {}
  ~CpuTimer() { sum_ += cpu_seconds() - start_; }
  CpuTimer(const CpuTimer&) = delete;
  CpuTimer& operator=(const CpuTimer&) = delete;

 private:
  double& sum_;
  double start_;
};



std::vector<double> axpy(const std::vector<double>& u, double alpha, const std::vector<double>& d) {
  std::vector<double> w(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) w[i] = u[i] + alpha * d[i];
  return w;
}

struct LineSearchResult {
  double alpha;
  std::size_t evaluations;
  std::vector<double> gradient;  // grad E(u + alpha d): the next iteration's, not evaluated again
  std::vector<double> eta;       // the viscosities there: the next Hessian's
};

// Minimises the convex phi(alpha) = E(u + alpha d) through its derivative
// phi'(alpha) = grad E(u + alpha d).d, which increases with alpha. A step is
// accepted when c phi'(0) <= phi'(alpha) <= 0: still on the descending side,
// so the energy has fallen (phi decreases on [0, alpha]), and close enough to
// the minimum (a strong-Wolfe-like curvature test). The full step is tried
// first, then the zero of phi' is bracketed (by doubling) and closed in by
// regula falsi (Illinois variant). Accepting points just past the minimum
// would be cheaper but can raise the energy where tau is steep (the
// regularised yield), which was measured. grad0 is grad E(u).
LineSearchResult line_minimise(const ChuteEnergy& energy, const std::vector<double>& u, const std::vector<double>& d,
                               double slope0, const std::vector<double>& grad0, const std::vector<double>& eta0) {
  constexpr double c = 0.25;
  constexpr std::size_t max_evaluations = 60;
  std::vector<double> g_eval, g_lo = grad0, eta_eval, eta_lo = eta0;
  auto slope = [&](double alpha) {
    g_eval = energy.gradient(axpy(u, alpha, d), &eta_eval);
    return dot(g_eval, d);
  };
  auto accept = [&](double s) { return s <= 0 && s >= c * slope0; };
  std::size_t n = 0;
  double lo = 0, s_lo = slope0, hi = 1, s_hi = slope(hi);
  ++n;
  if (accept(s_hi)) return {1.0, n, std::move(g_eval), std::move(eta_eval)};
  while (s_hi < 0 && n < max_evaluations) {  // still descending: expand
    lo = hi;
    s_lo = s_hi;
    g_lo = std::move(g_eval);
    eta_lo = std::move(eta_eval);
    hi *= 2;
    s_hi = slope(hi);
    ++n;
    if (accept(s_hi)) return {hi, n, std::move(g_eval), std::move(eta_eval)};
  }
  int side = 0;
  while (n < max_evaluations) {
    const double a = (lo * s_hi - hi * s_lo) / (s_hi - s_lo);
    const double s = slope(a);
    ++n;
    if (accept(s)) return {a, n, std::move(g_eval), std::move(eta_eval)};
    if (s < 0) {
      lo = a;
      s_lo = s;
      g_lo = std::move(g_eval);
      eta_lo = std::move(eta_eval);
      if (side == -1) s_hi *= 0.5;
      side = -1;
    } else {
      hi = a;
      s_hi = s;
      if (side == 1) s_lo *= 0.5;
      side = 1;
    }
  }
  return {lo, n, std::move(g_lo), std::move(eta_lo)};  // the best point known on the descending side
}

}  // namespace

Method parse_method(const std::string& name) {
  if (name == "picard") return Method::Picard;
  if (name == "newton") return Method::Newton;
  throw std::invalid_argument("unknown method '" + name + "' (picard | newton)");
}

const char* method_name(Method m) { return m == Method::Picard ? "picard" : "newton"; }

std::vector<double> cell_pressure(const ChuteProblem& pr) {
  const ChuteGrid& g = pr.grid;
  const double cos_t = 1.0 / std::sqrt(1.0 + pr.tan_theta * pr.tan_theta);
  std::vector<double> P(g.cells());
  for (std::size_t j = 0; j < g.cells_y(); ++j)
    for (std::size_t k = 0; k < g.cells_z(); ++k)
      P[g.cell(j, k)] = pr.phi * pr.G * cos_t * (g.H - (g.z(k) + 0.5 * g.hz()));
  return P;
}

double body_force(const ChuteProblem& pr) {
  const double cos_t = 1.0 / std::sqrt(1.0 + pr.tan_theta * pr.tan_theta);
  return pr.phi * pr.G * pr.tan_theta * cos_t;
}

ChuteSolution solve_chute(const ChuteProblem& pr, const ViscosityLaw& law, const SolverOptions& o) {
  const ChuteGrid& g = pr.grid;
  ChuteSolution s;
  SolveTiming& t = s.timing;
  const double cpu_started = cpu_seconds();
  s.pressure = cell_pressure(pr);
  const ChuteEnergy energy(g, law, s.pressure, body_force(pr), o.gamma_dot_floor);
  const std::vector<double>& b = energy.load();
  const double b_norm = norm(b);
  const std::size_t max_iterations = o.max_iterations ? o.max_iterations : (o.method == Method::Newton ? 200 : 5000);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto started = std::chrono::steady_clock::now();
  auto out_of_time = [&] {
    return o.time_limit_seconds > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > o.time_limit_seconds;
  };

  // Start from the given velocities or from the Newtonian flow of unit
  // viscosity, scaled to the minimum of the energy along it (a good start
  // whatever the law's viscosity scale).
  const double start_began = cpu_seconds();
  CrossSectionOperator op(g);
  std::unique_ptr<SpdSolver> picard_solver;  // Picard's, and the Newtonian start's
  auto make_picard_solver = [&] {
    if (picard_solver) return;
    CpuTimer timer(t.analysis);
    picard_solver = std::make_unique<SpdSolver>(op.pattern());
  };
  std::vector<double> u;
  if (!o.initial_v.empty()) {  // a given start (grid sequencing): no Newtonian solve needed
    if (o.initial_v.size() != g.nodes()) throw std::invalid_argument("initial_v needs one value per node");
    u.assign(g.unknowns(), 0.0);
    for (std::size_t j = 1; j + 1 < g.ny; ++j)
      for (std::size_t k = 1; k < g.nz; ++k) u[g.unknown(j, k)] = o.initial_v[g.node(j, k)];
  } else {
    make_picard_solver();
    picard_solver->factorize(op.matrix(std::vector<double>(g.cells(), 1.0)));
    u = picard_solver->solve(b);
  }
  {
    // Scaled to the minimum of the energy along the start.
    const std::vector<double> zero(u.size(), 0.0);
    std::vector<double> eta_zero;
    const std::vector<double> grad_zero = energy.gradient(zero, &eta_zero);
    const LineSearchResult start = line_minimise(energy, zero, u, -dot(b, u), grad_zero, eta_zero);
    for (double& x : u) x *= start.alpha;
  }
  t.start = cpu_seconds() - start_began - t.analysis;
  auto timed_energy = [&](const std::vector<double>& x) {
    CpuTimer timer(t.energy);
    return energy.energy(x);
  };

  const std::size_t energy_every = o.energy_every ? o.energy_every : 50;
  auto energy_due = [&](std::size_t it, bool last) { return o.record_energy && (it % energy_every == 0 || last); };
  // The stop needs a small step and a small residual at the new iterate.
  const double residual_tolerance = std::max(o.tolerance, o.residual_tolerance);

  if (o.method == Method::Picard) {
    make_picard_solver();
    std::vector<double> eta;
    std::vector<double> grad = energy.gradient(u, &eta);
    for (std::size_t it = 1; it <= max_iterations; ++it) {
      std::vector<double> values;
      {
        CpuTimer timer(t.assembly);
        values = op.matrix(eta);
      }
      {
        CpuTimer timer(t.factorisation);
        picard_solver->factorize(values);
      }
      std::vector<double> u_new;
      {
        CpuTimer timer(t.solves);
        u_new = picard_solver->solve(b);
      }
      std::vector<double> du(u.size());
      for (std::size_t i = 0; i < u.size(); ++i) du[i] = u_new[i] - u[i];
      const double change = norm(du) / std::max(norm(u_new), 1e-300);
      for (std::size_t i = 0; i < u.size(); ++i) u[i] += o.relaxation * du[i];
      const double residual = norm(grad) / b_norm;
      {
        CpuTimer timer(t.line_search);
        grad = energy.gradient(u, &eta);  // at the new iterate: the stop's residual and the next matrix
      }
      const bool converged = change < o.tolerance && norm(grad) / b_norm < residual_tolerance;
      const bool last = converged || it == max_iterations || out_of_time();
      s.history.push_back({it, residual, change, energy_due(it, last) ? timed_energy(u) : nan, o.relaxation, 0});
      if (converged) {
        s.converged = true;
        break;
      }
      if (last) break;
    }
    s.factorizations = picard_solver->numeric_factorizations();
  } else {
    std::unique_ptr<SpdSolver> newton_solver;
    {
      CpuTimer timer(t.analysis);
      newton_solver = std::make_unique<SpdSolver>(energy.hessian_pattern());
    }
    // A short line-search step makes a small change far from the solution
    // (--tolerance 3e-3 once stopped 54% off that way): hence the residual.
    std::vector<double> eta;  // the viscosities at u, from the gradient: the Hessian needs them too
    std::vector<double> grad = energy.gradient(u, &eta);
    // Chord steps: near the solution the Hessian hardly changes, and on fine
    // grids its factorisation costs ~20 solves, so a kept factor pays as long
    // as it keeps cutting the residual fast (SolverOptions::reuse_factorisation).
    bool refactorise = true;
    for (std::size_t it = 1; it <= max_iterations; ++it) {
      const bool fresh = refactorise || !o.reuse_factorisation || g.unknowns() < o.reuse_min_unknowns;
      if (fresh) {
        std::vector<double> values;
        {
          CpuTimer timer(t.assembly);
          values = energy.hessian(u, eta);
        }
        CpuTimer timer(t.factorisation);
        newton_solver->factorize(values);
      }
      std::vector<double> d;
      {
        CpuTimer timer(t.solves);
        d = newton_solver->solve(grad);
      }
      for (double& x : d) x = -x;
      const double slope0 = dot(grad, d);
      if (!(slope0 < 0)) {  // the gradient vanished to round-off: nothing left to do
        s.history.push_back({it, norm(grad) / b_norm, 0.0, energy_due(it, true) ? timed_energy(u) : nan, 0.0, 0});
        s.converged = true;
        break;
      }
      LineSearchResult ls{};
      {
        CpuTimer timer(t.line_search);
        ls = line_minimise(energy, u, d, slope0, grad, eta);
        u = axpy(u, ls.alpha, d);
      }
      const double change = std::abs(ls.alpha) * norm(d) / std::max(norm(u), 1e-300);
      const double residual = norm(grad) / b_norm;
      grad = std::move(ls.gradient);  // at the new iterate, from the line search
      eta = std::move(ls.eta);
      const double residual_new = norm(grad) / b_norm;
      const bool converged = change < o.tolerance && residual_new < residual_tolerance;
      const bool full_step = ls.alpha == 1.0;
      refactorise = !(full_step && (fresh ? residual_new < residual : residual_new < o.reuse_contraction * residual));
      const bool last = converged || it == max_iterations || out_of_time();
      s.history.push_back({it, residual, change, energy_due(it, last) ? timed_energy(u) : nan, ls.alpha,
                           ls.evaluations});
      if (converged) {
        s.converged = true;
        break;
      }
      if (last) break;
    }
    s.factorizations = newton_solver->numeric_factorizations();
  }

  s.v = op.to_nodes(u);
  s.gamma_dot = energy.shear_rates(u);
  s.eta.resize(g.cells());
  for (std::size_t c = 0; c < g.cells(); ++c) s.eta[c] = energy.viscosity(c, s.gamma_dot[c]);
  for (double x : s.v)
    if (!std::isfinite(x)) throw std::runtime_error("the chute solver produced a non-finite velocity");
  t.total = cpu_seconds() - cpu_started;
  return s;
}

std::vector<double> interpolate_nodes(const ChuteGrid& f, const std::vector<double>& v, const ChuteGrid& t) {
  std::vector<double> out(t.nodes());
  for (std::size_t j = 0; j < t.ny; ++j) {
    for (std::size_t k = 0; k < t.nz; ++k) {
      const double fy = std::min(t.y(j) / f.hy(), static_cast<double>(f.ny - 1));
      const double fz = std::min(t.z(k) / f.hz(), static_cast<double>(f.nz - 1));
      const std::size_t j0 = std::min(static_cast<std::size_t>(fy), f.ny - 2);
      const std::size_t k0 = std::min(static_cast<std::size_t>(fz), f.nz - 2);
      const double a = fy - static_cast<double>(j0), c = fz - static_cast<double>(k0);
      out[t.node(j, k)] = (1 - a) * (1 - c) * v[f.node(j0, k0)] + a * (1 - c) * v[f.node(j0 + 1, k0)] +
                          (1 - a) * c * v[f.node(j0, k0 + 1)] + a * c * v[f.node(j0 + 1, k0 + 1)];
    }
  }
  return out;
}

ChuteSolution solve_chute_sequenced(const ChuteProblem& pr, const LawFactory& law, const SolverOptions& o,
                                    std::size_t min_cells) {
  const ChuteGrid& g = pr.grid;
  const std::size_t ny_c = (g.ny + 1) / 2, nz_c = (g.nz + 1) / 2;
  SolverOptions fine = o;
  std::vector<ChuteSolution::Level> levels;
  double coarse_cpu = 0;
  if (ny_c - 1 >= min_cells && nz_c - 1 >= min_cells && o.initial_v.empty()) {
    ChuteProblem coarse = pr;
    coarse.grid = ChuteGrid(ny_c, nz_c, g.W, g.H);
    SolverOptions co = o;
    co.tolerance = std::max(o.tolerance, 1e-5);
    co.record_energy = false;
    const ChuteSolution cs = solve_chute_sequenced(coarse, law, co, min_cells);
    coarse_cpu = cs.timing.total + cs.timing.coarse;
    levels = cs.coarse_levels;
    levels.push_back({ny_c, nz_c, cs.history.size()});
    // A coarse failure only costs its time: the fine solve starts afresh.
    if (cs.converged) fine.initial_v = interpolate_nodes(coarse.grid, cs.v, g);
  }
  ChuteSolution s = solve_chute(pr, law(g), fine);
  s.coarse_levels = std::move(levels);
  s.timing.coarse = coarse_cpu;
  return s;
}

}  // namespace gr::continuum
