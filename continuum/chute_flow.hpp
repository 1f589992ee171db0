#pragma once
// Steady flow down an inclined chute (docs/continuum.md):
//   d/dy(eta v_y) + d/dz(eta v_z) + rho_s phi G sin(theta) = 0,
//   eta = mu P / gamma_dot,  gamma_dot = |grad v|,  P = rho_s phi G cos(theta) (H - z),
// with the co-directional flow rule, v = 0 on the walls and floor and a
// traction-free surface. Two solvers of the same discrete problem (the
// minimiser of the convex energy of chute_energy.hpp), both on CHOLMOD with the
// pattern analysed once:
//  - Picard: freeze eta at the current velocity, solve the 5-point SPD system,
//    relax; linear convergence, slow where the law is nearly rigid.
//  - Newton: solve with the energy's 9-point Hessian, then minimise the energy
//    along the step (a line search on the convex function of one variable);
//    quadratic convergence near the solution.
// Both stop when the relative norm of the velocity change falls below the
// tolerance and the relative residual at the new iterate below
// max(tolerance, residual_tolerance). Units: d = rho_s = 1.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "continuum/chute_grid.hpp"
#include "continuum/viscosity_laws.hpp"

namespace gr::continuum {

struct ChuteProblem {
  ChuteGrid grid;
  double G = 64.0 / 50.0;  // gravity, P0/(rho_s d) (paper S5: 64 G0)
  double tan_theta = 0.5;
  double phi = 0.60;
};

enum class Method { Picard, Newton };
Method parse_method(const std::string& name);  // "picard" | "newton"; throws std::invalid_argument
const char* method_name(Method method);

struct SolverOptions {
  Method method = Method::Newton;
  double tolerance = 1e-8;          // relative Frobenius norm of the velocity change
  // Both methods also need the relative residual ||grad E|| / ||b|| at the
  // new iterate below max(tolerance, residual_tolerance): a small change
  // alone can come from a short step (Newton) or a slow contraction (Picard).
  double residual_tolerance = 1e-6;
  std::size_t max_iterations = 0;   // 0: 200 for Newton, 5000 for Picard
  double relaxation = 0.5;          // Picard only
  // Newton: once a freshly factorised step was a full step (alpha = 1) that
  // lowered the residual, keep the factor for the next steps (chord steps:
  // a solve instead of a factorisation) while each cuts the residual by at
  // least reuse_contraction and still takes the full step; else refactorise.
  // Only from reuse_min_unknowns unknowns: below, a factorisation costs about
  // as much as a chord step's gradients (41 x 50: 1 ms), and the exact Hessian
  // wins on iterations.
  bool reuse_factorisation = true;
  double reuse_contraction = 0.5;
  std::size_t reuse_min_unknowns = 20000;
  double gamma_dot_floor = 1e-10;   // below it the law continues as Newtonian (eta finite at rest)
  // Newton: when the law is the same at mirror cells (y -> W - y), solve each
  // step on the half section (mirror_fold.hpp; the same flow, about a third of
  // the factorisation's cost). false: always the whole section.
  bool mirror_symmetry = true;
  bool record_energy = true;        // false: never (the history's energy is all NaN)
  // Record the energy every energy_every iterations and at the last; 0: 50.
  // The energy's quadrature costs ~50 law evaluations per cell, more than a
  // whole Newton iteration (~5) and far more than a Picard one.
  std::size_t energy_every = 0;
  double time_limit_seconds = 0;    // stop (not converged) once exceeded; 0: no limit
  std::vector<double> initial_v;    // start from these node velocities (empty: the scaled Newtonian flow)
};

struct IterationRecord {
  std::size_t iteration;
  double residual;   // ||grad E(v)|| / ||b|| at the iterate the step starts from
  double change;     // ||v_new - v|| / ||v_new||
  double energy;     // E after the step (NaN when not recorded)
  double step;       // Newton: line-search step length; Picard: the relaxation
  std::size_t line_search_evaluations;
};

// Where a solve's CPU time went (process CPU seconds, user + system), summed
// over the iterations on the grid of the solution.
struct SolveTiming {
  double start = 0;          // the Newtonian start and its scaling
  double analysis = 0;       // CHOLMOD's ordering and symbolic factorisation
  double assembly = 0;       // Hessian (Newton) or 5-point matrix (Picard) values
  double factorisation = 0;  // numeric LL^T
  double solves = 0;         // triangular solves
  double line_search = 0;    // Newton: gradients along the step; Picard: the gradient
  double energy = 0;         // energies recorded in the history
  double total = 0;          // the solve on this grid
  double coarse = 0;         // grid sequencing's coarser solves (their totals)
};

struct ChuteSolution {
  std::vector<double> v;                          // nodes, node(j, k)
  std::vector<double> gamma_dot, eta, pressure;   // cells, cell(j, k)
  std::vector<IterationRecord> history;
  bool converged = false;
  std::size_t factorizations = 0;
  bool mirror_folded = false;  // Newton's steps were solved on the half section (SolverOptions::mirror_symmetry)
  // Grid sequencing: the coarser solves that made the start (nodes ny x nz,
  // iterations), coarsest first.
  struct Level {
    std::size_t ny, nz, iterations;
  };
  std::vector<Level> coarse_levels;
  SolveTiming timing;
  // The nonlocal fluidity model only (nonlocal_fluidity.hpp), else empty: g,
  // g_loc and xi at the cells, and per iteration the fluidity equation's
  // relative residual and the relative change of g.
  std::vector<double> fluidity, local_fluidity, cooperativity_length;
  std::vector<double> fluidity_residual, fluidity_change;
};

ChuteSolution solve_chute(const ChuteProblem& problem, const ViscosityLaw& law, const SolverOptions& options);

// Grid sequencing: solve on grids coarsened by two (while they keep at least
// min_cells cells a side: so from 40 cells a side, the paper's 41 x 50 grid
// included), each start interpolated from the one below. The
// law is made per grid (a DEM Theta field is interpolated anew), hence the
// factory. The coarse solves stop at a looser tolerance (1e-5).
using LawFactory = std::function<ViscosityLaw(const ChuteGrid&)>;
ChuteSolution solve_chute_sequenced(const ChuteProblem& problem, const LawFactory& law, const SolverOptions& options,
                                    std::size_t min_cells = 20);

// Bilinear interpolation of a node field onto another grid of the same section.
std::vector<double> interpolate_nodes(const ChuteGrid& from, const std::vector<double>& v, const ChuteGrid& to);

// Lithostatic pressure at the cell centres.
std::vector<double> cell_pressure(const ChuteProblem& problem);
// rho_s phi G sin(theta).
double body_force(const ChuteProblem& problem);
// Throws std::runtime_error ("<solver> produced a non-finite velocity") unless
// every velocity is finite: a solver's last check before it returns.
void require_finite_velocity(const std::vector<double>& v, const char* solver);

}  // namespace gr::continuum
