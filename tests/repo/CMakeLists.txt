# The repository holds everything it names: no tracked file may point at a path outside the
# checkout (a workplace folder, ../shared, the method by its old name). Skipped (exit 77,
# shown as "Skipped" by ctest) where the source tree is not a git checkout.
find_program(REPO_TEST_BASH bash REQUIRED)
add_test(NAME repo_no_outside_paths
  COMMAND ${REPO_TEST_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/no_outside_paths.sh ${PROJECT_SOURCE_DIR})
add_test(NAME repo_no_outside_paths_self_test
  COMMAND ${REPO_TEST_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/no_outside_paths.sh --self-test)
set_tests_properties(repo_no_outside_paths repo_no_outside_paths_self_test PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS repo)
