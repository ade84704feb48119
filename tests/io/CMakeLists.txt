# Grid assets I/O (issue 3's format), atomic folders, SHA-256, summary, the
# label image round trip, and the `info` and `labels` commands compiled
# straight from src/cli (they only need CLI11).
climbcover_test(test_io
  SOURCES atomic_dir_test.cpp sha256_test.cpp grid_json_test.cpp layers_test.cpp assets_io_test.cpp
          summary_test.cpp info_cmd_test.cpp ${PROJECT_SOURCE_DIR}/src/cli/info_cmd.cpp
          label_image_test.cpp ${PROJECT_SOURCE_DIR}/src/cli/labels_cmd.cpp
  LIBS climbcover_io climbcover_segment opencv_core opencv_imgcodecs CLI11::CLI11)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)

# Issue 15: PNG and float TIFF without OpenCV's imgcodecs, checked against it.
climbcover_test(test_image_codec SOURCES image_codec_test.cpp LIBS climbcover_image_codec opencv_core opencv_imgcodecs)
