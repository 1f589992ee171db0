#pragma once
// Reads the kept points (cut == 0) of coarse-grained fields files for the
// fits: dem-run run files and cg fields files (one layout: /fields/planar,
// /fields/lines), with the run's dimension, geometry and mu_p from /case
// (gr::coarsegrain::read_case_info).
#include <limits>
#include <string>
#include <vector>

#include "fit/collapse.hpp"

namespace gr::fit {

// The temperature datasets a fit can use (docs/rheology.md, "Which Theta"):
// the paper's (default), about the mean flow at each particle's centre, and
// that plus the collective variance of the plane velocity.
const std::vector<std::string>& theta_dataset_names();

struct FieldsInput {
  std::string theta_dataset = "Theta";  // which Theta the points carry (set before reading)
  // Points whose I is less certain than this (standard error / I) are left
  // out (set before reading; 0 = none left out). Not a cut of the paper: a
  // diagnostic for regions whose shear rate the averaging did not resolve
  // (docs/rheology.md, "Unresolved shear rates").
  double max_relative_I_error = 0;
  // Points with I outside [I_min, I_max] are left out (set before reading;
  // the default keeps every I). A diagnostic too: it asks what p the runs
  // give where they overlap in I, without the stretches that one geometry
  // covers alone (docs/rheology.md, "A range of I").
  double I_min = 0;
  double I_max = std::numeric_limits<double>::infinity();
  std::vector<RunInfo> runs;
  std::vector<RheologyPoint> points;
  std::vector<std::string> skipped;  // files, groups or points left out, with the reason
};

// Adds the file's points, with Theta from the dataset into.theta_dataset;
// throws InputError naming the file when it holds no coarse-grained fields,
// no case information, or not that Theta dataset. An unfinished dem-run run
// file is skipped (listed in `skipped`).
void read_fields_file(const std::string& path, FieldsInput& into);

// "3d-mup0.4" -> dimension 3, mu_p 0.4; throws InputError otherwise.
void parse_family(const std::string& family, int* dimension, double* mu_p);

// Only the runs (and their points) of one family, renumbered.
FieldsInput select_family(const FieldsInput& all, int dimension, double mu_p);

}  // namespace gr::fit
