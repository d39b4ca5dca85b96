# --- Stability under stress (issue 7): still water, the time step swept, violent impacts,
# overlapping runs; stability_test.cpp. Each test runs the overmps binary on one thread, so
# ctest -j2 spreads them over two cores (about 330 s of CPU in all, measured under load).
add_executable(stress_stability_test stability_test.cpp)
target_link_libraries(stress_stability_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(stress_stability_test PRIVATE
  OVERMPS_BIN="$<TARGET_FILE:overmps>" OVERMPS_CASES="${CMAKE_SOURCE_DIR}/mps/cases"
  STRESS_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
add_dependencies(stress_stability_test overmps)
gtest_discover_tests(stress_stability_test PROPERTIES LABELS stress TIMEOUT 900 DISCOVERY_TIMEOUT 30)
# --- end of the stability block
