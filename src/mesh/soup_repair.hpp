// Internal: CGAL polygon-soup repair behind a header free of CGAL.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

namespace climbcover {

struct Soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

struct SoupRepairStats {
  std::size_t points_merged = 0;
  std::size_t triangles_removed = 0;  // degenerate (repeated vertex or zero area) and duplicated
};

// Merges duplicated points, removes degenerate and duplicated triangles and
// unused points (CGAL::Polygon_mesh_processing::repair_polygon_soup), then
// drops zero-area triangles, which CGAL's soup repair keeps.
SoupRepairStats repairSoup(Soup& soup);

}  // namespace climbcover
