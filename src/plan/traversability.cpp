#include "climbcover/plan/traversability.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>

#include "climbcover/core/error.hpp"
#include "components.hpp"
#include "large_buffer.hpp"

namespace climbcover {
namespace {

// Free mask: traversable and farther than r from every non-traversable cell
// (the disk |d|^2 <= r^2), theta periodic. Exact and linear in cells, in
// integers, in two separable passes:
//   1. along i (periodic), per column: the distance v to the nearest
//      obstacle in the same column, capped at r + 1 ("farther than r");
//   2. along j, per row: a cell is blocked when some column j' holds an
//      obstacle at v <= r rows with (j - j')^2 + v^2 <= r^2, i.e. when j
//      lies in [j' - h(v), j' + h(v)], h(v) = floor(sqrt(r^2 - v^2)); one
//      sweep each way covers the right and left halves of those intervals.
// (OpenCV's "precise" distance transform is not used: it works in float and
// misplaces the boundary by a cell once squared distances reach millions.)
template <class Dist>
void dilatedFreeWith(const GridGeometry& g, const std::vector<std::uint8_t>& b, int r,
                     std::vector<std::uint8_t>& free) {
  const int rows = g.i_max, cols = g.j_max;
  const Dist cap = Dist(r + 1);
  std::vector<Dist> v, run(std::size_t(cols), cap);
  detail::assignLarge(v, g.cells(), cap);
  // Pass 1, downwards then upwards, each primed with the r + 1 rows that
  // precede row 0 (or follow the last row) across the seam.
  const auto step = [&](int i, Dist* out) {
    const std::uint8_t* br = &b[g.index(g.wrapRow(i), 0)];
    for (int j = 0; j < cols; ++j) {
      const Dist n = br[j] ? Dist(run[std::size_t(j)] < cap ? run[std::size_t(j)] + 1 : cap) : Dist(0);
      run[std::size_t(j)] = n;
      if (out && n < out[j]) out[j] = n;
    }
  };
  for (int i = -(r + 1); i < 0; ++i) step(i, nullptr);
  for (int i = 0; i < rows; ++i) step(i, &v[g.index(i, 0)]);
  std::fill(run.begin(), run.end(), cap);
  for (int i = rows + r; i >= rows; --i) step(i, nullptr);
  for (int i = rows - 1; i >= 0; --i) step(i, &v[g.index(i, 0)]);

  // Pass 2.
  std::vector<int> half(std::size_t(r) + 1);
  for (int d = 0; d <= r; ++d) {
    int h = int(std::sqrt(double(r) * r - double(d) * d));
    while (std::int64_t(h + 1) * (h + 1) + std::int64_t(d) * d <= std::int64_t(r) * r) ++h;
    while (std::int64_t(h) * h + std::int64_t(d) * d > std::int64_t(r) * r) --h;
    half[std::size_t(d)] = h;
  }
  detail::assignLarge(free, g.cells(), std::uint8_t(0));
  for (int i = 0; i < rows; ++i) {
    const Dist* vr = &v[g.index(i, 0)];
    const std::uint8_t* br = &b[g.index(i, 0)];
    std::uint8_t* fr = &free[g.index(i, 0)];
    long reach = -1;
    for (int j = 0; j < cols; ++j) {
      if (vr[j] <= Dist(r)) reach = std::max(reach, long(j) + half[vr[j]]);
      fr[j] = (br[j] != 0 && long(j) > reach) ? 1 : 0;
    }
    reach = cols;
    for (int j = cols - 1; j >= 0; --j) {
      if (vr[j] <= Dist(r)) reach = std::min(reach, long(j) - half[vr[j]]);
      if (long(j) >= reach) fr[j] = 0;
    }
  }
}

void dilatedFree(const GridGeometry& g, const std::vector<std::uint8_t>& b, int r, std::vector<std::uint8_t>& free) {
  if (r < 0xfffe)
    dilatedFreeWith<std::uint16_t>(g, b, r, free);
  else
    dilatedFreeWith<std::uint32_t>(g, b, r, free);
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[std::size_t(x)] != x) {
    parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    x = parent[std::size_t(x)];
  }
  return x;
}

// 8-connected components of the cells where mask != 0, ids renumbered 1..n
// in row-major order of each component's first cell (deterministic whatever
// labelling algorithm OpenCV picks). With `join_seam`, components touching
// across the seam (row 0 against row i_max-1, 8-neighbourhood) are merged.
// Returns n; fills `ids` (0 outside the mask) and, if given, cells per id.
int components(const GridGeometry& g, const std::uint8_t* mask, bool join_seam, std::vector<std::int32_t>& ids,
               std::vector<std::size_t>* sizes) {
  detail::assignLarge(ids, g.cells(), std::int32_t(0));
  if (sizes) sizes->assign(1, 0);
  const int n = labelComponents8(g.i_max, g.j_max, mask, ids.data());
  if (n <= 0) return 0;

  std::vector<int> parent(std::size_t(n) + 1);
  std::iota(parent.begin(), parent.end(), 0);
  if (join_seam && g.i_max >= 2) {
    const std::int32_t* top = &ids[g.index(g.i_max - 1, 0)];
    const std::int32_t* bottom = &ids[g.index(0, 0)];
    for (int j = 0; j < g.j_max; ++j) {
      if (bottom[j] == 0) continue;
      for (int dj = -1; dj <= 1; ++dj) {
        const int j2 = j + dj;
        if (j2 < 0 || j2 >= g.j_max || top[j2] == 0) continue;
        const int a = findRoot(parent, bottom[j]), c = findRoot(parent, top[j2]);
        if (a != c) parent[std::size_t(std::max(a, c))] = std::min(a, c);
      }
    }
  }
  std::vector<std::int32_t> remap(std::size_t(n) + 1, 0);  // OpenCV label -> final id
  std::vector<std::int32_t> root_id(std::size_t(n) + 1, 0);
  std::vector<std::size_t> count(std::size_t(n) + 1, 0);
  int next = 0;
  for (std::int32_t& v : ids) {
    if (v == 0) continue;
    std::int32_t& r = remap[std::size_t(v)];
    if (r == 0) {
      std::int32_t& id = root_id[std::size_t(findRoot(parent, v))];
      if (id == 0) id = ++next;
      r = id;
    }
    v = r;
    ++count[std::size_t(r)];
  }
  if (sizes) sizes->assign(count.begin(), count.begin() + next + 1);
  return next;
}

}  // namespace

