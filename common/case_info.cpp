#include "common/case_info.hpp"

namespace gr {
namespace {

void text_dataset(h5::Location g, const std::string& name, const std::string& value, const std::string& description) {
  h5::write_string(g, name, value);
  const h5::Handle d = h5::open_dataset(g, name);
  h5::write_attribute(d.id(), "description", description);
}

}  // namespace

void write_case_group(h5::Location file, const CaseInfo& c) {
  const h5::Handle g = h5::ensure_group(file, kCaseGroup);
  text_dataset(g.id(), "text", c.text, "the case file as given to dem-run, verbatim (before --set overrides)");
  text_dataset(g.id(), "effective", c.effective,
               "every case key with its effective value (defaults and --set overrides applied), one 'key = value' "
               "a line, in the case file's units");
  h5::write_attribute(g.id(), "units", std::string(kCaseUnits));
  h5::write_attribute(g.id(), "source", c.source);
  h5::write_attribute(g.id(), "dem_version", c.dem_version);
  h5::write_attribute(g.id(), "seed", static_cast<long long>(c.seed));
  h5::write_attribute(g.id(), "dimension", static_cast<long long>(c.dimension));
  h5::write_attribute(g.id(), "geometry", c.geometry);
  h5::write_attribute(g.id(), "mu_p", c.mu_p);
  h5::write_attribute(g.id(), "Lx", c.Lx);
  const std::pair<const char*, const std::optional<double>*> optional[] = {
      {"Ly", &c.Ly},       {"P_wall", &c.P_wall},       {"V_wall", &c.V_wall},         {"G", &c.G},
      {"theta_deg", &c.theta_deg}, {"tan_theta", &c.tan_theta}, {"shear_rate", &c.shear_rate}};
  for (const auto& [name, value] : optional)
    if (value->has_value()) h5::write_attribute(g.id(), name, **value);
}

}  // namespace gr
