# Grid: the unfolded theta x z grid assets from a labelled cloud (paper
# section 3.2): axis frame, binning, cell reduction with attachment
# footprints, enclosed skin, holes.
add_library(climbcover_grid STATIC
  axis_frame.cpp
  axis_fit.cpp
  cell_reduce.cpp
  samples.cpp
  binning.cpp
  surface_reduce.cpp
  enclosure.cpp
  holes.cpp
  unfold.cpp
)
target_link_libraries(climbcover_grid PUBLIC climbcover_core Eigen3::Eigen)
# Per-point and per-cell loops run in parallel when OpenMP is there; every
# result is per point or per cell (or an integer sum), so it does not depend
# on the number of threads.
if(OpenMP_CXX_FOUND)
  target_link_libraries(climbcover_grid PUBLIC OpenMP::OpenMP_CXX)
else()
  target_compile_options(climbcover_grid PRIVATE -Wno-unknown-pragmas)
endif()

# The exact surface mode (ray casting with a CGAL AABB tree) is the grid
# stage's only CGAL translation unit; it reads the mesh stage's LabelledMesh.
# It is a library of its own, linked by the mesh plugin (mesh_plugin.hpp):
# the climbcover binary calls it through mesh_plugin::castCellRays and so
# maps neither CGAL's GMP nor the mesh stage's libraries.
add_library(climbcover_grid_exact STATIC surface_exact.cpp)
target_link_libraries(climbcover_grid_exact PUBLIC climbcover_grid climbcover_mesh PRIVATE CGAL::CGAL)
set_target_properties(climbcover_grid climbcover_grid_exact PROPERTIES POSITION_INDEPENDENT_CODE ON)
