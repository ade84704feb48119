#include "climbcover/plan/waypoint.hpp"

namespace climbcover {

std::string_view name(WaypointKind kind) {
  switch (kind) {
    case WaypointKind::inspect:
      return "inspect";
    case WaypointKind::connect:
      return "connect";
    case WaypointKind::border:
      return "border";
  }
  return "unknown";
}

std::optional<WaypointKind> parseWaypointKind(std::string_view text) {
  for (WaypointKind k : {WaypointKind::inspect, WaypointKind::connect, WaypointKind::border})
    if (text == name(k)) return k;
  return std::nullopt;
}

Waypoint makeWaypoint(const GridAssets& assets, CellIndex cell, WaypointKind kind, int segment) {
  Waypoint w;
  w.cell = cell;
  w.kind = kind;
  w.segment = segment;
  w.position = assets.point(cell.i, cell.j);
  w.normal = assets.normalAt(cell.i, cell.j);
  return w;
}

}  // namespace climbcover
