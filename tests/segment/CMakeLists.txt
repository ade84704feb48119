climbcover_test(test_segment
  SOURCES skin_model_test.cpp segment_mesh_test.cpp radius_guard_test.cpp real_models_segment_test.cpp
          ../prepare/test_meshes.cpp
  LIBS climbcover_prepare climbcover_segment)
