# Stress tests (label: stress). Each block below is self-contained.

# --- Checkpoints and restart (issue 7, "Faults: no data lost") ---------------------------
# checkpoint_test: the file format; a restored simulation repeats the continuous one bit for
# bit (hydrostatic, hydrostatic-overlap, 50 steps each; about 10 s on 1 core).
add_executable(checkpoint_test checkpoint_test.cpp)
target_link_libraries(checkpoint_test PRIVATE overmps_core GTest::gtest_main)
target_compile_definitions(checkpoint_test PRIVATE OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases")
gtest_discover_tests(checkpoint_test PROPERTIES LABELS stress ENVIRONMENT OMP_NUM_THREADS=1)
# restart_cli.sh: overmps run --restart after --end-time, SIGTERM and SIGINT; bad restarts.
# kill_midwrite.sh: SIGKILL at random moments of a run writing VTK every step; no truncated
# file, and the run finished by restarts equals the one never killed.
foreach(t restart_cli kill_midwrite)
  add_test(NAME stress.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:overmps>
                                         ${CMAKE_SOURCE_DIR}/mps/cases)
  set_tests_properties(stress.${t} PROPERTIES LABELS stress TIMEOUT 600)
endforeach()
# --- end of checkpoints and restart -----------------------------------------------------
