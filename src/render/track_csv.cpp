#include "climbcover/render/track_csv.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "climbcover/core/error.hpp"

namespace climbcover::render {
namespace {

double number(const std::string& field, const std::string& source, std::size_t line, int column) {
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (field.empty() || end != field.c_str() + field.size() || !std::isfinite(v))
    throw InputError(source, "line " + std::to_string(line) + ", field " + std::to_string(column + 1) + ": '" +
                                 field + "' is not a finite number");
  return v;
}

}  // namespace

Track parseTrackCsv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(source, "is empty (expected the header " + std::string(kTrackHeader) + ")");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kTrackHeader) throw InputError(source, "line 1: the header must be " + std::string(kTrackHeader));
  Track t;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, ',');) f.push_back(field);
    if (!line.empty() && line.back() == ',') f.push_back("");
    if (f.size() != 12)
      throw InputError(source, "line " + std::to_string(n) + ": " + std::to_string(f.size()) + " fields, expected 12");
    // Every field must be a number, even those not drawn: a broken row is
    // a broken file, not a sample to guess at.
    for (int c = 0; c < 12; ++c) number(f[std::size_t(c)], source, n, c);
    TrackSample s;
    s.time_s = number(f[0], source, n, 0);
    s.theta = number(f[1], source, n, 1);
    s.axial = number(f[2], source, n, 2);
    s.position = {number(f[4], source, n, 4), number(f[5], source, n, 5), number(f[6], source, n, 6)};
    s.orientation = Eigen::Quaterniond(number(f[10], source, n, 10), number(f[7], source, n, 7),
                                       number(f[8], source, n, 8), number(f[9], source, n, 9));
    t.samples.push_back(s);
  }
  return t;
}

}  // namespace climbcover::render
