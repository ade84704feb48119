# The example-aircraft generator. Standard C++ only, so it links nothing.
add_executable(make_example_aircraft make_example_aircraft.cpp aircraft_mesh.cpp)
# The committed output must be reproducible bit for bit: no fused
# multiply-add contraction, which would change the last bits of coordinates
# depending on the target CPU and optimisation level.
target_compile_options(make_example_aircraft PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

# Rewrites the committed mesh after a change to the generator.
add_custom_target(regenerate_example_aircraft
  COMMAND make_example_aircraft ${PROJECT_SOURCE_DIR}/data/example/aircraft.obj
  DEPENDS make_example_aircraft
  COMMENT "Regenerating data/example/aircraft.obj"
  VERBATIM)
