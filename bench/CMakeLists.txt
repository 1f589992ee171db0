# Programs, one per file and named after it: bench_dem_* are Google
# Benchmark programs over the DEM kernels; bench_chute_* time whole continuum
# solves (seconds each, so a plain program that prints a table); the others
# are helpers of the bench scripts (start_state_from_checkpoint: bench/vs_lammps.py;
# core_link_round_trip: the distance between two cores, printed beside
# two-thread timings).
find_package(Threads REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(name MATCHES "^bench_chute")
    target_link_libraries(${name} PRIVATE gr_continuum)
  elseif(name STREQUAL "core_link_round_trip")
    target_link_libraries(${name} PRIVATE Threads::Threads)
  else()
    target_link_libraries(${name} PRIVATE gr_dem benchmark::benchmark)
  endif()
endforeach()
