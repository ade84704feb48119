include(GoogleTest)

# climbcover_test(NAME SOURCES... LIBS ... [FIXTURES F...] [MAKES_FIXTURE F]):
# one GoogleTest executable, registered with ctest test by test. Tests run
# from the build tree and find the committed data through
# CLIMBCOVER_SOURCE_DIR.
# A shared fixture (tests/support/shared_fixture.hpp) is a folder of outputs
# that many tests read, made once per ctest run: MAKES_FIXTURE F registers
# `NAME.fixture`, the executable's SharedFixture.Make, as F's set-up test;
# FIXTURES F makes every test of NAME run after it.
function(climbcover_test name)
  cmake_parse_arguments(T "" "MAKES_FIXTURE" "SOURCES;LIBS;FIXTURES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CLIMBCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CLIMBCOVER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(required ${T_FIXTURES})
  if(T_MAKES_FIXTURE)
    list(APPEND required ${T_MAKES_FIXTURE})
    add_test(NAME ${name}.fixture COMMAND ${name} --gtest_filter=SharedFixture.Make)
    set_tests_properties(${name}.fixture PROPERTIES FIXTURES_SETUP ${T_MAKES_FIXTURE} TIMEOUT 900)
  endif()
  if(required)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-SharedFixture.*"
                         PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED "${required}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

climbcover_test(test_core SOURCES core/labels_test.cpp core/frame_test.cpp core/grid_test.cpp LIBS climbcover_core)

foreach(stage mesh cloud segment grid prepare plan track coverage export io render cli example fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
