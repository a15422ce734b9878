# interFoam (VOF) cases of foamCases/: generated meshes up to date, every mesh builds and
# passes checkMesh, short coarse runs of the dam break and the smallest spillway end cleanly
# and conserve water. OpenFOAM v1912 is Debian's 'openfoam' package; without it the OpenFOAM
# tests report "skipped" (exit 77). foam_test.sh says what each test does.
set(FOAM_TEST ${CMAKE_CURRENT_SOURCE_DIR}/foam_test.sh)
set(FOAM_CASES ${PROJECT_SOURCE_DIR}/foamCases)

# The committed blockMeshDicts equal what the geometry module writes now (needs the driver:
# run ctest after building, e.g. scripts/test or 'cmake --build build').
add_test(NAME foam_blockMeshDicts_current
  COMMAND bash ${FOAM_TEST} dicts ${FOAM_CASES} $<TARGET_FILE:wcmps_app>)

foreach(case damBreak ogee45_H100 ogee45_H133 ogee45_Hd ogee60_H075 ogee60_H100 ogee60_H150 ogee60_Hd
             curvedBed_q1115 curvedBed_q0375 ogee60_H075_lean ogee60_H100_lean ogee60_Hd_lean)
  add_test(NAME foam_mesh_${case} COMMAND bash ${FOAM_TEST} mesh ${FOAM_CASES} ${case})
  set_tests_properties(foam_mesh_${case} PROPERTIES TIMEOUT 600)
endforeach()
# The rating curve's further heads: the same crests and generator as the scenes above, at the
# levels a rating study runs (scripts/rating: medium) and the coarse one.
foreach(case ogee45_H050 ogee45_H075 ogee45_H150 ogee60_H050 ogee60_H133)
  add_test(NAME foam_mesh_${case} COMMAND bash ${FOAM_TEST} mesh ${FOAM_CASES} ${case} "coarse medium")
  set_tests_properties(foam_mesh_${case} PROPERTIES TIMEOUT 600)
endforeach()

# Short coarse runs: a few tenths of a second of simulated time, ~1000-6000 cells.
add_test(NAME foam_run_damBreak COMMAND bash ${FOAM_TEST} run ${FOAM_CASES} damBreak 0.3)
add_test(NAME foam_run_ogee45_H100 COMMAND bash ${FOAM_TEST} run ${FOAM_CASES} ogee45_H100 0.5)
set_tests_properties(foam_run_damBreak foam_run_ogee45_H100 PROPERTIES TIMEOUT 600)

# fvc::reconstruct of an exact uniform flux on inclined cells: right with the solvers that
# foamCases/solvers rebuilds (target openfoam_solvers), wrong with Debian's stock binary.
add_test(NAME foam_canary
  COMMAND bash ${FOAM_TEST} canary ${FOAM_CASES} ${CMAKE_BINARY_DIR}/openfoam)
set_tests_properties(foam_canary PROPERTIES TIMEOUT 120)

# foamCases/tools/foamSummary.py's command line and numbers on a case folder the test makes
# (no OpenFOAM needed), under the project's Python.
include(${PROJECT_SOURCE_DIR}/cmake/WcmpsPython.cmake)
if(WCMPS_PYTHON)
  add_test(NAME foam_summary_cli
    COMMAND ${WCMPS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_foam_summary.py)
  set_tests_properties(foam_summary_cli PROPERTIES TIMEOUT 120)
endif()

get_property(foam_tests DIRECTORY PROPERTY TESTS)
# WCMPS_BUILD_DIR: Allrun (in the tests' temporary copies) finds <build>/openfoam/bin there.
set_tests_properties(${foam_tests} PROPERTIES SKIP_RETURN_CODE 77 LABELS foam
  ENVIRONMENT "WCMPS_BUILD_DIR=${CMAKE_BINARY_DIR}")
