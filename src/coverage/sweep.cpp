#include "climbcover/coverage/sweep.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "climbcover/core/error.hpp"

namespace climbcover::skin {
namespace {

constexpr double kTwoPi = 2 * M_PI;

double wrapPi(double a) { return a - kTwoPi * std::floor((a + M_PI) / kTwoPi); }

Eigen::Vector3d unitOr(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const double n = v.norm();
  return n > 1e-12 && std::isfinite(n) ? Eigen::Vector3d(v / n) : fallback;
}

// Tangent direction of travel at a pose: the heading with its normal part
// removed (the +x of the frame when the heading is along the normal).
Eigen::Vector3d tangent(const SensorPose& p) {
  const Eigen::Vector3d n = unitOr(p.normal, Eigen::Vector3d::UnitZ());
  Eigen::Vector3d t = p.heading - p.heading.dot(n) * n;
  if (t.norm() < 1e-9) t = Eigen::Vector3d::UnitX() - n.x() * n;
  if (t.norm() < 1e-9) t = Eigen::Vector3d::UnitY() - n.y() * n;
  return t.normalized();
}

struct Point2 {
  double s = 0, z = 0;  // s = theta * rho_ref (unwrapped), z axial
};

class Sweeper {
 public:
  Sweeper(const SkinSamples& skin, const SweepSettings& st) : skin_(skin), st_(st), g_(skin.geometry) {
    half_ = st.sensor_width / 2;
    k_ = std::max(1, st.points_per_half);
    gap_ = st.pass_gap > 0 ? st.pass_gap : half_;
    th_.resize(skin.size());
    ax_.resize(skin.size());
    for (std::size_t n = 0; n < skin.size(); ++n) {
      th_[n] = skin.samples[n].theta;
      ax_[n] = skin.samples[n].axial;
    }
    result_.passes.assign(skin.size(), 0);
    last_sweep_.assign(skin.size(), -1);
    last_travel_.assign(skin.size(), 0);
  }

  // The footprint at a pose: 2K+1 points in (theta, z), theta unwrapped to
  // lie within pi of `theta_ref`.
  void footprint(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Eigen::Vector3d& t, double theta_ref,
                 std::vector<Eigen::Vector2d>& out) const {
    const Eigen::Vector3d y = n.cross(t).normalized();
    out.resize(std::size_t(2 * k_ + 1));
    for (int m = -k_; m <= k_; ++m) {
      Eigen::Vector3d q = p + (double(m) / k_) * half_ * y;
      if (st_.projector) q = st_.projector->project(q);
      const Cylindrical c = skin_.frame.toCylindrical(q);
      out[std::size_t(m + k_)] = {theta_ref + wrapPi(c.theta - theta_ref), c.axial};
    }
  }

  void motion(const SensorPose& a, const SensorPose& b, bool scan) {
    const Eigen::Vector3d na = unitOr(a.normal, Eigen::Vector3d::UnitZ()), nb = unitOr(b.normal, na);
    const Eigen::Vector3d ta = tangent(a), tb = tangent(b);
    // The turn about the normal from ta to tb (b's tangent carried to a's plane).
    const Eigen::Vector3d tb_in_a = unitOr(tb - tb.dot(na) * na, ta);
    const double phi = std::atan2(ta.cross(tb_in_a).dot(na), ta.dot(tb_in_a));
    const int steps = std::max(1, int(std::ceil(std::abs(phi) / st_.max_turn_rad)));
    const double dist = (b.position - a.position).norm();
    if (!scan) {
      travel_ += dist + std::abs(phi) * half_;
      in_sweep_ = false;
      return;
    }
    // Standing still (a run of one waypoint driven straight through: no
    // turn but the normals' rounding, ~1e-9 rad): nothing moves, so no
    // sweep starts, as on the track, where the robot drives through.
    if (dist == 0 && std::abs(phi) < 1e-6) return;
    if (!in_sweep_) {
      ++sweep_;
      in_sweep_ = true;
    }
    const double theta_ref = skin_.frame.toCylindrical(a.position).theta;
    footprint(a.position, na, ta, theta_ref, prev_);
    for (int k = 1; k <= steps; ++k) {
      const double f = double(k) / steps;
      const Eigen::Vector3d p = a.position + f * (b.position - a.position);
      const Eigen::Vector3d n = unitOr((1 - f) * na + f * nb, na);
      const Eigen::Vector3d t0 = Eigen::AngleAxisd(f * phi, na) * ta;
      const Eigen::Vector3d t = unitOr(t0 - t0.dot(n) * n, ta);
      footprint(p, n, t, theta_ref, next_);
      const double step_travel = dist / steps + std::abs(phi) / steps * half_;
      sweepBetween(travel_, travel_ + step_travel);
      travel_ += step_travel;
      std::swap(prev_, next_);
    }
    result_.scanning_travel_m += dist;
  }

  SweepResult take() {
    result_.sweeps = std::size_t(sweep_ + 1);
    return std::move(result_);
  }

 private:
  void sweepBetween(double t0, double t1) {
    for (int m = 0; m < 2 * k_; ++m) {
      const std::size_t u = std::size_t(m), v = u + 1;
      triangle(prev_[u], prev_[v], next_[v], t0, t1);
      triangle(prev_[u], next_[v], next_[u], t0, t1);
    }
  }

  void hit(std::size_t s, double t0, double t1) {
    if (last_sweep_[s] == sweep_ && t0 - last_travel_[s] <= gap_) {
      last_travel_[s] = t1;
      return;
    }
    if (result_.passes[s] < std::numeric_limits<std::uint16_t>::max()) ++result_.passes[s];
    last_sweep_[s] = sweep_;
    last_travel_[s] = t1;
  }

