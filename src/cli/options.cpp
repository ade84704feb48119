#include "options.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "climbcover/core/error.hpp"

namespace climbcover::cli {

std::vector<double> parseNumbers(const std::string& text, std::size_t n, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    if (used == 0 || used != item.size() || !std::isfinite(x))
      throw InputError(option, "'" + text + "' is not a list of " + std::to_string(n) + " numbers separated by commas");
    v.push_back(x);
  }
  if (v.size() != n)
    throw InputError(option, "'" + text + "' needs exactly " + std::to_string(n) + " numbers separated by commas");
  return v;
}

Eigen::Vector3d parseVector3(const std::string& text, const std::string& option) {
  const auto v = parseNumbers(text, 3, option);
  return {v[0], v[1], v[2]};
}

std::string formatMs(double ms) {
  char buf[32];
  if (ms >= 1000)
    std::snprintf(buf, sizeof buf, "%.2f s", ms / 1000);
  else
    std::snprintf(buf, sizeof buf, "%.1f ms", ms);
  return buf;
}

}  // namespace climbcover::cli
