# The thin CLI. One file per subcommand.
# `info` and `labels` are linked by test_io too: compiled once for both
# (each such file costs a minute of CPU under the sanitizers).
add_library(climbcover_cli_io OBJECT info_cmd.cpp labels_cmd.cpp)
target_link_libraries(climbcover_cli_io PUBLIC climbcover_io climbcover_segment CLI11::CLI11)
target_include_directories(climbcover_cli_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(climbcover
  main.cpp
  first_touch.cpp
  options.cpp
  inspect_cmd.cpp
  prepare_cmd.cpp
  plan_cmd.cpp
  demo_cmd.cpp
  track_cmd.cpp
  known_leaks.cpp
  render_cmd.cpp
  coverage_cmd.cpp
  export_cmd.cpp
)
target_link_libraries(climbcover PRIVATE climbcover_cli_io climbcover_prepare climbcover_export climbcover_io climbcover_track CLI11::CLI11)
target_link_libraries(climbcover PRIVATE climbcover_render_plain climbcover_cloud_lazy)  # PCL: the plugin, cloud_plugin.hpp
target_link_libraries(climbcover PRIVATE climbcover_coverage climbcover_mesh_lazy)
set_target_properties(climbcover PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# One translation unit for the commands: each included CLI11 (header-only in
# Debian's 2.1), whose inline code and global validators cost 8 s of CPU per
# file in the release build and 45 s under ASan+UBSan at -O2 -g. Together:
# 36 s instead of about 150 s (release). Their anonymous namespaces become
# one: two files defining the same helper is a compile error, so name them
# after their command.
set_target_properties(climbcover PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_compile_definitions(climbcover PRIVATE CLIMBCOVER_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# export --ros loads the bag writer module at run time; build it with the executable.
add_dependencies(climbcover climbcover-rosbag climbcover-imaging)