  void triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, double t0, double t1) {
    // Edge functions in (theta, z); the sign of the area decides the side.
    const double area2 = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    const double scale = std::max({std::abs(b.x() - a.x()), std::abs(c.x() - a.x()), 1e-300}) *
                         std::max({std::abs(b.y() - a.y()), std::abs(c.y() - a.y()), 1e-300});
    if (!(std::abs(area2) > 1e-12 * scale)) return;
    const double sign = area2 > 0 ? 1 : -1;
    const double eps = -1e-12 * std::abs(area2);
    const double th0 = std::min({a.x(), b.x(), c.x()}), th1 = std::max({a.x(), b.x(), c.x()});
    const double z0 = std::min({a.y(), b.y(), c.y()}), z1 = std::max({a.y(), b.y(), c.y()});
    const int j0 = std::max(0, int(std::floor((z0 - g_.z_min) / g_.dz)));
    const int j1 = std::min(g_.j_max - 1, int(std::floor((z1 - g_.z_min) / g_.dz)));
    if (j0 > j1) return;
    const int r0 = int(std::floor((th0 - g_.theta_min) / g_.dtheta)), r1 = int(std::floor((th1 - g_.theta_min) / g_.dtheta));
    for (int r = r0; r <= r1; ++r) {
      const int row = g_.wrapRow(r);
      const double offset = double(r - row) * g_.dtheta;
      const std::size_t c0 = g_.index(row, j0), c1 = g_.index(row, j1) + 1;
      for (std::size_t n = skin_.cell_begin[c0]; n < skin_.cell_begin[c1]; ++n) {
        const double x = double(th_[n]) + offset, y = ax_[n];
        if (x < th0 || x > th1 || y < z0 || y > z1) continue;
        const double e0 = sign * ((b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x()));
        const double e1 = sign * ((c.x() - b.x()) * (y - b.y()) - (c.y() - b.y()) * (x - b.x()));
        const double e2 = sign * ((a.x() - c.x()) * (y - c.y()) - (a.y() - c.y()) * (x - c.x()));
        if (e0 >= eps && e1 >= eps && e2 >= eps) hit(n, t0, t1);
      }
    }
  }

  const SkinSamples& skin_;
  const SweepSettings& st_;
  const GridGeometry& g_;
  double half_ = 0, gap_ = 0, travel_ = 0;
  int k_ = 1, sweep_ = -1;
  bool in_sweep_ = false;
  std::vector<float> th_, ax_;
  std::vector<int> last_sweep_;
  std::vector<double> last_travel_;
  std::vector<Eigen::Vector2d> prev_, next_;
  SweepResult result_;
};

void checkWidth(const SkinSamples& skin, double width) {
  if (!(width > 0) || !std::isfinite(width)) throw InputError("--sensor-width", "must be a positive width in metres");
  double rho_max = 0;
  for (const SkinSample& s : skin.samples) rho_max = std::max(rho_max, skin.frame.toCylindrical(s.position.cast<double>()).rho);
  const double length = skin.geometry.j_max * skin.geometry.dz;
  if (width >= M_PI * rho_max || width >= length)
    throw InputError("--sensor-width", std::to_string(width) + " m is wider than the aircraft (half its girth " +
                                           std::to_string(M_PI * rho_max) + " m, length " + std::to_string(length) +
                                           " m)");
}

}  // namespace

std::vector<SensorPose> posesFromWaypoints(const GridAssets& assets, const std::vector<Waypoint>& w) {
  std::vector<SensorPose> poses;
  if (w.empty()) return poses;
  poses.reserve(2 * w.size());
  const auto normal = [&](const Waypoint& p) {
    return p.normal.allFinite() && p.normal.norm() > 0.5 ? Eigen::Vector3d(p.normal.normalized())
                                                        : assets.frame.radial(assets.geometry.theta(p.cell.i));
  };
  const auto on_segment = [&](std::size_t n) {  // leg n -> n+1
    return n + 1 < w.size() && scans(w[n].kind) && w[n + 1].kind == w[n].kind && w[n].segment == w[n + 1].segment;
  };
  const double t0 = assets.geometry.theta(w[0].cell.i);
  const Eigen::Vector3d plus_theta = -std::sin(t0) * assets.frame.ex() + std::cos(t0) * assets.frame.ey();
  Eigen::Vector3d heading = w.size() > 1 ? Eigen::Vector3d(w[1].position - w[0].position) : plus_theta;
  for (std::size_t n = 0; n < w.size(); ++n) {
    SensorPose p;
    p.position = w[n].position;
    p.normal = normal(w[n]);
    if (n > 0) {  // arrival, with the incoming leg's heading
      p.heading = heading;
      // Turning in place on a run's waypoint, its first and last included:
      // the sensor is on from the run's first cell to its last, so the turns
      // into and out of the run scan their sectors (at the seam they scan
      // the half cell beyond the last waypoint, which no leg reaches).
      p.scan = scans(w[n].kind);
      poses.push_back(p);
    }
    if (n + 1 < w.size()) {
      const Eigen::Vector3d d = w[n + 1].position - w[n].position;
      if (d.norm() > 0) heading = d;
    }
    if (n + 1 == w.size() && n > 0) break;  // the last waypoint: arrival only
    p.heading = heading;                     // departure
    p.scan = on_segment(n);
    poses.push_back(p);
  }
  return poses;
}

SweepResult countPasses(const SkinSamples& skin, const std::vector<SensorPose>& poses, const SweepSettings& settings) {
  checkWidth(skin, settings.sensor_width);
  Sweeper sweeper(skin, settings);
  for (std::size_t n = 0; n + 1 < poses.size(); ++n)
    sweeper.motion(poses[n], poses[n + 1], settings.always_on || poses[n].scan);
  return sweeper.take();
}

}  // namespace climbcover::skin
