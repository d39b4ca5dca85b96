# overmps-compare: MPS runs against the OpenFOAM VOF reference and the SPHERIC Test 2 measurements.
# Uses only the VTK components the top level already finds (CommonCore CommonDataModel IOXML
# IOLegacy FiltersCore FiltersGeneral FiltersGeometry).
add_library(overmps_compare_lib STATIC
  src/time_series.cpp
  src/text_table.cpp
  src/probes_csv_reader.cpp
  src/run_info_reader.cpp
  src/particle_frames.cpp
  src/foam_table_reader.cpp
  src/vof_case_reader.cpp
  src/experiment_reader.cpp
  src/signal_metrics.cpp
  src/surface_distance.cpp
  src/particle_surface.cpp
  src/depth_map.cpp
  src/json_path.cpp
  src/criteria.cpp
  src/gnuplot_plotter.cpp
  src/comparison.cpp
  src/report_writer.cpp
  src/sha256.cpp
  src/html_report.cpp
)
target_include_directories(overmps_compare_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(overmps_compare_lib PUBLIC cxx_std_20)
target_link_libraries(overmps_compare_lib PUBLIC
  nlohmann_json::nlohmann_json yaml-cpp spdlog::spdlog
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::FiltersCore)

add_executable(overmps-compare app/main.cpp)
target_link_libraries(overmps-compare PRIVATE overmps_compare_lib overmps_buildinfo CLI11::CLI11)
