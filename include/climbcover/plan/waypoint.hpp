// Waypoints W (paper Definition 3.3): a grid cell of the path and its 3D
// pose, given by the inverse transform (eq. 1) of the grid assets: the point
// at radius R(i, j), angle theta(i), axial position z(j), and the normal N(i, j).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string_view>

#include "climbcover/core/grid.hpp"

namespace climbcover {

enum class WaypointKind : std::uint8_t {
  inspect,  // on an inspection segment p_k: the sensor scans here
  connect,  // on a connecting segment d_{k1,k2} (or the start cell): transit only
  border,   // on a border pass (border_pass.hpp): the sensor scans here too
};
// The sensor scans on `inspect` and `border` waypoints.
inline bool scans(WaypointKind kind) { return kind != WaypointKind::connect; }
// "inspect" / "connect" / "border", as written in path.csv.
std::string_view name(WaypointKind kind);
std::optional<WaypointKind> parseWaypointKind(std::string_view text);

struct Waypoint {
  CellIndex cell;
  WaypointKind kind = WaypointKind::inspect;
  // p_k's index in S; for `border`, the pass's index in Plan::borders; for
  // `connect`, the index of the run it leads to (a p_k, or a border pass
  // when the next scanning waypoint is `border`).
  int segment = -1;
  Eigen::Vector3d position{0, 0, 0};
  Eigen::Vector3d normal{0, 0, 0};
};

Waypoint makeWaypoint(const GridAssets& assets, CellIndex cell, WaypointKind kind, int segment);

}  // namespace climbcover
