# continuum: the finite-volume chute solver (depends on common and fit, for the
# Rheology type). CHOLMOD from Debian's libsuitesparse-dev (no CMake config).
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
add_library(gr_continuum
  spd_solver.cpp
  cross_section_operator.cpp
  viscosity_laws.cpp
  chute_energy.cpp
  chute_flow.cpp
  dem_section.cpp
  planar_predictor.cpp
)
target_include_directories(gr_continuum SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(gr_continuum PUBLIC gr_fit gr_coarsegrain gr_common PRIVATE ${CHOLMOD_LIBRARY})

add_executable(fv-chute apps/fv_chute.cpp)
target_link_libraries(fv-chute PRIVATE gr_continuum gr_fit fmt::fmt)
if(TARGET CLI11::CLI11)
  target_link_libraries(fv-chute PRIVATE CLI11::CLI11)
endif()

# fv-planar: the algebraic planar predictor (reads fields files through gr_coarsegrain).
add_executable(fv-planar apps/fv_planar.cpp)
target_link_libraries(fv-planar PRIVATE gr_continuum gr_coarsegrain gr_fit fmt::fmt)
if(TARGET CLI11::CLI11)
  target_link_libraries(fv-planar PRIVATE CLI11::CLI11)
endif()
