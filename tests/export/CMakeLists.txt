climbcover_test(test_export
  SOURCES
    number_format_test.cpp
    path_csv_test.cpp
    plan_json_test.cpp
    path_ply_test.cpp
    plan_png_test.cpp
    write_plan_test.cpp
    plan_folder_test.cpp
  LIBS climbcover_export opencv_imgcodecs)
target_include_directories(test_export PRIVATE ${PROJECT_SOURCE_DIR}/tests/plan)
