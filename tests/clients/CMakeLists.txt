# Client compatibility: our particle dumps must open in MDAnalysis and ParaView, and every
# HDF5 file must follow the conventions of tests/clients/LAYOUT.md.  Label: clients.
#
#   clients_reference_*  the Python prototype of LAYOUT.md (make_reference_dump.py) and the
#                        checks on it: these pass today and keep the checks honest.
#   clients_dem_run_*    the same checks on real dem-run output (a tiny 3D and 2D run with
#                        dumps); they pass once dem-run writes the LAYOUT.md layout.
# ParaView tests need pvpython (Debian: python3-paraview) and Xvfb; without them they are
# skipped (exit code 77).  Every test takes a few seconds.

set(GR_PYTHON /usr/bin/python3)  # Debian's python3: h5py, numpy, MDAnalysis
set(clients_src ${CMAKE_CURRENT_SOURCE_DIR})
set(clients_out ${CMAKE_CURRENT_BINARY_DIR})

# --- the prototype ------------------------------------------------------------------------
add_test(NAME clients_reference_dump
         COMMAND ${GR_PYTHON} ${clients_src}/make_reference_dump.py ${clients_out}/reference)
set_tests_properties(clients_reference_dump PROPERTIES
  FIXTURES_SETUP clients_reference LABELS clients TIMEOUT 60)

add_test(NAME clients_conventions_selftest
         COMMAND ${GR_PYTHON} ${clients_src}/selftest_h5_conventions.py ${clients_out}/selftest)
set_tests_properties(clients_conventions_selftest PROPERTIES LABELS clients TIMEOUT 60)

foreach(dim 3 2)
  set(stem ${clients_out}/reference/reference${dim}d.dump.h5)
  add_test(NAME clients_reference_dump_mdanalysis_${dim}d
           COMMAND ${GR_PYTHON} ${clients_src}/check_mdanalysis.py ${stem})
  add_test(NAME clients_reference_dump_paraview_${dim}d
           COMMAND ${clients_src}/run_pvpython.sh ${clients_src}/check_paraview.py ${stem}.xdmf ${stem})
  add_test(NAME clients_reference_dump_conventions_${dim}d
           COMMAND ${GR_PYTHON} ${clients_src}/check_h5_conventions.py ${stem})
  set_tests_properties(clients_reference_dump_mdanalysis_${dim}d
                       clients_reference_dump_paraview_${dim}d
                       clients_reference_dump_conventions_${dim}d
                       PROPERTIES FIXTURES_REQUIRED clients_reference LABELS clients TIMEOUT 120)
  set_tests_properties(clients_reference_dump_paraview_${dim}d PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# --- real dem-run output --------------------------------------------------------------------
# Tiny runs: 100 particles, 1 t0 of compaction, 4 outputs of 20 steps, a dump at every output.
file(MAKE_DIRECTORY ${clients_out}/dem-run)
set(clients_case_3d ${PROJECT_SOURCE_DIR}/cases/small/shear3d-small.ini)
set(clients_case_2d ${PROJECT_SOURCE_DIR}/cases/small/shear2d-small.ini)
foreach(dim 3 2)
  set(prefix ${clients_out}/dem-run/shear${dim}d)
  add_test(NAME clients_dem_run_${dim}d
           COMMAND $<TARGET_FILE:dem-run> --seed 1 ${clients_case_${dim}d}
                   --set system.n_particles=100 --set prepare.compaction_time=1
                   --set run.n_out=4 --set run.delta_n=20 --set output.dump_every=1
                   --threads 1 -q --overwrite -o ${prefix})
  set_tests_properties(clients_dem_run_${dim}d PROPERTIES
    FIXTURES_SETUP clients_dem_run_${dim}d LABELS clients TIMEOUT 120)

  add_test(NAME clients_dem_run_mdanalysis_${dim}d
           COMMAND ${GR_PYTHON} ${clients_src}/check_mdanalysis.py ${prefix}.dump.h5)
  add_test(NAME clients_dem_run_paraview_${dim}d
           COMMAND ${clients_src}/run_pvpython.sh ${clients_src}/check_paraview.py
                   ${prefix}.dump.h5.xdmf ${prefix}.dump.h5)
  add_test(NAME clients_dem_run_conventions_${dim}d
           COMMAND ${GR_PYTHON} ${clients_src}/check_h5_conventions.py
                   ${prefix}.run.h5 ${prefix}.dump.h5)
  # The dump alone (the run file's conventions belong to its writer; the test above checks both).
  add_test(NAME clients_dem_run_dump_conventions_${dim}d
           COMMAND ${GR_PYTHON} ${clients_src}/check_h5_conventions.py ${prefix}.dump.h5)
  set_tests_properties(clients_dem_run_mdanalysis_${dim}d
                       clients_dem_run_paraview_${dim}d
                       clients_dem_run_conventions_${dim}d
                       clients_dem_run_dump_conventions_${dim}d
                       PROPERTIES FIXTURES_REQUIRED clients_dem_run_${dim}d LABELS clients
                                  TIMEOUT 120)
  set_tests_properties(clients_dem_run_paraview_${dim}d PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# --- cg output: the fields layout (/case, /fields/planar, /fields/lines) ----------------------
# A fresh cg fields file of each kind must pass the conventions checker: planar fields from the
# tiny 2D run's dumps (the fixture above), line fields re-derived from the golden inclined-chute
# run's in-situ series.
file(MAKE_DIRECTORY ${clients_out}/cg)
add_test(NAME clients_cg_planar
         COMMAND $<TARGET_FILE:cg> ${clients_out}/dem-run/shear2d.run.h5 -o ${clients_out}/cg/planar.fields.h5)
set_tests_properties(clients_cg_planar PROPERTIES
  FIXTURES_REQUIRED clients_dem_run_2d FIXTURES_SETUP clients_cg_planar LABELS clients TIMEOUT 120)
add_test(NAME clients_cg_lines
         COMMAND $<TARGET_FILE:cg> ${PROJECT_SOURCE_DIR}/golden/dem/inclined3d.run.h5 --lines 20 20 --in-situ
                 -o ${clients_out}/cg/lines.fields.h5)
set_tests_properties(clients_cg_lines PROPERTIES FIXTURES_SETUP clients_cg_lines LABELS clients TIMEOUT 120)
foreach(kind planar lines)
  add_test(NAME clients_cg_conventions_${kind}
           COMMAND ${GR_PYTHON} ${clients_src}/check_h5_conventions.py ${clients_out}/cg/${kind}.fields.h5)
  set_tests_properties(clients_cg_conventions_${kind} PROPERTIES
    FIXTURES_REQUIRED clients_cg_${kind} LABELS clients TIMEOUT 120)
endforeach()
