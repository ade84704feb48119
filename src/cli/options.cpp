#include "options.hpp"

#include "climbcover/core/error.hpp"
#include "climbcover/export/plan_folder.hpp"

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

PlanOutput planOutput(const std::filesystem::path& plan_dir, const std::string& output, const io::FolderKind& kind) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(plan_dir)) throw InputError(plan_dir.string(), "is not a folder (pass the folder `plan` wrote)");
  if (!io::isPlanFolder(plan_dir))
    throw InputError((plan_dir / "plan.json").string(), "not found: " + plan_dir.string() + " is not a plan folder");
  PlanOutput p;
  p.dir = output.empty() ? plan_dir : fs::path(output);
  std::error_code ec;
  p.in_plan = fs::weakly_canonical(p.dir, ec) == fs::weakly_canonical(plan_dir, ec);
  if (!p.in_plan) io::AtomicDir::checkReplaceable(p.dir, kind);
  return p;
}

}  // namespace climbcover::cli
