# Read by ctest after GoogleTest's discovered tests (TEST_INCLUDE_FILES): the tests that run
# the driver with two OpenMP threads run alone. Beside another test a two-thread run spends
# most of its time at barriers waiting for the thread that shares a core (Checkpoint.* took
# 80 times its quiet time under ctest -j 2).
foreach(name
    Checkpoint.KilledAndRestartedRunEndsBitForBitLikeTheUninterruptedOne
    Checkpoint.SigtermStopsCleanlyWithACheckpoint
    Checkpoint.ForeignOrDamagedCheckpointsAreRefused)
  set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
endforeach()
