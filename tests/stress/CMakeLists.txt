# --- bad input (issue 7): malformed scenes, the memory estimate, the scene-loader fuzzer ---
add_executable(bad_input_test bad_input_test.cpp)
target_link_libraries(bad_input_test PRIVATE overmps_core GTest::gtest_main)
target_compile_definitions(bad_input_test PRIVATE BAD_INPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  OVERMPS_BIN="$<TARGET_FILE:overmps>" OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases")
add_dependencies(bad_input_test overmps)
# Listed when ctest runs, so a new file in bad-scenes/ is a new test without a rebuild.
gtest_discover_tests(bad_input_test PROPERTIES LABELS stress DISCOVERY_MODE PRE_TEST)
# --- end bad input ---
