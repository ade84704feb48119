climbcover_test(test_mesh SOURCES rules_test.cpp mesh_import_test.cpp assimp_isolated_test.cpp real_models_test.cpp LIBS climbcover_mesh)
