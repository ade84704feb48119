// Where two grids' attached footprints differ (footprint_diff.hpp). Only
// printed on request: it is how the A330-MRTT's lost IoU was traced to the
// wing box and the tailplane's carry-through (docs/segmentation.md).
#include "footprint_diff.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace climbcover::test {
namespace {
bool attachedIn(const GridAssets& g, LabelId l) {
  const LabelInfo* info = g.labels.find(l);
  return info && info->attached;
}
long cellAtSamePlace(const GridAssets& from, const GridAssets& to, std::size_t c) {
  const CellIndex ij = from.geometry.cell(c);
  const double rho = std::isfinite(from.radius[c]) ? double(from.radius[c]) : 1.0;
  const Eigen::Vector3d p = from.frame.toCartesian(rho, from.geometry.theta(ij.i), from.geometry.axial(ij.j));
  const Cylindrical q = to.frame.toCylindrical(p);
  const int j = to.geometry.colOf(q.axial);
  if (j < 0 || j >= to.geometry.j_max) return -1;
  return long(to.geometry.index(to.geometry.rowOf(q.theta), j));
}
}  // namespace

void printAttachedDiff(const GridAssets& a, const GridAssets& b) {
  const GridGeometry& g = a.geometry;
  // Per cell of a: 0 neither, 1 both, 2 a only, 3 b only (b's cell at the same place).
  std::vector<int> st(g.cells(), 0);
  std::vector<LabelId> bl(g.cells(), 0);
  std::map<std::string, std::array<std::size_t, 3>> per;  // label -> both, a only, b only
  for (std::size_t c = 0; c < g.cells(); ++c) {
    const long d = cellAtSamePlace(a, b, c);
    const bool ia = attachedIn(a, a.label[c]);
    const bool ib = d >= 0 && attachedIn(b, b.label[std::size_t(d)]);
    bl[c] = d >= 0 ? b.label[std::size_t(d)] : 0;
    st[c] = ia && ib ? 1 : ia ? 2 : ib ? 3 : 0;
    if (ia) per[a.labels.name(a.label[c])][ib ? 0 : 1]++;
    if (ib && !ia) per["(b) " + b.labels.name(bl[c])][2]++;
  }
  std::printf("a: z %.2f..%.2f, b: z %.2f..%.2f\n", g.z_min, g.z_min + g.dz * g.j_max, b.geometry.z_min,
              b.geometry.z_min + b.geometry.dz * b.geometry.j_max);
  std::printf("per label (a-grid view): both / a only / b only\n");
  for (const auto& [n, v] : per) std::printf("  %-22s %6zu %6zu %6zu\n", n.c_str(), v[0], v[1], v[2]);
  // Components of a-only and b-only cells (4-neighbour, theta periodic).
  std::vector<int> comp(g.cells(), -1);
  int nc = 0;
  for (std::size_t c0 = 0; c0 < g.cells(); ++c0) {
    if (st[c0] < 2 || comp[c0] >= 0) continue;
    std::vector<std::size_t> q{c0};
    comp[c0] = nc;
    double th_lo = 1e9, th_hi = -1e9, z_lo = 1e9, z_hi = -1e9;
    std::size_t edge = 0;  // cells 4-adjacent to a "both" cell
    std::map<std::string, int> labs;
    for (std::size_t h = 0; h < q.size(); ++h) {
      const CellIndex ij = g.cell(q[h]);
      const double th = g.theta(ij.i) * 180 / M_PI, z = g.axial(ij.j);
      th_lo = std::min(th_lo, th), th_hi = std::max(th_hi, th), z_lo = std::min(z_lo, z), z_hi = std::max(z_hi, z);
      labs[st[c0] == 2 ? a.labels.name(a.label[q[h]]) + "/b:" + b.labels.name(bl[q[h]])
                       : b.labels.name(bl[q[h]]) + "/a:" + a.labels.name(a.label[q[h]])]++;
      bool near_both = false;
      const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int j = ij.j + dj[k];
        if (j < 0 || j >= g.j_max) continue;
        const std::size_t n = g.index(g.wrapRow(ij.i + di[k]), j);
        if (st[n] == 1) near_both = true;
        if (st[n] == st[c0] && comp[n] < 0) comp[n] = nc, q.push_back(n);
      }
      edge += near_both;
    }
    if (q.size() >= 3) {
      std::printf("%s comp %3d: %4zu cells (%zu beside both) theta %.1f..%.1f z %.2f..%.2f :", st[c0] == 2 ? "A-ONLY" : "B-ONLY",
                  nc, q.size(), edge, th_lo, th_hi, z_lo, z_hi);
      for (const auto& [n, k] : labs) std::printf(" %s=%d", n.c_str(), k);
      std::printf("\n");
    }
    ++nc;
  }
  // A map, rows theta, columns z: '#' both, 'a' a only, 'b' b only, '.'
  // skin in a, ' ' no surface in a. CLIMBCOVER_SEGMENT_DIFF_MAP="z0,z1".
  if (const char* range = std::getenv("CLIMBCOVER_SEGMENT_DIFF_MAP")) {
    double z0 = -1e9, z1 = 1e9;
    std::sscanf(range, "%lf,%lf", &z0, &z1);
    std::printf("map of z %.2f .. %.2f\n", z0, z1);
    for (int i = 0; i < g.i_max; ++i) {
      std::printf("%7.1f ", g.theta(i) * 180 / M_PI);
      for (int j = 0; j < g.j_max; ++j)
        if (g.axial(j) >= z0 && g.axial(j) <= z1)
          std::putchar(std::isfinite(a.radius[g.index(i, j)]) || st[g.index(i, j)] ? ".#ab"[st[g.index(i, j)]] : ' ');
      std::printf("\n");
    }
  }
}


