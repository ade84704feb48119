# The thin CLI. One file per subcommand.
add_executable(climbcover
  main.cpp
  inspect_cmd.cpp
)
target_link_libraries(climbcover PRIVATE climbcover_mesh CLI11::CLI11)
set_target_properties(climbcover PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
