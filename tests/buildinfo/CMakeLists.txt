# The build's provenance (buildinfo/): the commit the generator bakes in, in and outside git.
add_test(NAME buildinfo.commit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(buildinfo.commit PROPERTIES LABELS buildinfo)
