// The cells the sensor line actually passes over (paper section 3.1: the
// line is perpendicular to the direction of travel, centred on the robot).
// A cell counts as swept when its centre lies under the line at some moment,
// the same rule the plan's coverage uses for an ideal robot (a cell within
// delta_j columns of an inspection waypoint of its row).
//
// The line is w wide in the unfolded plane (arc length rho * theta against
// z, rho = R under the robot). Between two states the motion is cut into
// sub-steps that move no point of the line by more than `resolution`, and a
// centre within resolution / 2 of a sub-step's line (and within w / 2 of its
// middle along it) is swept: nothing the line crosses is missed, and nothing
// farther than resolution / 2 from it is counted.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/track/planar_state.hpp"

namespace climbcover::track {

class SensorSweep {
 public:
  // Throws InputError naming --sensor-width when the width is not positive.
  // `resolution` defaults to an eighth of the smaller cell side at radius `rho_ref`.
  SensorSweep(const GridGeometry& geometry, double width, double rho_ref, double resolution = 0);

  double width() const { return width_; }
  double resolution() const { return resolution_; }

  // The line at one state (the robot standing still).
  void place(const PlanarState& s);
  // The line moving from `a` to `b` (a itself already placed).
  void move(const PlanarState& a, const PlanarState& b);

  const std::vector<std::uint8_t>& swept() const { return swept_; }
  // Swept cells among those where `mask` is non-zero.
  std::size_t countSwept(const std::vector<std::uint8_t>& mask) const;

 private:
  GridGeometry g_;
  double width_, resolution_;
  std::vector<std::uint8_t> swept_;
};

}  // namespace climbcover::track
