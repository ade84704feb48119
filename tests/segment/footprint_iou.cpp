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

}  // namespace climbcover::test
