#include "climbcover/plan/connecting_segment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace climbcover {
namespace {

// The 8 moves: (di, dj) and length in index units.
constexpr int kDi[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
constexpr int kDj[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
const double kLen[8] = {M_SQRT2, 1.0, M_SQRT2, 1.0, 1.0, M_SQRT2, 1.0, M_SQRT2};
constexpr std::uint8_t kNoParent = 255;

}  // namespace

ConnectionPlanner::ConnectionPlanner(const GridGeometry& geometry, const std::vector<std::uint8_t>& free)
    : geometry_(geometry), width_(std::size_t(geometry.j_max) + 2) {
  if (free.size() != geometry.cells()) throw std::invalid_argument("ConnectionPlanner: mask does not match the grid");
  const std::size_t height = std::size_t(geometry.i_max) + 2;
  if (height * width_ >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("ConnectionPlanner: grid too large for 32-bit cell indices");
  passable_.assign(height * width_, 0);
  for (int i = 0; i < geometry.i_max; ++i) {
    const std::uint8_t* src = &free[geometry.index(i, 0)];
    std::uint8_t* dst = &passable_[(std::size_t(i) + 1) * width_ + 1];
    for (int j = 0; j < geometry.j_max; ++j) dst[j] = src[j] ? 1 : 0;
  }
  weight_.assign(height, 0.0);
  for (int i = 0; i < geometry.i_max; ++i) weight_[std::size_t(i) + 1] = 1.0 + std::fabs(std::cos(geometry.theta(i)));
  g_.assign(height * width_, 0.0);
  stamp_.assign(height * width_, 0);
  parent_dir_.assign(height * width_, kNoParent);
  for (int k = 0; k < 8; ++k) offset_[k] = std::ptrdiff_t(kDi[k]) * std::ptrdiff_t(width_) + kDj[k];
  heap_.reserve(1024);
  trace_.reserve(1024);
}

double ConnectionPlanner::stepCost(CellIndex a, CellIndex b) const {
  const int di = b.i - a.i, dj = b.j - a.j;
  return weight(b.i) * ((di != 0 && dj != 0) ? M_SQRT2 : 1.0);
}

bool ConnectionPlanner::connect(CellIndex from, CellIndex to, std::vector<CellIndex>& between, double& cost) {
  between.clear();
  cost = 0;
  expanded_ = 0;
  if (!geometry_.inside(from.i, from.j) || !geometry_.inside(to.i, to.j) || !passable_[padded(from)] ||
      !passable_[padded(to)])
    throw std::invalid_argument("ConnectionPlanner: both ends must be free cells");
  if (from == to) return true;

  if (++generation_ == 0) {  // 2^32 searches: restart the stamps once
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  const std::uint32_t gen = generation_;
  const std::uint32_t source = padded(from), target = padded(to);
  const int ti = to.i + 1, tj = to.j + 1;  // padded coordinates
  const auto worse = [](const Node& a, const Node& b) {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.idx > b.idx;
  };
  const auto heuristic = [&](int i, int j) {
    const double di = i - ti, dj = j - tj;
    return std::sqrt(di * di + dj * dj);
  };

  heap_.clear();
  g_[source] = 0;
  stamp_[source] = gen;
  parent_dir_[source] = kNoParent;
  heap_.push_back({heuristic(from.i + 1, from.j + 1), 0.0, source});
  bool found = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), worse);
    const Node n = heap_.back();
    heap_.pop_back();
    if (n.g > g_[n.idx]) continue;  // stale: a cheaper way was found after this push
    if (n.idx == target) {
      found = true;
      break;
    }
    ++expanded_;
    const int row = int(n.idx / width_), col = int(n.idx - std::size_t(row) * width_);
    for (int k = 0; k < 8; ++k) {
      const std::uint32_t nb = std::uint32_t(std::ptrdiff_t(n.idx) + offset_[k]);
      if (!passable_[nb]) continue;
      const int nr = row + kDi[k];
      const double gn = n.g + weight_[std::size_t(nr)] * kLen[k];
      if (stamp_[nb] == gen && gn >= g_[nb]) continue;
      stamp_[nb] = gen;
      g_[nb] = gn;
      parent_dir_[nb] = std::uint8_t(k);
      heap_.push_back({gn + heuristic(nr, col + kDj[k]), gn, nb});
      std::push_heap(heap_.begin(), heap_.end(), worse);
    }
  }
  if (!found) return false;

  cost = g_[target];
  trace_.clear();
  for (std::uint32_t c = parent_dir_[target] == kNoParent ? source
                                                          : std::uint32_t(std::ptrdiff_t(target) - offset_[parent_dir_[target]]);
       c != source; c = std::uint32_t(std::ptrdiff_t(c) - offset_[parent_dir_[c]]))
    trace_.push_back(c);
  between.reserve(trace_.size());
  for (auto it = trace_.rbegin(); it != trace_.rend(); ++it) {
    const int row = int(*it / width_), col = int(*it - std::size_t(row) * width_);
    between.push_back({row - 1, col - 1});
  }
  return true;
}

}  // namespace climbcover
