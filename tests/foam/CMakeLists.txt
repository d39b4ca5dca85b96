# Tests of the OpenFOAM reference case foamCases/damBreakObstacle (label: foam).
# Skip them with `ctest -LE foam`. Without OpenFOAM the short run reports "skipped".
get_filename_component(OVERMPS_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(OVERMPS_FOAM_CASE ${OVERMPS_ROOT}/foamCases/damBreakObstacle)

# 1. mesh at 0.05 m, 0.05 s of flow in a temporary directory; output layout, water
#    volume, checkMesh (needs OpenFOAM v1912 and gmsh, about 10 s on 2 cores)
add_test(NAME foam.shortRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/short_run.sh ${OVERMPS_FOAM_CASE} 2)
set_tests_properties(foam.shortRun PROPERTIES
                     LABELS foam SKIP_RETURN_CODE 77 TIMEOUT 900 PROCESSORS 2
                     ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")

# 2. the foam case and mps/cases/kleefsman-*.yaml describe the same tank and probes
add_executable(foam_consistency_test consistency_test.cpp)
target_link_libraries(foam_consistency_test PRIVATE yaml-cpp overmps_test_support GTest::gtest_main)
target_compile_definitions(foam_consistency_test PRIVATE OVERMPS_SOURCE_DIR="${OVERMPS_ROOT}")
add_test(NAME foam.consistency COMMAND foam_consistency_test)
set_tests_properties(foam.consistency PROPERTIES LABELS foam)
