#pragma once
// The Theta field `fv-chute --mu-model theta` runs on when no --theta-file or
// --theta-constant is given: the committed DEM line fields of the tan 0.5
// chute (results/inclined-chute/tan0.5/lines.fields.h5), copied into the build
// tree's share/granular-rheology/ and installed beside the programs
// (continuum/CMakeLists.txt). Looked for, in order:
//   1. EXE_DIR/../share/granular-rheology/NAME (the build tree's
//      build/continuum/fv-chute and an installed PREFIX/bin/fv-chute alike,
//      so a moved install still finds its own copy);
//   2. the build tree's share/granular-rheology, compiled in;
//   3. the install location (CMAKE_INSTALL_FULL_DATADIR/granular-rheology), compiled in.
#include <optional>
#include <string>
#include <vector>

namespace gr::continuum {

// The file's name in share/granular-rheology/.
extern const char* const kDefaultThetaFieldName;
// What the field is, for messages and the output's attributes.
extern const char* const kDefaultThetaFieldDescription;

// The candidate paths in the order above, for an executable in exe_dir
// (empty: no executable-relative candidate).
std::vector<std::string> default_theta_field_candidates(const std::string& exe_dir);

// The first candidate that is a regular file.
std::optional<std::string> first_existing_file(const std::vector<std::string>& candidates);

// The directory of the running executable (/proc/self/exe), or "" if unknown.
std::string executable_directory();

}  // namespace gr::continuum
