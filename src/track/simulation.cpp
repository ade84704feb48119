#include "climbcover/track/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "climbcover/core/error.hpp"
#include "climbcover/track/sensor_sweep.hpp"
#include "climbcover/track/surface.hpp"

namespace climbcover::track {
namespace {

struct Leg {
  WaypointTarget a, b;
};

// Unfolded vector from the robot to target w, at the robot's radius.
Eigen::Vector2d toward(const PlanarState& r, const WaypointTarget& w) {
  return {r.rho * (w.theta - r.theta), w.z - r.z};
}

class Tracker {
 public:
  Tracker(const GridAssets& assets, const Plan& plan, const TrackSettings& s)
      : assets_(assets), plan_(plan), s_(s), surface_(assets, s.lever, s.controller.formula), controller_(s.controller) {
    const GridGeometry& g = assets.geometry;
    checkSettings(s);
    if (plan.waypoints.empty()) throw InputError("plan", "has no waypoints to track");
    reach_ = s.reach > 0 ? s.reach : s.controller.speed * s.dt;
    for (const Waypoint& w : plan.waypoints) targets_.push_back(waypointTarget(assets, w.cell));
    // The sweep's resolution from the median radius: the smallest (a nose
    // tip's few centimetres) made it a fraction of a millimetre, and a turn
    // in place there a thousand sub-steps.
    std::vector<double> radii;
    for (const auto& t : targets_) radii.push_back(t.rho);
    std::nth_element(radii.begin(), radii.begin() + std::ptrdiff_t(radii.size() / 2), radii.end());
    const double rho_ref = radii[radii.size() / 2];
    const double width = s.sensor_width != 0 ? s.sensor_width : plan.sensor_width;
    sweep_.emplace_back(g, width, rho_ref);
    sweep_.emplace_back(g, width, rho_ref);
    result_.sensor_width = width;
    result_.max_steps = s.max_steps > 0 ? s.max_steps : expectedSteps() * 4 + 1000;
    worst_.assign(targets_.size(), WorstPlace{});
  }

  TrackResult run() {
    const GridGeometry& g = assets_.geometry;
    const std::size_t n = targets_.size();
    PlanarState truth;
    truth.theta = targets_[0].theta;
    truth.z = targets_[0].z;
    truth.rho = surface_.rho(truth.theta, truth.z);
    if (n > 1) truth.psi = std::atan2(targets_[1].z - truth.z, truth.rho * (targets_[1].theta - truth.theta));
    std::size_t k = n > 1 ? 1 : n;
    bool outside = false;
    double deviation_sum = 0;
    double last_v = -1;  // the previous step's forward speed (none before the first)
    sweep_[1].place(truth);
    if (n > 1 && onInspectionLeg(1)) sweep_[0].place(truth);
    for (;; ++result_.steps) {
      const Pose pose = surface_.pose(truth);
      const PlanarState seen = surface_.planar().state(pose);
      const std::size_t k_before = k;
      while (k < n && reached(seen, k)) ++k;
      const bool done = k >= n;
      const int target = int(std::min(k, n - 1));
      const double dev = deviation(truth, pose.position, std::size_t(target));
      deviation_sum += dev;
      result_.max_deviation_m = std::max(result_.max_deviation_m, dev);
      WorstPlace& w = worst_[std::size_t(target)];
      if (dev > w.deviation)
        w = {target, plan_.waypoints[std::size_t(target)].cell, result_.steps * s_.dt, dev, seen, pose.position};
      const UnicycleCommand command = done ? UnicycleCommand{} : controller_.command(seen, targets_[k]);
      // Besides every N-th step, the steps where the target changes and
      // where a turn in place ends (the robot starts to drive): between two
      // rows the robot then heads for one target, and a turn in place is
      // written whole, so `coverage --track` sees the sensor's turns at a
      // run's ends as they are (issue 13).
      const bool turn_ends = result_.steps > 0 && command.v > 0 && last_v == 0;
      if (done || result_.steps % s_.every == 0 || k != k_before || turn_ends)
        result_.samples.push_back({result_.steps * s_.dt, seen, pose, target});
      if (done) {
        result_.completed = true;
        break;
      }
      if (result_.steps >= result_.max_steps) break;
      last_v = command.v;
      PlanarState next = integrate(truth, command, s_.dt, truth.rho);
      next.rho = surface_.rho(next.theta, next.z);
      if (!std::isfinite(next.rho)) next.rho = truth.rho;  // off the surface: keep the last radius
      const bool out = next.theta < g.theta_min || next.theta >= g.theta_min + 2 * M_PI;
      if (out && !outside) ++result_.seam_crossings;
      outside = out;
      if (onInspectionLeg(k)) sweep_[0].move(truth, next);
      sweep_[1].move(truth, next);
      result_.distance_m += (surface_.point(next.theta, next.z) - pose.position).norm();
      truth = next;
    }
    result_.last_target = int(std::min(k, n - 1));
    result_.time_s = result_.steps * s_.dt;
    result_.mean_deviation_m = deviation_sum / double(result_.steps + 1);
    const std::vector<std::uint8_t>& free = plan_.grids.free;
    result_.free_cells = std::size_t(std::count_if(free.begin(), free.end(), [](std::uint8_t v) { return v != 0; }));
    result_.planned_free_cells = plan_.stats.coverage.covered_free_cells;
    result_.swept_free_cells = sweep_[0].countSwept(free);
    result_.swept_free_cells_always_on = sweep_[1].countSwept(free);
    result_.swept = sweep_[0].swept();
    for (std::size_t c = 0; c < free.size() && result_.unswept.size() < kMaxUnswept; ++c)
      if (free[c] && !result_.swept[c]) result_.unswept.push_back(assets_.geometry.cell(c));
    collectWorst();
    return std::move(result_);
  }

