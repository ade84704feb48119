# Cloud stage: labelled clouds on disk and normal estimation (PCL). PCL is
# included only by these two files.
add_library(climbcover_cloud STATIC cloud_io.cpp normals.cpp)
target_link_libraries(climbcover_cloud PUBLIC climbcover_core climbcover_io PRIVATE pcl_common pcl_io pcl_io_ply pcl_features pcl_search pcl_kdtree pcl_sample_consensus pcl_octree)
target_include_directories(climbcover_cloud SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(climbcover_cloud PRIVATE ${PCL_DEFINITIONS})
if(OpenMP_CXX_FOUND)
  target_link_libraries(climbcover_cloud PRIVATE OpenMP::OpenMP_CXX)
endif()
