# Unit tests in tests/<module>/ (one test file per source file it tests), the
# tests of the programs through their command lines in tests/cli/<program
# family>/, shared helpers in tests/support/. One GoogleTest binary per
# folder; every *.cpp in it is a test file. ctest runs each TEST separately,
# named Suite.Test whatever the binary.
include(GoogleTest)

function(gr_test_binary name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    GR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GR_DEM_RUN="$<TARGET_FILE:dem-run>"
    GR_CG="$<TARGET_FILE:cg>"
    GR_FIT="$<TARGET_FILE:fit>"
    GR_FV_CHUTE="$<TARGET_FILE:fv-chute>"
    GR_FV_PLANAR="$<TARGET_FILE:fv-planar>"
    GR_THETA_CHECK="$<TARGET_FILE:theta-check>"
    GR_CMAKE="${CMAKE_COMMAND}")
  add_dependencies(${name} dem-run)
  add_dependencies(${name} cg fit fv-chute fv-planar theta-check)
  # GR_TEST_LABELS (set by the caller) labels every test of the binary.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${GR_TEST_LABELS}")
endfunction()

gr_test_binary(test_common common gr_common)
# The dump tests read back through coarsegrain/dump_reader (and write with dem/h5md_dump).
gr_test_binary(test_dem dem gr_dem gr_coarsegrain)
# Seeded fuzz tests and the kill -9 soak: `ctest -L fuzz`.
set(GR_TEST_LABELS fuzz)
gr_test_binary(test_fuzz fuzz gr_dem gr_coarsegrain)
unset(GR_TEST_LABELS)
gr_test_binary(test_coarsegrain coarsegrain gr_coarsegrain gr_dem)
find_package(nlohmann_json REQUIRED)
gr_test_binary(test_fit fit gr_fit nlohmann_json::nlohmann_json)
gr_test_binary(test_continuum continuum gr_continuum)

# The programs through their command lines: dem-run; cg, theta-check and the
# in-situ coarse-graining; fv-chute and fv-planar; the golden regression of
# dem-run, fit, fv-chute and fv-planar.
gr_test_binary(test_cli_dem_run cli/dem_run gr_dem gr_coarsegrain)
gr_test_binary(test_cli_coarsegrain cli/coarsegrain gr_coarsegrain)
gr_test_binary(test_cli_continuum cli/continuum gr_continuum)
gr_test_binary(test_cli_golden cli/golden gr_dem gr_coarsegrain nlohmann_json::nlohmann_json)

# The case files must be exactly what the generator makes from the paper's table.
add_test(NAME cases_match_generator
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/generate_cases.py --check)

add_subdirectory(workflow)
# The campaign on Snakemake, locally, resumed after SIGKILL, and on a real SLURM cluster (docs/campaign.md).
add_subdirectory(campaign)
# Client compatibility (MDAnalysis, ParaView) and HDF5 conventions: tests/clients/LAYOUT.md.
add_subdirectory(clients)
add_subdirectory(standalone)
