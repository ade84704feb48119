#include "turn_fan.hpp"

#include <cmath>

namespace climbcover::skin::detail {
namespace {

// Far wider than the rounding of a pseudo-angle (a few 1e-16) and of the
// inside test's tolerance (1e-12 of a triangle's area): the span only
// selects, the inside test decides.
constexpr double kMargin = 1e-7;
// A half's triangles lie within about a quarter turn of its middle step's
// direction; anything near the opposite direction (|pseudo-angle| 2) is
// not indexed.
constexpr double kMaxAbs = 1.9;

}  // namespace

void TurnFan::start(const Eigen::Vector2d& centre, const Eigen::Vector2d& toward0, const Eigen::Vector2d& toward1) {
  cx_ = centre.x(), cy_ = centre.y();
  const Eigen::Vector2d t[2] = {toward0, toward1};
  double extent = 0;
  for (int s = 0; s < 2; ++s) {
    ux_[s] = t[s].x(), uy_[s] = t[s].y();
    extent = std::max({extent, std::abs(t[s].x()), std::abs(t[s].y())});
  }
  // Samples this close to the centre have no direction worth the name.
  tiny_ = 1e-9 * extent;
  tri_.clear();
  step_.clear();
  span_.clear();
}

void TurnFan::add(const Triangle& t, int step, int side) {
  tri_.push_back(t);
  step_.push_back(step);
  Span sp;
  sp.side = side;
  span_.push_back(sp);
}

bool TurnFan::index() {
  for (int s = 0; s < 2; ++s)
    if (!(std::abs(ux_[s]) + std::abs(uy_[s]) > 0) || !std::isfinite(ux_[s] + uy_[s])) return false;
  buckets_ = kMinBuckets;
  while (buckets_ < kMaxBuckets && std::size_t(buckets_) * 2 < tri_.size()) buckets_ *= 2;  // ~4 per bucket a half
  for (auto& half : bucket_) {
    if (half.size() < std::size_t(buckets_)) half.resize(std::size_t(buckets_));
    for (int b = 0; b < buckets_; ++b) half[std::size_t(b)].clear();
  }
  const Eigen::Vector2d centre(cx_, cy_);
  for (std::size_t k = 0; k < tri_.size(); ++k) {
    Span& sp = span_[k];
    double lo = INFINITY, hi = -INFINITY;
    bool has_centre = false;
    const Triangle& t = tri_[k];  // its vertices, as makeTriangle stored them
    for (const Eigen::Vector2d& v : {Eigen::Vector2d(t.ax, t.ay), Eigen::Vector2d(t.bx, t.by), Eigen::Vector2d(t.cx, t.cy)}) {
      if (v == centre) {  // the footprints' centre, bit for bit: no direction
        has_centre = true;
        continue;
      }
      const double dx = v.x() - cx_, dy = v.y() - cy_;
      if (std::max(std::abs(dx), std::abs(dy)) <= tiny_) {
        sp.all = true;
        continue;
      }
      const double pa = pseudoAngle(sp.side, dx, dy);
      lo = std::min(lo, pa), hi = std::max(hi, pa);
    }
    // A cone must be narrower than a half turn and away from the direction
    // opposite this half's: else the triangle is tested everywhere.
    if (!(lo >= -kMaxAbs && hi <= kMaxAbs && hi - lo <= kMaxAbs)) sp.all = true;
    // A triangle holding the centre has no cone.
    if (!has_centre && t.inside(cx_, cy_)) sp.all = true;
    sp.lo = lo - kMargin, sp.hi = hi + kMargin;
    if (sp.all) {
      for (auto& half : bucket_)
        for (std::vector<int>& b : half) b.push_back(int(k));
      continue;
    }
    for (int b = bucketOf(sp.lo); b <= bucketOf(sp.hi); ++b) bucket_[std::size_t(sp.side)][std::size_t(b)].push_back(int(k));
  }
  return true;
}

}  // namespace climbcover::skin::detail
