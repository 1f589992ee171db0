#include "continuum/chute_sweep.hpp"

#include <stdexcept>

#include "continuum/solve_clock.hpp"

namespace gr::continuum {

double section_flux(const ChuteGrid& g, const std::vector<double>& v) {
  if (v.size() != g.nodes()) throw std::invalid_argument("section_flux needs one velocity per node");
  double q = 0;
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t k = 0; k < g.nz; ++k) {
      const double wy = (j == 0 || j + 1 == g.ny) ? 0.5 : 1.0, wz = (k == 0 || k + 1 == g.nz) ? 0.5 : 1.0;
      q += wy * wz * v[g.node(j, k)];
    }
  return q * g.hy() * g.hz();
}

double surface_speed(const ChuteGrid& g, const std::vector<double>& v) {
  if (v.size() != g.nodes()) throw std::invalid_argument("surface_speed needs one velocity per node");
  return v[g.node(g.ny / 2, g.nz - 1)];
}

std::vector<SweepPoint> solve_sweep(const ChuteProblem& problem, const std::vector<double>& slopes,
                                    const SlopeSolver& solve, bool warm_start) {
  std::vector<SweepPoint> points;
  for (double t : slopes) {
    ChuteProblem p = problem;
    p.tan_theta = t;
    const ChuteSolution* previous = warm_start && !points.empty() ? &points.back().solution : nullptr;
    SweepPoint pt;
    pt.tan_theta = t;
    const double began = cpu_seconds();
    pt.solution = solve(p, previous);
    pt.cpu_seconds = cpu_seconds() - began;
    for (const auto& l : pt.solution.coarse_levels) pt.coarse_iterations += l.iterations;
    pt.flux = section_flux(p.grid, pt.solution.v);
    pt.surface_speed = surface_speed(p.grid, pt.solution.v);
    const bool converged = pt.solution.converged;
    points.push_back(std::move(pt));
    if (!converged) break;
  }
  return points;
}

}  // namespace gr::continuum
