#include "climbcover/segment/grid_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "climbcover/core/union_find.hpp"

namespace climbcover {
namespace {

// 21 bits per axis in one 64-bit key.
constexpr int kAxisBits = 21;
constexpr std::int64_t kAxisCells = std::int64_t(1) << kAxisBits;

std::uint64_t keyOf(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (std::uint64_t(x) << (2 * kAxisBits)) | (std::uint64_t(y) << kAxisBits) | std::uint64_t(z);
}

}  // namespace

std::vector<std::int32_t> gridClusters(const std::vector<Eigen::Vector3f>& points, double tolerance,
                                       std::size_t min_points) {
  const std::size_t n = points.size();
  std::vector<std::int32_t> id(n, -1);
  if (n == 0 || !(tolerance > 0)) return id;
  Eigen::Vector3f lo = points[0], hi = points[0];
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // Cells at least the tolerance wide (wider if the extent would need more
  // than 2^21 per axis): every neighbour of a point is then in the 27 cells
  // around its own.
  const double extent = double((hi - lo).maxCoeff());
  const double cell = std::max(tolerance, extent / double(kAxisCells - 2));
  const float tol2 = float(tolerance * tolerance);
  auto cellOf = [&](const Eigen::Vector3f& p, int axis) {
    return std::clamp<std::int64_t>(std::int64_t(std::floor(double(p[axis] - lo[axis]) / cell)), 0, kAxisCells - 2) + 1;
  };
  // The points sorted by cell (stable: by index within a cell), so that a
  // cell is one run of `order`.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  for (std::size_t k = 0; k < n; ++k)
    keyed[k] = {keyOf(cellOf(points[k], 0), cellOf(points[k], 1), cellOf(points[k], 2)), std::uint32_t(k)};
  std::sort(keyed.begin(), keyed.end());
  std::vector<Eigen::Vector3f> sorted(n);
  for (std::size_t k = 0; k < n; ++k) sorted[k] = points[keyed[k].second];
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> runs;  // cell -> [begin, end) in sorted
  runs.reserve(n / 4 + 16);
  for (std::size_t b = 0; b < n;) {
    std::size_t e = b;
    while (e < n && keyed[e].first == keyed[b].first) ++e;
    runs.emplace(keyed[b].first, std::make_pair(std::uint32_t(b), std::uint32_t(e)));
    b = e;
  }
  // Union over sorted positions. Each pair of neighbouring cells is met
  // once: the cell itself (pairs a < b) and the 13 neighbours with a larger
  // key offset.
  UnionFind sets(n);
  const std::int64_t mask = kAxisCells - 1;
  for (const auto& [key, run] : runs) {
    const std::int64_t cx = std::int64_t(key >> (2 * kAxisBits)) & mask, cy = std::int64_t(key >> kAxisBits) & mask,
                       cz = std::int64_t(key) & mask;
    for (std::uint32_t a = run.first; a < run.second; ++a)
      for (std::uint32_t b = a + 1; b < run.second; ++b)
        if ((sorted[a] - sorted[b]).squaredNorm() < tol2) sets.unite(a, b);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (std::make_tuple(dx, dy, dz) <= std::make_tuple(0, 0, 0)) continue;  // the other half meets this pair
          const auto it = runs.find(keyOf(cx + dx, cy + dy, cz + dz));
          if (it == runs.end()) continue;
          for (std::uint32_t a = run.first; a < run.second; ++a)
            for (std::uint32_t b = it->second.first; b < it->second.second; ++b)
              if ((sorted[a] - sorted[b]).squaredNorm() < tol2) sets.unite(a, b);
        }
  }
  // Sizes per component, then ids by each component's lowest point index.
  std::vector<std::uint32_t> root_of(n);  // by point index
  for (std::size_t k = 0; k < n; ++k) root_of[keyed[k].second] = sets.find(std::uint32_t(k));
  std::vector<std::uint32_t> size(n, 0);
  for (std::uint32_t r : root_of) ++size[r];
  std::vector<std::int32_t> number(n, -1);
  std::int32_t next = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t r = root_of[k];
    if (size[r] < min_points) continue;
    if (number[r] < 0) number[r] = next++;
    id[k] = number[r];
  }
  return id;
}

}  // namespace climbcover
