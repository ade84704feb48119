# The bundled example aircraft: the generator reproduces data/example, and
# the committed mesh has the parts, sizes and labels the demo relies on.
climbcover_test(test_example SOURCES example_aircraft_test.cpp LIBS climbcover_mesh)
target_compile_definitions(test_example PRIVATE EXAMPLE_GENERATOR="$<TARGET_FILE:make_example_aircraft>")
add_dependencies(test_example make_example_aircraft)
