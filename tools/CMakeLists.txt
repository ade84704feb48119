# Developer programs: the example aircraft generator and the benchmarks.
foreach(sub example bench check-surface fuzzers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
