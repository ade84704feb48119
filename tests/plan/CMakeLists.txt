climbcover_test(test_plan
  SOURCES
    traversability_test.cpp
    inspection_segment_test.cpp
    area_test.cpp
    connecting_segment_test.cpp
    waypoint_test.cpp
    planner_test.cpp
    clearance_test.cpp
    spacing_test.cpp
    border_pass_test.cpp
    exit_costs_test.cpp
    tour_test.cpp
    route_polish_test.cpp
    seam_turn_test.cpp
    raster_test.cpp
  LIBS climbcover_plan climbcover_coverage opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(test_plan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
