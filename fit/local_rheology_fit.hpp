#pragma once
// mu_loc(I), the local rheology of homogeneous flow, fitted to the points of
// the simple-shear (and Lees-Edwards) runs alone. The paper's form,
// mu_s + c I^(beta - gamma I^delta), has five parameters; the runs of one
// family give one cluster of points each (one wall speed, one I), so the
// form a fit may use is decided by how many distinct shear rates the runs
// have (runs whose median I lie within a factor kSameShearRate of each other
// count once: two seeds of one row are one cluster):
//   five or more        the paper's five-parameter form;
//   three or four       its gamma = 0 case mu_s + c I^beta (three parameters;
//                       five on three clusters made a curve with a maximum
//                       the data do not have, REPRODUCTION.md);
//   fewer               not fitted.
#include <optional>
#include <string>
#include <vector>

#include "fit/fields_input.hpp"
#include "fit/least_squares.hpp"
#include "fit/rheology.hpp"

namespace gr::fit {

struct LocalRheologyFit {
  std::size_t runs = 0;                      // homogeneous runs with points
  std::size_t shear_rates = 0;               // their distinct shear rates (clusters of I)
  std::string form;                          // the form fitted ("" if none)
  std::vector<std::string> parameter_names;  // of `form`, in fit.params order
  std::optional<FitResult> fit;
  std::optional<LocalRheology> law;          // the fit as the paper's form (gamma = 0 for the short one)
  std::string note;                          // why not fitted, or the starts that failed
};

// Fewest distinct shear rates for each form, and the ratio of median I
// below which two runs have the same one.
inline constexpr std::size_t kRatesForFullLocalForm = 5, kRatesForPowerLocalForm = 3;
inline constexpr double kSameShearRate = 1.25;

LocalRheologyFit fit_local_rheology(const FieldsInput& data);

}  // namespace gr::fit
