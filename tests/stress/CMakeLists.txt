# Stress tests (label: stress). Each block below is self-contained.

# --- Checkpoints and restart (issue 7, "Faults: no data lost") ---------------------------
# Run times measured on the shared 2-core machine at a load average of 9 (2026-12-12).
# checkpoint_test: the file format, the keys; a restored simulation repeats the continuous one
# bit for bit (hydrostatic, hydrostatic-overlap, a small overlapping dam break; 9 s, 1 thread).
add_executable(checkpoint_test checkpoint_test.cpp)
target_link_libraries(checkpoint_test PRIVATE overmps_core GTest::gtest_main)
target_compile_definitions(checkpoint_test PRIVATE OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases")
gtest_discover_tests(checkpoint_test PROPERTIES LABELS stress ENVIRONMENT OMP_NUM_THREADS=1)
# restart_cli.sh: overmps run --restart after --end-time, SIGTERM and SIGINT; bad restarts;
# the checkpoint keys (28 s). kill_midwrite.sh: SIGKILL at 8 random moments of a run writing
# VTK every step; no cut file, and the run finished by restarts equals the one never killed (34 s).
foreach(t restart_cli kill_midwrite)
  add_test(NAME stress.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:overmps>
                                         ${CMAKE_SOURCE_DIR}/mps/cases)
  set_tests_properties(stress.${t} PROPERTIES LABELS stress TIMEOUT 600)
endforeach()
# --- end of checkpoints and restart -----------------------------------------------------

# --- bad input (issue 7): malformed scenes, the memory estimate, the scene-loader fuzzer ---
add_executable(bad_input_test bad_input_test.cpp)
target_link_libraries(bad_input_test PRIVATE overmps_core GTest::gtest_main)
target_compile_definitions(bad_input_test PRIVATE BAD_INPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  OVERMPS_BIN="$<TARGET_FILE:overmps>" OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases")
add_dependencies(bad_input_test overmps)
# Listed when ctest runs, so a new file in bad-scenes/ is a new test without a rebuild.
gtest_discover_tests(bad_input_test PROPERTIES LABELS stress DISCOVERY_MODE PRE_TEST)

# libFuzzer on the scene loader, built by the test itself with clang++ (the default build uses
# g++); skipped when clang++ or libFuzzer is missing.
set(OVERMPS_FUZZ_SECONDS 30 CACHE STRING "How long ctest's scene_fuzz runs the fuzzer, s")
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME scene_fuzz COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.sh ${CMAKE_SOURCE_DIR}
         ${CMAKE_BINARY_DIR}/fuzz ${OVERMPS_FUZZ_SECONDS} "${_eigen_inc}" $<TARGET_FILE:yaml-cpp>)
set_tests_properties(scene_fuzz PROPERTIES LABELS "stress;fuzz" SKIP_RETURN_CODE 77
                     TIMEOUT 600)
# --- end bad input ---
