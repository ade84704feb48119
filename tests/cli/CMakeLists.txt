climbcover_test(test_cli SOURCES cli_test.cpp LIBS)
target_compile_definitions(test_cli PRIVATE CLIMBCOVER_EXE="$<TARGET_FILE:climbcover>")
add_dependencies(test_cli climbcover)
