# Mesh stage: import (assimp), part rules (yaml-cpp, RE2), repair and densify (CGAL).
# CGAL is included only by soup_repair.cpp and densify.cpp.
add_library(climbcover_mesh STATIC
  rules.cpp
  mesh_import.cpp
  assimp_read.cpp
  assimp_isolated.cpp
  ply_check.cpp
  off_check.cpp
  soup_repair.cpp
  densify.cpp
)
target_link_libraries(climbcover_mesh
  PUBLIC climbcover_core climbcover_io
  PRIVATE assimp::assimp yaml-cpp PkgConfig::RE2 CGAL::CGAL)
