# Mesh stage: import (assimp), part rules (yaml-cpp, RE2), repair and densify (CGAL).
# CGAL is included only by soup_repair.cpp and densify.cpp.
# climbcover_mesh: the functions with assimp, yaml-cpp/RE2 and CGAL, a normal
# static library (the tests and the plugin link it). climbcover_mesh_lazy:
# what the climbcover binary links instead, the forwarders of
# mesh_plugin.hpp, which load climbcover-mesh.so on first use. Both hold
# rules.cpp, the Rules class without yaml-cpp and RE2, which calls
# rulesBackend(): in one archive with it, so that the linker finds it
# whatever the order of the libraries.
add_library(climbcover_mesh_lazy STATIC rules.cpp rules_forward.cpp mesh_forward.cpp)
target_link_libraries(climbcover_mesh_lazy PUBLIC climbcover_core climbcover_io)

add_library(climbcover_mesh STATIC
  rules.cpp
  rules_yaml.cpp
  rules_direct.cpp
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
set_target_properties(climbcover_mesh_lazy climbcover_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON)

# castCellRays (grid/surface_exact.cpp, CGAL) rides in the same plugin.
climbcover_plugin(climbcover-mesh SOURCES mesh_plugin.cpp LIBS climbcover_mesh climbcover_grid_exact)
# Each rulesBackend() alone in its object, in unity builds too (mesh_plugin.hpp).
set_source_files_properties(rules_direct.cpp rules_forward.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
