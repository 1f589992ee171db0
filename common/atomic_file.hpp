#pragma once
// Write-then-rename: outputs are written as "<path>.part" and renamed onto
// <path> only when complete, so a killed run never leaves a truncated file
// under the final name (docs/file-formats.md).
#include <cstdio>
#include <string>

#include "common/errors.hpp"

namespace gr {

inline std::string partial_name(const std::string& path) { return path + ".part"; }

inline void commit_partial(const std::string& path) {
  if (std::rename(partial_name(path).c_str(), path.c_str()) != 0) {
    throw IoError(path + ": cannot rename " + partial_name(path) + " into place");
  }
}

}  // namespace gr
