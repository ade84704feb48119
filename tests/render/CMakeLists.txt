climbcover_test(test_render
  SOURCES
    colormap_test.cpp
    map_figure_test.cpp
    grid_maps_test.cpp
    label_layout_test.cpp
    area_figure_test.cpp
    plan_figure_test.cpp
    normal_figure_test.cpp
    track_csv_test.cpp
    camera_test.cpp
    zbuffer_test.cpp
    view3d_figure_test.cpp
    figure_set_test.cpp
  LIBS climbcover_render opencv_imgcodecs opencv_imgproc)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/plan ${PROJECT_SOURCE_DIR}/tests)

climbcover_test(test_render_cli SOURCES render_cli_test.cpp LIBS opencv_core opencv_imgcodecs MAKES_FIXTURE demo)
target_compile_definitions(test_render_cli PRIVATE CLIMBCOVER_EXE="$<TARGET_FILE:climbcover>")
add_dependencies(test_render_cli climbcover)
