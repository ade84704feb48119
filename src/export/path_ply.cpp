#include "climbcover/export/path_ply.hpp"

#include "climbcover/export/number_format.hpp"

namespace climbcover::io {
namespace {

void appendColour(std::string& out, const Rgb& c) {
  for (std::uint8_t v : c) {
    out += ' ';
    out += std::to_string(int(v));
  }
}

const Rgb& colourOf(WaypointKind k) {
  return k == WaypointKind::inspect ? kInspectColour : k == WaypointKind::border ? kBorderColour : kConnectColour;
}

// A step along one scanning run takes its colour; any other step is connecting.
const Rgb& stepColour(const Waypoint& a, const Waypoint& b) {
  return a.kind == b.kind && a.segment == b.segment ? colourOf(a.kind) : kConnectColour;
}

}  // namespace

std::string pathPly(const Plan& plan) {
  const auto& w = plan.waypoints;
  const std::size_t edges = w.empty() ? 0 : w.size() - 1;
  std::string out;
  out.reserve(512 + w.size() * 90 + edges * 24);
  out += "ply\nformat ascii 1.0\n";
  out += "comment climbcover plan version 1: the inspection path, one vertex per waypoint in travel order\n";
  out += "comment red: inspection segments, violet: border passes, brown: connecting segments\n";
  out += "element vertex " + std::to_string(w.size()) + "\n";
  for (const char* p : {"x", "y", "z", "nx", "ny", "nz"}) out += std::string("property float ") + p + "\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element edge " + std::to_string(edges) + "\n";
  out += "property int vertex1\nproperty int vertex2\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";
  for (const Waypoint& p : w) {
    const double v[6] = {p.position.x(), p.position.y(), p.position.z(), p.normal.x(), p.normal.y(), p.normal.z()};
    for (int k = 0; k < 6; ++k) {
      if (k) out += ' ';
      appendFixed(out, v[k], 6);
    }
    appendColour(out, colourOf(p.kind));
    out += '\n';
  }
  for (std::size_t n = 0; n < edges; ++n) {
    out += std::to_string(n);
    out += ' ';
    out += std::to_string(n + 1);
    appendColour(out, stepColour(w[n], w[n + 1]));
    out += '\n';
  }
  return out;
}

}  // namespace climbcover::io
