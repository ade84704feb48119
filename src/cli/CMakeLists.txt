# The thin CLI. One file per subcommand.
add_executable(climbcover
  main.cpp
  options.cpp
  inspect_cmd.cpp
  prepare_cmd.cpp
  info_cmd.cpp
)
target_link_libraries(climbcover PRIVATE climbcover_prepare climbcover_io CLI11::CLI11)
set_target_properties(climbcover PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
