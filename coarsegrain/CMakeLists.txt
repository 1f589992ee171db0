# coarsegrain: particles to continuum fields (depends on common only; reads a
# ParticleFrame, never dem internals).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
add_library(gr_coarsegrain
  planar_series.cpp
  planar_profiles.cpp
  time_statistics.cpp
  fields_file.cpp
)
target_link_libraries(gr_coarsegrain PUBLIC gr_common PRIVATE PkgConfig::FFTW3)
