# prepare: orders the mesh, cloud and grid stages into the one-off
# preprocessing of a new aircraft.
add_library(climbcover_prepare STATIC prepare.cpp)
target_link_libraries(climbcover_prepare PUBLIC climbcover_mesh_lazy climbcover_cloud_lazy climbcover_segment climbcover_grid climbcover_io)
add_dependencies(climbcover_prepare climbcover-cloud climbcover-mesh)  # prepare loads both plugins (cloud_plugin.hpp, mesh_plugin.hpp)
