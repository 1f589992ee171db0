# continuum: the finite-volume chute solver (depends on common and fit, for the
# Rheology type). CHOLMOD from Debian's libsuitesparse-dev (no CMake config),
# called through Eigen's CholmodSupport; Eigen is PUBLIC: spd_solver.hpp, a
# public header, holds the matrices as Eigen::SparseMatrix.
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
add_library(gr_continuum
  spd_solver.cpp
  grid_ordering.cpp
  cross_section_operator.cpp
  viscosity_laws.cpp
  chute_energy.cpp
  chute_flow.cpp
  mirror_fold.cpp
  dem_section.cpp
  planar_predictor.cpp
  default_theta_field.cpp
  slope_list.cpp
  chute_sweep.cpp
  fluidity_operator.cpp
  nonlocal_fluidity.cpp
)
target_include_directories(gr_continuum SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(gr_continuum PUBLIC gr_fit gr_coarsegrain gr_common Eigen3::Eigen
                                   PRIVATE ${CHOLMOD_LIBRARY} fmt::fmt OpenMP::OpenMP_CXX)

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

# The default Theta field of `fv-chute --mu-model theta` (default_theta_field.hpp):
# the committed DEM line fields of the tan 0.5 chute, copied into the build
# tree's share/granular-rheology/ (the install layout, so the build tree's
# programs find it beside them) and installed with the programs.
include(GNUInstallDirs)
set(GR_DEFAULT_THETA_SOURCE ${PROJECT_SOURCE_DIR}/results/inclined-chute/tan0.5/lines.fields.h5)
set(GR_DEFAULT_THETA_NAME chute-tan0.5.lines.fields.h5)
set(GR_DATA_BUILD_DIR ${PROJECT_BINARY_DIR}/share/granular-rheology)
set(GR_DATA_INSTALL_DIR ${CMAKE_INSTALL_FULL_DATADIR}/granular-rheology)
add_custom_command(OUTPUT ${GR_DATA_BUILD_DIR}/${GR_DEFAULT_THETA_NAME}
  COMMAND ${CMAKE_COMMAND} -E copy ${GR_DEFAULT_THETA_SOURCE} ${GR_DATA_BUILD_DIR}/${GR_DEFAULT_THETA_NAME}
  DEPENDS ${GR_DEFAULT_THETA_SOURCE}
  COMMENT "Copying the default Theta field into the build tree")
add_custom_target(gr_continuum_data ALL DEPENDS ${GR_DATA_BUILD_DIR}/${GR_DEFAULT_THETA_NAME})
add_dependencies(fv-chute gr_continuum_data)
target_compile_definitions(gr_continuum PRIVATE GR_DATA_BUILD_DIR="${GR_DATA_BUILD_DIR}"
                                                 GR_DATA_INSTALL_DIR="${GR_DATA_INSTALL_DIR}")

install(TARGETS fv-chute fv-planar RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${GR_DEFAULT_THETA_SOURCE} DESTINATION ${CMAKE_INSTALL_DATADIR}/granular-rheology
        RENAME ${GR_DEFAULT_THETA_NAME})
