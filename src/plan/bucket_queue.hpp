// The open list of the weighted A*: an exact min-priority queue that keeps
// the binary heap small.
//
// A* with a consistent heuristic pops f in non-decreasing order, so the
// queue splits the f axis into buckets of fixed width: only the bucket being
// drained is a heap; later buckets are plain arrays, heapified when reached.
// The pop order is exactly the single heap's (same comparator, same ties),
// but each pop costs the log of one bucket's size instead of the whole open
// list's, which on large grids (open lists of 10^5 nodes, a cache miss per
// heap level) is most of the search time. A node whose f falls below the
// current bucket (an inconsistency by rounding) goes into the current heap.
// Storage is kept between searches: no allocation per search once warm.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace climbcover::detail {

template <class Node, class Worse>
class BucketQueue {
 public:
  explicit BucketQueue(double width) : inv_width_(1.0 / width) {}

  void reset(double base_f) {
    for (std::size_t b = 0; b < used_; ++b) buckets_[b].clear();
    base_ = base_f;
    current_ = 0;
    used_ = 0;
  }

  void push(const Node& n) {
    const double x = (n.f - base_) * inv_width_;
    std::size_t b = x > 0 ? (x < double(kMaxBuckets - 1) ? std::size_t(x) : kMaxBuckets - 1) : 0;
    if (b <= current_) {
      if (used_ <= current_) grow(current_);
      std::vector<Node>& h = buckets_[current_];
      h.push_back(n);
      std::push_heap(h.begin(), h.end(), Worse{});
      return;
    }
    grow(b);
    buckets_[b].push_back(n);
  }

  // Removes the minimum into `out`; false when empty.
  bool pop(Node& out) {
    while (current_ < used_ && buckets_[current_].empty()) {
      if (++current_ < used_) std::make_heap(buckets_[current_].begin(), buckets_[current_].end(), Worse{});
    }
    if (current_ >= used_) return false;
    std::vector<Node>& h = buckets_[current_];
    std::pop_heap(h.begin(), h.end(), Worse{});
    out = h.back();
    h.pop_back();
    return true;
  }

 private:
  // Bounds the bucket array on pathological grids (a maze with paths of
  // millions of cells): everything beyond shares the last bucket, which
  // only costs heap work there.
  static constexpr std::size_t kMaxBuckets = std::size_t(1) << 20;

  void grow(std::size_t b) {
    if (b >= buckets_.size()) buckets_.resize(b + 1);
    if (b >= used_) used_ = b + 1;
  }

  std::vector<std::vector<Node>> buckets_;
  std::size_t current_ = 0, used_ = 0;  // buckets [0, used_) may hold nodes
  double base_ = 0, inv_width_;
};

}  // namespace climbcover::detail
