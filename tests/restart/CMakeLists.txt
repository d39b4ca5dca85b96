# Checkpoints and restart (label restart; issue 7, "Faults: no data lost"). Run times measured
# on the shared 2-core machine at a load average of 9 (2026-12-12).
# checkpoint_test: the file format, the keys; a restored simulation repeats the continuous one
# bit for bit (hydrostatic, hydrostatic-overlap, a small overlapping dam break; 9 s, 1 thread).
add_executable(checkpoint_test checkpoint_test.cpp)
target_link_libraries(checkpoint_test PRIVATE overmps_core overmps_test_support GTest::gtest_main)
target_compile_definitions(checkpoint_test PRIVATE OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases")
gtest_discover_tests(checkpoint_test PROPERTIES LABELS restart ENVIRONMENT OMP_NUM_THREADS=1)
# restart_cli.sh: overmps run --restart after --end-time, SIGTERM and SIGINT; bad restarts;
# the checkpoint keys (28 s). kill_midwrite.sh: SIGKILL at 8 random moments of a run writing
# VTK every step; no cut file, and the run finished by restarts equals the one never killed (34 s).
foreach(t restart_cli kill_midwrite)
  add_test(NAME restart.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:overmps>
                                          ${CMAKE_SOURCE_DIR}/mps/cases)
  set_tests_properties(restart.${t} PROPERTIES LABELS restart TIMEOUT 600)
endforeach()
