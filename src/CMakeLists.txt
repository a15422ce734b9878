# Scene geometry (bed curves, blockMesh writer) is its own small library so that the
# mesh side can be built and tested without the solver.
file(GLOB_RECURSE WCMPS_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wcmps/geometry/*.cpp)
add_library(wcmps_geometry STATIC ${WCMPS_GEOMETRY_SOURCES})
add_library(wcmps::geometry ALIAS wcmps_geometry)
set_target_properties(wcmps_geometry PROPERTIES EXPORT_NAME geometry)
target_include_directories(wcmps_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wcmps_geometry PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:wcmps_warnings>)

# The solver library: every other .cpp under wcmps/, so adding a physics file needs
# no edit here.
file(GLOB_RECURSE WCMPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wcmps/*.cpp)
list(FILTER WCMPS_SOURCES EXCLUDE REGEX "/wcmps/geometry/")
add_library(wcmps STATIC ${WCMPS_SOURCES})
add_library(wcmps::wcmps ALIAS wcmps)
target_include_directories(wcmps PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wcmps
  PUBLIC wcmps_geometry Eigen3::Eigen tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX Boost::headers
         VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  PRIVATE $<BUILD_INTERFACE:wcmps_warnings>)
# The sweeps' square roots as one instruction: without this GCC also tests each argument
# and would call the library to set errno for a negative one (never read; results equal).
target_compile_options(wcmps PRIVATE -fno-math-errno)
set_target_properties(wcmps PROPERTIES EXPORT_NAME wcmps)

file(GLOB_RECURSE WCMPS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(wcmps_app ${WCMPS_APP_SOURCES})
set_target_properties(wcmps_app PROPERTIES OUTPUT_NAME wcmps RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(wcmps_app PRIVATE wcmps Boost::program_options wcmps_warnings)

install(TARGETS wcmps wcmps_geometry EXPORT wcmpsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS wcmps_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY wcmps/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wcmps FILES_MATCHING PATTERN "*.hpp")
