// Speed and accuracy of the chute solvers (docs/speed-accuracy.md): solve
// time, iterations and factorisations of Picard and Newton on grids from the
// paper's 41 x 50 nodes to 400 x 500, for the local mu(I) law and the
// mu(I, Theta) law (a Theta rising with height, like the DEM's), and the
// discretisation error of each grid against the finest converged Newton
// solution; each method with and without grid sequencing (the start
// interpolated from the solution on a grid half as fine, recursively).
// Prints a markdown table (and writes it as CSV with --csv FILE).
//
//   bench_chute_solvers [--time-limit S] [--picard-time-limit S] [--csv FILE] [--largest NY NZ]
//
// A solve is cut off at the time limit (default 300 s of wall clock per grid;
// Picard's may be set apart, default the same) and reported as not
// converged, with the velocity change it had reached.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "continuum/chute_flow.hpp"
#include "continuum/relative_l2.hpp"
#include "continuum/solve_clock.hpp"

namespace {

using namespace gr::continuum;

// CPU seconds (continuum/solve_clock.hpp): the machine is shared, so wall
// time measures the load as much as the solver.

struct Grid {
  std::size_t ny, nz;
};

double error_against(const ChuteGrid& g, const std::vector<double>& v, const ChuteGrid& fine,
                     const std::vector<double>& vf) {
  return relative_l2_error(v, interpolate_nodes(fine, vf, g));
}

ViscosityLaw make_law(const std::string& name, const ChuteGrid& g) {
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  if (name == "local") return local_law(r);
  std::vector<double> theta(g.cells());
  for (std::size_t j = 0; j < g.cells_y(); ++j)
    for (std::size_t k = 0; k < g.cells_z(); ++k)
      theta[g.cell(j, k)] = 1e-3 * std::exp(3.0 * (g.z(k) + 0.5 * g.hz()) / g.H);
  return theta_law(r, theta);
}

struct Row {
  std::string law, method;
  Grid grid;
  double seconds, cpu, change, error;
  std::size_t iterations, factorizations;
  bool converged;
  ChuteGrid g;
  std::vector<double> v;
};

}  // namespace

int main(int argc, char** argv) {
  double time_limit = 300, picard_time_limit = -1;
  std::string csv;
  std::vector<Grid> grids = {{41, 50}, {81, 100}, {161, 200}, {400, 500}};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--time-limit") && i + 1 < argc) time_limit = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--picard-time-limit") && i + 1 < argc) picard_time_limit = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc) csv = argv[++i];
    else if (!std::strcmp(argv[i], "--largest") && i + 2 < argc) {
      grids.back() = {static_cast<std::size_t>(std::atol(argv[i + 1])), static_cast<std::size_t>(std::atol(argv[i + 2]))};
      i += 2;
    } else {
      std::fprintf(stderr, "usage: %s [--time-limit S] [--picard-time-limit S] [--csv FILE] [--largest NY NZ]\n", argv[0]);
      return 2;
    }
  }
  std::sort(grids.begin(), grids.end(), [](const Grid& a, const Grid& b) { return a.ny * a.nz < b.ny * b.nz; });
  std::vector<Row> rows;
  for (const std::string law : {"local", "theta"}) {
    for (const Grid& gr : grids) {
      for (const auto& [m, sequenced] : {std::pair{Method::Newton, false}, std::pair{Method::Newton, true},
                                         std::pair{Method::Picard, false}, std::pair{Method::Picard, true}}) {
        if (sequenced && gr.ny < 41) continue;  // no coarser grid to start from
        ChuteProblem p;
        p.grid = ChuteGrid(gr.ny, gr.nz, 20.0, 20.0);
        p.tan_theta = 0.5;
        SolverOptions o;
        o.method = m;
        o.tolerance = 1e-8;
        o.record_energy = false;
        o.time_limit_seconds = m == Method::Picard && picard_time_limit >= 0 ? picard_time_limit : time_limit;
        o.max_iterations = m == Method::Picard ? 100000 : 500;
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpu_seconds();
        ChuteSolution s =
            sequenced ? solve_chute_sequenced(p, [&](const ChuteGrid& g) { return make_law(law, g); }, o)
                      : solve_chute(p, make_law(law, p.grid), o);
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double cpu = cpu_seconds() - c0;
        std::string name = method_name(m);
        if (sequenced) {
          name += " + sequencing (";
          for (const auto& l : s.coarse_levels) name += std::to_string(l.iterations) + " on " + std::to_string(l.ny) + ", ";
          name.resize(name.size() - 2);
          name += ")";
        }
        rows.push_back({law, name, gr, secs, cpu, s.history.back().change, 0, s.history.size(), s.factorizations,
                        s.converged, p.grid, std::move(s.v)});
        std::fprintf(stderr, "%s %s %zux%zu: %.2f s wall, %.3f s CPU, %zu iterations%s\n", law.c_str(), name.c_str(),
                     gr.ny, gr.nz, secs, cpu, rows.back().iterations, rows.back().converged ? "" : " (not converged)");
      }
    }
  }
  // Discretisation error against the finest Newton solution of the same law.
  for (Row& r : rows) {
    for (const Row& f : rows)
      if (f.law == r.law && f.method.rfind("newton", 0) == 0 && f.converged && f.grid.ny == grids.back().ny &&
          f.grid.nz == grids.back().nz)
        r.error = error_against(r.g, r.v, f.g, f.v);
  }
  std::printf("| law | grid (nodes) | method | CPU seconds | wall seconds | iterations (finest grid) | factorisations | "
              "converged | final change | error vs finest Newton |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows)
    std::printf("| %s | %zu x %zu | %s | %.3f | %.3f | %zu | %zu | %s | %.2e | %.2e |\n", r.law.c_str(), r.grid.ny,
                r.grid.nz, r.method.c_str(), r.cpu, r.seconds, r.iterations, r.factorizations,
                r.converged ? "yes" : "no", r.change, r.error);
  if (!csv.empty()) {
    std::ofstream o(csv);
    o << "law,ny,nz,method,seconds,cpu_seconds,iterations,factorizations,converged,final_change,error_vs_finest\n";
    // Units (docs/file-formats.md): text columns have none; seconds are wall-clock seconds, cpu_seconds the
    // process's CPU (user + system) during the solve.
    o << "# ,1,1,,s,s,1,1,1,1,1\n";
    for (const Row& r : rows)
      o << r.law << "," << r.grid.ny << "," << r.grid.nz << ",\"" << r.method << "\"," << r.seconds << "," << r.cpu
        << "," << r.iterations
        << "," << r.factorizations << "," << (r.converged ? 1 : 0) << "," << r.change << "," << r.error << "\n";
  }
  return 0;
}
