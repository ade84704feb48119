#include "climbcover/coverage/skin_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "climbcover/core/error.hpp"
#include "jitter.hpp"

namespace climbcover::coverage {

SkinSamples skinFromMesh(const LabelledMesh& mesh, const GridAssets& assets, const MeshSkinSettings& settings,
                         MeshSkinStats* stats) {
  const double h = settings.sampling.spacing;
  if (!(h > 0) || !std::isfinite(h)) throw InputError("--spacing", "must be a positive length in metres");
  if (!(settings.radius_tol > 0)) throw InputError("--radius-tol", "must be a positive length in metres");
  const GridGeometry& g = assets.geometry;
  SkinSamples skin;
  skin.geometry = g;
  skin.frame = assets.frame;
  skin.labels = assets.labels;
  skin.spacing = h;
  skin.lattice.resize(g.cells());
  for (std::size_t c = 0; c < g.cells(); ++c) skin.lattice[c] = cellLattice(assets, c, h);

  MeshSkinStats st;
  // Samples per triangle, counted first so that the work can be split.
  std::vector<std::size_t> first(mesh.faces.size() + 1, 0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double e = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const std::size_t n = std::size_t(std::max(1.0, std::ceil(e / h - 1e-9)));
    first[f + 1] = first[f] + n * n;
    if (first[f + 1] >= (std::size_t(1) << 31))
      throw InputError("--spacing", "gives more than 2^31 samples on this mesh; use a larger spacing");
  }
  struct Candidate {
    std::uint32_t cell;
    SkinSample s;
  };
  // Triangles in fixed chunks, each chunk's kept samples in triangle order:
  // concatenated, the order is the triangles' whatever the threads.
  constexpr std::size_t kChunk = 4096;
  const std::size_t chunks = (mesh.faces.size() + kChunk - 1) / kChunk;
  std::vector<std::vector<Candidate>> kept(chunks);
  double mesh_area = 0, off_label = 0, off_radius = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : mesh_area, off_label, off_radius)
  for (std::ptrdiff_t ci = 0; ci < std::ptrdiff_t(chunks); ++ci)
  for (std::size_t f = std::size_t(ci) * kChunk; f < std::min(mesh.faces.size(), std::size_t(ci + 1) * kChunk); ++f) {
    const auto& t = mesh.faces[f];
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double area = cross.norm() / 2;
    mesh_area += area;
    if (!(area > 0)) continue;
    const std::size_t n = std::size_t(std::llround(std::sqrt(double(first[f + 1] - first[f]))));
    const Eigen::Vector3d u = (b - a) / double(n), v = (c - a) / double(n);
    const double sub_area = area / double(n * n);
    Eigen::Vector3d normal = cross.normalized();
    std::size_t k = 0;
    // Sub-triangles: (p, q) with p + q < n upright, p + q < n - 1 inverted.
    for (std::size_t p = 0; p < n; ++p)
      for (std::size_t q = 0; p + q < n; ++q)
        for (int inverted = 0; inverted < 2; ++inverted) {
          if (inverted && p + q + 1 >= n) continue;
          auto [r1, r2] = jitter(settings.sampling.seed, f, k);
          if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;  // uniform in the triangle
          const Eigen::Vector3d corner = a + double(p) * u + double(q) * v;
          const Eigen::Vector3d x = inverted ? Eigen::Vector3d(corner + u + v - r1 * u - r2 * v)
                                             : Eigen::Vector3d(corner + r1 * u + r2 * v);
          ++k;
          const Cylindrical cyl = assets.frame.toCylindrical(x);
          const int i = g.rowOf(cyl.theta), j = g.colOf(cyl.axial);
          if (j < 0 || j >= g.j_max) {
            off_label += sub_area;
            continue;
          }
          const std::size_t cell = g.index(i, j);
          if (skin.lattice[cell].n_theta == 0) {
            off_label += sub_area;
            continue;
          }
          const SurfacePoint sp = gridSurface(assets, cyl.theta, cyl.axial);
          if (!(std::abs(cyl.rho - sp.rho) <= settings.radius_tol)) {
            off_radius += sub_area;
            continue;
          }
          Candidate& cd = kept[std::size_t(ci)].emplace_back();
          cd.cell = std::uint32_t(cell);
          cd.s.position = x.cast<float>();
          const Eigen::Vector3d radial = assets.frame.radial(cyl.theta);
          cd.s.normal = (normal.dot(radial) < 0 ? -normal : normal).cast<float>();
          cd.s.theta = float(cyl.theta);
          cd.s.axial = float(cyl.axial);
          cd.s.area = float(sub_area);
          cd.s.label = assets.label[cell];
        }
  }
  st.mesh_area_m2 = mesh_area;
  st.rejected_label_m2 = off_label;
  st.rejected_radius_m2 = off_radius;
  // Grouped by cell, in triangle order within a cell (a counting sort).
  skin.cell_begin.assign(g.cells() + 1, 0);
  for (const auto& chunk : kept)
    for (const Candidate& cd : chunk) ++skin.cell_begin[cd.cell + 1];
  std::partial_sum(skin.cell_begin.begin(), skin.cell_begin.end(), skin.cell_begin.begin());
  std::vector<std::uint32_t> fill(skin.cell_begin.begin(), skin.cell_begin.end() - 1);
  skin.samples.resize(skin.cell_begin.back());
  for (const auto& chunk : kept)
    for (const Candidate& cd : chunk) skin.samples[fill[cd.cell]++] = cd.s;
  if (stats) *stats = st;
  return skin;
}

}  // namespace climbcover::coverage
