# Export: the plan's files for robots and viewers (path.csv, plan.json,
# plan.png, path.ply), written atomically through climbcover_io.
add_library(climbcover_export STATIC
  number_format.cpp
  path_csv.cpp
  plan_json.cpp
  path_ply.cpp
  write_plan.cpp
  plan_folder.cpp
  poses_csv.cpp
  expected_coverage.cpp
  scene_builder.cpp
  gltf_forward.cpp
  ros_bag.cpp
  coverage_json.cpp
)
target_link_libraries(climbcover_export
  PUBLIC climbcover_plan climbcover_io nlohmann_json::nlohmann_json
  PRIVATE climbcover_track climbcover_coverage climbcover_image_codec)
# plan.png, drawn with OpenCV: in the imaging plugin (io/imaging_plugin.hpp)
# and the tests; write_plan.cpp reaches it through the plugin.
add_library(climbcover_plan_png STATIC plan_png.cpp)
target_link_libraries(climbcover_plan_png PUBLIC climbcover_plan climbcover_export PRIVATE opencv_core opencv_imgproc climbcover_image_codec)
set_target_properties(climbcover_plan_png PROPERTIES POSITION_INDEPENDENT_CODE ON)

# glTF (tinygltf): gltf_scene.cpp is a library of its own, linked by the
# tests and by the plugin climbcover-gltf.so (gltf_plugin.hpp), which the
# binary loads for `export --gltf` and `demo` only.
find_package(TinyGLTF REQUIRED)
add_library(climbcover_export_gltf STATIC gltf_scene.cpp)
target_link_libraries(climbcover_export_gltf PUBLIC climbcover_core PRIVATE TinyGLTF::TinyGLTF)
set_target_properties(climbcover_export_gltf PROPERTIES POSITION_INDEPENDENT_CODE ON)
climbcover_plugin(climbcover-gltf SOURCES gltf_plugin.cpp LIBS climbcover_export_gltf)
add_dependencies(climbcover_export climbcover-gltf)

# The ROS bag writer, a plugin (io/plugin.hpp) loaded by `export --ros` only:
# librosbag maps 15 shared libraries more than the binary (Python,
# console_bridge, class_loader, ...) that no other command should pay for at
# start-up. It sees the Scene header alone (plain data), not climbcover's
# libraries. Debian's rosbag headers include the ROS 2 layout of pluginlib
# and class_loader.
climbcover_plugin(climbcover-rosbag SOURCES rosbag/ros_bag_module.cpp
  LIBS Eigen3::Eigen rosbag_storage roscpp_serialization rostime console_bridge boost_filesystem)
target_include_directories(climbcover-rosbag PRIVATE ${PROJECT_SOURCE_DIR}/include
  /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils /usr/include/rcutils
  /usr/include/ament_index_cpp)
# Linked into the imaging plugin too (io/imaging_plugin.hpp).
set_target_properties(climbcover_export PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(climbcover_export PRIVATE -fno-semantic-interposition)
