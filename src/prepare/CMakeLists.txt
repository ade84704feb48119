# prepare: orders the mesh, cloud and grid stages into the one-off
# preprocessing of a new aircraft.
add_library(climbcover_prepare STATIC prepare.cpp)
target_link_libraries(climbcover_prepare PUBLIC climbcover_mesh climbcover_cloud climbcover_segment climbcover_grid climbcover_io)
