#pragma once
// Checks of a fields file (a dem-run run file or a cg output) before any
// reader uses it: the format version, and every profile
// dataset of /fields/planar and /fields/lines for shape, finiteness, sign
// and cut flags. The checksums themselves are verified by the HDF5 layer as
// each dataset is read. A violation is an IoError "FILE: damaged fields
// file: DATASET: what" (exit 4): the file was altered, not mistyped.
#include "common/hdf5_file.hpp"

namespace gr::coarsegrain {

// The root of an open fields file: checks the format and both field groups
// (whichever are present). Call it once, before reading the fields.
void check_fields_file(h5::Location file);

}  // namespace gr::coarsegrain
