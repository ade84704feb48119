#include "climbcover/segment/skin_model.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace climbcover {
namespace {

constexpr float kNoSample = -1.0f;

struct Circle {
  Eigen::Vector2d c{0, 0};
  double r = 0;
  bool ok = false;
};

Circle through(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double d = 2 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  if (std::abs(d) < 1e-12) return {};
  const double a2 = a.squaredNorm(), b2 = b.squaredNorm(), c2 = c.squaredNorm();
  Circle k;
  k.c = {(a2 * (b.y() - c.y()) + b2 * (c.y() - a.y()) + c2 * (a.y() - b.y())) / d,
         (a2 * (c.x() - b.x()) + b2 * (a.x() - c.x()) + c2 * (b.x() - a.x())) / d};
  k.r = (a - k.c).norm();
  k.ok = std::isfinite(k.r);
  return k;
}

// Algebraic (Kasa) least squares: x^2 + y^2 + D x + E y + F = 0.
Circle leastSquares(const std::vector<Eigen::Vector2d>& p) {
  if (p.size() < 3) return {};
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& q : p) {
    const Eigen::Vector3d row(q.x(), q.y(), 1.0);
    A += row * row.transpose();
    b -= row * q.squaredNorm();
  }
  const Eigen::Vector3d s = A.ldlt().solve(b);
  Circle k;
  k.c = {-s[0] / 2, -s[1] / 2};
  const double r2 = k.c.squaredNorm() - s[2];
  if (!(r2 > 0)) return {};
  k.r = std::sqrt(r2);
  k.ok = true;
  return k;
}

// A small deterministic generator (the same samples on every run and
// machine; std::uniform_int_distribution is not specified bit for bit).
struct Lcg {
  std::uint64_t s;
  std::uint32_t next(std::uint32_t n) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return std::uint32_t((s >> 33) % n);
  }
};

Circle ransacCircle(const std::vector<Eigen::Vector2d>& p, const SkinModelSettings& st) {
  const std::uint32_t n = std::uint32_t(p.size());
  if (n < 3) return {};
  Lcg rng{0x5eed17u + n};
  // One absolute tolerance per slice, from the samples' median distance to
  // their centroid (mostly skin): a tolerance relative to each candidate's
  // own radius would favour huge circles through the wing tips.
  Eigen::Vector2d mean(0, 0);
  for (const auto& q : p) mean += q;
  mean /= double(n);
  std::vector<double> rad;
  for (const auto& q : p) rad.push_back((q - mean).norm());
  std::nth_element(rad.begin(), rad.begin() + std::ptrdiff_t(n / 2), rad.end());
  const double tol = st.inlier_tol * rad[n / 2];
  Circle best;
  std::size_t best_in = 0;
  for (int it = 0; it < st.ransac_iterations; ++it) {
    const std::uint32_t i = rng.next(n), j = rng.next(n), k = rng.next(n);
    if (i == j || j == k || i == k) continue;
    const Circle c = through(p[i], p[j], p[k]);
    if (!c.ok) continue;
    std::size_t in = 0;
    for (const auto& q : p) in += std::abs((q - c.c).norm() - c.r) <= tol;
    if (in > best_in) best_in = in, best = c;
  }
  if (!best.ok || best_in * 2 < p.size()) return {};
  std::vector<Eigen::Vector2d> inliers;
  for (const auto& q : p)
    if (std::abs((q - best.c).norm() - best.r) <= tol) inliers.push_back(q);
  const Circle refined = leastSquares(inliers);
  return refined.ok ? refined : best;
}

int sectorOf(const Eigen::Vector2d& v, int bins) {
  const double a = std::atan2(v.y(), v.x());  // -pi .. pi
  int b = int(std::floor((a + M_PI) / (2 * M_PI) * bins));
  return std::clamp(b, 0, bins - 1);
}

