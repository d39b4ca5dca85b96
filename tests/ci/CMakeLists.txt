# CI comparison (label ci-compare): a short MPS run and a short VOF run of the
# MARIN dam break, compared by overmps-compare against compare/criteria/ci.yaml.
# About 15-25 min on 2 cores; skip it with `ctest -LE ci-compare`.
# Exit 77 (skipped) when neither OpenFOAM nor the experiment data is available.
# KEEP_TEST_DIRS=1 keeps the temporary directory; OVERMPS_EXP_DATA overrides the data path.
add_test(NAME ci.compare
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci_compare.sh
                 $<TARGET_FILE:overmps> $<TARGET_FILE:overmps-compare> ${CMAKE_SOURCE_DIR})
set_tests_properties(ci.compare PROPERTIES
                     LABELS ci-compare SKIP_RETURN_CODE 77 TIMEOUT 1800 PROCESSORS 2
                     ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")
