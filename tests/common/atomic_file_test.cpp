// common/atomic_file.hpp: the up-front check that an output can be written
// where it is asked for (require_output_directory), which fit, cg, fv-chute
// and fv-planar make before their work.
#include "common/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

TEST(RequireOutputDirectory, AcceptsAnExistingDirectoryAndABareName) {
  const fs::path dir = fs::temp_directory_path() / "gr_require_output_ok";
  fs::create_directories(dir);
  EXPECT_NO_THROW(gr::require_output_directory((dir / "out.h5").string()));
  EXPECT_NO_THROW(gr::require_output_directory("out.h5"));  // the working directory
  fs::remove_all(dir);
}

TEST(RequireOutputDirectory, RefusesAMissingDirectoryOrAFileNamingIt) {
  const fs::path dir = fs::temp_directory_path() / "gr_require_output_bad";
  fs::remove_all(dir);
  try {
    gr::require_output_directory((dir / "sub" / "out.h5").string());
    FAIL() << "no IoError for a missing directory";
  } catch (const gr::IoError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "sub").string()), std::string::npos) << e.what();
  }
  fs::create_directories(dir);
  std::ofstream(dir / "plain") << "x";
  EXPECT_THROW(gr::require_output_directory((dir / "plain" / "out.h5").string()), gr::IoError);
  fs::remove_all(dir);
}

}  // namespace
