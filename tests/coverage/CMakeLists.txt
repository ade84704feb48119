climbcover_test(test_coverage
  SOURCES
    skin_samples_test.cpp
    sweep_test.cpp
    patches_test.cpp
    skin_mesh_test.cpp
  LIBS climbcover_coverage)

# The command line, run as a user would (builds the executable first).
climbcover_test(test_coverage_cli SOURCES coverage_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_coverage_cli PRIVATE CLIMBCOVER_EXE="$<TARGET_FILE:climbcover>")
add_dependencies(test_coverage_cli climbcover)
