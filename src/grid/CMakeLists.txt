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
target_sources(climbcover_grid PRIVATE surface_exact.cpp)
target_link_libraries(climbcover_grid PUBLIC climbcover_mesh PRIVATE CGAL::CGAL)
