#include "continuum/chute_flow.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "continuum/chute_energy.hpp"
#include "continuum/cross_section_operator.hpp"
#include "continuum/mirror_fold.hpp"
#include "continuum/solve_clock.hpp"
#include "continuum/spd_solver.hpp"
#include "continuum/vector_norms.hpp"

namespace gr::continuum {
namespace {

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

// The line search's curvature constants (line_minimise's c). Newton's steps
// stop at the first acceptable point, Newton's usual 0.9, not close to the
// minimum (0.25 once): the local law's regularisation window makes many cells
// nearly plastic, where the linearisation overestimates how far they move,
// and the minimum along such a direction throws them out of place, after
// which the steps are short (400 x 500: 11 iterations at a residual ~10 and
// 85 evaluations on the fine grid, against none and 22). The start is scaled
// close to the minimum along it (a single search, on a direction of no
// such bias).
constexpr double kNewtonCurvature = 0.9;
constexpr double kStartCurvature = 0.25;

// Descends along d on the convex phi(alpha) = E(u + alpha d) through its
// derivative phi'(alpha) = grad E(u + alpha d).d, which increases with alpha.
// A step is accepted when c phi'(0) <= phi'(alpha) <= 0: still on the
// descending side, so the energy has fallen (phi decreases on [0, alpha]),
// and the slope has lost at least the fraction 1 - c of its size (the
// curvature test of the Wolfe conditions). The full step is tried first, then
// the zero of phi' is bracketed (by doubling) and closed in by regula falsi
// (Illinois variant). Accepting points just past the minimum would be
// cheaper but can raise the energy where tau is steep (the regularised
// yield), which was measured. grad0 is grad E(u).
LineSearchResult line_minimise(const ChuteEnergy& energy, const std::vector<double>& u, const std::vector<double>& d,
                               double slope0, const std::vector<double>& grad0, const std::vector<double>& eta0,
                               double c) {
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

// What the Picard and Newton iterations share: the discrete problem, the stop
// rules, and the solution whose history and timing they fill in.
class ChuteIteration {
 public:
  ChuteIteration(const ChuteEnergy& e, const SolverOptions& o, ChuteSolution& s)
      : energy(e),
        options(o),
        timing(s.timing),
        max_iterations(o.max_iterations ? o.max_iterations : (o.method == Method::Newton ? 200 : 5000)),
        residual_tolerance(std::max(o.tolerance, o.residual_tolerance)),
        solution_(s),
        b_norm_(norm(e.load())),
        energy_every_(o.energy_every ? o.energy_every : 50),
        time_limit_(o.time_limit_seconds) {}

  // ||grad E|| / ||b||: the residual of the history and of the stop.
  double relative_residual(const std::vector<double>& grad) const { return norm(grad) / b_norm_; }

  // Records iteration it, which ended at u; true when the iteration stops
  // there (converged, out of iterations or out of time).
  bool record(std::size_t it, double residual, double change, const std::vector<double>& u, double step,
              std::size_t line_search_evaluations, bool converged) {
    const bool last = converged || it == max_iterations || time_limit_.exceeded();
    solution_.history.push_back({it, residual, change, energy_due(it, last) ? timed_energy(u) : kNotRecorded,
                                 step, line_search_evaluations});
    if (converged) solution_.converged = true;
    return last;
  }

  void count_factorizations(const SpdSolver& solver) { solution_.factorizations = solver.numeric_factorizations(); }
  void mark_mirror_folded(bool folded) { solution_.mirror_folded = folded; }

  const ChuteEnergy& energy;
  const SolverOptions& options;
  SolveTiming& timing;
  const std::size_t max_iterations;
  // The stop needs a small step and a small residual at the new iterate.
  const double residual_tolerance;

 private:
  static constexpr double kNotRecorded = std::numeric_limits<double>::quiet_NaN();
  // The energy's quadrature costs more than an iteration: only every
  // energy_every iterations, and at the last.
  bool energy_due(std::size_t it, bool last) const {
    return options.record_energy && (it % energy_every_ == 0 || last);
  }
  double timed_energy(const std::vector<double>& u) const {
    CpuTimer timer(timing.energy);
    return energy.energy(u);
  }

  ChuteSolution& solution_;
  const double b_norm_;
  const std::size_t energy_every_;
  const WallClockLimit time_limit_;
};

// A solver with the pattern analysed. Timed apart: the analysis is paid once
// per solve, the factorisations once per iteration.
std::unique_ptr<SpdSolver> analysed_solver(const SparsePattern& pattern, double& analysis_seconds) {
  CpuTimer timer(analysis_seconds);
  return std::make_unique<SpdSolver>(pattern);
}

// The 5-point operator's solver, analysed on first use: the Newtonian start
// and Picard share one analysis, and Newton from a given start needs none.
class PicardSolverOnDemand {
 public:
  PicardSolverOnDemand(const CrossSectionOperator& op, double& analysis_seconds)
      : op_(op), analysis_seconds_(analysis_seconds) {}
  SpdSolver& get() {
    if (!solver_) solver_ = analysed_solver(op_.pattern(), analysis_seconds_);
    return *solver_;
  }

 private:
  const CrossSectionOperator& op_;
  double& analysis_seconds_;
  std::unique_ptr<SpdSolver> solver_;
};

// The unknowns of a node velocity field: the wall and floor nodes are not
// unknowns (v = 0 there), so a given start's values there are dropped.
std::vector<double> unknowns_of(const ChuteGrid& g, const std::vector<double>& v) {
  if (v.size() != g.nodes()) throw std::invalid_argument("initial_v needs one value per node");
  std::vector<double> u(g.unknowns(), 0.0);
  for (std::size_t j = 1; j + 1 < g.ny; ++j)
    for (std::size_t k = 1; k < g.nz; ++k) u[g.unknown(j, k)] = v[g.node(j, k)];
  return u;
}

// u scaled to the minimum of the energy along it.
void scale_to_energy_minimum(const ChuteEnergy& energy, std::vector<double>& u) {
  const std::vector<double> zero(u.size(), 0.0);
  std::vector<double> eta_zero;
  const std::vector<double> grad_zero = energy.gradient(zero, &eta_zero);
  const LineSearchResult start = line_minimise(energy, zero, u, -dot(energy.load(), u), grad_zero, eta_zero, kStartCurvature);
  for (double& x : u) x *= start.alpha;
}

// The given velocities (grid sequencing, a warm sweep: no Newtonian solve
// needed) or the Newtonian flow of unit viscosity, scaled to the minimum of
// the energy along it: a good start whatever the law's viscosity scale.
std::vector<double> starting_velocity(const ChuteIteration& ci, const CrossSectionOperator& op,
                                      PicardSolverOnDemand& picard) {
  const double began = cpu_seconds();
  const SolverOptions& o = ci.options;
  const ChuteGrid& g = op.grid();
  std::vector<double> u;
  if (!o.initial_v.empty()) {
    u = unknowns_of(g, o.initial_v);
  } else {
    SpdSolver& solver = picard.get();
    solver.factorize(op.matrix(std::vector<double>(g.cells(), 1.0)));
    u = solver.solve(ci.energy.load());
  }
  scale_to_energy_minimum(ci.energy, u);
  ci.timing.start = cpu_seconds() - began - ci.timing.analysis;
  return u;
}

// Picard's target: the 5-point system's solution with the viscosities frozen
// at eta (the energy's gradient is that system's residual, so its fixed
// point is Newton's minimiser).
std::vector<double> solve_frozen_viscosity(const CrossSectionOperator& op, SpdSolver& solver,
                                           const std::vector<double>& eta, const std::vector<double>& b,
                                           SolveTiming& t) {
  SpdMatrix A;
  {
    CpuTimer timer(t.assembly);
    A = op.matrix(eta);
  }
  {
    CpuTimer timer(t.factorisation);
    solver.factorize(A);
  }
  CpuTimer timer(t.solves);
  return solver.solve(b);
}

// u moved by the relaxed step relaxation (u_new - u). Returns the change the
// stop measures, that of the full step: ||u_new - u|| / ||u_new||.
double relax_towards(std::vector<double>& u, const std::vector<double>& u_new, double relaxation) {
  std::vector<double> du(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) du[i] = u_new[i] - u[i];
  const double change = norm(du) / std::max(norm(u_new), 1e-300);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] += relaxation * du[i];
  return change;
}

// Picard (chute_flow.hpp) from u: u ends at the last iterate.
void iterate_picard(ChuteIteration& ci, const CrossSectionOperator& op, SpdSolver& solver, std::vector<double>& u) {
  const SolverOptions& o = ci.options;
  std::vector<double> eta;
  std::vector<double> grad = ci.energy.gradient(u, &eta);
  for (std::size_t it = 1; it <= ci.max_iterations; ++it) {
    const std::vector<double> u_new = solve_frozen_viscosity(op, solver, eta, ci.energy.load(), ci.timing);
    const double change = relax_towards(u, u_new, o.relaxation);
    const double residual = ci.relative_residual(grad);
    {
      CpuTimer timer(ci.timing.line_search);
      grad = ci.energy.gradient(u, &eta);  // at the new iterate: the stop's residual and the next matrix
    }
    const bool converged = change < o.tolerance && ci.relative_residual(grad) < ci.residual_tolerance;
    if (ci.record(it, residual, change, u, o.relaxation, 0, converged)) break;
  }
  ci.count_factorizations(solver);
}

// The Hessian at u (eta: the viscosities there), factorised; folded onto
// the half section when the solve uses the mirror symmetry (mirror_fold.hpp).
void factorise_hessian(const ChuteEnergy& energy, SpdSolver& solver, const std::vector<double>& u,
                       const std::vector<double>& eta, const MirrorFold* fold, SolveTiming& t) {
  SpdMatrix H;
  {
    CpuTimer timer(t.assembly);
    H = energy.hessian(u, eta);
    if (fold) H = fold->fold_matrix(H);
  }
  CpuTimer timer(t.factorisation);
  solver.factorize(H);
}

// The Newton direction -H^-1 grad, H as last factorised (a chord step when
// the factor was kept); through the half section when folded.
std::vector<double> newton_direction(const SpdSolver& solver, const std::vector<double>& grad, const MirrorFold* fold,
                                     SolveTiming& t) {
  std::vector<double> d;
  {
    CpuTimer timer(t.solves);
    d = fold ? fold->unfold_vector(solver.solve(fold->fold_vector(grad))) : solver.solve(grad);
  }
  for (double& x : d) x = -x;
  return d;
}

// Whether the next step may reuse the factor: only while the steps are full
// (near the solution, where the Hessian hardly changes); a fresh factor need
// only have lowered the residual, a kept one must cut it by the contraction,
// else its slower steps cost more than a factorisation.
bool keep_factor(double alpha, bool fresh, double residual, double residual_new, double contraction) {
  const bool full_step = alpha == 1.0;
  return full_step && (fresh ? residual_new < residual : residual_new < contraction * residual);
}

// Newton with line search (chute_flow.hpp) from u: u ends at the last iterate.
void iterate_newton(ChuteIteration& ci, std::vector<double>& u) {
  const SolverOptions& o = ci.options;
  SolveTiming& t = ci.timing;
  // The mirror symmetry halves the linear algebra (mirror_fold.hpp) when the
  // law has it; the iterates then start, and stay, exactly symmetric.
  std::optional<MirrorFold> mirror;
  if (o.mirror_symmetry && mirror_symmetric_law(ci.energy)) {
    mirror.emplace(ci.energy.grid(), ci.energy.hessian_pattern());
    mirror->symmetrise(u);
  }
  const MirrorFold* fold = mirror ? &*mirror : nullptr;
  ci.mark_mirror_folded(fold != nullptr);
  const std::unique_ptr<SpdSolver> solver =
      analysed_solver(fold ? fold->half_pattern() : ci.energy.hessian_pattern(), t.analysis);
  // Chord steps: near the solution the Hessian hardly changes, and on fine
  // grids its factorisation costs ~20 solves, so a kept factor pays as long
  // as it keeps cutting the residual fast (SolverOptions::reuse_factorisation).
  const bool chord_steps = o.reuse_factorisation && ci.energy.unknowns() >= o.reuse_min_unknowns;
  std::vector<double> eta;  // the viscosities at u, from the gradient: the Hessian needs them too
  std::vector<double> grad = ci.energy.gradient(u, &eta);
  bool refactorise = true;
  for (std::size_t it = 1; it <= ci.max_iterations; ++it) {
    const bool fresh = refactorise || !chord_steps;
    if (fresh) factorise_hessian(ci.energy, *solver, u, eta, fold, t);
    const std::vector<double> d = newton_direction(*solver, grad, fold, t);
    const double slope0 = dot(grad, d);
    if (!(slope0 < 0)) {  // the gradient vanished to round-off: nothing left to do
      ci.record(it, ci.relative_residual(grad), 0.0, u, 0.0, 0, true);
      break;
    }
    LineSearchResult ls{};
    {
      CpuTimer timer(t.line_search);
      ls = line_minimise(ci.energy, u, d, slope0, grad, eta, kNewtonCurvature);
      u = axpy(u, ls.alpha, d);
    }
    // A short line-search step makes a small change far from the solution
    // (--tolerance 3e-3 once stopped 54% off that way): hence the residual.
    const double change = std::abs(ls.alpha) * norm(d) / std::max(norm(u), 1e-300);
    const double residual = ci.relative_residual(grad);
    grad = std::move(ls.gradient);  // at the new iterate, from the line search
    eta = std::move(ls.eta);
    const double residual_new = ci.relative_residual(grad);
    const bool converged = change < o.tolerance && residual_new < ci.residual_tolerance;
    refactorise = !keep_factor(ls.alpha, fresh, residual, residual_new, o.reuse_contraction);
    if (ci.record(it, residual, change, u, ls.alpha, ls.evaluations, converged)) break;
  }
  ci.count_factorizations(*solver);
}

// The solution's node velocities and cell shear rates and viscosities at u;
// a non-finite velocity is an error, not a result.
void pack_solution(const ChuteEnergy& energy, const CrossSectionOperator& op, const std::vector<double>& u,
                   ChuteSolution& s) {
  s.v = op.to_nodes(u);
  s.gamma_dot = energy.shear_rates(u);
  s.eta.resize(op.grid().cells());
  for (std::size_t c = 0; c < op.grid().cells(); ++c) s.eta[c] = energy.viscosity(c, s.gamma_dot[c]);
  require_finite_velocity(s.v, "the chute solver");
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
void require_finite_velocity(const std::vector<double>& v, const char* solver) {
  for (double x : v)
    if (!std::isfinite(x)) throw std::runtime_error(std::string(solver) + " produced a non-finite velocity");
}

ChuteSolution solve_chute(const ChuteProblem& pr, const ViscosityLaw& law, const SolverOptions& o) {
  ChuteSolution s;
  const double cpu_started = cpu_seconds();
  s.pressure = cell_pressure(pr);
  const ChuteEnergy energy(pr.grid, law, s.pressure, body_force(pr), o.gamma_dot_floor);
  ChuteIteration ci(energy, o, s);
  const CrossSectionOperator op(pr.grid);
  PicardSolverOnDemand picard(op, s.timing.analysis);
  std::vector<double> u = starting_velocity(ci, op, picard);
  if (o.method == Method::Picard)
    iterate_picard(ci, op, picard.get(), u);
  else
    iterate_newton(ci, u);
  pack_solution(energy, op, u, s);
  s.timing.total = cpu_seconds() - cpu_started;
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