# The thin CLI. One file per subcommand.
add_executable(climbcover
  main.cpp
  options.cpp
  inspect_cmd.cpp
  prepare_cmd.cpp
  info_cmd.cpp
  plan_cmd.cpp
  demo_cmd.cpp
  labels_cmd.cpp
  track_cmd.cpp
  known_leaks.cpp
  render_cmd.cpp
  coverage_cmd.cpp
  export_cmd.cpp
)
target_link_libraries(climbcover PRIVATE climbcover_prepare climbcover_export climbcover_io climbcover_track CLI11::CLI11)
target_link_libraries(climbcover PRIVATE climbcover_render climbcover_cloud_lazy)  # PCL: the plugin, cloud_plugin.hpp
target_link_libraries(climbcover PRIVATE climbcover_coverage climbcover_mesh)
set_target_properties(climbcover PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(climbcover PRIVATE CLIMBCOVER_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# export --ros loads the bag writer module at run time; build it with the executable.
add_dependencies(climbcover climbcover-rosbag)
