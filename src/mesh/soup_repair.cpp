// The one translation unit of the import stage that includes CGAL.
#include "soup_repair.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <algorithm>

namespace climbcover {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace PMP = CGAL::Polygon_mesh_processing;

SoupRepairStats repairSoup(Soup& soup) {
  SoupRepairStats st;
  if (soup.triangles.empty()) {
    st.points_merged = 0;
    soup.points.clear();
    return st;
  }
  std::vector<K::Point_3> pts;
  pts.reserve(soup.points.size());
  for (const auto& p : soup.points) pts.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polys;
  polys.reserve(soup.triangles.size());
  for (const auto& t : soup.triangles) polys.push_back({t[0], t[1], t[2]});
  const std::size_t n_points = pts.size(), n_polys = polys.size();

  PMP::repair_polygon_soup(pts, polys);

  Soup out;
  out.points.reserve(pts.size());
  for (const auto& p : pts) out.points.push_back({p.x(), p.y(), p.z()});
  for (const auto& poly : polys) {
    if (poly.size() != 3) continue;  // pinched polygons split into others; keep triangles only
    const K::Point_3 &a = pts[poly[0]], &b = pts[poly[1]], &c = pts[poly[2]];
    if (CGAL::collinear(a, b, c)) continue;  // zero area: no surface to inspect
    out.triangles.push_back({poly[0], poly[1], poly[2]});
  }
  st.points_merged = n_points > out.points.size() ? n_points - out.points.size() : 0;
  st.triangles_removed = n_polys - out.triangles.size();
  soup = std::move(out);
  return st;
}

}  // namespace climbcover
