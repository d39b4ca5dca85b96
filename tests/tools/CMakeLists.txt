# The drivers on tools/runs.py (label tools): ./Allrun and bench/run-vs-error, run for real but
# short (OpenFOAM needed: skipped without). About 1-2 min on 2 cores.
add_test(NAME tools.drivers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/drivers_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(tools.drivers PROPERTIES LABELS tools SKIP_RETURN_CODE 77 TIMEOUT 900 PROCESSORS 2
                     ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")
# tools/run-figures pair on made-up runs with known differences (a second).
add_test(NAME tools.run_figures_pair
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_figures_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(tools.run_figures_pair PROPERTIES LABELS tools TIMEOUT 60)
# tools/face-acceleration on a made-up frame with a known face acceleration (a second).
add_test(NAME tools.face_acceleration
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/face_acceleration_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(tools.face_acceleration PROPERTIES LABELS tools TIMEOUT 60)
# tools/front-profiles on a made-up MPS frame and interFoam set with known depths (a second).
add_test(NAME tools.front_profiles
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/front_profiles_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(tools.front_profiles PROPERTIES LABELS tools TIMEOUT 60)
# tools/run-figures history on a made-up run, interFoam case and measurement (a second).
add_test(NAME tools.run_figures_history
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_figures_history_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(tools.run_figures_history PROPERTIES LABELS tools TIMEOUT 60)
# tools/run-figures ripple on a made-up gauge with a known ripple (a second).
add_test(NAME tools.run_figures_ripple
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_figures_ripple_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(tools.run_figures_ripple PROPERTIES LABELS tools TIMEOUT 60)
# tools/fine-water on a made-up overlapping run and uniform reference with known water (a second).
add_test(NAME tools.fine_water
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fine_water_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(tools.fine_water PROPERTIES LABELS tools TIMEOUT 60)
