#include "climbcover/export/path_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>

#include "climbcover/export/number_format.hpp"

namespace climbcover::io {

std::string pathCsv(const GridGeometry& g, const Plan& plan) {
  std::string out;
  out.reserve(64 + plan.waypoints.size() * 110);
  out += kPathCsvHeader;
  out += '\n';
  // A line at a time in a local buffer, one append each: appending number
  // by number was a third of writing the file.
  char line[16 + 3 * 12 + 8 * (kFixedMaxChars + 1) + 1];
  for (const Waypoint& w : plan.waypoints) {
    const std::string_view kind = name(w.kind);  // "inspect", "connect", "border"
    char* p = line;
    std::memcpy(p, kind.data(), std::min<std::size_t>(kind.size(), 16));
    p += std::min<std::size_t>(kind.size(), 16);
    for (const long v : {long(w.segment), long(w.cell.i), long(w.cell.j)}) {
      *p++ = ',';
      p = std::to_chars(p, p + 12, v).ptr;
    }
    for (double v : {g.theta(w.cell.i), g.axial(w.cell.j), w.position.x(), w.position.y(), w.position.z(),
                     w.normal.x(), w.normal.y(), w.normal.z()}) {
      *p++ = ',';
      p = formatFixed(p, v, 6);
    }
    *p++ = '\n';
    out.append(line, std::size_t(p - line));
  }
  return out;
}

}  // namespace climbcover::io