void printLostSamples(const GridAssets& a, const LabelledCloud& ca, const GridAssets& b, const LabelledCloud& cb,
                      double tol) {
  auto key = [](const Eigen::Vector3f& p) {
    return std::to_string(std::lround(p.x() * 1e4)) + "," + std::to_string(std::lround(p.y() * 1e4)) + "," +
           std::to_string(std::lround(p.z() * 1e4));
  };
  std::unordered_map<std::string, std::size_t> at;
  for (std::size_t k = 0; k < cb.size(); ++k) at.emplace(key(cb.points[k]), k);
  const GridGeometry& g = a.geometry;
  std::map<std::string, std::array<double, 3>> tally;  // count, sum of (rho_b - R_b), found-in-b
  for (std::size_t k = 0; k < ca.size(); ++k) {
    if (!attachedIn(a, ca.labels[k])) continue;
    const Cylindrical q = a.frame.toCylindrical(ca.points[k].cast<double>());
    const int j = g.colOf(q.axial);
    if (j < 0 || j >= g.j_max) continue;
    const std::size_t c = g.index(g.rowOf(q.theta), j);
    if (!attachedIn(a, a.label[c]) || !(std::abs(q.rho - double(a.radius[c])) <= tol)) continue;
    const long d = cellAtSamePlace(a, b, c);
    if (d >= 0 && attachedIn(b, b.label[std::size_t(d)])) continue;
    const auto it = at.find(key(ca.points[k]));
    std::string n = a.labels.name(ca.labels[k]) + " -> ";
    double off = 0;
    if (it == at.end()) n += "(not in b)";
    else {
      n += b.labels.name(cb.labels[it->second]);
      const Cylindrical qb = b.frame.toCylindrical(cb.points[it->second].cast<double>());
      const int jb = b.geometry.colOf(qb.axial);
      if (jb >= 0 && jb < b.geometry.j_max) off = qb.rho - double(b.radius[b.geometry.index(b.geometry.rowOf(qb.theta), jb)]);
      n += off > tol ? " (above b's R)" : off < -tol ? " (below b's R)" : " (within)";
    }
    auto& t = tally[n];
    t[0] += 1, t[1] += off;
  }
  std::printf("a's footprint samples in cells b does not see as attached:\n");
  for (const auto& [n, t] : tally) std::printf("  %-50s %7.0f  mean rho-R_b %.3f\n", n.c_str(), t[0], t[1] / t[0]);
}

}  // namespace climbcover::test
