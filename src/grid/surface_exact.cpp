// The one translation unit of the grid stage that includes CGAL (AABB tree).
#include "climbcover/grid/surface_exact.hpp"

#include <Eigen/Geometry>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>

#include "climbcover/grid/binning.hpp"
#include "climbcover/mesh/densify.hpp"

namespace climbcover {
namespace {
constexpr std::size_t kMaxAreaSamples = 100'000'000;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
using Hit = Tree::Intersection_and_primitive_id<K::Ray_3>::Type;

// Area samples for the footprints (see surface_exact.hpp): the mesh refined
// so that every cell receives points at the typical skin radius, as densify
// does for the paper's rule, normals turned outward. castCellRays does not
// know which labels are attached, so every face is sampled; reduceSurface
// uses such samples for footprints only.
LabelledCloud areaSamples(const LabelledMesh& mesh, const CylFrame& frame, const GridGeometry& g,
                          const std::vector<std::vector<SurfaceSample>>& rows,
                          const std::vector<std::vector<std::size_t>>& row_counts) {
  // Typical skin radius: the median over the cells of the outermost hit
  // (each cell's hits are sorted by radius).
  std::vector<float> outer;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::size_t end = 0;
    for (std::size_t count : row_counts[i]) {
      end += count;
      if (count > 0) outer.push_back(rows[i][end - 1].rho);
    }
  }
  double rho = g.dz / g.dtheta;  // no hit at all: an arc as long as dz
  if (!outer.empty()) {
    std::nth_element(outer.begin(), outer.begin() + std::ptrdiff_t(outer.size() / 2), outer.end());
    rho = outer[outer.size() / 2];
  }
  double h = 0.5 * std::min(g.dz, std::max(rho, 1e-3) * g.dtheta);
  // A coarser sampling rather than a refusal: prepare has already checked
  // the input against its point limit with its own, similar, edge length.
  while (estimateDensePoints(mesh, h) > kMaxAreaSamples) h *= 1.5;
  LabelledCloud area = densify(mesh, h, std::size_t(-1));
  const Eigen::Vector3f ez = frame.ez().cast<float>(), o = frame.origin().cast<float>();
  for (std::size_t k = 0; k < area.size(); ++k) {
    const Eigen::Vector3f d = area.points[k] - o;
    if (area.normals[k].dot(d - d.dot(ez) * ez) < 0) area.normals[k] = -area.normals[k];
  }
  return area;
}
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
  const LabelledCloud area = areaSamples(mesh, frame, g, rows, row_counts);
  const BinnedCloud bins = binCloud(area, frame, g, g.z_min, g.z_min + g.j_max * g.dz);
  const PackedSamples& near = bins.samples;

  // Packed in cell order: the cell's ray hits, then its area samples.
  std::vector<std::size_t> offsets{0};
  offsets.reserve(g.cells() + 1);
  std::vector<SurfaceSample> samples;
  samples.reserve(near.samples().size() + g.cells());
  for (int i = 0; i < g.i_max; ++i) {
    std::size_t first = 0;
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t hits = row_counts[std::size_t(i)][std::size_t(j)];
      samples.insert(samples.end(), rows[std::size_t(i)].begin() + std::ptrdiff_t(first),
                     rows[std::size_t(i)].begin() + std::ptrdiff_t(first + hits));
      first += hits;
      const std::size_t c = g.index(i, j);
      for (std::size_t k = near.offsets()[c]; k < near.offsets()[c + 1]; ++k) {
        SurfaceSample a = near.samples()[k];
        a.footprint_only = true;
        samples.push_back(a);
      }
      offsets.push_back(samples.size());
    }
    std::vector<SurfaceSample>().swap(rows[std::size_t(i)]);
  }
  return PackedSamples(std::move(offsets), std::move(samples));
}

}  // namespace climbcover
