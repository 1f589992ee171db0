# coarsegrain: particles to continuum fields (depends on common only; reads a
# ParticleFrame, never dem internals).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
add_library(gr_coarsegrain
  planar_series.cpp
  snapshot_bins.cpp
  planar_profiles.cpp
  time_statistics.cpp
  fields_file.cpp
  fields_checks.cpp
  block_jackknife.cpp
  line_series.cpp
  line_fields.cpp
  imposed_shear.cpp
)
# Eigen is PUBLIC: contact_stress.hpp, a public header, is written with it.
target_link_libraries(gr_coarsegrain PUBLIC gr_common Eigen3::Eigen PRIVATE PkgConfig::FFTW3)
target_sources(gr_coarsegrain PRIVATE dump_reader.cpp)

add_executable(cg apps/cg.cpp)
target_link_libraries(cg PRIVATE gr_coarsegrain fmt::fmt)
target_link_libraries(cg PRIVATE CLI11::CLI11)

# The Lees-Edwards check of the temperature definitions (docs/coarse-graining.md).
add_executable(theta-check apps/theta_check.cpp)
target_link_libraries(theta-check PRIVATE gr_coarsegrain fmt::fmt)
target_link_libraries(theta-check PRIVATE CLI11::CLI11)