std::size_t Traversability::freeCells() const {
  return std::accumulate(region_cells.begin(), region_cells.end(), std::size_t(0));
}

std::size_t Traversability::traversableCells() const {
  std::size_t n = 0;
  for (std::uint8_t v : traversable) n += v != 0;
  return n;
}

int Traversability::largestRegion() const {
  int best = 0;
  for (int r = 1; r <= regions; ++r)
    if (best == 0 || region_cells[std::size_t(r)] > region_cells[std::size_t(best)]) best = r;
  return best;
}

Traversability traversabilityFromFree(const GridGeometry& geometry, std::vector<std::uint8_t> traversable,
                                      std::vector<std::uint8_t> free, int delta_j) {
  if (traversable.size() != geometry.cells() || free.size() != geometry.cells())
    throw InputError("assets", "traversability grid has " + std::to_string(traversable.size()) + " cells, expected " +
                                   std::to_string(geometry.cells()));
  Traversability t;
  t.geometry = geometry;
  t.delta_j = delta_j;
  for (auto& v : traversable) v = v != 0 ? 1 : 0;
  t.traversable = std::move(traversable);
  t.free = std::move(free);
  for (std::size_t k = 0; k < t.free.size(); ++k) t.free[k] = (t.free[k] && t.traversable[k]) ? 1 : 0;

  std::vector<std::uint8_t> blocked;
  detail::assignLarge(blocked, t.free.size(), std::uint8_t(0));
  for (std::size_t k = 0; k < t.free.size(); ++k) blocked[k] = t.free[k] ? 0 : 1;
  t.obstacles = components(geometry, blocked.data(), /*join_seam=*/true, t.obstacle, nullptr);
  t.regions = components(geometry, t.free.data(), /*join_seam=*/false, t.region, &t.region_cells);
  return t;
}

Traversability computeTraversability(const GridGeometry& geometry, std::vector<std::uint8_t> traversable,
                                     int delta_j) {
  if (traversable.size() != geometry.cells())
    throw InputError("assets", "traversability grid has " + std::to_string(traversable.size()) + " cells, expected " +
                                   std::to_string(geometry.cells()));
  if (delta_j < 0) throw InputError("--delta-j", "the dilation radius must not be negative");
  for (auto& v : traversable) v = v != 0 ? 1 : 0;
  std::vector<std::uint8_t> free;
  dilatedFree(geometry, traversable, delta_j, free);
  return traversabilityFromFree(geometry, std::move(traversable), std::move(free), delta_j);
}

std::vector<std::uint8_t> traversabilityGrid(const GridAssets& assets) {
  const GridGeometry& g = assets.geometry;
  if (assets.label.size() != g.cells() || assets.radius.size() != g.cells() || assets.normal.size() != 3 * g.cells())
    throw InputError("assets", "the label, radius and normal layers do not match the " + std::to_string(g.i_max) +
                                   " x " + std::to_string(g.j_max) + " grid");
  // One lookup per label id, not per cell.
  std::uint8_t traversable_id[256];
  for (int id = 0; id < 256; ++id) traversable_id[id] = assets.labels.traversable(LabelId(id)) ? 1 : 0;
  std::vector<std::uint8_t> b;
  detail::assignLarge(b, g.cells(), std::uint8_t(0));
  for (std::size_t k = 0; k < b.size(); ++k) {
    b[k] = traversable_id[assets.label[k]];
    if (b[k] && !std::isfinite(assets.radius[k])) {
      const CellIndex c = g.cell(k);
      throw InputError("assets", "cell (" + std::to_string(c.i) + ", " + std::to_string(c.j) + ") is '" +
                                     assets.labels.name(assets.label[k]) +
                                     "' (traversable) but has no radius; re-run prepare");
    }
  }
  return b;
}

Traversability computeTraversability(const GridAssets& assets, int delta_j) {
  return computeTraversability(assets.geometry, traversabilityGrid(assets), delta_j);
}

}  // namespace climbcover
