# Plan stage: the paper's sections 3.3 to 3.5 on grid assets (segments,
# areas, weighted A*, waypoints). Pure computation: no files, no CLI.
add_library(climbcover_plan STATIC
  traversability.cpp
  components.cpp
  contours.cpp
  inspection_segment.cpp
  area.cpp
  connecting_segment.cpp
  waypoint.cpp
  planner.cpp
  clearance.cpp
  spacing.cpp
  sensor_footprint.cpp
  border_pass.cpp
  reach_pass.cpp
  sensor_stages.cpp
  exit_costs.cpp
  tour.cpp
  tour_bounds.cpp
  optimized_order.cpp
  route_polish.cpp
  seam_turn.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(climbcover_plan
  PUBLIC climbcover_core
  PRIVATE Threads::Threads)
# Linked into the imaging plugin too (its figures draw plans): position-
# independent, without semantic interposition so that the compiler still
# inlines across the planner's own functions as in the binary.
set_target_properties(climbcover_plan PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(climbcover_plan PRIVATE -fno-semantic-interposition)
