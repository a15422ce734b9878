# Tests of mpsvof-compare: unit tests of its pieces, and end-to-end runs of the
# tool on synthetic data written by the tests themselves (a particle lattice as
# .vtp + .pvd, an OpenFOAM case meshed by /usr/bin/blockMesh with analytic fields).
if(NOT TARGET mpsvof_compare_core)
  return()  # the tool is switched off (WCMPS_BUILD_COMPARE=OFF)
endif()

file(GLOB COMPARE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(compare_tests ${COMPARE_TEST_SOURCES})
target_link_libraries(compare_tests PRIVATE mpsvof_compare_core GTest::gtest GTest::gtest_main)
if(TARGET wcmps_warnings)
  target_link_libraries(compare_tests PRIVATE wcmps_warnings)
endif()
find_program(COMPARE_TEST_BLOCKMESH blockMesh PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT COMPARE_TEST_BLOCKMESH)
  set(COMPARE_TEST_BLOCKMESH /usr/bin/blockMesh)
endif()
target_compile_definitions(compare_tests PRIVATE
  MPSVOF_EXE="$<TARGET_FILE:mpsvof-compare>"
  MPSVOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MPSVOF_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  MPSVOF_BLOCKMESH="${COMPARE_TEST_BLOCKMESH}")
add_dependencies(compare_tests mpsvof-compare)
gtest_discover_tests(compare_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS compare)
