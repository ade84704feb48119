// The sensor line swept over the skin samples (issue 12), counting passes.
//
// Sensor model (paper section 3.1): a straight line of `sensor_width`,
// centred on the robot, in the tangent plane, perpendicular to the direction
// of travel. Its footprint on the skin is the line projected onto the skin:
// radially (towards the axis) for the grid's surface, which is the closest
// point on a surface of revolution; a SkinProjector can project onto
// something else (the mesh, CGAL, in skin_mesh.hpp). Between two poses the
// robot moves and turns linearly; the area the line covers is the union of
// the quadrilaterals between consecutive footprints, built in the skin's
// (theta, z) parameters from 2 K + 1 projected points of the line (K per
// half), with turns cut into steps of at most `max_turn_rad` so that turning
// in place sweeps the right disk sectors.
//
// Passes, not time steps: a sample counts one pass each time the line comes
// over it anew. Hits in one sweep (a run of consecutive scanning motions)
// separated by no more than `pass_gap` of travel (centre distance plus the
// line ends' turning) are the same pass; a new sweep (sensor off, then on
// again) always starts a new pass.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "climbcover/coverage/skin_samples.hpp"
#include "climbcover/plan/waypoint.hpp"  // the struct only: coverage does not link the plan stage

namespace climbcover::skin {

struct SensorPose {
  Eigen::Vector3d position{0, 0, 0};  // on the skin, mesh coordinates
  Eigen::Vector3d normal{0, 0, 1};    // outward unit normal
  Eigen::Vector3d heading{1, 0, 0};   // direction of travel (projected onto the tangent plane)
  bool scan = false;                  // the sensor is on from this pose to the next
};

// The plan's path as poses: at each waypoint the robot arrives with the
// heading of the leg it came along and turns in place to the next leg's
// (the paper's controller), so each waypoint gives two poses (one for the
// first and last). The sensor is on exactly while the robot is on a run (an
// inspection segment or a border pass, `scans`): along a leg between two
// waypoints of the same run, and turning in place at any waypoint of a run,
// its first and last included (the sensor is switched on at the run's first
// cell and off when the robot leaves its last: the turns into and out of
// the run scan their disc sectors; beside the seam, where no leg may go,
// they scan the half cell beyond the run's last waypoint).
std::vector<SensorPose> posesFromWaypoints(const GridAssets& assets, const std::vector<Waypoint>& waypoints);

// Maps a point near the skin to the skin (the footprint's projection).
class SkinProjector {
 public:
  virtual ~SkinProjector() = default;
  virtual Eigen::Vector3d project(const Eigen::Vector3d& p) const = 0;
};

struct SweepSettings {
  double sensor_width = 0.8;  // m (--sensor-width)
  bool always_on = false;     // ignore SensorPose::scan: the sensor scans on every motion
  int points_per_half = 2;    // K above
  double max_turn_rad = 0.035;  // 2 degrees
  double pass_gap = 0;          // m; 0: half the sensor width
  const SkinProjector* projector = nullptr;  // null: radial projection (a projector must be safe to call from two threads)
  // Threads that sweep parts of the path (1 to 8). The path is cut into
  // four parts a thread at motions with the sensor off, which the threads
  // take in order; each part starts from the state one sweeper would have
  // there (travel, sweep count), so the passes are those of one thread,
  // bit for bit.
  unsigned threads = 1;
  // A turn in place as one fan of its steps' triangles (turn_fan.hpp): the
  // same passes, a third of the work. False: step by step (the reference
  // the tests compare it with).
  bool fan_turns = true;
};

struct SweepResult {
  std::vector<std::uint16_t> passes;  // per sample (saturates at 65535)
  std::size_t sweeps = 0;             // runs of scanning motions
  double scanning_travel_m = 0;       // centre distance travelled with the sensor on
  std::size_t fanned_turns = 0;       // turns in place swept as one fan (SweepSettings::fan_turns)
};

// Throws InputError naming --sensor-width when the width is not positive or
// the line is wider than the aircraft (half the largest girth of the skin,
// where it would reach round to the far side, or the skin's axial length).
SweepResult countPasses(const SkinSamples& skin, const std::vector<SensorPose>& poses, const SweepSettings& settings);

}  // namespace climbcover::skin
