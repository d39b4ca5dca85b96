# Unit tests of the solver's modules, and end-to-end runs of the overmps binary.
set(MPS_UNIT_TESTS kernel_operators_test neighbors_test surface_test scene_test vtk_test
    ppe_test geometry_test overlap_test threads_test numerics_test)
foreach(t ${MPS_UNIT_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE overmps_core GTest::gtest_main)
  gtest_discover_tests(${t} PROPERTIES LABELS mps)
endforeach()
target_compile_definitions(overlap_test PRIVATE OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases")
target_compile_definitions(threads_test PRIVATE OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases")

# End-to-end: the binary on the shipped scenes (physics regressions).
add_executable(mps_run_test run_test.cpp)
target_link_libraries(mps_run_test PRIVATE overmps_core GTest::gtest_main)
target_compile_definitions(mps_run_test PRIVATE
  OVERMPS_BIN="$<TARGET_FILE:overmps>" OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases")
add_dependencies(mps_run_test overmps)
gtest_discover_tests(mps_run_test PROPERTIES LABELS mps-run DISCOVERY_TIMEOUT 30)
