climbcover_test(test_export
  SOURCES
    number_format_test.cpp
    path_csv_test.cpp
    plan_json_test.cpp
    path_ply_test.cpp
    plan_png_test.cpp
    write_plan_test.cpp
    plan_folder_test.cpp
  LIBS climbcover_export climbcover_plan_png opencv_imgcodecs)
target_include_directories(test_export PRIVATE ${PROJECT_SOURCE_DIR}/tests/plan)

# The export scene and its writers (glTF read back by assimp; the bag
# module is exercised through the command line below).
climbcover_test(test_export_scene
  SOURCES scene_builder_test.cpp gltf_scene_test.cpp coverage_json_test.cpp
  LIBS climbcover_export climbcover_export_gltf climbcover_track assimp::assimp nlohmann_json::nlohmann_json)
target_include_directories(test_export_scene PRIVATE ${PROJECT_SOURCE_DIR}/tests/plan)

# `climbcover export` run as a user would, checked by python3-rosbag and f3d.
climbcover_test(test_export_cli SOURCES export_cli_test.cpp
  LIBS climbcover_export climbcover_io opencv_imgcodecs nlohmann_json::nlohmann_json)
target_include_directories(test_export_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/plan)
target_compile_definitions(test_export_cli PRIVATE CLIMBCOVER_EXE="$<TARGET_FILE:climbcover>")
add_dependencies(test_export_cli climbcover)
