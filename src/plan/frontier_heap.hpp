// The frontier of the route polish's near-end Dijkstras (route_polish.cpp):
// a binary heap of end ids keyed by (dist[end], end), a total order, with
// decrease-key, so each end is in it at most once. The lazy heap it
// replaced pushed an entry per improvement and popped the stale ones (0.9 M
// of the 5 M instructions of those searches on the paper-size example);
// both settle the ends in the same order.
#pragma once
#include <cstddef>
#include <vector>

namespace climbcover::detail {

class FrontierHeap {
 public:
  explicit FrontierHeap(const std::vector<double>& dist) : dist_(dist), pos_(dist.size(), -1) {}
  bool empty() const { return heap_.empty(); }
  void push(int e) {
    pos_[std::size_t(e)] = int(heap_.size());
    heap_.push_back(e);
    up(heap_.size() - 1);
  }
  void decreased(int e) { up(std::size_t(pos_[std::size_t(e)])); }
  int pop() {
    const int top = heap_.front();
    pos_[std::size_t(top)] = -1;
    const int last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      pos_[std::size_t(last)] = 0;
      down(0);
    }
    return top;
  }
  void clear() {
    for (int e : heap_) pos_[std::size_t(e)] = -1;
    heap_.clear();
  }

 private:
  bool before(int a, int b) const {
    const double da = dist_[std::size_t(a)], db = dist_[std::size_t(b)];
    return da < db || (da == db && a < b);
  }
  void place(std::size_t at, int e) {
    heap_[at] = e;
    pos_[std::size_t(e)] = int(at);
  }
  void up(std::size_t at) {
    const int e = heap_[at];
    while (at > 0) {
      const std::size_t parent = (at - 1) / 2;
      if (!before(e, heap_[parent])) break;
      place(at, heap_[parent]);
      at = parent;
    }
    place(at, e);
  }
  void down(std::size_t at) {
    const int e = heap_[at];
    const std::size_t n = heap_.size();
    for (;;) {
      std::size_t child = 2 * at + 1;
      if (child >= n) break;
      if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
      if (!before(heap_[child], e)) break;
      place(at, heap_[child]);
      at = child;
    }
    place(at, e);
  }

  const std::vector<double>& dist_;
  std::vector<int> heap_;
  std::vector<int> pos_;  // per end: its index in heap_, -1 when not in it
};

}  // namespace climbcover::detail
