#include "climbcover/coverage/sweep.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <exception>
#include <string>
#include <atomic>
#include <future>
#include <thread>

#include "climbcover/core/error.hpp"

#include "sweeper.hpp"

namespace climbcover::skin {
namespace {

using detail::Sweeper;

void checkWidth(const SkinSamples& skin, double width) {
  if (!(width > 0) || !std::isfinite(width)) throw InputError("--sensor-width", "must be a positive width in metres");
  // From the positions when the samples have them (the mesh's skin has no
  // grid R), else the grid surface's R (the same up to the float rounding of
  // a position, about 1e-7 of it).
  double rho_max = skin.has_points ? 0 : skin.rho_max;
  if (skin.has_points)
    for (const SkinSample& s : skin.samples)
      rho_max = std::max(rho_max, skin.frame.toCylindrical(s.position.cast<double>()).rho);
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
  const auto scan = [&](std::size_t n) { return settings.always_on || poses[n].scan; };
  const std::size_t motions = poses.size() > 1 ? poses.size() - 1 : 0;
  const auto run = [&](Sweeper& s, std::size_t from, std::size_t to) {
    for (std::size_t n = from; n < to; ++n) s.motion(poses[n], poses[n + 1], scan(n));
  };
  // Parts cut at motions with the sensor off (a sweep never spans one),
  // near every quarter of the path per thread, taken by the threads in
  // order as each finishes its last: the cost of a motion varies (a turn
  // fan, a long leg), so equal halves by count left one thread idle for up
  // to a third of the sweep. One part: no thread.
  std::vector<std::size_t> starts = {0};
  if (settings.threads > 1 && motions >= 64) {
    const std::size_t parts = 4 * std::size_t(std::min(settings.threads, 8u));
    for (std::size_t k = 1; k < parts; ++k)
      for (std::size_t n = std::max(k * motions / parts, starts.back() + 1); n < motions; ++n)
        if (!scan(n)) {
          starts.push_back(n);
          break;
        }
  }
  starts.push_back(motions);
  const std::size_t parts = starts.size() - 1;
  if (parts == 1) {
    const detail::SampleCoords coords(skin);
    Sweeper sweeper(skin, settings, &coords);
    run(sweeper, 0, motions);
    return sweeper.take();
  }
  // One dry pass (the state at each part's start, and the totals) on this
  // thread while the first worker sweeps part 0, which starts from the
  // initial state; a part after it waits for the pass (a fraction of one
  // part's time).
  std::vector<Sweeper::State> at(parts);
  Sweeper dry(skin, settings, nullptr);
  const detail::SampleCoords coords(skin);
  std::promise<void> states;
  const std::shared_future<void> states_ready = states.get_future().share();
  const std::size_t workers = std::min<std::size_t>(settings.threads, parts);
  std::vector<SweepResult> results(workers);
  std::vector<std::exception_ptr> failures(workers);
  std::atomic<std::size_t> next{0};
  const auto work = [&](std::size_t w) {
    try {
      Sweeper s(skin, settings, &coords);
      for (std::size_t p = next++; p < parts; p = next++) {  // increasing parts per worker
        if (p > 0) {
          states_ready.wait();
          s.resumeAt(at[p]);
        }
        run(s, starts[p], starts[p + 1]);
      }
      results[w] = s.take();
    } catch (...) {
      failures[w] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t w = 1; w < workers; ++w) threads.emplace_back(work, w);
  std::exception_ptr dry_failure;
  try {
    for (std::size_t p = 0; p < parts; ++p) {
      at[p] = dry.state();
      run(dry, starts[p], starts[p + 1]);
    }
  } catch (...) {  // no worker may wait for ever, nor take another part
    dry_failure = std::current_exception();
    next = parts;
  }
  states.set_value();
  if (!dry_failure) work(0);
  for (std::thread& t : threads) t.join();
  if (dry_failure) std::rethrow_exception(dry_failure);
  for (const std::exception_ptr& f : failures)
    if (f) std::rethrow_exception(f);
  SweepResult total = dry.take();  // sweeps and scanning travel of the whole path
  total.passes = std::move(results[0].passes);
  total.fanned_turns = results[0].fanned_turns;
  for (std::size_t w = 1; w < workers; ++w) {
    for (std::size_t k = 0; k < total.passes.size(); ++k)
      total.passes[k] = std::uint16_t(std::min<unsigned>(65535u, unsigned(total.passes[k]) + results[w].passes[k]));
    total.fanned_turns += results[w].fanned_turns;
  }
  return total;
}

}  // namespace climbcover::skin
