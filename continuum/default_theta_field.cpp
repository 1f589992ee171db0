#include "continuum/default_theta_field.hpp"

#include <filesystem>
#include <system_error>

// Both directories come from continuum/CMakeLists.txt; a build without them
// (another build system) still finds the executable-relative copy.
#ifndef GR_DATA_BUILD_DIR
#define GR_DATA_BUILD_DIR ""
#endif
#ifndef GR_DATA_INSTALL_DIR
#define GR_DATA_INSTALL_DIR ""
#endif

namespace gr::continuum {

const char* const kDefaultThetaFieldName = "chute-tan0.5.lines.fields.h5";
const char* const kDefaultThetaFieldDescription =
    "the DEM line fields of the tan 0.5 inclined chute (results/inclined-chute/tan0.5, W = 20 d)";

std::vector<std::string> default_theta_field_candidates(const std::string& exe_dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  if (!exe_dir.empty())
    out.push_back((fs::path(exe_dir).parent_path() / "share" / "granular-rheology" / kDefaultThetaFieldName)
                      .lexically_normal()
                      .string());
  for (const char* dir : {GR_DATA_BUILD_DIR, GR_DATA_INSTALL_DIR}) {
    if (*dir == '\0') continue;
    const std::string p = (fs::path(dir) / kDefaultThetaFieldName).lexically_normal().string();
    bool seen = false;
    for (const auto& q : out) seen = seen || q == p;
    if (!seen) out.push_back(p);
  }
  return out;
}

std::optional<std::string> first_existing_file(const std::vector<std::string>& candidates) {
  for (const auto& c : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(c, ec)) return c;
  }
  return std::nullopt;
}

std::string executable_directory() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

}  // namespace gr::continuum
