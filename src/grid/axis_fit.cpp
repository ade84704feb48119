#include "climbcover/grid/axis_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

// Robust, and smooth: every estimate is first found with hard trimming
// (robust to a fairing or a wing box, but a point crossing a cut changes the
// result by a step) and then polished by iteratively reweighted least
// squares with Tukey's biweight, whose weights fall continuously to zero;
// slices share their border points through linear (hat) weights. So a tiny
// move of the points (float rounding of a cloud moved rigidly) moves the
// axis by as little, and cells whose border passes exactly through a row of
// points (a facet edge on a cell border) see those points on the same side.

namespace climbcover {
namespace {

constexpr int kSectors = 16;

// Quantile q of v (by value; v is copied).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const auto it = v.begin() + std::ptrdiff_t(q * double(v.size() - 1));
  std::nth_element(v.begin(), it, v.end());
  return *it;
}

double tukey(double residual, double cut) {
  if (!(residual < cut)) return 0;
  const double u = residual / cut;
  return (1 - u * u) * (1 - u * u);
}

// Weighted least-squares circle in Kasa's linear form
// x^2 + y^2 + D x + E y + F = 0, in coordinates relative to `mean` (for
// conditioning far from the origin).
bool kasa(const std::vector<Eigen::Vector2d>& pts, const std::vector<double>& w, const Eigen::Vector2d& mean,
          Eigen::Vector2d& centre, double& radius) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (!(w[k] > 0)) continue;
    const Eigen::Vector2d x = pts[k] - mean;
    const Eigen::Vector3d row(x.x(), x.y(), 1.0);
    a.noalias() += w[k] * row * row.transpose();
    b.noalias() -= w[k] * x.squaredNorm() * row;
    ++count;
  }
  if (count < 3) return false;
  const Eigen::Vector3d s = a.ldlt().solve(b);
  const Eigen::Vector2d c = -0.5 * s.head<2>();
  const double r2 = c.squaredNorm() - s(2);
  if (!s.allFinite() || !(r2 > 0)) return false;
  centre = c + mean;
  radius = std::sqrt(r2);
  return true;
}

// The circle of points with prior weights (0 = not in the slice).
CircleFit circleOf(const std::vector<Eigen::Vector2d>& pts, const std::vector<double>& prior) {
  CircleFit out;
  const std::size_t n = pts.size();
  std::size_t m = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < n; ++k)
    if (prior[k] > 0) mean += pts[k], ++m;
  if (m < 16) return out;
  mean /= double(m);

  std::vector<double> w = prior, res(n), active;
  Eigen::Vector2d c;
  double r = 0;
  auto residuals = [&] {
    active.clear();
    for (std::size_t k = 0; k < n; ++k) {
      res[k] = std::abs((pts[k] - c).norm() - r);
      if (prior[k] > 0) active.push_back(res[k]);
    }
  };
  // 1. Start: trimmed least squares, refit on the 60 % of the points closest
  // to the previous circle until that set settles. (A cut at a few median
  // residuals after one plain fit is not enough: a fairing over a third of
  // the section pulls the first circle so far that all residuals look alike.)
  for (int round = 0; round < 12; ++round) {
    if (!kasa(pts, w, mean, c, r)) return out;
    residuals();
    const double cut = quantile(active, 0.6);
    bool changed = false;
    for (std::size_t k = 0; k < n; ++k) {
      const double keep = prior[k] > 0 && res[k] <= cut ? prior[k] : 0;
      changed = changed || (keep > 0) != (w[k] > 0);
      w[k] = keep;
    }
    if (!changed) break;
  }
  // 2. Polish with the biweight. Its cut: 4 median residuals of the points
  // kept (the circle's own spread, up to a facet's sagitta), at least 0.1 %
  // of the radius so that an exact circle is not cut on rounding noise.
  double cut = 0;
  for (int round = 0; round < 8; ++round) {
    std::vector<double> kept;
    for (std::size_t k = 0; k < n; ++k)
      if (w[k] > 0) kept.push_back(res[k]);
    cut = std::max(4 * quantile(kept, 0.5), 1e-3 * r);
    for (std::size_t k = 0; k < n; ++k) w[k] = prior[k] * tukey(res[k], 2 * cut);
    const Eigen::Vector2d c_old = c;
    if (!kasa(pts, w, mean, c, r)) return out;
    residuals();
    if ((c - c_old).norm() < 1e-12 * r) break;
  }
  bool sector[kSectors] = {};
  double ss = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!(prior[k] > 0) || !(res[k] <= cut)) continue;
    ++out.inliers;
    ss += res[k] * res[k];
    const Eigen::Vector2d d = pts[k] - c;
    const int s = int(std::floor((std::atan2(d.y(), d.x()) + M_PI) / (2 * M_PI) * kSectors));
    sector[std::clamp(s, 0, kSectors - 1)] = true;
  }
  out.sectors = int(std::count(sector, sector + kSectors, true));
  out.centre = c;
  out.radius = r;
  out.rms = out.inliers ? std::sqrt(ss / double(out.inliers)) : 0;
  out.ok = 2 * out.inliers >= m && out.sectors >= 12 && out.rms <= 0.02 * r;
  return out;
}

