# Grid assets I/O (issue 3's format), atomic folders, SHA-256, summary, the
# label image round trip, and the `info` and `labels` commands (src/cli's
# climbcover_cli_io, the objects the executable links).
climbcover_test(test_io
  SOURCES atomic_dir_test.cpp sha256_test.cpp grid_json_test.cpp layers_test.cpp assets_io_test.cpp
          summary_test.cpp info_cmd_test.cpp label_image_test.cpp
  LIBS climbcover_cli_io opencv_core opencv_imgcodecs)

# Issue 15: PNG and float TIFF without OpenCV's imgcodecs, checked against it.
climbcover_test(test_image_codec SOURCES image_codec_test.cpp png_indexed_test.cpp deflate_rle_test.cpp
                LIBS climbcover_image_codec climbcover_tiff TIFF::TIFF ZLIB::ZLIB opencv_core opencv_imgcodecs)
target_include_directories(test_image_codec PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
