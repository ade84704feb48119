# Fuzz harnesses (issue 7). The harness library is built in every build so
# that tests/fuzz replays the committed corpora through it; the libFuzzer
# executables only with -DCLIMBCOVER_FUZZ=ON and clang (build-fuzz, see
# tools/fuzz and docs/reliability.md).
add_library(climbcover_fuzz_harness STATIC
  grid_json_harness.cpp
  label_image_harness.cpp
  rules_harness.cpp
  mesh_import_harness.cpp
)
target_include_directories(climbcover_fuzz_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(climbcover_fuzz_harness PUBLIC climbcover_io climbcover_mesh)

if(CLIMBCOVER_FUZZ)
  foreach(t gridJson labelImage rules meshImport)
    string(REGEX REPLACE "([A-Z])" "_\\1" snake ${t})
    string(TOLOWER "fuzz_${snake}" exe)
    add_executable(${exe} fuzz_entry.cpp ${PROJECT_SOURCE_DIR}/src/cli/known_leaks.cpp)
    target_compile_definitions(${exe} PRIVATE CLIMBCOVER_FUZZ_TARGET=${t})
    target_link_libraries(${exe} PRIVATE climbcover_fuzz_harness)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
