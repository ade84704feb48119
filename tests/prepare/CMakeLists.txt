climbcover_test(test_prepare SOURCES prepare_test.cpp test_meshes.cpp LIBS climbcover_prepare)
