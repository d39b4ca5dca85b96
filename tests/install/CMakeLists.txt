# cmake --install into a temporary prefix (label install).
add_test(NAME install.prefix COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install.prefix PROPERTIES LABELS install)