// Running median of the residuals over `window` sectors (circular; empty
// sectors skipped), then, for sectors without a sample, the nearest filled one's.
std::vector<float> medianProfile(const std::vector<float>& residual, int window) {
  const int n = int(residual.size());
  std::vector<float> out(std::size_t(n), 0.0f), w;
  const int half = window / 2;
  for (int b = 0; b < n; ++b) {
    w.clear();
    for (int d = -half; d <= half; ++d) {
      const float r = residual[std::size_t(((b + d) % n + n) % n)];
      if (r != std::numeric_limits<float>::infinity()) w.push_back(r);
    }
    if (w.empty()) continue;
    std::nth_element(w.begin(), w.begin() + std::ptrdiff_t(w.size() / 2), w.end());
    out[std::size_t(b)] = w[w.size() / 2];
  }
  return out;
}

}  // namespace

SkinModel SkinModel::fit(const std::vector<Eigen::Vector3d>& points, const CylFrame& frame,
                         const SkinModelSettings& st) {
  SkinModel m;
  m.settings_ = st;
  m.frame_ = frame;
  if (points.empty() || !(st.slice > 0) || st.bins < 8) return m;
  std::vector<Eigen::Vector3d> local(points.size());  // (x, y, axial) in the frame
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d d = points[k] - frame.origin();
    local[k] = {frame.ex().dot(d), frame.ey().dot(d), frame.ez().dot(d)};
    z_lo = std::min(z_lo, local[k].z());
    z_hi = std::max(z_hi, local[k].z());
  }
  const int n_slices = std::max(1, int(std::ceil((z_hi - z_lo) / st.slice)));
  m.z0_ = z_lo;
  std::vector<int> slice_of(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    slice_of[k] = std::clamp(int((local[k].z() - z_lo) / st.slice), 0, n_slices - 1);

  std::vector<Eigen::Vector2d> centres(std::size_t(n_slices), Eigen::Vector2d::Zero());
  const std::size_t cells = std::size_t(n_slices) * std::size_t(st.bins);
  for (int pass = 0; pass < 2; ++pass) {
    // The outermost sample per (slice, sector) about the slice's centre.
    std::vector<float> best(cells, kNoSample);
    std::vector<Eigen::Vector2d> where(cells);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const int s = slice_of[k];
      const Eigen::Vector2d v = local[k].head<2>() - centres[std::size_t(s)];
      const std::size_t c = std::size_t(s) * std::size_t(st.bins) + std::size_t(sectorOf(v, st.bins));
      const float r = float(v.norm());
      if (r > best[c]) best[c] = r, where[c] = local[k].head<2>();
    }
    m.slices_.assign(std::size_t(n_slices), SkinSlice{});
    m.fitted_slices_ = 0;
    std::vector<Eigen::Vector2d> samples;
    for (int s = 0; s < n_slices; ++s) {
      samples.clear();
      for (int b = 0; b < st.bins; ++b) {
        const std::size_t c = std::size_t(s) * std::size_t(st.bins) + std::size_t(b);
        if (best[c] >= 0) samples.push_back(where[c]);
      }
      if (int(samples.size()) < st.min_filled) continue;
      const Circle circle = ransacCircle(samples, st);
      if (!circle.ok) continue;
      SkinSlice& sl = m.slices_[std::size_t(s)];
      sl.fitted = true;
      sl.centre = circle.c;
      sl.radius = circle.r;
      // Residuals about the circle, per sector about the circle's centre.
      std::vector<float> residual(std::size_t(st.bins), std::numeric_limits<float>::infinity());
      for (const auto& q : samples) {
        const Eigen::Vector2d v = q - circle.c;
        float& r = residual[std::size_t(sectorOf(v, st.bins))];
        const float e = float(v.norm() - circle.r);
        if (r == std::numeric_limits<float>::infinity() || e > r) r = e;
      }
      const std::vector<float> med = medianProfile(residual, st.median_window);
      sl.profile.resize(std::size_t(st.bins));
      for (int b = 0; b < st.bins; ++b) sl.profile[std::size_t(b)] = float(circle.r) + med[std::size_t(b)];
      ++m.fitted_slices_;
    }
    if (m.fitted_slices_ == 0) return m;
    // Unfitted slices: the nearest fitted slice's model (the nearer end first on ties).
    std::vector<int> nearest(std::size_t(n_slices), -1);
    int last = -1;
    for (int s = 0; s < n_slices; ++s) {
      if (m.slices_[std::size_t(s)].fitted) last = s;
      nearest[std::size_t(s)] = last;
    }
    last = -1;
    for (int s = n_slices - 1; s >= 0; --s) {
      if (m.slices_[std::size_t(s)].fitted) last = s;
      if (last >= 0 && (nearest[std::size_t(s)] < 0 || last - s < s - nearest[std::size_t(s)])) nearest[std::size_t(s)] = last;
    }
    for (int s = 0; s < n_slices; ++s)
      if (!m.slices_[std::size_t(s)].fitted) {
        const SkinSlice& from = m.slices_[std::size_t(nearest[std::size_t(s)])];
        SkinSlice& to = m.slices_[std::size_t(s)];
        to.centre = from.centre;
        to.radius = from.radius;
        to.profile = from.profile;
      }
    for (int s = 0; s < n_slices; ++s) centres[std::size_t(s)] = m.slices_[std::size_t(s)].centre;
  }
  // The barrel's radius: a robust maximum (the 80th percentile of the
  // fitted slices), not the largest, which one bad slice could set.
  std::vector<double> radii;
  for (const SkinSlice& s : m.slices_)
    if (s.fitted) radii.push_back(s.radius);
  const std::size_t at = std::min(radii.size() - 1, radii.size() * 4 / 5);
  std::nth_element(radii.begin(), radii.begin() + std::ptrdiff_t(at), radii.end());
  m.max_radius_ = radii[at];
  return m;
}

