# The campaign on Snakemake (label `campaign`; docs/campaign.md, "Tests"): the
# quick preset run uninterrupted (fixture campaign_reference), then killed and
# resumed (after SIGKILL and after SIGTERM), continued on a "fresh clone" from the checkpoints kept in results/,
# redone from the committed fields alone, and through a real single-node SLURM
# cluster started by the test. Each uses both cores (PROCESSORS 2).
#   ctest --test-dir build -L campaign --output-on-failure
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR})

function(gr_campaign_test name script)
  add_test(NAME campaign_${name} COMMAND bash ${dir}/${script} ${out}/${name} ${CMAKE_BINARY_DIR} ${ARGN})
  set_tests_properties(campaign_${name} PROPERTIES LABELS campaign TIMEOUT 400 PROCESSORS 2)
endfunction()

gr_campaign_test(reference reference.sh)
set_tests_properties(campaign_reference PROPERTIES FIXTURES_SETUP campaign_ref)
foreach(t resume_sigkill resume_sigterm kept_checkpoint slurm_cluster)
  gr_campaign_test(${t} ${t}.sh ${out}/reference)
  set_tests_properties(campaign_${t} PROPERTIES FIXTURES_REQUIRED campaign_ref)
endforeach()
set_tests_properties(campaign_slurm_cluster PROPERTIES SKIP_RETURN_CODE 77)
gr_campaign_test(from_results from_results.sh)
gr_campaign_test(presets presets.sh)
