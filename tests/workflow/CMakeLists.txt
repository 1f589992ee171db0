# Smoke tests of the figure scripts in workflow/ (label `workflow`): each runs one
# script on committed inputs, or on fv-planar / fv-chute output that the fixture
# workflow_fv_outputs makes from golden data, with /usr/bin/python3 and
# MPLBACKEND=Agg, writing its PNG into a fresh folder under this build folder;
# check_png.py fails the test when the script exits non-zero or the PNG is
# missing, not a PNG, at most 200 px a side or blank. Seconds each.
#   ctest --test-dir build -L workflow --output-on-failure
set(py /usr/bin/python3)
set(wf ${PROJECT_SOURCE_DIR}/workflow)
set(src ${PROJECT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_png.py)
set(fv ${out}/fv_outputs)

# gr_figure_test(NAME SCRIPT ARGS...): runs workflow/SCRIPT ARGS... -o DIR/NAME.png
# in the fresh DIR = build/tests/workflow/NAME and checks the PNG.
function(gr_figure_test name script)
  add_test(NAME workflow_${name}
           COMMAND ${py} ${check} --fresh ${out}/${name} --expect ${name}.png --
                   ${py} ${wf}/${script} ${ARGN} -o ${out}/${name}/${name}.png)
  set_tests_properties(workflow_${name} PROPERTIES LABELS workflow TIMEOUT 60 ENVIRONMENT MPLBACKEND=Agg)
endfunction()

# plot_fields.py: dem-run run files (walled 2D/3D, chute, periodic-z Lees-Edwards)
# and cg fields files of each planar geometry.
foreach(run shear2d shear3d chute2d lees-edwards3d)
  gr_figure_test(plot_fields_${run} plot_fields.py ${src}/golden/dem/${run}.run.h5)
endforeach()
foreach(fields S3-03-2d-mup0.4-simple_shear S3-16-2d-mup0.4-shear_gravity S3-19-2d-mup0.4-chute-theta90)
  string(REGEX REPLACE "^S3-[0-9]+-2d-mup0.4-" "" geometry ${fields})
  gr_figure_test(plot_fields_fit_${geometry} plot_fields.py ${src}/golden/fit/${fields}.seed1.fields.h5)
endforeach()

gr_figure_test(plot_rheology plot_rheology.py ${src}/golden/fit/rheology.json)

gr_figure_test(plot_planar_prediction_shear_gravity plot_planar_prediction.py
               ${src}/golden/continuum/planar_shear_gravity.h5)
gr_figure_test(plot_planar_prediction_chute plot_planar_prediction.py ${src}/golden/continuum/planar_chute.h5)

foreach(slope tan0.5 tan0.6)
  set(dir ${src}/results/inclined-chute/${slope})
  gr_figure_test(plot_chute_comparison_${slope} plot_chute_comparison.py
                 --theta ${dir}/chute_theta.h5 --local ${dir}/chute_local.h5 --nonlocal ${dir}/chute_nonlocal.h5)
endforeach()

gr_figure_test(plot_chute_collapse plot_chute_collapse.py
               ${src}/results/inclined-chute/tan0.5/lines.fields.h5 ${src}/results/inclined-chute/tan0.6/lines.fields.h5)
# A dem-run run file (/fields/lines); the golden run is too short to keep a point.
gr_figure_test(plot_chute_collapse_run_file plot_chute_collapse.py ${src}/golden/dem/inclined3d.run.h5)

gr_figure_test(plot_convergence plot_convergence.py ${src}/golden/continuum/chute_local.h5
               ${src}/golden/continuum/chute_local_picard.h5 ${src}/golden/continuum/chute_theta.h5)

gr_figure_test(plot_chute_solvers plot_chute_solvers.py ${src}/bench/chute_solvers.csv)

# The same scripts on what today's fv-planar and fv-chute write.
add_test(NAME workflow_fv_outputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_fv_outputs.sh ${fv}
                 $<TARGET_FILE:fv-planar> $<TARGET_FILE:fv-chute>)
set_tests_properties(workflow_fv_outputs PROPERTIES LABELS workflow TIMEOUT 60 FIXTURES_SETUP workflow_fv)
gr_figure_test(plot_planar_prediction_fresh plot_planar_prediction.py ${fv}/planar_chute.h5)
gr_figure_test(plot_chute_comparison_fresh plot_chute_comparison.py
               --theta ${fv}/chute_theta.h5 --local ${fv}/chute_local.h5)
gr_figure_test(plot_convergence_fresh plot_convergence.py ${fv}/chute_theta.h5 ${fv}/chute_local.h5)
set_tests_properties(workflow_plot_planar_prediction_fresh workflow_plot_chute_comparison_fresh
                     workflow_plot_convergence_fresh PROPERTIES FIXTURES_REQUIRED workflow_fv)

# compare_chute.sh end to end on the golden inclined-chute run: cg lines, fv-chute
# under both laws, plot_chute_comparison.py. It finds the programs under the build
# folder it is given.
add_test(NAME workflow_compare_chute
         COMMAND ${py} ${check} --fresh ${out}/compare_chute --expect chute_comparison.png --
                 bash ${wf}/compare_chute.sh ${src}/golden/dem/inclined3d.run.h5 ${out}/compare_chute
                 ${CMAKE_BINARY_DIR})
set_tests_properties(workflow_compare_chute PROPERTIES LABELS workflow TIMEOUT 60 ENVIRONMENT MPLBACKEND=Agg)

# workflow/Snakefile on one tiny run, then plot_fields.py on its kept fields file.
add_test(NAME workflow_snakefile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/snakefile_smoke.sh ${out}/snakefile ${CMAKE_BINARY_DIR})
set_tests_properties(workflow_snakefile PROPERTIES LABELS workflow TIMEOUT 120 ENVIRONMENT MPLBACKEND=Agg)

# The slope sweep figure (workflow/chute_sweep.sh) on its committed sweeps and the DEM chute's points.
gr_figure_test(plot_chute_sweep plot_chute_sweep.py
               --sweep ${src}/results/inclined-chute/sweep/sweep-local.h5
               --sweep ${src}/results/inclined-chute/sweep/sweep-nonlocal.h5
               --dem ${src}/results/inclined-chute/tan0.5 --dem ${src}/results/inclined-chute/tan0.6)

# shortcut_sensitivity.py (REPRODUCTION.md, "What was reduced"): a made-up bias
# undone on the golden fit files' simple-shear rows changes the fit, and the
# corrected copies hold exactly the originals divided by the ratios.
add_test(NAME workflow_shortcut_sensitivity
         COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/check_shortcut_sensitivity.py ${wf}/shortcut_sensitivity.py
                 ${PROJECT_BINARY_DIR} ${out}/shortcut_sensitivity ${src}/golden/fit)
set_tests_properties(workflow_shortcut_sensitivity PROPERTIES LABELS workflow TIMEOUT 300)

# pairwise_p.py (REPRODUCTION.md, "Which pairs of rows disagree about p"): on made-up
# points that collapse exactly with p = 0.15, every pair of groups and every
# group against the rest gives 0.15 back, a homogeneous cluster off its
# window's centre included; a file without the fit's columns is refused.
add_test(NAME workflow_pairwise_p
         COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/check_pairwise_p.py ${wf}/pairwise_p.py ${out}/pairwise_p)
set_tests_properties(workflow_pairwise_p PROPERTIES LABELS workflow TIMEOUT 60 ENVIRONMENT MPLBACKEND=Agg)

# contact_stiffness.py (cases/README.md, kappa): a made-up profile whose base
# carries P = 8 gives kappa / P_max = 1250 at kappa = 1e4, a wall's contact
# spike left out; a file that is not a fields file is refused with exit 2.
add_test(NAME workflow_contact_stiffness
         COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/check_contact_stiffness.py ${wf}/contact_stiffness.py ${out}/contact_stiffness)
set_tests_properties(workflow_contact_stiffness PROPERTIES LABELS workflow TIMEOUT 60)

# plot_stiffness_bias.py (cases/README.md, kappa): a made-up report whose
# stiff run is 2x and 4/3x colder and 2% more frictional gives those ratios
# back, leaves a soft-only row out, and refuses a report with no pair.
add_test(NAME workflow_stiffness_bias
         COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/check_stiffness_bias.py ${wf}/plot_stiffness_bias.py ${out}/stiffness_bias)
set_tests_properties(workflow_stiffness_bias PROPERTIES LABELS workflow TIMEOUT 60 ENVIRONMENT MPLBACKEND=Agg)

# price_shortcuts.py adopt (docs/speed-accuracy.md, "Shortcuts"): a made-up
# campaign fields file that is the kappa = 1e5 variant of S3-18 is adopted
# (fields copied, no measured cost); offered as 3e4 or under seed 2 it is
# refused with exit 2 naming the key, and nothing is written.
add_test(NAME workflow_shortcut_adopt
         COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/check_shortcut_adopt.py ${wf}/price_shortcuts.py ${out}/shortcut_adopt)
set_tests_properties(workflow_shortcut_adopt PROPERTIES LABELS workflow TIMEOUT 60)

# price_shortcuts.py's rigid-limit fit q = q_rigid + C kappa^-b: made-up
# values give q_rigid, C and b back, and a flat q has no soft part.
add_test(NAME workflow_rigid_limit_fit
         COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/check_rigid_limit_fit.py ${wf})
set_tests_properties(workflow_rigid_limit_fit PROPERTIES LABELS workflow TIMEOUT 60)

# rigid_limit.py: made-up runs at kappa 1e4 and 1e5 whose Theta is
# Theta_rigid + C kappa^-1/2 give Theta_rigid back, soft-dominated planes
# are left out, and a pair that differs in Lx is refused (exit 2).
add_test(NAME workflow_rigid_limit
         COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/check_rigid_limit.py ${wf}/rigid_limit.py ${out}/rigid_limit)
set_tests_properties(workflow_rigid_limit PROPERTIES LABELS workflow TIMEOUT 60)

# rigid_limit_family.sh (results/reduced-2d-mup0.*-stiff/rigid-limit/): a row
# with no fields file or two, a missing file and too few arguments each get
# exit 2 with a message, before anything is written; stiff_against_soft.sh
# refuses the same rows.
add_test(NAME workflow_rigid_limit_family_usage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_rigid_limit_family_usage.sh ${wf}/rigid_limit_family.sh ${out}/rigid_limit_family)
set_tests_properties(workflow_rigid_limit_family_usage PROPERTIES LABELS workflow TIMEOUT 60)

# rigid_inputs.sh (the headline's rigid-limit inputs, workflow/headline.sh): the
# same refusals as rigid_limit_family.sh (it reads its runs through pair_groups.sh),
# and from made-up runs at two stiffnesses the rigid copy, its table, figure and
# inputs.txt; a refused call leaves the folder of a good one as it was.
add_test(NAME workflow_rigid_inputs_usage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_rigid_limit_family_usage.sh ${wf}/rigid_inputs.sh ${out}/rigid_inputs_usage)
set_tests_properties(workflow_rigid_inputs_usage PROPERTIES LABELS workflow TIMEOUT 60)
add_test(NAME workflow_rigid_inputs
         COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/check_rigid_inputs.py ${wf}/rigid_inputs.sh ${out}/rigid_inputs)
set_tests_properties(workflow_rigid_inputs PROPERTIES LABELS workflow TIMEOUT 60)

# total_shear_cut.py (REPRODUCTION.md, the headline): the kept planes below a
# total shear are left out (temperatures 0), the rest and the cut flags kept;
# a file without cg's averaging_time is refused with exit 2, nothing written.
add_test(NAME workflow_total_shear_cut
         COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/check_total_shear_cut.py ${wf}/total_shear_cut.py ${out}/total_shear_cut)
set_tests_properties(workflow_total_shear_cut PROPERTIES LABELS workflow TIMEOUT 60)
