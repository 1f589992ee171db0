cmake_minimum_required(VERSION 3.25)
project(granular_rheology VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the DEM is useless at -O0 and a user who types `cmake ..`
# should get the fast, deterministic build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Determinism contract (docs/dem-model.md): no fused multiply-add contraction and
# never -ffast-math, so the same binary gives the same bytes for any threads.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)
# sqrt without errno: the same correctly rounded values, but no library call
# on the error path, so that loops with a square root can be vectorised.
add_compile_options(-fno-math-errno)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# The DEM's contact loops are written for the vectoriser (dem/contact_forces.cpp):
# compiled for the build machine's vector width they run several contacts per
# instruction. The values do not depend on the width (no contraction, no
# reassociation, IEEE sqrt and division in every lane), only the speed does.
set(GR_ARCH "native" CACHE STRING "-march= for the build (native: the build machine's CPU; empty: the compiler's default)")
if(GR_ARCH)
  add_compile_options(-march=${GR_ARCH})
endif()

option(GR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(fmt REQUIRED)
# Header-only (Debian's libcli11-dev); common/command_line.hpp includes it, so
# without it nothing builds: say so at configure time.
find_package(CLI11 REQUIRED CONFIG)
# Header-only (Debian's libeigen3-dev): the coarse-graining's 3 x 3 tensor algebra.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The version string stamped into every output file (docs/file-formats.md), taken
# from git at every build, not only at configure time.
set(GR_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/common/version.hpp)
add_custom_target(gr_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${GR_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/common/make_version.cmake
  BYPRODUCTS ${GR_VERSION_HEADER}
  COMMENT "Stamping the git version")

# Libraries, in dependency order: common <- coarsegrain, common <- dem (dem-run links both).
add_subdirectory(common)
add_subdirectory(coarsegrain)
add_subdirectory(dem)
add_subdirectory(fit)
add_subdirectory(continuum)

if(GR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(GR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
