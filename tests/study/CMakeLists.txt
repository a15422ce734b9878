# The paired-study layer (study/, scripts/study, scripts/stability, scripts/claims): the
# runner, its cache, the comparison wrapper, the classification and the report, on tiny runs
# (a few steps each) of the real scenes. Python unittest under the project's interpreter
# (cmake/WcmpsPython.cmake: Debian's, with numpy and matplotlib), through run_unittest.py,
# which makes a module whose tests all skip (the VOF tests without OpenFOAM's interFoam)
# "skipped" in ctest, not passed; the full studies are commands, not tests.
include(${PROJECT_SOURCE_DIR}/cmake/WcmpsPython.cmake)
if(NOT WCMPS_PYTHON)
  message(STATUS "tests/study: no ${WCMPS_PYTHON_PATH}, the study tests are not added")
  return()
endif()
if(NOT TARGET mpsvof-compare)
  message(STATUS "tests/study: the comparison tool is not built, the study tests are not added")
  return()
endif()

set(STUDY_ENV
  "PYTHONPATH=${PROJECT_SOURCE_DIR}"
  "WCMPS_EXE=$<TARGET_FILE:wcmps_app>"
  "MPSVOF_COMPARE=$<TARGET_FILE:mpsvof-compare>"
  "STUDY_NICE=0"
  "PYTHONDONTWRITEBYTECODE=1")

foreach(t units runner vof study accuracy executors lean crest_rows rating validation)
  add_test(NAME study_${t}
    COMMAND ${WCMPS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_unittest.py test_${t}.py)
  set_tests_properties(study_${t} PROPERTIES ENVIRONMENT "${STUDY_ENV}" LABELS study
                       TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()

# The Slurm executor on a real Slurm: a single-node cluster (scripts/slurm-local: munged,
# MariaDB, slurmdbd, slurmctld, slurmd in a temporary folder) that the test starts and
# stops itself. Needs root and scripts/deps' slurm-wlm, slurmdbd, munge and mariadb-server;
# reports "skipped" without them, fails instead under STUDY_SLURM_REQUIRED=1 (.ci/run).
add_test(NAME study_slurm
  COMMAND ${WCMPS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_unittest.py test_slurm.py)
set_tests_properties(study_slurm PROPERTIES ENVIRONMENT "${STUDY_ENV}" LABELS "study;slurm"
                     TIMEOUT 900 SKIP_RETURN_CODE 77)
