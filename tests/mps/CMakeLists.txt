# The solver's modules (label mps): one executable for all the unit tests, as compare/ has
# (one link instead of one per file; ctest still runs every test on its own), and the
# end-to-end runs of the overmps binary (label mps-run).
add_executable(mps_unit_tests
  kernel_operators_test.cpp neighbors_test.cpp surface_test.cpp scene_test.cpp vtk_test.cpp
  ppe_test.cpp geometry_test.cpp overlap_test.cpp threads_test.cpp step_test.cpp
  numerics_test.cpp probes_test.cpp)
target_link_libraries(mps_unit_tests PRIVATE overmps_core overmps_test_support GTest::gtest_main)
target_compile_definitions(mps_unit_tests PRIVATE OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases")
gtest_discover_tests(mps_unit_tests PROPERTIES LABELS mps)

add_executable(mps_run_test run_test.cpp)
target_link_libraries(mps_run_test PRIVATE overmps_core overmps_test_support GTest::gtest_main)
target_compile_definitions(mps_run_test PRIVATE
  OVERMPS_BIN="$<TARGET_FILE:overmps>" OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases"
  OVERMPS_VERSION="${PROJECT_VERSION}" OVERMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(mps_run_test overmps)
gtest_discover_tests(mps_run_test PROPERTIES LABELS mps-run DISCOVERY_TIMEOUT 30)

# The scene-key table's outputs: docs/scene-keys.md is what `overmps schema --markdown` prints,
# and the JSON Schema of `overmps schema` accepts the shipped scenes and refuses faults
# (skipped without Debian's python3-jsonschema).
add_test(NAME SceneKeys.DocsAreGenerated
  COMMAND bash -c "diff -u '${CMAKE_SOURCE_DIR}/docs/scene-keys.md' <('$<TARGET_FILE:overmps>' schema --markdown) || \
    { echo 'docs/scene-keys.md is stale: build/bin/overmps schema --markdown > docs/scene-keys.md'; exit 1; }")
add_test(NAME SceneKeys.SchemaChecksScenes
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scene_schema_test.py $<TARGET_FILE:overmps> ${CMAKE_SOURCE_DIR})
set_tests_properties(SceneKeys.DocsAreGenerated SceneKeys.SchemaChecksScenes PROPERTIES LABELS mps)
set_tests_properties(SceneKeys.SchemaChecksScenes PROPERTIES SKIP_RETURN_CODE 77)
