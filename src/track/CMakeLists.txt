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
# Linked into the imaging plugin too (io/imaging_plugin.hpp).
set_target_properties(climbcover_track PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(climbcover_track PRIVATE -fno-semantic-interposition)
