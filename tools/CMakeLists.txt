# Developer programs: the example aircraft generator and the benchmarks.
# check_surface is a replication tool no test runs: the instrumented build
# (tools/test --sanitize) skips it, 53 s of its compile time.
set(tool_dirs example bench fuzzers)
if(NOT CLIMBCOVER_SANITIZE)
  list(APPEND tool_dirs check-surface)
endif()
foreach(sub ${tool_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
