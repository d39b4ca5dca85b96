# Stress tests (label: stress): bad input, the scene-loader fuzzer, stability under stress.
# Each block below is self-contained. Checkpoints and restart are in tests/restart/.

# --- bad input (issue 7): malformed scenes, the memory estimate, the scene-loader fuzzer ---
add_executable(bad_input_test bad_input_test.cpp)
target_link_libraries(bad_input_test PRIVATE overmps_core overmps_test_support GTest::gtest_main)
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

# --- Stability under stress (issue 7): still water, the time step swept, violent impacts,
# overlapping runs; stability_test.cpp. Each test runs the overmps binary on one thread, so
# ctest -j2 spreads them over two cores (about 330 s of CPU in all, measured under load).
add_executable(stress_stability_test stability_test.cpp)
target_link_libraries(stress_stability_test PRIVATE overmps_test_support GTest::gtest_main)
target_compile_definitions(stress_stability_test PRIVATE
  OVERMPS_BIN="$<TARGET_FILE:overmps>" OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases"
  STRESS_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
add_dependencies(stress_stability_test overmps)
# Known failures: what issue 7 asks and the solver does not manage yet (the figures measured
# are beside each test in stability_test.cpp). Label known-failure instead of stress: ./Alltest
# leaves them out, `./Alltest -L known-failure` runs them. A test that passes comes off this
# list (and so back under stress).
# Empty since issue 12's defaults: the three that were here (StillWater.FineStaysAtRestForTenSeconds,
# Impact.TallColumnKeepsEveryParticleInTheTank, Impact.OverturnKeepsEveryParticleInTheTank) pass.
set(STRESS_KNOWN_FAILURES)
list(JOIN STRESS_KNOWN_FAILURES ":" _known)
gtest_discover_tests(stress_stability_test TEST_FILTER "-${_known}"
                     PROPERTIES LABELS stress TIMEOUT 900 DISCOVERY_TIMEOUT 30)
if(STRESS_KNOWN_FAILURES)
  gtest_discover_tests(stress_stability_test TEST_FILTER "${_known}"
                       PROPERTIES LABELS known-failure TIMEOUT 900 DISCOVERY_TIMEOUT 30)
endif()
# --- end of the stability block