struct Section {
  double t = 0;  // weighted mean axial coordinate of the slice's points
  Eigen::Vector2d centre;
  double radius = 0;
  double weight = 0;  // how much of a barrel section it is, in [0, 1]
};

struct LineFit {
  bool ok = false;
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();  // centre(t) = a + b t
  int used = 0;
  double radius = 0;  // median radius of the sections used
};

// Weighted least squares of centre(t) = a + b t; the slope only when asked
// and the sections span at least `min_span` along the axis (else b = 0 and a
// is the mean centre).
bool solveLine(const std::vector<Section>& secs, const std::vector<double>& w, bool fit_slope, double min_span,
               LineFit& f) {
  double n = 0, st = 0, stt = 0, t_lo = 1e300, t_hi = -1e300;
  int count = 0;
  Eigen::Vector2d sx = Eigen::Vector2d::Zero(), stx = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < secs.size(); ++k) {
    if (!(w[k] > 0)) continue;
    const Section& s = secs[k];
    n += w[k];
    st += w[k] * s.t;
    stt += w[k] * s.t * s.t;
    sx += w[k] * s.centre;
    stx += w[k] * s.t * s.centre;
    t_lo = std::min(t_lo, s.t);
    t_hi = std::max(t_hi, s.t);
    ++count;
  }
  if (count == 0) return false;
  const double var = stt - st * st / n;
  if (fit_slope && count >= 3 && t_hi - t_lo >= min_span && var > 0) {
    f.b = (stx - st * sx / n) / var;
    f.a = (sx - f.b * st) / n;
  } else {
    f.b.setZero();
    f.a = sx / n;
  }
  f.used = count;
  return true;
}

// The line through the sections' centres: trimmed (sections farther than 3
// median distances from the previous line dropped: a slice through a wing box
// or a door frame whose circle is off), then polished with the biweight.
LineFit fitLine(const std::vector<Section>& secs, bool fit_slope, double r_ref) {
  LineFit f;
  std::vector<double> w(secs.size()), d(secs.size());
  for (std::size_t k = 0; k < secs.size(); ++k) w[k] = secs[k].weight;
  auto distances = [&](std::vector<double>& used) {
    used.clear();
    for (std::size_t k = 0; k < secs.size(); ++k) {
      d[k] = (secs[k].centre - (f.a + f.b * secs[k].t)).norm();
      if (secs[k].weight > 0) used.push_back(d[k]);
    }
  };
  std::vector<double> used;
  for (int round = 0; round < 3; ++round) {
    if (!solveLine(secs, w, fit_slope, r_ref, f)) return LineFit{};
    distances(used);
    const double cut = std::max(3 * quantile(used, 0.5), 1e-4 * r_ref);
    for (std::size_t k = 0; k < secs.size(); ++k) w[k] = d[k] <= cut ? secs[k].weight : 0;
  }
  for (int round = 0; round < 8; ++round) {
    std::vector<double> kept;
    for (std::size_t k = 0; k < secs.size(); ++k)
      if (w[k] > 0) kept.push_back(d[k]);
    const double cut = std::max(6 * quantile(kept, 0.5), 2e-4 * r_ref);
    for (std::size_t k = 0; k < secs.size(); ++k) w[k] = secs[k].weight * tukey(d[k], cut);
    if (!solveLine(secs, w, fit_slope, r_ref, f)) return LineFit{};
    distances(used);
  }
  std::vector<double> radii;
  for (std::size_t k = 0; k < secs.size(); ++k)
    if (w[k] > 0) radii.push_back(secs[k].radius);
  f.radius = quantile(radii, 0.5);
  f.ok = true;
  return f;
}

}  // namespace

CircleFit fitCircle(const std::vector<Eigen::Vector2d>& points) {
  return circleOf(points, std::vector<double>(points.size(), 1.0));
}

