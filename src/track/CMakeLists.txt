# Track: robot poses, the planar state of eq. (7), and the path-following
# simulation (paper section 4.2, issue 8). Pure computation on a Plan: the
# CLI reads and writes the files.
add_library(climbcover_track STATIC
  pose.cpp
  planar_state.cpp
  surface.cpp
  unicycle.cpp
  sensor_sweep.cpp
  simulation.cpp
  track_files.cpp
)
target_link_libraries(climbcover_track
  PUBLIC climbcover_plan
  PRIVATE nlohmann_json::nlohmann_json)
