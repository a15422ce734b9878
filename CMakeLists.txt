cmake_minimum_required(VERSION 3.25)
project(wcmps VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: the solver is useless at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(WCMPS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WCMPS_BUILD_COMPARE "Build the MPS/VOF comparison tool" ON)
option(WCMPS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WCMPS_BUILD_OPENFOAM_SOLVERS "Rebuild interFoam and potentialFoam from Debian's openfoam source package (foamCases/solvers)" ON)
option(WCMPS_FUZZ "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)
if(WCMPS_FUZZ)
  set(WCMPS_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for the library the target calls
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)  # and the header-only property_tree
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

# Warnings for our own code only; third-party headers come in as SYSTEM.
add_library(wcmps_warnings INTERFACE)
target_compile_options(wcmps_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(WCMPS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
add_subdirectory(src)
if(WCMPS_BUILD_COMPARE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/compare/CMakeLists.txt)
  add_subdirectory(compare)
endif()
if(WCMPS_BUILD_OPENFOAM_SOLVERS)
  add_subdirectory(foamCases/solvers)
endif()
if(WCMPS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WCMPS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Installed package: find_package(wcmps) gives wcmps::wcmps.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/wcmpsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/wcmpsConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wcmps)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wcmpsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wcmpsConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/wcmpsConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wcmps)
install(EXPORT wcmpsTargets NAMESPACE wcmps:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wcmps)
