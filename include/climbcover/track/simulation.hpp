// The tracking simulation (issue 8, paper section 4.2): the unicycle of
// unicycle.hpp fed the plan's waypoints one by one, with a fixed time step.
// At every step the robot's true planar state gives its 3D pose on the
// surface (UnfoldedSurface::pose), and the controller sees only what a real
// robot's odometry would give: that pose turned back into (theta, z, psi)
// by eq. (7) (PlanarFrame::state).
//
// Waypoint n counts as reached when the robot is within `reach` of it, or
// has passed the line through it perpendicular to the leg from n-1 (so a
// segment's last cell is driven over, not stopped short of; see
// docs/tracking.md). Then n+1 becomes the target.
//
// Measured per step, all from the robot's true pose:
//   deviation  the 3D distance from the robot to the planned path, that is
//              the unfolded straight line between consecutive waypoints
//              mapped onto the surface (so a robot on that line deviates 0),
//              over the legs around the current target (n-2 .. n+1);
//   sweep      the cells under the sensor line (sensor_sweep.hpp) while the
//              robot is on an inspection leg (one end or both `inspect`),
//              and, separately, with the sensor always on;
//   seam       a crossing when theta leaves [theta_min, theta_min + 2 pi).
#pragma once
#include <cstddef>
#include <vector>

#include "climbcover/plan/planner.hpp"
#include "climbcover/track/planar_state.hpp"
#include "climbcover/track/pose.hpp"
#include "climbcover/track/unicycle.hpp"

namespace climbcover::track {

struct TrackSettings {
  ControllerSettings controller;
  double dt = 0.05;                          // s (--dt)
  double sensor_width = 0;                   // m, 0: the plan's (--sensor-width)
  double lever = PlanarFrame::kDefaultLever;  // m, eq. (7)'s P2 distance
  double reach = 0;                          // m, 0: one step, speed * dt (--reach)
  std::size_t max_steps = 0;                 // 0: four times the expected steps (--max-steps)
  std::size_t every = 1;                     // keep every N-th step in samples (--every)
  std::size_t worst_places = 5;
};

struct TrackSample {
  double time = 0;
  PlanarState state;  // as eq. (7) gives it from the pose
  Pose pose;
  int waypoint = 0;  // the target, an index into Plan::waypoints (path.csv's row - 1)
};

struct WorstPlace {
  int waypoint = 0;  // the target while the error was largest
  CellIndex cell;
  double time = 0, deviation = 0;
  PlanarState state;
  Eigen::Vector3d position{0, 0, 0};
};

inline constexpr std::size_t kMaxUnswept = 100;

struct TrackResult {
  bool completed = false;
  std::size_t steps = 0, max_steps = 0;
  int last_target = 0;  // when not completed: the waypoint the robot was heading for
  double time_s = 0, distance_m = 0;
  double mean_deviation_m = 0, max_deviation_m = 0;
  double sensor_width = 0;
  std::size_t free_cells = 0, planned_free_cells = 0;  // all free cells; those the plan covers
  std::size_t swept_free_cells = 0;                    // on inspection legs
  std::size_t swept_free_cells_always_on = 0;          // sensor on all the time
  std::size_t seam_crossings = 0;
  std::vector<WorstPlace> worst;  // largest deviation per target, descending
  std::vector<TrackSample> samples;
  std::vector<std::uint8_t> swept;  // per cell, on inspection legs
  std::vector<CellIndex> unswept;   // free cells not swept, the first kMaxUnswept in grid order
};

// Throws InputError naming the option (--speed, --gain, --heading-threshold,
// --dt, --every, --reach, --sensor-width) for settings that cannot run.
void checkSettings(const TrackSettings& settings);

// Throws InputError naming the option for bad settings (see WaypointController,
// SensorSweep; --dt, --every, --reach) and for a plan without waypoints.
// A controller that does not finish within max_steps returns completed = false.
TrackResult simulate(const GridAssets& assets, const Plan& plan, const TrackSettings& settings);

}  // namespace climbcover::track
