// The summary `prepare` prints at the end and `climbcover info` prints from
// the files: the facts a user checks first (did the grid cover the
// aircraft, at what resolution, how much of it can the robot walk on).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "climbcover/io/assets_io.hpp"

namespace climbcover::io {
namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string num(double v, int precision = 6) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

std::string vec(const Eigen::Vector3d& v) { return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

struct Stats {
  std::vector<std::size_t> per_label = std::vector<std::size_t>(256, 0);
  std::size_t surface = 0, traversable = 0;
  double r_min = INFINITY, r_max = -INFINITY;
};

Stats stats(const GridAssets& g) {
  Stats s;
  const std::size_t n = std::min(g.label.size(), g.radius.size());
  for (std::size_t k = 0; k < n; ++k) {
    ++s.per_label[g.label[k]];
    if (g.labels.traversable(g.label[k])) ++s.traversable;
    const float r = g.radius[k];
    if (std::isfinite(r)) {
      ++s.surface;
      s.r_min = std::min(s.r_min, double(r));
      s.r_max = std::max(s.r_max, double(r));
    }
  }
  return s;
}

double percent(std::size_t part, std::size_t whole) { return whole ? 100.0 * double(part) / double(whole) : 0.0; }

std::string pct(std::size_t part, std::size_t whole) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << percent(part, whole) << " %";
  return s.str();
}

// A provenance value as text, whatever JSON type a writer chose.
std::string text(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

const nlohmann::json* field(const nlohmann::json& obj, const char* key) {
  if (!obj.is_object()) return nullptr;
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

}  // namespace

std::string summary(const AssetsFile& a) {
  const GridAssets& grid = a.grid;
  const GridGeometry& g = grid.geometry;
  const Stats s = stats(grid);
  const std::size_t n = g.cells();
  std::ostringstream o;
  o << "grid:        " << g.i_max << " x " << g.j_max << " cells (theta rows x axial columns), " << n << " cells\n";
  o << "resolution:  dtheta " << num(g.dtheta * kDeg) << " deg (" << num(g.dtheta) << " rad), dz " << num(g.dz)
    << " m";
  if (s.surface) o << "; " << num(g.dtheta * s.r_max, 3) << " m of arc per row at the largest radius";
  o << "\n";
  o << "extent:      theta " << num(g.theta_min * kDeg) << " .. " << num((g.theta_min + g.i_max * g.dtheta) * kDeg)
    << " deg (seam at " << num(g.theta_min * kDeg) << "), axial " << num(g.z_min) << " .. "
    << num(g.z_min + g.j_max * g.dz) << " m (" << num(g.j_max * g.dz) << " m)\n";
  o << "frame:       origin " << vec(grid.frame.origin()) << ", axis " << vec(grid.frame.ez()) << ", up "
    << vec(grid.frame.ey()) << "\n";
  o << "surface:     " << s.surface << " cells with a radius (" << pct(s.surface, n) << ")";
  if (s.surface) o << ", radius " << num(s.r_min, 4) << " .. " << num(s.r_max, 4) << " m";
  o << "\n";
  o << "labels:      " << std::setw(3) << "id" << "  " << std::left << std::setw(16) << "name" << std::right
    << std::setw(10) << "cells" << "  " << std::setw(9) << "share" << "\n";
  for (const auto& l : grid.labels.all()) {
    o << "             " << std::setw(3) << int(l.id) << "  " << std::left << std::setw(16) << l.name << std::right
      << std::setw(10) << s.per_label[l.id] << "  " << std::setw(9) << pct(s.per_label[l.id], n)
      << (l.traversable ? "  traversable" : "") << (l.attached ? "  attached part" : "") << "\n";
  }
  o << "traversable: " << s.traversable << " cells (" << pct(s.traversable, n) << ")\n";
  if (const auto* holes = field(a.source, "holes")) {
    const auto* filled = field(*holes, "filled");
    const auto* empty = field(*holes, "empty");
    o << "holes:       " << (filled ? text(*filled) : "?") << " filled from their neighbours, "
      << (empty ? text(*empty) : "?") << " left empty\n";
  }
  if (const auto* input = field(a.source, "input")) {
    o << "source:      " << text(*input);
    if (const auto* sha = field(a.source, "sha256")) o << " (sha256 " << text(*sha) << ")";
    o << "\n";
  }
  if (const auto* rules = field(a.source, "rules")) o << "rules:       " << text(*rules) << "\n";
  if (a.history.is_array() && !a.history.empty()) {
    o << "history:     " << a.history.size() << (a.history.size() == 1 ? " edit" : " edits");
    const auto& last = a.history.back();
    if (const auto* action = field(last, "action")) {
      o << ", last: " << text(*action);
      if (const auto* input = field(last, "input")) o << " " << text(*input);
    }
    o << "\n";
  }
  return o.str();
}

nlohmann::ordered_json summaryJson(const AssetsFile& a) {
  const GridAssets& grid = a.grid;
  const GridGeometry& g = grid.geometry;
  const Stats s = stats(grid);
  const std::size_t n = g.cells();
  auto arr = [](const Eigen::Vector3d& v) { return nlohmann::ordered_json::array({v.x(), v.y(), v.z()}); };
  nlohmann::ordered_json j;
  j["i_max"] = g.i_max;
  j["j_max"] = g.j_max;
  j["cells"] = n;
  j["dtheta"] = g.dtheta;
  j["dtheta_deg"] = g.dtheta * kDeg;
  j["dz"] = g.dz;
  j["theta_min"] = g.theta_min;
  j["z_min"] = g.z_min;
  j["z_max"] = g.z_min + g.j_max * g.dz;
  j["frame"] = {{"origin", arr(grid.frame.origin())}, {"axis", arr(grid.frame.ez())}, {"up", arr(grid.frame.ey())}};
  j["surface_cells"] = s.surface;
  if (s.surface) {
    j["radius_min"] = s.r_min;
    j["radius_max"] = s.r_max;
  }
  nlohmann::ordered_json labels = nlohmann::ordered_json::array();
  for (const auto& l : grid.labels.all())
    labels.push_back({{"id", int(l.id)},
                      {"name", l.name},
                      {"cells", s.per_label[l.id]},
                      {"percent", percent(s.per_label[l.id], n)},
                      {"traversable", l.traversable},
                      {"attached", l.attached}});
  j["labels"] = std::move(labels);
  j["traversable_cells"] = s.traversable;
  j["source"] = nlohmann::ordered_json(a.source);
  j["history_entries"] = a.history.is_array() ? a.history.size() : 0;
  return j;
}

}  // namespace climbcover::io
