# overmps_buildinfo: the version and git commit of the build, and the provenance a run records
# (--version of both tools, run.json and metrics.json). BuildInfo.cpp is regenerated at every
# build (generate.cmake), rewritten only when the commit changed.
set(OVERMPS_COMMIT "" CACHE STRING
    "Commit to record when the source is not a git work tree (default: git rev-parse, else 'unknown')")
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/BuildInfo.cpp)
add_custom_target(overmps_buildinfo_generate
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${_gen}
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/BuildInfo.cpp.in -DVERSION=${PROJECT_VERSION}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          "-DCOMMIT_OVERRIDE=${OVERMPS_COMMIT}" -P ${CMAKE_CURRENT_SOURCE_DIR}/generate.cmake
  BYPRODUCTS ${_gen}
  VERBATIM)
add_library(overmps_buildinfo STATIC ${_gen} Provenance.cpp)
add_dependencies(overmps_buildinfo overmps_buildinfo_generate)
target_include_directories(overmps_buildinfo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(overmps_buildinfo PUBLIC nlohmann_json::nlohmann_json)
