#include "footprint_iou.hpp"

#include <cmath>

namespace climbcover::test {
namespace {
bool attachedObstacle(const GridAssets& g, LabelId l) {
  const LabelInfo* info = g.labels.find(l);
  return info && info->attached;
}

// The cell of `to` at the surface point of cell c of `from` (its R; the two
// frames' axes differ slightly), or -1 beyond `to`'s axial extent.
long partner(const GridAssets& from, const GridAssets& to, std::size_t c, const Eigen::Isometry3d& move) {
  const CellIndex ij = from.geometry.cell(c);
  const double rho = std::isfinite(from.radius[c]) ? double(from.radius[c]) : 1.0;
  const Eigen::Vector3d p = move * from.frame.toCartesian(rho, from.geometry.theta(ij.i), from.geometry.axial(ij.j));
  const Cylindrical q = to.frame.toCylindrical(p);
  const int j = to.geometry.colOf(q.axial);
  if (j < 0 || j >= to.geometry.j_max) return -1;
  return long(to.geometry.index(to.geometry.rowOf(q.theta), j));
}
}  // namespace

double attachedIoU(const GridAssets& a, const GridAssets& b, const Eigen::Isometry3d& a_to_b) {
  std::size_t inter = 0, only_a = 0, only_b = 0;
  for (std::size_t c = 0; c < a.label.size(); ++c) {
    if (!attachedObstacle(a, a.label[c])) continue;
    const long d = partner(a, b, c, a_to_b);
    (d >= 0 && attachedObstacle(b, b.label[std::size_t(d)]) ? inter : only_a)++;
  }
  const Eigen::Isometry3d b_to_a = a_to_b.inverse();
  for (std::size_t c = 0; c < b.label.size(); ++c) {
    if (!attachedObstacle(b, b.label[c])) continue;
    const long d = partner(b, a, c, b_to_a);
    if (!(d >= 0 && attachedObstacle(a, a.label[std::size_t(d)]))) ++only_b;
  }
  const std::size_t uni = inter + only_a + only_b;
  return uni ? double(inter) / double(uni) : 1.0;
}

GridAssets visibleFootprints(const GridAssets& grid, const LabelledCloud& cloud, UnfoldSettings settings,
                             double hidden) {
  const GridGeometry& g = grid.geometry;
  LabelledCloud seen = cloud;
  for (std::size_t k = 0; k < seen.size(); ++k) {
    if (!attachedObstacle(grid, seen.labels[k])) continue;
    const Cylindrical q = grid.frame.toCylindrical(seen.points[k].cast<double>());
    const int j = g.colOf(q.axial);
    if (j < 0 || j >= g.j_max) continue;
    const float r = grid.radius[g.index(g.rowOf(q.theta), j)];
    if (std::isfinite(r) && q.rho < double(r) - hidden) seen.labels[k] = label::kEmpty;
  }
  settings.z_range = {g.z_min, g.z_min + g.dz * g.j_max};
  return unfold(seen, grid.frame, grid.labels, settings).grid;
}

}  // namespace climbcover::test
