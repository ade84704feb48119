#include "climbcover/export/path_ply.hpp"

#include <charconv>

#include "climbcover/export/number_format.hpp"

namespace climbcover::io {
namespace {

// " r g b" at p; returns the end (at most 12 characters).
char* writeColour(char* p, const Rgb& c) {
  for (std::uint8_t v : c) {
    *p++ = ' ';
    p = std::to_chars(p, p + 3, int(v)).ptr;
  }
  return p;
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
  // A line at a time in a local buffer, one append each (path_csv.cpp).
  char line[6 * (kFixedMaxChars + 1) + 2 * 24 + 16];
  for (const Waypoint& p : w) {
    const double v[6] = {p.position.x(), p.position.y(), p.position.z(), p.normal.x(), p.normal.y(), p.normal.z()};
    char* c = line;
    for (int k = 0; k < 6; ++k) {
      if (k) *c++ = ' ';
      c = formatFixed(c, v[k], 6);
    }
    c = writeColour(c, colourOf(p.kind));
    *c++ = '\n';
    out.append(line, std::size_t(c - line));
  }
  for (std::size_t n = 0; n < edges; ++n) {
    char* c = std::to_chars(line, line + 24, n).ptr;
    *c++ = ' ';
    c = std::to_chars(c, c + 24, n + 1).ptr;
    c = writeColour(c, stepColour(w[n], w[n + 1]));
    *c++ = '\n';
    out.append(line, std::size_t(c - line));
  }
  return out;
}

}  // namespace climbcover::io
