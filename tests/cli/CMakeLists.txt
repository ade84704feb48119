climbcover_test(test_cli SOURCES cli_test.cpp LIBS)
target_compile_definitions(test_cli PRIVATE CLIMBCOVER_EXE="$<TARGET_FILE:climbcover>")
add_dependencies(test_cli climbcover)

# Issue 7: bad input and faults through the binary, one file per class exercised.
climbcover_test(test_cli_bad_input
  SOURCES mesh_import_bad_input_test.cpp cloud_io_bad_input_test.cpp rules_bad_input_test.cpp
          assets_bad_input_test.cpp label_image_bad_input_test.cpp plan_options_bad_input_test.cpp fault_test.cpp
          output_folder_test.cpp
  LIBS climbcover_io opencv_core opencv_imgcodecs)
target_compile_definitions(test_cli_bad_input PRIVATE CLIMBCOVER_EXE="$<TARGET_FILE:climbcover>")
add_dependencies(test_cli_bad_input climbcover)

# Issue 15: which shared libraries each command maps (the cloud plugin).
climbcover_test(test_cli_lazy_load SOURCES lazy_load_test.cpp LIBS)
target_compile_definitions(test_cli_lazy_load PRIVATE CLIMBCOVER_EXE="$<TARGET_FILE:climbcover>")
add_dependencies(test_cli_lazy_load climbcover climbcover-cloud climbcover-rosbag climbcover-mesh climbcover-gltf climbcover-tiff)
