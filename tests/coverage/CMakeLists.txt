climbcover_test(test_coverage
  SOURCES
    skin_samples_test.cpp
    sweep_test.cpp
    patches_test.cpp
    skin_mesh_test.cpp
  LIBS climbcover_coverage)
