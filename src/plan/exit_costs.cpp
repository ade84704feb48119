#include "climbcover/plan/exit_costs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bucket_queue.hpp"
#include "large_buffer.hpp"

namespace climbcover {
namespace {

constexpr int kDi[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
constexpr int kDj[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
const double kLen[8] = {M_SQRT2, 1.0, M_SQRT2, 1.0, 1.0, M_SQRT2, 1.0, M_SQRT2};
// f-width of one bucket of the open list (bucket_queue.hpp). A* only pops
// f over the detour, but a Dijkstra pops every cost from 0 to its radius
// (hundreds of units): ConnectionPlanner's 0.002 left it scanning about 15
// empty buckets per settled cell. The pop order does not depend on it.
constexpr double kBucketWidth = 0.01;
// How many entries ahead the flood prefetches a cell's neighbourhood.
constexpr std::size_t kAhead = 16;
constexpr std::size_t kPrefetchCells = std::size_t(1) << 21;

}  // namespace

bool MultiTargetSearch::Worse::operator()(const Node& a, const Node& b) const {
  if (a.g != b.g) return a.g > b.g;
  return a.idx > b.idx;
}

MultiTargetSearch::MultiTargetSearch(const GridGeometry& geometry, const std::vector<std::uint8_t>& free)
    : geometry_(geometry), width_(std::size_t(geometry.j_max) + 2), free_(&free) {
  if (free.size() != geometry.cells()) throw std::invalid_argument("MultiTargetSearch: mask does not match the grid");
  const std::size_t height = std::size_t(geometry.i_max) + 2;
  if (height * width_ >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("MultiTargetSearch: grid too large for 32-bit cell indices");
  weight_.assign(height, 0.0);
  for (int i = 0; i < geometry.i_max; ++i) weight_[std::size_t(i) + 1] = 1.0 + std::fabs(std::cos(geometry.theta(i)));
  for (int k = 0; k < 8; ++k) offset_[k] = std::ptrdiff_t(kDi[k]) * std::ptrdiff_t(width_) + kDj[k];
  open_ = std::make_unique<OpenList>(kBucketWidth);
}

MultiTargetSearch::~MultiTargetSearch() = default;

// The per-cell state of search(), built on its first call (joinNeighbours
// does not need it): free or blocked, and the targets.
void MultiTargetSearch::buildState() {
  detail::assignLarge(state_, paddedCells(), CellState{0.0, 0, kBlocked});
  const std::vector<std::uint8_t>& free = *free_;
  for (int i = 0; i < geometry_.i_max; ++i)
    for (int j = 0; j < geometry_.j_max; ++j)
      if (free[geometry_.index(i, j)]) state_[(std::size_t(i) + 1) * width_ + std::size_t(j) + 1].target = kFree;
  for (std::size_t t = 0; t < cells_.size(); ++t) state_[padded(cells_[t])].target = std::int32_t(t);
  generation_ = 0;
}

void MultiTargetSearch::setTargets(const std::vector<CellIndex>& cells, const std::vector<int>& groups) {
  if (cells.size() != groups.size()) throw std::invalid_argument("MultiTargetSearch: one group per target");
  for (std::size_t t = 0; t < cells.size(); ++t) {
    const CellIndex c = cells[t];
    if (!geometry_.inside(c.i, c.j) || !(*free_)[geometry_.index(c)] || groups[t] < 0)
      throw std::invalid_argument("MultiTargetSearch: targets must be free cells with a group");
  }
  std::vector<std::uint32_t> at(cells.size());
  for (std::size_t t = 0; t < cells.size(); ++t) at[t] = padded(cells[t]);
  std::sort(at.begin(), at.end());
  if (std::adjacent_find(at.begin(), at.end()) != at.end())
    throw std::invalid_argument("MultiTargetSearch: two targets on one cell");
  if (!state_.empty()) {
    for (CellIndex c : cells_) state_[padded(c)].target = kFree;
    for (std::size_t t = 0; t < cells.size(); ++t) state_[padded(cells[t])].target = std::int32_t(t);
  }
  cells_ = cells;
  groups_ = groups;
  group_size_.clear();
  for (std::size_t t = 0; t < cells.size(); ++t) {
    if (std::size_t(groups[t]) >= group_size_.size()) group_size_.resize(std::size_t(groups[t]) + 1, 0);
    ++group_size_[std::size_t(groups[t])];
  }
}

void MultiTargetSearch::search(CellIndex source, int own_group, std::size_t groups_wanted, Result& out) {
  if (!geometry_.inside(source.i, source.j) || !(*free_)[geometry_.index(source)])
    throw std::invalid_argument("MultiTargetSearch: the source must be a free cell");
  if (state_.empty()) buildState();
  out.cost.assign(groups_.size(), std::numeric_limits<double>::infinity());
  out.radius = 0;
  out.complete = false;
  out.expanded = 0;
  if (++generation_ == 0) {  // after 2^32 searches the stamps restart once
    for (CellState& c : state_) c.stamp = 0;
    generation_ = 1;
  }
  const std::uint32_t gen = generation_;
  std::vector<std::uint32_t> left = group_size_;  // targets not yet settled, per group
  std::size_t targets_left = groups_.size(), groups_done = 0;
  OpenList& open = *open_;
  open.reset(0.0);
  const std::uint32_t s = padded(source);
  state_[s].g = 0;
  state_[s].stamp = gen;
  open.push({0.0, 0.0, s, source.i + 1});
  Node n{};
  while (targets_left > 0) {
    if (!open.pop(n)) {
      out.complete = true;
      break;
    }
    if (n.g > state_[n.idx].g) continue;  // stale
    ++out.expanded;
    out.radius = n.g;
    const std::int32_t t = state_[n.idx].target;
    if (t >= 0 && out.cost[std::size_t(t)] == std::numeric_limits<double>::infinity()) {
      out.cost[std::size_t(t)] = n.g;
      --targets_left;
      const int grp = groups_[std::size_t(t)];
      // A group counts once its first target is settled: its other targets
      // (an area's far corners) may lie well beyond the nearest groups.
      if (left[std::size_t(grp)]-- == group_size_[std::size_t(grp)] && grp != own_group && groups_wanted > 0 &&
          ++groups_done >= groups_wanted)
        break;
    }
    for (int k = 0; k < 8; ++k) {
      const std::uint32_t nb = std::uint32_t(std::ptrdiff_t(n.idx) + offset_[k]);
      CellState& c = state_[nb];
      if (c.target == kBlocked) continue;
      const int nr = n.row + kDi[k];
      const double gn = n.g + weight_[std::size_t(nr)] * kLen[k];  // the step n -> nb enters nb
      if (c.stamp == gen && gn >= c.g) continue;
      c.g = gn;
      c.stamp = gen;
      open.push({gn, gn, nb, nr});
    }
  }
  if (targets_left == 0) out.complete = true;
}

// Dial's buckets, exact here: every step costs w >= 1 (eq. 6), so with
// buckets one cost unit wide nothing settled from bucket k lands in k, and a
// cell's cost is final when its bucket is reached. A step costs at most
// 2 sqrt 2 < 3, so four buckets in a ring hold everything pending. No heap:
// this pass settles every free cell of the grid. Its own per-cell record
// (cost, cost back, label) instead of the search state plus two arrays: one
// memory access per neighbour instead of three, which on 10 M cells (a
// cache miss each) was most of the flood's time. A blocked cell costs
// -infinity, so the one test "cheaper than what it has" also skips it; each
// row's eight step costs, both ways, are taken once (the same products).
std::size_t MultiTargetSearch::flood(detail::LargeArray<FloodCell>& cells) {
  constexpr double kUnreached = std::numeric_limits<double>::infinity();
  const std::size_t height = paddedCells() / width_;
  // Every record written once, row by row from the mask (a fill first and
  // then the free cells was two passes over 240 MB at 10 M cells).
  cells = detail::LargeArray<FloodCell>(paddedCells());
  const std::vector<std::uint8_t>& free = *free_;
  const FloodCell blocked{-kUnreached, 0.0, -1}, open{kUnreached, 0.0, -1};
  for (std::size_t col = 0; col < width_; ++col) cells[col] = blocked, cells[(height - 1) * width_ + col] = blocked;
  for (int i = 0; i < geometry_.i_max; ++i) {
    const std::uint8_t* src = &free[geometry_.index(i, 0)];
    FloodCell* row = &cells[(std::size_t(i) + 1) * width_];
    row[0] = blocked;
    for (int j = 0; j < geometry_.j_max; ++j) row[j + 1] = src[j] ? open : blocked;
    row[width_ - 1] = blocked;
  }
  struct Entry {
    double g;
    std::uint32_t idx;
    std::int32_t row;
  };
  // Per padded row r and direction k: the step r -> r + kDi[k] (it enters
  // the neighbour's row) and the step back (it enters row r).
  std::vector<std::array<double, 8>> enter(height), leave(height);
  for (std::size_t r = 1; r + 1 < height; ++r)
    for (int k = 0; k < 8; ++k) {
      enter[r][std::size_t(k)] = weight_[r + std::size_t(kDi[k])] * kLen[k];
      leave[r][std::size_t(k)] = weight_[r] * kLen[k];
    }
  std::vector<Entry> ring[4];
  // The sources in cell order (ties in a bucket go by push order).
  std::vector<std::uint32_t> at(cells_.size());
  for (std::size_t t = 0; t < cells_.size(); ++t) at[t] = padded(cells_[t]);
  std::vector<std::uint32_t> by_cell(cells_.size());
  for (std::size_t t = 0; t < by_cell.size(); ++t) by_cell[t] = std::uint32_t(t);
  std::sort(by_cell.begin(), by_cell.end(), [&](std::uint32_t x, std::uint32_t y) { return at[x] < at[y]; });
  for (std::uint32_t t : by_cell) {
    const std::uint32_t k = at[t];
    cells[k].g = 0;
    cells[k].label = std::int32_t(t);
    ring[0].push_back({0.0, k, std::int32_t(k / width_)});
  }
  std::size_t pending = ring[0].size();
  // Below a few million cells the record stays in cache: no prefetching.
  const bool prefetch = paddedCells() >= kPrefetchCells;
  std::size_t expanded = 0;
  // The neighbour offsets in registers and the eight steps unrolled: the
  // loop over a member array was half the flood's instructions.
  std::ptrdiff_t off[8], bytes[8];  // in cells, and in bytes (no scaling per step)
  for (int k = 0; k < 8; ++k) off[k] = offset_[k], bytes[k] = offset_[k] * std::ptrdiff_t(sizeof(FloodCell));
  FloodCell* const base = cells.data();
  for (std::size_t bucket = 0; pending > 0; ++bucket) {
    std::vector<Entry>& here = ring[bucket & 3];
    // Fixed while it drains: a step costs at least 1, so nothing lands here.
    const std::size_t count = here.size();
    const std::size_t ahead = prefetch ? count : 0;
    for (std::size_t q = 0; q < count; ++q) {
      if (q + kAhead < ahead) {
        // The neighbourhood of a cell kAhead pops on: the flood jumps about
        // a 240 MB array (10 M cells), one cache miss per row otherwise.
        const FloodCell* c = &cells[here[q + kAhead].idx];
        for (const std::ptrdiff_t r : {-std::ptrdiff_t(width_), std::ptrdiff_t(0), std::ptrdiff_t(width_)}) {
          __builtin_prefetch(c + r - 1, 1);
          __builtin_prefetch(c + r + 1, 1);
        }
      }
      const Entry e = here[q];
      FloodCell* const at = base + e.idx;
      if (e.g > at->g) continue;  // stale
      ++expanded;
      const std::int32_t label = at->label;
      const double back = at->back;
      const double* const up = enter[std::size_t(e.row)].data();
      const double* const down = leave[std::size_t(e.row)].data();
#pragma GCC unroll 8
      for (int k = 0; k < 8; ++k) {
        FloodCell& c = *reinterpret_cast<FloodCell*>(reinterpret_cast<char*>(at) + bytes[k]);
        const double gn = e.g + up[k];
        if (!(gn < c.g)) continue;  // not cheaper, or blocked
        c.g = gn;
        c.label = label;
        c.back = back + down[k];  // the step nb -> e enters e
        ring[std::size_t(gn) & 3].push_back({gn, std::uint32_t(std::ptrdiff_t(e.idx) + off[k]), e.row + kDi[k]});
      }
    }
    here.clear();
    pending = ring[0].size() + ring[1].size() + ring[2].size() + ring[3].size();
  }
  return expanded;
}

namespace {

// Every step x -> y between cells of two targets' trees closes a path
// a -> x -> y -> b: f(a, b, cost) for each. Each pair of neighbouring cells
// is read once, for both steps (four of the eight directions per cell).
// Rows in order: the scan reads rows r..r + 1 only (the search itself
// jumps about the whole grid). A cell is reached exactly when it has a
// label.
template <class Cells, class F>
void forEachJoin(const Cells& cells, std::size_t height, std::size_t width, const std::vector<double>& weight, F&& f) {
  // Right, and the three below: (0, 1), (1, -1), (1, 0), (1, 1): directions
  // 4 to 7, as offsets in the padded grid, the four unrolled.
  const std::ptrdiff_t w = std::ptrdiff_t(width);
  const std::ptrdiff_t down[4] = {1, w - 1, w, w + 1};
  for (std::size_t r = 1; r + 1 < height; ++r) {
    const double w_here = weight[r], w_below = weight[r + 1];
    for (std::size_t col = 1; col + 1 < width; ++col) {
      const std::size_t y = r * width + col;
      const std::int32_t b = cells[y].label;
      if (b < 0) continue;
#pragma GCC unroll 4
      for (int d = 0; d < 4; ++d) {
        const int k = 4 + d;
        const std::size_t x = std::size_t(std::ptrdiff_t(y) + down[d]);
        const std::int32_t a = cells[x].label;
        if (a < 0 || a == b) continue;
        const double w_x = kDi[k] == 0 ? w_here : w_below;  // x's row
        f(a, b, cells[x].g + w_here * kLen[k] + cells[y].back);  // x -> y enters y's row
        f(b, a, cells[y].g + w_x * kLen[k] + cells[x].back);     // y -> x enters x's row
      }
    }
  }
}

}  // namespace

std::size_t MultiTargetSearch::joinNeighbours(std::vector<double>& pairs) {
  const std::size_t t = groups_.size();
  pairs.assign(t * t, std::numeric_limits<double>::infinity());
  detail::LargeArray<FloodCell> cells;
  const std::size_t expanded = flood(cells);
  forEachJoin(cells, paddedCells() / width_, width_, weight_, [&](std::int32_t a, std::int32_t b, double c) {
    double& slot = pairs[std::size_t(a) * t + std::size_t(b)];
    if (c < slot) slot = c;
  });
  return expanded;
}

std::size_t MultiTargetSearch::joinNeighbours(std::vector<Join>& joins) {
  joins.clear();
  detail::LargeArray<FloodCell> cells;
  const std::size_t expanded = flood(cells);
  // Per target, its joins so far: a target has a handful of neighbours, so
  // a linear scan finds the pair.
  std::vector<std::vector<Join>> from(groups_.size());
  forEachJoin(cells, paddedCells() / width_, width_, weight_, [&](std::int32_t a, std::int32_t b, double c) {
    std::vector<Join>& list = from[std::size_t(a)];
    auto it = std::find_if(list.begin(), list.end(), [b](const Join& j) { return j.to == b; });
    if (it == list.end())
      list.push_back({a, b, c});
    else if (c < it->cost)
      it->cost = c;
  });
  for (std::vector<Join>& list : from) {
    std::sort(list.begin(), list.end(), [](const Join& u, const Join& v) { return u.to < v.to; });
    joins.insert(joins.end(), list.begin(), list.end());
  }
  return expanded;
}

}  // namespace climbcover
