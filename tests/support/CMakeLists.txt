# Helpers every C++ test may use (support.hpp); written once, linked by each test target.
add_library(overmps_test_support STATIC support.cpp)
target_include_directories(overmps_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(overmps_test_support PUBLIC nlohmann_json::nlohmann_json)
