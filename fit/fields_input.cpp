#include "fit/fields_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "coarsegrain/fields_checks.hpp"
#include "common/file_seal.hpp"
#include "coarsegrain/fields_file.hpp"
#include "common/errors.hpp"
#include "common/hdf5_file.hpp"

namespace gr::fit {

const std::vector<std::string>& theta_dataset_names() {
  static const std::vector<std::string> names = {"Theta", "Theta_centre", "Theta_collective"};
  return names;
}

void parse_family(const std::string& family, int* dimension, double* mu_p) {
  int d = 0;
  double m = 0;
  char tail = 0;
  if (std::sscanf(family.c_str(), "%dd-mup%lf%c", &d, &m, &tail) != 2 || (d != 2 && d != 3) || !std::isfinite(m) ||
      m < 0)
    throw InputError("--family", 0, family, "expected DIMd-mupMU, for example 3d-mup0.4");
  *dimension = d;
  *mu_p = m;
}

void read_fields_file(const std::string& path, FieldsInput& into) {
  verify_seal(path, "fields file");  // before HDF5 parses a byte of it
  h5::File f(path, h5::Mode::ReadOnly);
  const h5::Location root = f.id();
  RunInfo run;
  run.source = path;
  const CaseInfo info = coarsegrain::read_case_info(root);
  coarsegrain::check_fields_file(root);  // format, shapes, finite values (checksums: on every read)
  run.geometry = info.geometry;
  run.dimension = info.dimension;
  run.mu_p = info.mu_p;

  // A dem-run run file is rewritten at every checkpoint: until the run has
  // finished its fields are partial averages, so they are left out.
  if (h5::exists(root, "run")) {
    h5::Handle g = h5::open_group(root, "run");
    if (h5::has_attribute(g.id(), "finished") && h5::read_integer_attribute(g.id(), "finished") == 0) {
      into.skipped.push_back(path + ": run not finished (partial fields of its last checkpoint)");
      return;
    }
  }
  const std::string& theta = into.theta_dataset;
  const auto& known = theta_dataset_names();
  if (std::find(known.begin(), known.end(), theta) == known.end())
    throw InputError("--theta", 0, theta, "not a Theta dataset (Theta, Theta_centre or Theta_collective)");
  int groups = 0;
  const std::size_t id = into.runs.size();
  for (const std::string g : {coarsegrain::kPlanarGroup, coarsegrain::kLinesGroup}) {
    if (!h5::exists(root, g + "/I")) continue;
    ++groups;
    if (!h5::exists(root, g + "/" + theta))
      throw InputError(path, 0, g,
                       "no dataset " + theta +
                           " (fields written before the centre temperature was stored, or line fields, which "
                           "hold only the paper's Theta): fit with --theta Theta, or recoarse-grain");
    const auto I = h5::read_array<double>(root, g + "/I"), mu = h5::read_array<double>(root, g + "/mu");
    const auto th = h5::read_array<double>(root, g + "/" + theta), phi = h5::read_array<double>(root, g + "/phi");
    const auto Ie = h5::read_array<double>(root, g + "/I_error"), mue = h5::read_array<double>(root, g + "/mu_error");
    const auto the = h5::read_array<double>(root, g + "/" + theta + "_error");
    const auto phie = h5::read_array<double>(root, g + "/phi_error");
    const auto cut = h5::read_array<std::uint8_t>(root, g + "/cut");
    for (const auto* v : {&mu, &th, &phi, &Ie, &mue, &the, &phie})
      if (v->size() != I.size()) throw InputError(path, 0, g, "datasets of different lengths");
    if (cut.size() != I.size()) throw InputError(path, 0, g, "datasets of different lengths");
    std::size_t kept = 0, unresolved = 0, out_of_range = 0;
    const double max_rel = into.max_relative_I_error;
    for (std::size_t k = 0; k < I.size(); ++k) {
      if (cut[k] != 0 || !(I[k] > 0 && mu[k] > 0 && th[k] > 0)) continue;
      if (max_rel > 0 && !(Ie[k] <= max_rel * I[k])) {
        ++unresolved;
        continue;
      }
      if (!(I[k] >= into.I_min && I[k] <= into.I_max)) {
        ++out_of_range;
        continue;
      }
      into.points.push_back(RheologyPoint{id, I[k], mu[k], th[k], phi[k], Ie[k], mue[k], the[k], phie[k]});
      ++kept;
    }
    if (unresolved > 0)
      into.skipped.push_back(path + ":" + g + ": " + std::to_string(unresolved) + " of " +
                             std::to_string(kept + unresolved + out_of_range) +
                             " kept points left out, I error above " + (std::ostringstream() << max_rel).str() + " I");
    if (out_of_range > 0)
      into.skipped.push_back(path + ":" + g + ": " + std::to_string(out_of_range) + " of " +
                             std::to_string(kept + unresolved + out_of_range) + " kept points left out, I outside [" +
                             (std::ostringstream() << into.I_min).str() + ", " +
                             (std::ostringstream() << into.I_max).str() + "]");
    if (kept == 0) into.skipped.push_back(path + ":" + g + ": every point is cut");
  }
  if (groups == 0)
    throw InputError(path, 0, "",
                     std::string("no coarse-grained fields (") + coarsegrain::kPlanarGroup + " or " +
                         coarsegrain::kLinesGroup + ")");
  into.runs.push_back(run);
}

FieldsInput select_family(const FieldsInput& all, int dimension, double mu_p) {
  FieldsInput out;
  out.theta_dataset = all.theta_dataset;
  out.max_relative_I_error = all.max_relative_I_error;
  out.I_min = all.I_min;
  out.I_max = all.I_max;
  std::vector<long> remap(all.runs.size(), -1);
  for (std::size_t r = 0; r < all.runs.size(); ++r) {
    const RunInfo& run = all.runs[r];
    if (run.dimension == dimension && std::fabs(run.mu_p - mu_p) < 1e-9) {
      remap[r] = static_cast<long>(out.runs.size());
      out.runs.push_back(run);
    } else {
      out.skipped.push_back(run.source + ": not in the family (" + std::to_string(run.dimension) + "D, mu_p = " +
                            std::to_string(run.mu_p) + ")");
    }
  }
  for (const auto& p : all.points) {
    if (remap[p.run] < 0) continue;
    RheologyPoint q = p;
    q.run = static_cast<std::size_t>(remap[p.run]);
    out.points.push_back(q);
  }
  out.skipped.insert(out.skipped.end(), all.skipped.begin(), all.skipped.end());
  return out;
}

}  // namespace gr::fit
