// A turn in place as one fan of triangles (sweep.cpp).
//
// Turning in place, the sensor line rotates about its centre: the sweep
// cuts the turn into steps of `max_turn_rad` and tests the samples under
// each step's triangles, so the samples near the centre were tested once
// per step (two thirds of the demo's sample tests were in turns). Every
// triangle of the turn has the footprints' common centre C as a vertex or
// lies beside it, so it lies within the cone from C that its vertices span:
// a sample can only be inside the triangles whose cone holds its direction
// from C. The fan indexes the triangles by that direction (a pseudo-angle,
// monotone in the angle, per half of the line), and the sweep tests each
// sample of the turn's box once against the few triangles its direction
// selects, in step order: the same triangles, the same inside tests, the
// same hits in the same order per sample as step by step, so the same
// passes, bit for bit (tests/coverage/sweep_test.cpp compares them).
#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

#include "sweep_triangle.hpp"

namespace climbcover::skin::detail {

class TurnFan {
 public:
  // A new fan about `centre`; `toward[s]`: the direction from the centre
  // to half s of the line at the turn's middle step.
  void start(const Eigen::Vector2d& centre, const Eigen::Vector2d& toward0, const Eigen::Vector2d& toward1);
  // A valid triangle of step `step`, on half `side` (0, 1) of the line.
  // Triangles are added in step order.
  void add(const Triangle& t, int step, int side);
  // Indexes the triangles; false when a direction is too wide to index
  // (a degenerate turn: the caller then sweeps step by step).
  bool index();

  const std::vector<Triangle>& triangles() const { return tri_; }
  // Calls f(triangle, step) for each triangle that may hold (x, y), in the
  // order they were added.
  template <class F>
  void forEachCandidate(double x, double y, F&& f) const {
    const double dx = x - cx_, dy = y - cy_;
    if (std::max(std::abs(dx), std::abs(dy)) <= tiny_) {  // at the centre: every triangle
      for (std::size_t k = 0; k < tri_.size(); ++k) f(tri_[k], step_[k]);
      return;
    }
    double pa[2];
    const std::vector<int>* list[2];
    for (int s = 0; s < 2; ++s) {
      pa[s] = pseudoAngle(s, dx, dy);
      list[s] = &bucket_[std::size_t(s)][std::size_t(bucketOf(pa[s]))];
    }
    // The two halves' lists merged by triangle (both ascending).
    std::size_t u = 0, v = 0;
    const std::vector<int>&l0 = *list[0], &l1 = *list[1];
    while (u < l0.size() || v < l1.size()) {
      int k;
      if (v == l1.size() || (u < l0.size() && l0[u] < l1[v])) k = l0[u++];
      else if (u == l0.size() || l1[v] < l0[u]) k = l1[v++];
      else k = l0[u++], ++v;
      const Span& sp = span_[std::size_t(k)];
      if (sp.all || (pa[sp.side] >= sp.lo && pa[sp.side] <= sp.hi)) f(tri_[std::size_t(k)], step_[std::size_t(k)]);
    }
  }

 private:
  // Buckets over the pseudo-angle's (-2, 2]: 64, or about one per 4
  // triangles of a half for fine turn steps (`coverage --turn-step`), so
  // that a sample meets a few triangles whatever the step.
  static constexpr int kMinBuckets = 64, kMaxBuckets = 8192;
  struct Span {
    double lo = 0, hi = 0;  // pseudo-angle range on its half, margin included
    int side = 0;
    bool all = false;  // tested for every sample
  };
  // Monotone in the angle of (dx, dy) from direction toward[s], in (-2, 2].
  double pseudoAngle(int s, double dx, double dy) const {
    const double u = dx * ux_[s] + dy * uy_[s], w = dy * ux_[s] - dx * uy_[s];
    const double sum = std::abs(u) + std::abs(w);
    if (u >= 0) return w / sum;
    return w >= 0 ? 2 - w / sum : -2 - w / sum;
  }
  int bucketOf(double pa) const { return std::clamp(int((pa + 2) * (buckets_ / 4.0)), 0, buckets_ - 1); }

  double cx_ = 0, cy_ = 0, tiny_ = 0;
  double ux_[2] = {1, 1}, uy_[2] = {0, 0};
  std::vector<Triangle> tri_;
  std::vector<int> step_;
  std::vector<Span> span_;
  int buckets_ = kMinBuckets;
  std::array<std::vector<std::vector<int>>, 2> bucket_;
};

}  // namespace climbcover::skin::detail
