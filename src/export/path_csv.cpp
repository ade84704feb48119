#include "climbcover/export/path_csv.hpp"

#include "climbcover/export/number_format.hpp"

namespace climbcover::io {

std::string pathCsv(const GridGeometry& g, const Plan& plan) {
  std::string out;
  out.reserve(64 + plan.waypoints.size() * 110);
  out += kPathCsvHeader;
  out += '\n';
  for (const Waypoint& w : plan.waypoints) {
    out += name(w.kind);
    out += ',';
    out += std::to_string(w.segment);
    out += ',';
    out += std::to_string(w.cell.i);
    out += ',';
    out += std::to_string(w.cell.j);
    for (double v : {g.theta(w.cell.i), g.axial(w.cell.j), w.position.x(), w.position.y(), w.position.z(),
                     w.normal.x(), w.normal.y(), w.normal.z()}) {
      out += ',';
      appendFixed(out, v, 6);
    }
    out += '\n';
  }
  return out;
}

}  // namespace climbcover::io
