#include "climbcover/plan/connecting_segment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bucket_queue.hpp"
#include "large_buffer.hpp"

namespace climbcover {
namespace {

// The 8 moves: (di, dj) and length in index units.
constexpr int kDi[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
constexpr int kDj[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
const double kLen[8] = {M_SQRT2, 1.0, M_SQRT2, 1.0, 1.0, M_SQRT2, 1.0, M_SQRT2};
constexpr std::uint8_t kNoParent = 255;
// f-width of one bucket of the open list, in cost units (a step costs 1 to
// 2 sqrt 2). Buckets start at the source's f and A* only pops f up to the
// path's cost, so the buckets span the detour, not the path: narrow ones
// are cheap. On the 10 M-cell benchmark grids (docs/performance.md) the
// heap inside the bucket was 40% of the search at 0.02, whose buckets held
// thousands of nodes of a wide front; 0.002 took a quarter off the plan
// (0.005 and 0.001 about the same, 0.0002 slower again: more empty buckets).
// The pop order, hence the path, does not depend on the width.
constexpr double kBucketWidth = 0.002;
constexpr std::size_t kPrefetchCells = std::size_t(1) << 21;

}  // namespace

ConnectionPlanner::ConnectionPlanner(const GridGeometry& geometry, const std::vector<std::uint8_t>& free,
                                     Heuristic heuristic)
    : geometry_(geometry), heuristic_(heuristic), width_(std::size_t(geometry.j_max) + 2) {
  if (free.size() != geometry.cells()) throw std::invalid_argument("ConnectionPlanner: mask does not match the grid");
  const std::size_t height = std::size_t(geometry.i_max) + 2;
  if (height * width_ >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("ConnectionPlanner: grid too large for 32-bit cell indices");
  state_ = std::make_unique<detail::LazyZeroArray<CellState>>(height * width_);
  detail::LazyZeroArray<CellState>& state = *state_;
  for (int i = 0; i < geometry.i_max; ++i) {
    const std::uint8_t* src = &free[geometry.index(i, 0)];
    const std::size_t row = (std::size_t(i) + 1) * width_ + 1;
    for (int j = 0; j < geometry.j_max; ++j) state[row + std::size_t(j)].passable = src[j] ? 1 : 0;
  }
  weight_.assign(height, 0.0);
  for (int i = 0; i < geometry.i_max; ++i) weight_[std::size_t(i) + 1] = 1.0 + std::fabs(std::cos(geometry.theta(i)));
  row_prefix_.assign(height + 1, 0.0);
  for (std::size_t r = 0; r < height; ++r) row_prefix_[r + 1] = row_prefix_[r] + weight_[r];
  for (int k = 0; k < 8; ++k) offset_[k] = std::ptrdiff_t(kDi[k]) * std::ptrdiff_t(width_) + kDj[k];
  open_ = std::make_unique<OpenList>(kBucketWidth);
  trace_.reserve(1024);
}

bool ConnectionPlanner::Worse::operator()(const Node& a, const Node& b) const {
  if (a.f != b.f) return a.f > b.f;
  if (a.g != b.g) return a.g < b.g;
  return a.idx > b.idx;
}

ConnectionPlanner::~ConnectionPlanner() = default;

double ConnectionPlanner::stepCost(CellIndex a, CellIndex b) const {
  const int di = b.i - a.i, dj = b.j - a.j;
  return weight(b.i) * ((di != 0 && dj != 0) ? M_SQRT2 : 1.0);
}

bool ConnectionPlanner::connect(CellIndex from, CellIndex to, std::vector<CellIndex>& between, double& cost) {
  between.clear();
  cost = 0;
  expanded_ = 0;
  if (!geometry_.inside(from.i, from.j) || !geometry_.inside(to.i, to.j) || !(*state_)[padded(from)].passable ||
      !(*state_)[padded(to)].passable)
    throw std::invalid_argument("ConnectionPlanner: both ends must be free cells");
  if (from == to) return true;

  detail::LazyZeroArray<CellState>& state = *state_;
  if (++generation_ == 0) {  // after 2^32 searches the stamps restart once
    for (std::size_t k = 0; k < state.size(); ++k) state[k].stamp = 0;
    generation_ = 1;
  }
  const std::uint32_t gen = generation_;
  const std::uint32_t source = padded(from), target = padded(to);
  const int ti = to.i + 1, tj = to.j + 1;  // padded coordinates
  const bool rows = heuristic_ == Heuristic::rows;
  const double* prefix = row_prefix_.data();
  const auto heuristic = [&](int i, int j) {
    const double di = i - ti, dj = j - tj;
    if (!rows) return std::sqrt(di * di + dj * dj);
    // Every row between here and the target row must be entered once, at
    // w(row) per unit of length; every column costs at least 1 more, except
    // where a diagonal step enters a row and a column at once, for at least
    // sqrt 2 - 1 more. With w >= 1 this is at least the octile distance and
    // so at least the Euclidean one: no need to take the maximum.
    const double w_rows = i < ti ? prefix[ti + 1] - prefix[i + 1] : prefix[i] - prefix[ti];
    const double a = std::fabs(di), b = std::fabs(dj);
    return w_rows + b - (2.0 - M_SQRT2) * std::min(a, b);
  };

  OpenList& open = *open_;
  const double h0 = heuristic(from.i + 1, from.j + 1);
  open.reset(h0);
  state[source].g = 0.0;
  state[source].stamp = gen;
  state[source].parent = kNoParent;
  open.push({h0, 0.0, source, from.i + 1});
  bool found = false;
  // Below a few million cells the state stays in cache: no prefetching.
  const bool prefetch = state.size() >= kPrefetchCells;
  Node n{};
  while (open.pop(n)) {
    if (n.g > state[n.idx].g) continue;  // stale: a cheaper way was found after this push
    if (n.idx == target) {
      found = true;
      break;
    }
    ++expanded_;
    if (prefetch)
      if (const Node* next = open.peek()) {
        // The likely next cell's neighbourhood, fetched while this one is
        // expanded: on 10 M cells each of its rows is a cache miss.
        const CellState* c = &state[next->idx];
        for (const std::ptrdiff_t r : {-std::ptrdiff_t(width_), std::ptrdiff_t(0), std::ptrdiff_t(width_)}) {
          __builtin_prefetch(c + r - 1, 1);
          __builtin_prefetch(c + r + 1, 1);
        }
      }
    const int row = n.row, col = int(n.idx - std::size_t(row) * width_);
    for (int k = 0; k < 8; ++k) {
      const std::uint32_t nb = std::uint32_t(std::ptrdiff_t(n.idx) + offset_[k]);
      CellState& c = state[nb];
      if (!c.passable) continue;
      const int nr = row + kDi[k];
      const double gn = n.g + weight_[std::size_t(nr)] * kLen[k];
      if (c.stamp == gen && gn >= c.g) continue;
      c.g = gn;
      c.stamp = gen;
      c.parent = std::uint8_t(k);
      open.push({gn + heuristic(nr, col + kDj[k]), gn, nb, nr});
    }
  }
  if (!found) return false;

  cost = state[target].g;
  trace_.clear();
  for (std::uint32_t c = std::uint32_t(std::ptrdiff_t(target) - offset_[state[target].parent]); c != source;
       c = std::uint32_t(std::ptrdiff_t(c) - offset_[state[c].parent]))
    trace_.push_back(c);
  between.reserve(trace_.size());
  for (auto it = trace_.rbegin(); it != trace_.rend(); ++it) {
    const int row = int(*it / width_), col = int(*it - std::size_t(row) * width_);
    between.push_back({row - 1, col - 1});
  }
  return true;
}

}  // namespace climbcover
