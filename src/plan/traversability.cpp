#include "climbcover/plan/traversability.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <string>

#include "climbcover/core/error.hpp"

namespace climbcover {
namespace {

// Free mask: traversable and farther than r from every non-traversable cell,
// theta periodic. The rows are padded by r wrapped rows on each side so that
// the distance transform sees the obstacles across the seam; the exact (Felzenszwalb)
// Euclidean transform is linear in cells, unlike a dilation whose cost grows
// with the element's area.
std::vector<std::uint8_t> dilatedFree(const GridGeometry& g, const std::vector<std::uint8_t>& b, int r) {
  const int rows = g.i_max, cols = g.j_max;
  std::vector<std::uint8_t> free(g.cells(), 0);
  bool any_obstacle = false;
  for (std::uint8_t v : b) {
    if (v == 0) {
      any_obstacle = true;
      break;
    }
  }
  if (!any_obstacle) {
    for (std::size_t k = 0; k < free.size(); ++k) free[k] = 1;
    return free;
  }
  cv::Mat1b padded(rows + 2 * r, cols);
  for (int p = 0; p < padded.rows; ++p) {
    const int src = g.wrapRow(p - r);
    std::memcpy(padded.ptr(p), &b[g.index(src, 0)], std::size_t(cols));
  }
  cv::Mat1f dist;
  cv::distanceTransform(padded, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  // Squared distances are integers; 0.5 of slack absorbs the float rounding
  // of their square roots, so the test is exactly |d|^2 > r^2.
  const double limit = double(r) * double(r) + 0.5;
  for (int i = 0; i < rows; ++i) {
    const float* d = dist.ptr<float>(i + r);
    const std::size_t row = g.index(i, 0);
    for (int j = 0; j < cols; ++j) {
      const double dd = double(d[j]);
      free[row + std::size_t(j)] = (b[row + std::size_t(j)] != 0 && dd * dd > limit) ? 1 : 0;
    }
  }
  return free;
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
int components(const GridGeometry& g, const std::vector<std::uint8_t>& mask, bool join_seam,
               std::vector<std::int32_t>& ids, std::vector<std::size_t>* sizes) {
  ids.assign(g.cells(), 0);
  if (sizes) sizes->assign(1, 0);
  cv::Mat1b m(g.i_max, g.j_max, const_cast<std::uint8_t*>(mask.data()));
  cv::Mat1i labels(g.i_max, g.j_max, ids.data());  // OpenCV writes straight into `ids`
  const int n = cv::connectedComponents(m, labels, 8, CV_32S) - 1;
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
  }
  if (sizes) {
    sizes->assign(std::size_t(next) + 1, 0);
    for (std::int32_t v : ids) ++(*sizes)[std::size_t(v)];
    (*sizes)[0] = 0;
  }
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

Traversability computeTraversability(const GridGeometry& geometry, std::vector<std::uint8_t> traversable,
                                     int delta_j) {
  if (traversable.size() != geometry.cells())
    throw InputError("assets", "traversability grid has " + std::to_string(traversable.size()) + " cells, expected " +
                                   std::to_string(geometry.cells()));
  if (delta_j < 0) throw InputError("--delta-j", "the dilation radius must not be negative");
  Traversability t;
  t.geometry = geometry;
  t.delta_j = delta_j;
  for (auto& v : traversable) v = v != 0 ? 1 : 0;
  t.traversable = std::move(traversable);
  t.free = dilatedFree(geometry, t.traversable, delta_j);

  std::vector<std::uint8_t> blocked(t.free.size());
  for (std::size_t k = 0; k < blocked.size(); ++k) blocked[k] = t.free[k] ? 0 : 1;
  t.obstacles = components(geometry, blocked, /*join_seam=*/true, t.obstacle, nullptr);
  t.regions = components(geometry, t.free, /*join_seam=*/false, t.region, &t.region_cells);
  return t;
}

Traversability computeTraversability(const GridAssets& assets, int delta_j) {
  const GridGeometry& g = assets.geometry;
  if (assets.label.size() != g.cells() || assets.radius.size() != g.cells() || assets.normal.size() != 3 * g.cells())
    throw InputError("assets", "the label, radius and normal layers do not match the " + std::to_string(g.i_max) +
                                   " x " + std::to_string(g.j_max) + " grid");
  // One lookup per label id, not per cell.
  std::uint8_t traversable_id[256];
  for (int id = 0; id < 256; ++id) traversable_id[id] = assets.labels.traversable(LabelId(id)) ? 1 : 0;
  std::vector<std::uint8_t> b(g.cells());
  for (std::size_t k = 0; k < b.size(); ++k) {
    b[k] = traversable_id[assets.label[k]];
    if (b[k] && !std::isfinite(assets.radius[k])) {
      const CellIndex c = g.cell(k);
      throw InputError("assets", "cell (" + std::to_string(c.i) + ", " + std::to_string(c.j) + ") is '" +
                                     assets.labels.name(assets.label[k]) +
                                     "' (traversable) but has no radius; re-run prepare");
    }
  }
  return computeTraversability(g, std::move(b), delta_j);
}

}  // namespace climbcover