AxisFit fitBarrelAxis(const std::vector<Eigen::Vector3d>& body, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& direction, bool fit_direction, const AxisFitSettings& settings) {
  AxisFit out;
  out.point = point;
  out.direction = direction.normalized();
  const std::size_t n = body.size();
  const std::size_t min_pts = std::max<std::size_t>(settings.min_slice_points, 16);
  const int slices = int(std::min<std::size_t>(std::size_t(std::max(settings.slices, 1)), n / min_pts));
  if (slices < 3) return out;

  Eigen::Vector3d dir = out.direction, c0 = point;
  std::vector<double> f(n);  // position in slice units, slice s centred on s
  std::vector<std::size_t> offsets, order(n);
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> prior, ts;
  bool fitted = false;
  for (int it = 0; it < settings.iterations; ++it) {
    const Eigen::Vector3d u = dir.unitOrthogonal(), v = dir.cross(u);
    double t_lo = 1e300, t_hi = -1e300;
    for (std::size_t k = 0; k < n; ++k) {
      f[k] = dir.dot(body[k] - c0);
      t_lo = std::min(t_lo, f[k]);
      t_hi = std::max(t_hi, f[k]);
    }
    if (!(t_hi > t_lo)) break;
    const double len = (t_hi - t_lo) / slices;
    for (std::size_t k = 0; k < n; ++k) f[k] = (f[k] - t_lo) / len - 0.5;
    // Counting sort by the lower of the two slices a point shares
    // (floor(f) in [-1, slices - 1], bin floor(f) + 1); stable, so sums run
    // in the same order every time.
    auto binOf = [&](std::size_t k) {
      return std::size_t(std::clamp(int(std::floor(f[k])), -1, slices - 1) + 1);
    };
    offsets.assign(std::size_t(slices) + 2, 0);
    for (std::size_t k = 0; k < n; ++k) ++offsets[binOf(k) + 1];
    for (std::size_t b = 1; b < offsets.size(); ++b) offsets[b] += offsets[b - 1];
    {
      std::vector<std::size_t> cursor(offsets.begin(), offsets.end() - 1);
      for (std::size_t k = 0; k < n; ++k) order[cursor[binOf(k)]++] = k;
    }

    std::vector<Section> sections;
    for (int s = 0; s < slices; ++s) {
      // Slice s: bin s (points between s - 1 and s) and bin s + 1 (between
      // s and s + 1), each point weighted by its closeness to s.
      pts.clear();
      prior.clear();
      double wt = 0, wsum = 0;
      for (std::size_t q = offsets[std::size_t(s)]; q < offsets[std::size_t(s) + 2]; ++q) {
        const std::size_t k = order[q];
        const double w = std::max(0.0, 1 - std::abs(f[k] - s));
        const Eigen::Vector3d d = body[k] - c0;
        pts.emplace_back(u.dot(d), v.dot(d));
        prior.push_back(w);
        wt += w * (t_lo + (f[k] + 0.5) * len);
        wsum += w;
      }
      if (wsum < 0.5 * double(min_pts)) continue;
      const CircleFit cf = circleOf(pts, prior);
      if (cf.ok) sections.push_back({wt / wsum, cf.centre, cf.radius, 0});
    }
    if (sections.empty()) break;

    // The barrel: sections near the robust largest radius (the 90th
    // percentile), full weight within barrel_tol, fading to none at twice it.
    std::vector<double> radii;
    for (const Section& s : sections) radii.push_back(s.radius);
    const double r_ref = quantile(radii, 0.9), tol = settings.barrel_tol;
    for (Section& s : sections) s.weight = std::clamp((2 * tol - std::abs(s.radius / r_ref - 1)) / tol, 0.0, 1.0);

    const LineFit lf = fitLine(sections, fit_direction, r_ref);
    if (!lf.ok) break;
    const Eigen::Vector3d new_c0 = c0 + lf.a.x() * u + lf.a.y() * v;
    const Eigen::Vector3d new_dir = (dir + lf.b.x() * u + lf.b.y() * v).normalized();
    const double moved = (new_dir - dir).norm() + (new_c0 - c0).norm() / r_ref;
    dir = new_dir;
    c0 = new_c0;
    fitted = true;
    out.radius = lf.radius;
    out.slices = lf.used;
    if (moved < 1e-11) break;  // far below the float rounding of the points
  }
  if (!fitted) return out;
  out.ok = true;
  out.direction = dir;
  out.point = c0 + dir * dir.dot(point - c0);
  return out;
}

}  // namespace climbcover
