include(GoogleTest)
# One folder per part of the toolkit; each registers its own tests (tests/README.md).
# support/: the helpers every C++ test links.
add_subdirectory(support)
foreach(part mps restart stress foam compare ci bench tools buildinfo install views)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
