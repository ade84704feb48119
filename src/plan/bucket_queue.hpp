// The open list of the weighted A*: an exact min-priority queue that keeps
// the binary heap small.
//
// A* with a consistent heuristic pops f in non-decreasing order, so the
// queue splits the f axis into buckets of fixed width: only the bucket being
// drained is a heap; a later bucket is a linked list of nodes in one shared
// pool, turned into the heap when it is reached. The pop order is exactly
// the single heap's (same comparator, same ties), but each pop costs the log
// of one bucket's size instead of the whole open list's, which on large
// grids (open lists of 10^5 nodes, a cache miss per heap level) was most of
// the search time. A node whose f falls below the current bucket (an
// inconsistency by rounding) goes into the current heap.
// Storage (pool, heap, bucket heads) is kept between searches: once warm, a
// search allocates nothing.
// A bitmap marks the buckets that hold nodes, so that reaching the next one
// costs a word scan per 64 buckets: narrow buckets (0.002 cost units) leave
// hundreds empty between the nodes of a short search, and stepping through
// them one by one was two thirds of the 544 short A* searches of the
// optimised order's internal costs (issue 14).
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>


#include "large_buffer.hpp"

namespace climbcover::detail {

template <class Node, class Worse>
class BucketQueue {
 public:
  explicit BucketQueue(double width) : inv_width_(1.0 / width) {}

  void reset(double base_f) {
    // A bucket's head is set exactly while its occupied bit is: clear the
    // heads the bits name, not the whole range. A search that stops at its
    // target leaves the buckets of the f range beyond it; filling all of
    // them was 10 M of the paper-size plan's 78 M instructions (1 762
    // searches, each span thousands of 0.002-wide buckets).
    const std::size_t words = (used_ + 63) / 64;
    for (std::size_t w = 0; w < words; ++w) {
      for (std::uint64_t bits = occupied_[w]; bits != 0; bits &= bits - 1)
        head_[w * 64 + std::size_t(__builtin_ctzll(bits))] = kNone;
      occupied_[w] = 0;
    }
    pool_.clear();
    heap_.clear();
    base_ = base_f;
    current_ = 0;
    used_ = 0;
  }

  void push(const Node& n) {
    const double x = (n.f - base_) * inv_width_;
    const std::size_t b = x > 0 ? (x < double(kMaxBuckets - 1) ? std::size_t(x) : kMaxBuckets - 1) : 0;
    if (b <= current_) {
      pushLarge(heap_, n);
      std::push_heap(heap_.begin(), heap_.end(), Worse{});
      return;
    }
    if (b >= head_.size()) {
      head_.resize(std::max(b + 1, 2 * head_.size()), kNone);
      occupied_.resize((head_.size() + 63) / 64, 0);
    }
    if (b >= used_) used_ = b + 1;
    pushLarge(pool_, Link{n, head_[b]});
    head_[b] = std::uint32_t(pool_.size() - 1);
    occupied_[b / 64] |= std::uint64_t(1) << (b % 64);
  }

  // The node the next pop gives unless a cheaper one is pushed first (for
  // prefetching), or nullptr when that is not at hand.
  const Node* peek() const { return heap_.empty() ? nullptr : &heap_.front(); }

  // Removes the minimum into `out`; false when empty.
  bool pop(Node& out) {
    while (heap_.empty()) {
      if (!nextOccupied()) return false;
      for (std::uint32_t k = head_[current_]; k != kNone; k = pool_[k].next) pushLarge(heap_, pool_[k].node);
      head_[current_] = kNone;
      occupied_[current_ / 64] &= ~(std::uint64_t(1) << (current_ % 64));
      std::make_heap(heap_.begin(), heap_.end(), Worse{});
    }
    std::pop_heap(heap_.begin(), heap_.end(), Worse{});
    out = heap_.back();
    heap_.pop_back();
    return true;
  }

 private:
  // Bounds the bucket array on pathological grids (a maze with paths of
  // millions of cells): everything beyond shares the last bucket, which
  // only costs heap work there.
  static constexpr std::size_t kMaxBuckets = std::size_t(1) << 22;
  static constexpr std::uint32_t kNone = 0xffffffffu;
  struct Link {
    Node node;
    std::uint32_t next;
  };

  // Moves current_ to the next bucket after it that holds nodes; false when none does.
  bool nextOccupied() {
    std::size_t b = current_ + 1;
    if (b >= used_) return false;
    std::size_t w = b / 64;
    std::uint64_t bits = occupied_[w] & (~std::uint64_t(0) << (b % 64));
    const std::size_t words = (used_ + 63) / 64;
    while (bits == 0) {
      if (++w >= words) return false;
      bits = occupied_[w];
    }
    current_ = w * 64 + std::size_t(__builtin_ctzll(bits));
    return current_ < used_;
  }

  std::vector<Node> heap_;           // the current bucket
  std::vector<Link> pool_;           // nodes of later buckets, as linked lists
  std::vector<std::uint32_t> head_;  // first pool entry per bucket
  std::vector<std::uint64_t> occupied_;  // bit b: bucket b holds nodes (b > current_)
  std::size_t current_ = 0, used_ = 0;
  double base_ = 0, inv_width_;
};

}  // namespace climbcover::detail
