include(GoogleTest)
# One folder per module; each adds its own test executables.
foreach(dir rib reyes slvm vm cli hider primitives pipeline gallery stability imgdiff reference texture farm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
