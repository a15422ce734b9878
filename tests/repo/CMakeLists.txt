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

# No tracked file names a package archive (scripts/deps derives its deb-src entry from the
# machine's apt sources), and that derivation on apt folders the test makes.
add_test(NAME repo_no_archive_hosts
  COMMAND ${REPO_TEST_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/no_archive_hosts.sh ${PROJECT_SOURCE_DIR})
add_test(NAME repo_no_archive_hosts_self_test
  COMMAND ${REPO_TEST_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/no_archive_hosts.sh --self-test)
add_test(NAME repo_apt_sources
  COMMAND ${REPO_TEST_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/apt_sources.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo_no_archive_hosts repo_no_archive_hosts_self_test repo_apt_sources PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS repo)

# Every include in src/wcmps points down the layers (geometry, base, physics, boundaries,
# case, solver, io, run), so that a folder can be read and tested without the ones above.
add_test(NAME repo_include_layers
  COMMAND ${REPO_TEST_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/include_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME repo_include_layers_self_test
  COMMAND ${REPO_TEST_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/include_layers.sh --self-test)
set_tests_properties(repo_include_layers repo_include_layers_self_test PROPERTIES TIMEOUT 60 LABELS repo)
