# Segment: the fuselage skin and its appendages found from geometry, for
# meshes and clouds whose parts are not named (issue 17). Between mesh/cloud
# and grid: it relabels a LabelledMesh before densification. Eigen only.
add_library(climbcover_segment STATIC
  skin_model.cpp
  segment_mesh.cpp
  segment_cloud.cpp
  piece_class.cpp
  grid_clusters.cpp
  radius_guard.cpp
)
target_link_libraries(climbcover_segment PUBLIC climbcover_core Eigen3::Eigen)
