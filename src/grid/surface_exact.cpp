// The one translation unit of the grid stage that includes CGAL (AABB tree).
#include "climbcover/grid/surface_exact.hpp"

#include <Eigen/Geometry>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>

namespace climbcover {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
using Hit = Tree::Intersection_and_primitive_id<K::Ray_3>::Type;
}  // namespace

PackedSamples castCellRays(const LabelledMesh& mesh, const CylFrame& frame, const GridGeometry& g) {
  Triangles tris;
  tris.reserve(mesh.faces.size());
  std::vector<Eigen::Vector3f> face_normal(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Eigen::Vector3d &a = mesh.vertices[mesh.faces[f][0]], &b = mesh.vertices[mesh.faces[f][1]],
                          &c = mesh.vertices[mesh.faces[f][2]];
    tris.emplace_back(K::Point_3(a.x(), a.y(), a.z()), K::Point_3(b.x(), b.y(), b.z()), K::Point_3(c.x(), c.y(), c.z()));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    face_normal[f] = n.norm() > 0 ? Eigen::Vector3f(n.normalized().cast<float>()) : Eigen::Vector3f::Zero();
  }
  Tree tree(tris.begin(), tris.end());
  tree.build();

  // Rows are independent; each keeps its hits, then they are packed in cell
  // order so the result does not depend on scheduling.
  std::vector<std::vector<SurfaceSample>> rows(std::size_t(g.i_max));
  std::vector<std::vector<std::size_t>> row_counts(std::size_t(g.i_max));
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < g.i_max; ++i) {
    const Eigen::Vector3d dir = frame.radial(g.theta(i));
    std::vector<Hit> hits;
    auto& out = rows[std::size_t(i)];
    auto& counts = row_counts[std::size_t(i)];
    counts.assign(std::size_t(g.j_max), 0);
    for (int j = 0; j < g.j_max; ++j) {
      const Eigen::Vector3d o = frame.toCartesian(0.0, 0.0, g.axial(j));
      const K::Ray_3 ray(K::Point_3(o.x(), o.y(), o.z()), K::Vector_3(dir.x(), dir.y(), dir.z()));
      hits.clear();
      tree.all_intersections(ray, std::back_inserter(hits));
      std::vector<SurfaceSample> cell;
      for (const Hit& h : hits) {
        const std::size_t f = std::size_t(h.second - tris.cbegin());
        double rho = -1;
        if (const K::Point_3* p = boost::get<K::Point_3>(&h.first)) {
          rho = (Eigen::Vector3d(p->x(), p->y(), p->z()) - o).norm();
        } else if (const K::Segment_3* s = boost::get<K::Segment_3>(&h.first)) {
          // The ray lies in the face's plane: the face is edge-on, take its far end.
          rho = std::max((Eigen::Vector3d(s->source().x(), s->source().y(), s->source().z()) - o).norm(),
                         (Eigen::Vector3d(s->target().x(), s->target().y(), s->target().z()) - o).norm());
        }
        if (rho < 0) continue;
        Eigen::Vector3f n = face_normal[f];
        if (n.cast<double>().dot(dir) < 0) n = -n;  // outward, whatever the face's winding
        cell.push_back({float(rho), mesh.faceLabel(f), n});
      }
      // Stable order within the cell (intersection order is the tree's).
      std::sort(cell.begin(), cell.end(), [](const SurfaceSample& a, const SurfaceSample& b) {
        return a.rho != b.rho ? a.rho < b.rho : a.label < b.label;
      });
      counts[std::size_t(j)] = cell.size();
      out.insert(out.end(), cell.begin(), cell.end());
    }
  }
  std::vector<std::size_t> offsets{0};
  offsets.reserve(g.cells() + 1);
  std::vector<SurfaceSample> samples;
  for (int i = 0; i < g.i_max; ++i) {
    for (std::size_t c : row_counts[std::size_t(i)]) offsets.push_back(offsets.back() + c);
    samples.insert(samples.end(), rows[std::size_t(i)].begin(), rows[std::size_t(i)].end());
  }
  return PackedSamples(std::move(offsets), std::move(samples));
}

}  // namespace climbcover
