# bench/run-vs-error (the run-time-against-error benchmark, never run here): its command line,
# its scene variants (every one must load: `overmps check`) and its ratio and table code, on
# a fake results file. Label bench-script; a few seconds.
add_test(NAME bench.runVsErrorScript
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_vs_error_test.sh
                 ${CMAKE_SOURCE_DIR}/bench/run-vs-error $<TARGET_FILE_DIR:overmps>)
set_tests_properties(bench.runVsErrorScript PROPERTIES LABELS bench-script TIMEOUT 120)
