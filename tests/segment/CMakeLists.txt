climbcover_test(test_segment
  SOURCES skin_model_test.cpp segment_mesh_test.cpp radius_guard_test.cpp real_models_segment_test.cpp
          segment_cloud_test.cpp footprint_iou.cpp footprint_diff.cpp ../prepare/test_meshes.cpp
  LIBS climbcover_prepare climbcover_segment)

# The guard and --segment through the binary, as a user meets them.
climbcover_test(test_segment_cli SOURCES segment_cli_test.cpp ../prepare/test_meshes.cpp LIBS climbcover_core)
target_compile_definitions(test_segment_cli PRIVATE CLIMBCOVER_EXE="$<TARGET_FILE:climbcover>")
add_dependencies(test_segment_cli climbcover)
