# dem: the discrete-element engine (library) and dem-run (a thin program).
add_library(gr_dem
  case_config.cpp
  particle_state.cpp
  pair_list.cpp
  thread_team.cpp
  work_split.cpp
  contact_forces.cpp
  insertion.cpp
  simulation.cpp
  planar_state.cpp
  observables.cpp
  run_series.cpp
  checkpoint.cpp
  h5md_dump.cpp
  run_driver.cpp
)
target_link_libraries(gr_dem PUBLIC gr_common OpenMP::OpenMP_CXX)

add_executable(dem-run apps/dem_run.cpp apps/progress_line.cpp apps/insitu_frame.cpp apps/insitu_planar.cpp apps/insitu_lines.cpp)
target_link_libraries(dem-run PRIVATE gr_dem gr_coarsegrain fmt::fmt)
target_link_libraries(dem-run PRIVATE CLI11::CLI11)
