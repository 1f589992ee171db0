# The repository is self-contained (docs/README.md): a clone in an empty
# folder builds and runs without anything beside it. Label: standalone.
add_test(NAME standalone_clone_builds_and_runs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clone_and_run.sh ${PROJECT_SOURCE_DIR} 2)
set_tests_properties(standalone_clone_builds_and_runs PROPERTIES LABELS standalone TIMEOUT 1200)
