#pragma once
// Runs the HDF5 conventions checker (tests/clients/check_h5_conventions.py,
// docs/file-formats.md "Conventions for every file") on output files, and the
// CSV header check: a line of column names, then a `#` line of as many units.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/subprocess.hpp"

namespace gr::testing {

// Exit code 0 when every dataset outside the ignored prefixes (e.g. "/fields")
// follows the conventions; the checker's report is in .out.
inline ProcessResult check_h5_conventions(const std::vector<std::string>& files,
                                          const std::vector<std::string>& ignore,
                                          const std::filesystem::path& cwd) {
  std::vector<std::string> argv = {"/usr/bin/python3",
                                   std::string(GR_SOURCE_DIR) + "/tests/clients/check_h5_conventions.py"};
  for (const auto& p : ignore) argv.insert(argv.end(), {"--ignore", p});
  argv.insert(argv.end(), files.begin(), files.end());
  return run_process(argv, cwd);
}

inline std::size_t csv_fields(const std::string& line) {
  std::size_t n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) ++n;
  }
  return n;
}

// The first two lines of a CSV: names, then "# " and one unit per column.
inline void expect_csv_units_line(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string names, units;
  ASSERT_TRUE(std::getline(in, names)) << path;
  ASSERT_TRUE(std::getline(in, units)) << path;
  ASSERT_EQ(units.rfind("# ", 0), 0u) << path << ": second line is not a `# ` units line: " << units;
  EXPECT_EQ(csv_fields(units.substr(2)), csv_fields(names)) << path << ":\n" << names << "\n" << units;
  EXPECT_EQ(names.find('#'), std::string::npos) << path;
}

}  // namespace gr::testing
