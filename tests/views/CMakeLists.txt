# tools/paraview-views (label views): refusals always; rendering under Xvfb when installed.
add_test(NAME views.render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/views_test.sh
         $<TARGET_FILE:overmps> $<TARGET_FILE:overmps-compare> ${CMAKE_SOURCE_DIR})
set_tests_properties(views.render PROPERTIES LABELS views SKIP_RETURN_CODE 77 TIMEOUT 300)
