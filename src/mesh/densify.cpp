// Densification: every triangle is refined into a regular sub-triangulation
// whose edges are at most max_edge long, and the refinement's vertices become
// the cloud.
//
// Why not CGAL's PMP::split_long_edges: it bisects the listed edges but not
// the edges it adds to keep faces triangular, so long CAD panels end up as
// fans with no vertex inside (cells of the grid without points). Bisecting
// those too (longest-edge bisection) keeps the shape of thin input triangles,
// and the long thin fuselage panels of a CAD export then refine into
// millions of slivers (4.2 million points on the example instead of about
// half a million). A per-triangle lattice along the two edges at the largest
// angle gives edges <= max_edge with a point density close to the minimum
// for any triangle shape, in one linear pass, and deterministically.
#include "climbcover/mesh/densify.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "climbcover/core/error.hpp"

namespace climbcover {
namespace {

struct PointHash {
  std::size_t operator()(const Eigen::Vector3f& p) const {
    std::uint32_t b[3];
    std::memcpy(b, p.data(), sizeof b);
    return (std::size_t(b[0]) * 73856093u) ^ (std::size_t(b[1]) * 19349663u) ^ (std::size_t(b[2]) * 83492791u);
  }
};

// Lattice counts along c->a and c->b so that the three edge directions of
// the sub-triangles (u, v and u - v) are all at most h.
std::pair<int, int> latticeCounts(const Eigen::Vector3d& ca, const Eigen::Vector3d& cb, double h) {
  int n1 = std::max(1, int(std::ceil(ca.norm() / h))), n2 = std::max(1, int(std::ceil(cb.norm() / h)));
  for (int guard = 0; guard < 64 && (ca / n1 - cb / n2).norm() > h; ++guard) {
    // Refine the direction whose step is longer; the angle at c is >= 60
    // degrees, so this converges in a few steps.
    if (ca.norm() / n1 >= cb.norm() / n2)
      n1 = int(std::ceil(n1 * 1.25));
    else
      n2 = int(std::ceil(n2 * 1.25));
  }
  return {n1, n2};
}

}  // namespace

std::size_t estimateDensePoints(const LabelledMesh& mesh, double max_edge) {
  std::size_t n = 0;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    const auto [n1, n2] = latticeCounts(a - c, b - c, max_edge);
    n += std::size_t(n1 + 1) * std::size_t(n2 + 1) / 2 + std::size_t(n1 + n2) + 1;
  }
  return n;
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
  cloud.points.reserve(estimate);
  cloud.labels.reserve(estimate);
  cloud.normals.reserve(estimate);

  // Faces part by part (in part order) so the output order is stable; points
  // shared by neighbouring triangles of a part (its vertices, and edge points
  // where both sides sample the edge alike) are kept once.
  std::vector<std::vector<std::size_t>> by_part(mesh.parts.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) by_part[mesh.face_part[f]].push_back(f);
  // Point -> its index in the cloud, so a point shared by several faces
  // (a vertex, or an edge point both sides sample alike) is kept once with
  // the mean of their normals: at a facet edge, the outermost point then
  // carries the edge's normal, not one facet's.
  std::unordered_map<Eigen::Vector3f, std::size_t, PointHash> seen;
  for (std::size_t p = 0; p < by_part.size(); ++p) {
    seen.clear();
    const LabelId label = mesh.parts[p].label;
    for (std::size_t f : by_part[p]) {
      const auto& t = mesh.faces[f];
      // c: the vertex at the largest angle, opposite the longest edge.
      int k = 0;
      double longest = -1;
      for (int e = 0; e < 3; ++e) {
        const double l = (mesh.vertices[t[(e + 1) % 3]] - mesh.vertices[t[(e + 2) % 3]]).squaredNorm();
        if (l > longest) longest = l, k = e;
      }
      const Eigen::Vector3d& c = mesh.vertices[t[k]];
      const Eigen::Vector3d ca = mesh.vertices[t[(k + 1) % 3]] - c, cb = mesh.vertices[t[(k + 2) % 3]] - c;
      const auto [n1, n2] = latticeCounts(ca, cb, max_edge);
      const Eigen::Vector3d fn = ca.cross(cb);
      // The face's own normal: exact for a mesh, where PCA over neighbours
      // would blur it across creases (winding is fixed to outward later).
      const Eigen::Vector3f normal = fn.norm() > 0 ? Eigen::Vector3f(fn.normalized().cast<float>()) : Eigen::Vector3f::Zero();
      // A point strictly inside the triangle lies on no other face of a
      // part (faces meet only at edges), so only edge points are looked up:
      // most of a large panel's points skip the hash map, which cost more
      // than everything else in densify (a cache miss and a node per point).
      auto emitInterior = [&](const Eigen::Vector3f& q) {
        cloud.points.push_back(q);
        cloud.labels.push_back(label);
        cloud.normals.push_back(normal);
      };
      auto emit = [&](const Eigen::Vector3f& q) {
        const auto [it, fresh] = seen.try_emplace(q, cloud.points.size());
        if (fresh) {
          cloud.points.push_back(q);
          cloud.labels.push_back(label);
          cloud.normals.push_back(normal);
        } else {
          // Windings may disagree in a soup: add the normal facing the same way.
          Eigen::Vector3f& n = cloud.normals[it->second];
          n += n.dot(normal) < 0 ? Eigen::Vector3f(-normal) : normal;
        }
      };
      for (int s = 0; s <= n1; ++s) {
        // t/n2 <= 1 - s/n1, in integers to avoid rounding at the far edge.
        const int t_max = int((std::int64_t(n1 - s) * n2) / n1);
        for (int u = 0; u <= t_max; ++u) {
          const Eigen::Vector3f q = (c + ca * (double(s) / n1) + cb * (double(u) / n2)).cast<float>();
          // Interior: s, u > 0 and s/n1 + u/n2 < 1 (in integers, as t_max).
          const bool interior = s > 0 && u > 0 && std::int64_t(u) * n1 < std::int64_t(n1 - s) * n2;
          if (interior)
            emitInterior(q);
          else
            emit(q);
        }
        // The far edge itself (s/n1 + t/n2 == 1) when the lattice misses it.
        if ((std::int64_t(n1 - s) * n2) % n1 != 0) {
          const double tt = double(n1 - s) / n1;
          const Eigen::Vector3f q = (c + ca * (double(s) / n1) + cb * tt).cast<float>();
          emit(q);
        }
      }
    }
    if (cloud.points.size() > max_points)
      throw InputError("--max-edge", "densifying made more than " + std::to_string(max_points) + " points");
  }
  for (auto& n : cloud.normals)
    if (n.norm() > 0) n.normalize();
  st.output_points = cloud.points.size();
  if (stats) *stats = st;
  return cloud;
}

}  // namespace climbcover
