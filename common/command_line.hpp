#pragma once
// Command-line parsing shared by every program: CLI11 parses, --help and
// --version are answered with exit code 0, and a parse error becomes the
// bad-input exit code. Header-only so that only the programs need CLI11.
#include <CLI/CLI.hpp>

#include <cmath>
#include <optional>
#include <string>

#include "common/errors.hpp"
#include "common/version.hpp"

namespace gr {

// A numeric option must be a finite number: CLI11's PositiveNumber and Range
// let NaN through (every comparison with NaN is false) and accept inf.
inline const CLI::Validator kFinite(
    [](std::string& text) -> std::string {
      double v = 0;
      if (!CLI::detail::lexical_cast(text, v)) return "'" + text + "' is not a number";
      if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
      return {};
    },
    "FINITE");

// Returns the exit code to return at once, or nullopt to go on.
inline std::optional<int> parse_command_line(CLI::App& app, const std::string& program, int argc, char** argv) {
  app.set_version_flag("--version", program + " " + kVersion + " (" + kGitDescribe + ")",
                       "print the version, then exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace gr
