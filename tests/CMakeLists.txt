include(GoogleTest)
# One folder per part of the toolkit; each registers its own tests.
foreach(part mps foam compare stress ci bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
