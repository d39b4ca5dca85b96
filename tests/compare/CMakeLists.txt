# Unit tests of overmps-compare (label: compare). Fixtures are written by the tests into temp
# directories; no third-party data is read but by App.PublishedSeriesMatchesItsSha256, which
# hashes ../shared/data/kleefsman/test_case_2_exp_data.dat where it exists (skipped otherwise).
add_executable(overmps_compare_tests
  test_fixtures.cpp
  test_readers.cpp
  test_foam_reader.cpp
  test_metrics.cpp
  test_surface.cpp
  test_criteria.cpp
  test_app.cpp
  test_plotter.cpp
)
target_link_libraries(overmps_compare_tests PRIVATE overmps_compare_lib overmps_test_support GTest::gtest_main
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy)
target_compile_definitions(overmps_compare_tests PRIVATE
  OVERMPS_COMPARE_EXE="$<TARGET_FILE:overmps-compare>" OVERMPS_VERSION="${PROJECT_VERSION}"
  OVERMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(overmps_compare_tests overmps-compare)
gtest_discover_tests(overmps_compare_tests PROPERTIES LABELS compare DISCOVERY_TIMEOUT 60)
