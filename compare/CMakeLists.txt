# mpsvof-compare: the MPS/VOF comparison tool. Uses VTK, toml++ and Boost but not
# the wcmps library (only the header-only kernel in src/wcmps/kernel.hpp), so it
# builds while the solver is in pieces.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(mpsvof_compare LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(tomlplusplus 3 REQUIRED)
endif()

find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOGeometry FiltersCore)
# The top level found VTK first, so the VTK:: targets live in its scope and CMake
# resolves their link interfaces there; the third-party targets that this second
# find_package brought in (JsonCpp for IOGeometry) must be visible there too.
foreach(dep IN ITEMS JsonCpp::JsonCpp)
  if(TARGET ${dep})
    get_target_property(is_global ${dep} IMPORTED_GLOBAL)
    if(NOT is_global)
      set_target_properties(${dep} PROPERTIES IMPORTED_GLOBAL TRUE)
    endif()
  endif()
endforeach()
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
# The plot script's interpreter (the default of --python): the project's Python
# (cmake/WcmpsPython.cmake), named even where it is not found; -DMPSVOF_PYTHON=... sets
# another for this tool alone.
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/WcmpsPython.cmake)
if(NOT MPSVOF_PYTHON)
  if(WCMPS_PYTHON)
    set(MPSVOF_PYTHON "${WCMPS_PYTHON}")
  else()
    set(MPSVOF_PYTHON "${WCMPS_PYTHON_PATH}")
  endif()
endif()

file(GLOB MPSVOF_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER MPSVOF_CORE_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(mpsvof_compare_core STATIC ${MPSVOF_CORE_SOURCES})
target_include_directories(mpsvof_compare_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)  # wcmps/kernel.hpp, header only
target_link_libraries(mpsvof_compare_core
  PUBLIC VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOGeometry VTK::FiltersCore
         tomlplusplus::tomlplusplus)
if(TARGET wcmps_warnings)
  target_link_libraries(mpsvof_compare_core PRIVATE wcmps_warnings)
else()
  target_compile_options(mpsvof_compare_core PRIVATE -Wall -Wextra -Wpedantic)
endif()

add_executable(mpsvof-compare src/main.cpp)
set_target_properties(mpsvof-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(mpsvof-compare PRIVATE mpsvof_compare_core Boost::program_options)
if(TARGET wcmps_warnings)
  target_link_libraries(mpsvof-compare PRIVATE wcmps_warnings)
endif()
target_compile_definitions(mpsvof-compare PRIVATE
  MPSVOF_PYTHON="${MPSVOF_PYTHON}"
  MPSVOF_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_compare.py")
vtk_module_autoinit(TARGETS mpsvof-compare MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                    VTK::IOGeometry VTK::FiltersCore)
