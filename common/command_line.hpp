#pragma once
// Command-line parsing shared by every program: CLI11 parses, --help and
// --version are answered with exit code 0, and a parse error becomes the
// bad-input exit code. Header-only so that only the programs need CLI11.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "common/errors.hpp"
#include "common/version.hpp"

namespace gr {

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