double SkinModel::sliceDistance(const SkinSlice& s, const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d v = xy - s.centre;
  const int bins = settings_.bins;
  // Linear between sector centres, so that the distance is continuous.
  const double a = std::atan2(v.y(), v.x());
  const double u = (a + M_PI) / (2 * M_PI) * bins - 0.5;
  const int b0 = int(std::floor(u));
  const double t = u - b0;
  const float r0 = s.profile[std::size_t((b0 % bins + bins) % bins)];
  const float r1 = s.profile[std::size_t(((b0 + 1) % bins + bins) % bins)];
  return v.norm() - ((1 - t) * r0 + t * r1);
}

double SkinModel::distance(const Eigen::Vector3d& p) const {
  if (slices_.empty() || fitted_slices_ == 0) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d d = p - frame_.origin();
  const Eigen::Vector2d xy(frame_.ex().dot(d), frame_.ey().dot(d));
  const double u = (frame_.ez().dot(d) - z0_) / settings_.slice - 0.5;
  const int n = int(slices_.size());
  const int s0 = std::clamp(int(std::floor(u)), 0, n - 1);
  const int s1 = std::clamp(s0 + 1, 0, n - 1);
  const double t = std::clamp(u - std::floor(u), 0.0, 1.0);
  if (u < 0) return sliceDistance(slices_.front(), xy);
  if (u >= n - 1) return sliceDistance(slices_.back(), xy);
  return (1 - t) * sliceDistance(slices_[std::size_t(s0)], xy) + t * sliceDistance(slices_[std::size_t(s1)], xy);
}

double SkinModel::radiusAt(double theta, double z) const {
  if (!fitted()) return std::numeric_limits<double>::quiet_NaN();
  // Bisection along the ray from the axis: the distance grows with rho.
  double lo = 0, hi = 4 * max_radius_ + 1;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (distance(frame_.toCartesian(mid, theta, z)) < 0) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace climbcover
