include(GoogleTest)

# climbcover_test(NAME SOURCES... LIBS ...): one GoogleTest executable,
# registered with ctest test by test. Tests run from the build tree and find
# the committed data through CLIMBCOVER_SOURCE_DIR.
function(climbcover_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CLIMBCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CLIMBCOVER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

climbcover_test(test_core SOURCES core/labels_test.cpp core/frame_test.cpp core/grid_test.cpp LIBS climbcover_core)

foreach(stage mesh cloud segment grid prepare plan track coverage export io render cli example fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