 private:
  // Unfolded path length at the speed, plus a turn in place of up to pi per
  // waypoint (exponential decay of the heading error down to the threshold).
  std::size_t expectedSteps() const {
    double length = 0;
    for (std::size_t k = 1; k < targets_.size(); ++k) {
      const auto& a = targets_[k - 1];
      const auto& b = targets_[k];
      length += std::hypot(0.5 * (a.rho + b.rho) * (b.theta - a.theta), b.z - a.z);
    }
    const ControllerSettings& c = s_.controller;
    const double turn_s = std::log(M_PI / c.heading_threshold) / c.gain + 5 * s_.dt;
    const double steps = (length / c.speed + double(targets_.size()) * turn_s) / s_.dt;
    return std::size_t(std::min(steps, 1e12));
  }

  bool reached(const PlanarState& r, std::size_t k) const {
    const Eigen::Vector2d to = toward(r, targets_[k]);
    if (to.norm() <= reach_) return true;
    // Passed the line through waypoint k perpendicular to the incoming leg.
    const Eigen::Vector2d leg(r.rho * (targets_[k].theta - targets_[k - 1].theta), targets_[k].z - targets_[k - 1].z);
    return leg.dot(-to) >= 0;
  }

  // The sensor scans on every leg that starts or ends at an `inspect`
  // waypoint: the plan counts a cell covered by any inspect waypoint, and a
  // segment of a single cell (beside the seam, between obstacles) has no
  // leg inside it.
  bool onInspectionLeg(std::size_t k) const {
    return scans(plan_.waypoints[k - 1].kind) || scans(plan_.waypoints[k].kind);
  }

  // Distance to the legs around target k, each the unfolded straight line
  // between two waypoints mapped onto the surface.
  double deviation(const PlanarState& r, const Eigen::Vector3d& p, std::size_t k) const {
    double best = std::numeric_limits<double>::infinity();
    const std::size_t first = k >= 2 ? k - 2 : 0, last = std::min(k + 1, targets_.size() - 1);
    if (first == last) return (surface_.point(targets_[k].theta, targets_[k].z) - p).norm();
    for (std::size_t a = first; a < last; ++a) {
      const Eigen::Vector2d pa = toward(r, targets_[a]), pb = toward(r, targets_[a + 1]);
      const Eigen::Vector2d ab = pb - pa;
      const double t = ab.squaredNorm() > 0 ? std::clamp(-pa.dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const Eigen::Vector2d q = pa + t * ab;
      const Eigen::Vector3d on_path = surface_.point(r.theta + q.x() / r.rho, r.z + q.y());
      best = std::min(best, (on_path - p).norm());
    }
    return best;
  }

  void collectWorst() {
    std::vector<WorstPlace> w;
    for (const WorstPlace& p : worst_)
      if (p.deviation > 0) w.push_back(p);
    std::sort(w.begin(), w.end(), [](const WorstPlace& a, const WorstPlace& b) {
      return a.deviation != b.deviation ? a.deviation > b.deviation : a.waypoint < b.waypoint;
    });
    if (w.size() > s_.worst_places) w.resize(s_.worst_places);
    result_.worst = std::move(w);
  }

  const GridAssets& assets_;
  const Plan& plan_;
  TrackSettings s_;
  UnfoldedSurface surface_;
  WaypointController controller_;
  std::vector<WaypointTarget> targets_;
  std::vector<SensorSweep> sweep_;  // [0] inspection legs, [1] always on
  std::vector<WorstPlace> worst_;
  double reach_ = 0;
  TrackResult result_;
};

}  // namespace

void checkSettings(const TrackSettings& s) {
  const WaypointController controller(s.controller);  // --speed, --gain, --heading-threshold
  if (!(s.dt > 0) || !std::isfinite(s.dt)) throw InputError("--dt", "must be a positive time step in seconds");
  if (s.every < 1) throw InputError("--every", "must be at least 1");
  // The discrete heading loop e <- (1 - K dt) e diverges for K dt >= 2.
  if (!(s.controller.gain * s.dt < 2))
    throw InputError("--gain", "times --dt must stay below 2, or the heading error grows every step (gain " +
                                   std::to_string(s.controller.gain) + " 1/s, dt " + std::to_string(s.dt) + " s)");
  if (!(s.reach >= 0) || !std::isfinite(s.reach)) throw InputError("--reach", "must be a distance >= 0 in metres");
  if (!(s.sensor_width >= 0) || !std::isfinite(s.sensor_width))
    throw InputError("--sensor-width", "must be a positive width in metres");
}

TrackResult simulate(const GridAssets& assets, const Plan& plan, const TrackSettings& settings) {
  return Tracker(assets, plan, settings).run();
}

}  // namespace climbcover::track
