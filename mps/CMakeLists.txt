file(GLOB_RECURSE OVERMPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(overmps_core STATIC ${OVERMPS_SOURCES})
target_include_directories(overmps_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(overmps_core PUBLIC -march=x86-64-v2)
target_link_libraries(overmps_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp
                      nlohmann_json::nlohmann_json ${VTK_LIBRARIES})

add_executable(overmps app/main.cpp)
target_link_libraries(overmps PRIVATE overmps_core overmps_buildinfo CLI11::CLI11 spdlog::spdlog)
