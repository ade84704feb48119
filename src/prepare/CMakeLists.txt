# prepare: orders the mesh, cloud and grid stages into the one-off
# preprocessing of a new aircraft.
add_library(climbcover_prepare STATIC prepare.cpp)
target_link_libraries(climbcover_prepare PUBLIC climbcover_mesh climbcover_cloud_lazy climbcover_segment climbcover_grid climbcover_io)
add_dependencies(climbcover_prepare climbcover-cloud)  # prepare loads the cloud plugin (cloud_plugin.hpp)
