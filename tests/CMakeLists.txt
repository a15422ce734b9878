find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per library; each globs its folder of tests/wcmps and the
# folders below it, so a new test file needs no edit here. The folders follow
# src/wcmps's: a source's tests are test_<source name>.cpp in the folder of the same
# name; tests of whole scenes, test_<scene>.cpp, sit at the top. EXCLUDE: folders that
# another executable takes. Tests that run the driver get its path and the source tree
# through compile definitions.
function(wcmps_test_area name dir lib)
  cmake_parse_arguments(PARSE_ARGV 3 area "" "" "EXCLUDE")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  foreach(folder IN LISTS area_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${folder}/")
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  # the shared helpers (test_support.hpp, ...) by name from every folder
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
  target_link_libraries(${name} PRIVATE ${lib} GTest::gtest GTest::gtest_main wcmps_warnings ${area_UNPARSED_ARGUMENTS})
  target_compile_definitions(${name} PRIVATE
    WCMPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WCMPS_BINARY_DIR="${PROJECT_BINARY_DIR}"
    WCMPS_EXE="${PROJECT_BINARY_DIR}/bin/wcmps")
  if(lib STREQUAL "wcmps")
    add_dependencies(${name} wcmps_app)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

wcmps_test_area(wcmps_tests wcmps wcmps EXCLUDE geometry)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/serial_tests.cmake)
wcmps_test_area(geometry_tests wcmps/geometry wcmps_geometry)
if(WCMPS_BUILD_COMPARE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/compare/CMakeLists.txt)
  add_subdirectory(compare)
endif()
add_subdirectory(foam)
add_subdirectory(study)
add_subdirectory(repo)

# A tiny consumer project built against the installed tree (find_package(wcmps)).
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
