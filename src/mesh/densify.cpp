// The translation unit of the densify stage that includes CGAL's remeshing.
#include "climbcover/mesh/densify.hpp"

#include <Eigen/Geometry>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <map>

#include "climbcover/core/error.hpp"

namespace climbcover {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::size_t estimateDensePoints(const LabelledMesh& mesh, double max_edge) {
  // Splitting until edges are <= h leaves roughly one vertex per 0.35 h^2 of
  // area (edges between h/2 and h), plus the vertices on long thin panels'
  // edges; the estimate errs high on purpose since it guards allocation.
  double area = 0, edges = 0;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    area += 0.5 * (b - a).cross(c - a).norm();
    edges += (b - a).norm() + (c - b).norm() + (a - c).norm();
  }
  const double h = max_edge;
  return std::size_t(area / (0.35 * h * h) + edges / h) + mesh.vertices.size();
}

LabelledCloud densify(const LabelledMesh& mesh, double max_edge, std::size_t max_points, DensifyStats* stats) {
  if (!(max_edge > 0) || !std::isfinite(max_edge)) throw InputError("--max-edge", "must be a positive length in metres");
  const std::size_t estimate = estimateDensePoints(mesh, max_edge);
  if (estimate > max_points)
    throw InputError("--max-edge", "would make about " + std::to_string(estimate) + " points, more than the limit " +
                                       std::to_string(max_points) + " (use a coarser grid or a larger --max-edge)");
  DensifyStats st;
  st.input_vertices = mesh.vertices.size();
  LabelledCloud cloud;
  cloud.points.reserve(std::min(estimate, max_points));
  cloud.labels.reserve(std::min(estimate, max_points));

  // Faces grouped by part, in part order, so the output order is stable.
  std::vector<std::vector<std::size_t>> by_part(mesh.parts.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) by_part[mesh.face_part[f]].push_back(f);

  for (std::size_t p = 0; p < by_part.size(); ++p) {
    if (by_part[p].empty()) continue;
    // Local soup of this part, with vertices renumbered.
    std::map<std::uint32_t, std::size_t> local;
    std::vector<K::Point_3> pts;
    std::vector<std::array<std::size_t, 3>> polys;
    for (std::size_t f : by_part[p]) {
      std::array<std::size_t, 3> t{};
      for (int c = 0; c < 3; ++c) {
        auto [it, fresh] = local.try_emplace(mesh.faces[f][c], pts.size());
        if (fresh) {
          const Eigen::Vector3d& v = mesh.vertices[mesh.faces[f][c]];
          pts.emplace_back(v.x(), v.y(), v.z());
        }
        t[c] = it->second;
      }
      polys.push_back(t);
    }
    const std::size_t before = pts.size();
    // Real exports are not manifold; orienting the soup duplicates the
    // vertices it must so that a Surface_mesh can hold it.
    PMP::orient_polygon_soup(pts, polys);
    st.non_manifold_fixed += pts.size() - before;
    SurfaceMesh sm;
    PMP::polygon_soup_to_polygon_mesh(pts, polys, sm);
    PMP::split_long_edges(edges(sm), max_edge, sm);
    const LabelId l = mesh.parts[p].label;
    for (auto v : sm.vertices()) {
      const K::Point_3& q = sm.point(v);
      cloud.points.emplace_back(float(q.x()), float(q.y()), float(q.z()));
      cloud.labels.push_back(l);
    }
    if (cloud.points.size() > max_points)
      throw InputError("--max-edge", "densifying made more than " + std::to_string(max_points) + " points");
  }
  st.output_points = cloud.points.size();
  if (stats) *stats = st;
  return cloud;
}

}  // namespace climbcover
