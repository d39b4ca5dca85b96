# Micro-benchmarks (Google Benchmark): cmake -DOVERMPS_BENCH=ON, then build/bin/overmps_bench.
# Never run by ctest: these are slow and their timings mean something only as ratios.
find_package(benchmark REQUIRED)
add_executable(overmps_bench step_bench.cpp)
target_link_libraries(overmps_bench PRIVATE overmps_core benchmark::benchmark)
