cmake_minimum_required(VERSION 3.22)
project(overmps VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOLegacy FiltersCore
             FiltersGeneral FiltersGeometry)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(buildinfo)
add_subdirectory(mps)
if(EXISTS ${CMAKE_SOURCE_DIR}/compare/CMakeLists.txt)
  add_subdirectory(compare)
endif()

# cmake --install build --prefix PREFIX: the two tools, the scenes, the VOF case, the CI criteria,
# the ParaView script and the docs (ctest install.prefix checks it).
include(GNUInstallDirs)
install(TARGETS overmps RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET overmps-compare)
  install(TARGETS overmps-compare RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
set(OVERMPS_SHARE ${CMAKE_INSTALL_DATADIR}/overmps)
install(DIRECTORY mps/cases/ DESTINATION ${OVERMPS_SHARE}/cases FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY foamCases/damBreakObstacle DESTINATION ${OVERMPS_SHARE}/foamCases USE_SOURCE_PERMISSIONS
        REGEX "/(processor[0-9]+|postProcessing|log\\.[^/]*|polyMesh|[0-9.]+)$" EXCLUDE
        REGEX "/(tank\\.msh|heightProbes|\\.gitignore)$" EXCLUDE)
install(FILES compare/criteria/ci.yaml DESTINATION ${OVERMPS_SHARE}/criteria)
install(PROGRAMS tools/paraview-views DESTINATION ${OVERMPS_SHARE}/tools)
install(FILES README.md CHANGELOG.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md" PATTERN "*.png")

option(OVERMPS_TESTS "Build the tests" ON)
if(OVERMPS_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

option(OVERMPS_BENCH "Build the micro-benchmarks" OFF)
if(OVERMPS_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
