# Coverage: what the sensor scanned on the skin itself, in m^2 (issue 12).
# Pure computation on plain data, and below the plan stage in the link
# graph (it needs only core), so that the planner can report the skin
# coverage it expects. File reading and the mesh (CGAL) are at the edges.
add_library(climbcover_coverage STATIC
  skin_samples.cpp
  sweep.cpp
  turn_fan.cpp
  summary.cpp
  patches.cpp
  skin_mesh.cpp
  coverage_json.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(climbcover_coverage PUBLIC climbcover_core PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
if(OpenMP_CXX_FOUND)
  target_link_libraries(climbcover_coverage PRIVATE OpenMP::OpenMP_CXX)
else()
  target_compile_options(climbcover_coverage PRIVATE -Wno-unknown-pragmas)
endif()
# Linked into the imaging plugin too (io/imaging_plugin.hpp).
set_target_properties(climbcover_coverage PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(climbcover_coverage PRIVATE -fno-semantic-interposition)
