# Cloud stage: labelled clouds on disk and normal estimation (PCL). PCL is
# included only by cloud_io.cpp, normals.cpp and clusters.cpp.
#
# climbcover_cloud: the PCL functions, a normal static library (the tests and
# the plugin link it). climbcover_cloud_lazy: what the climbcover binary
# links, no PCL: orientOutward and the forwarders of cloud_plugin.hpp, which
# load climbcover-cloud.so (the same functions, as a plugin) on first use.
add_library(climbcover_cloud_lazy STATIC cloud_forward.cpp orient.cpp)
target_link_libraries(climbcover_cloud_lazy PUBLIC climbcover_core climbcover_io)
set_target_properties(climbcover_cloud_lazy PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(climbcover_cloud STATIC cloud_io.cpp normals.cpp clusters.cpp)
target_link_libraries(climbcover_cloud PUBLIC climbcover_core climbcover_cloud_lazy PRIVATE pcl_common pcl_io pcl_io_ply pcl_features pcl_search pcl_kdtree pcl_sample_consensus pcl_octree pcl_segmentation)
target_include_directories(climbcover_cloud SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(climbcover_cloud PRIVATE ${PCL_DEFINITIONS})
set_target_properties(climbcover_cloud PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(OpenMP_CXX_FOUND)
  target_link_libraries(climbcover_cloud PRIVATE OpenMP::OpenMP_CXX)
endif()

climbcover_plugin(climbcover-cloud SOURCES cloud_plugin.cpp LIBS climbcover_cloud)
# Targets that call the forwarders need the plugin built: climbcover_prepare
# depends on it (src/prepare), and so everything that links prepare.
