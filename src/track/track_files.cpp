#include "climbcover/track/track_files.hpp"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace climbcover::track {
namespace {

// Fixed decimals, "-0.000" as "0.000", locale-free: the same as export's
// number_format (which this library cannot use: export depends on track).
void appendFixed(std::string& out, double value, int decimals) {
  if (!std::isfinite(value)) {
    out += "nan";
    return;
  }
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) throw std::runtime_error("number too large to format");
  const char* begin = buf;
  if (*begin == '-') {
    bool zero = true;
    for (const char* c = begin + 1; c != r.ptr; ++c) zero = zero && (*c == '0' || *c == '.');
    if (zero) ++begin;
  }
  out.append(begin, std::size_t(r.ptr - begin));
}

double share(std::size_t part, std::size_t whole) { return whole ? double(part) / double(whole) : 1.0; }

const char* name(ArcFormula f) { return f == ArcFormula::paper ? "paper" : "arc"; }

}  // namespace

std::string trackCsv(const TrackResult& r) {
  std::string out;
  out.reserve(64 + r.samples.size() * 150);
  out += kTrackCsvHeader;
  out += '\n';
  for (const TrackSample& s : r.samples) {
    const Eigen::Quaterniond& q = s.pose.orientation;
    appendFixed(out, s.time, 6);
    for (double v : {s.state.theta, s.state.z, s.state.psi, s.pose.position.x(), s.pose.position.y(),
                     s.pose.position.z()}) {
      out += ',';
      appendFixed(out, v, 6);
    }
    for (double v : {q.x(), q.y(), q.z(), q.w()}) {
      out += ',';
      appendFixed(out, v, 9);
    }
    out += ',';
    out += std::to_string(s.waypoint);
    out += '\n';
  }
  return out;
}

std::string trackJson(const TrackResult& r, const TrackSettings& s) {
  nlohmann::ordered_json j;
  j["format"] = "climbcover-track";
  j["version"] = 1;
  j["completed"] = r.completed;
  j["steps"] = r.steps;
  j["time_s"] = r.time_s;
  j["distance_m"] = r.distance_m;
  j["deviation_m"] = {{"mean", r.mean_deviation_m}, {"max", r.max_deviation_m}};
  j["sensor_width_m"] = r.sensor_width;
  j["coverage"] = {{"free_cells", r.free_cells},
                   {"swept_free_cells", r.swept_free_cells},
                   {"swept_share", share(r.swept_free_cells, r.free_cells)},
                   {"planned_free_cells", r.planned_free_cells},
                   {"planned_share", share(r.planned_free_cells, r.free_cells)},
                   {"swept_free_cells_sensor_always_on", r.swept_free_cells_always_on}};
  j["seam_crossings"] = r.seam_crossings;
  const ControllerSettings& c = s.controller;
  j["settings"] = {{"speed", c.speed},
                   {"gain", c.gain},
                   {"heading_threshold", c.heading_threshold},
                   {"formula", name(c.formula)},
                   {"dt", s.dt},
                   {"reach", s.reach > 0 ? s.reach : c.speed * s.dt},
                   {"lever", s.lever},
                   {"max_steps", r.max_steps},
                   {"every", s.every}};
  nlohmann::ordered_json worst = nlohmann::ordered_json::array();
  for (const WorstPlace& w : r.worst)
    worst.push_back({{"waypoint", w.waypoint},
                     {"i", w.cell.i},
                     {"j", w.cell.j},
                     {"time_s", w.time},
                     {"deviation_m", w.deviation},
                     {"theta", w.state.theta},
                     {"axial", w.state.z},
                     {"x", w.position.x()},
                     {"y", w.position.y()},
                     {"z", w.position.z()}});
  j["largest_deviations"] = std::move(worst);
  nlohmann::ordered_json unswept = nlohmann::ordered_json::array();
  for (const CellIndex& c : r.unswept) unswept.push_back({c.i, c.j});
  j["unswept_free_cells"] = std::move(unswept);  // [i, j], at most kMaxUnswept
  return j.dump(2) + "\n";
}

}  // namespace climbcover::track
